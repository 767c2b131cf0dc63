#pragma once
// What the SLQ solver is asked to do: the horizon, the cost weights, the iteration's knobs.
// All of it is the config's (planner.*, filled by config::slq_settings: the schema declares
// each default once); here it is unset (0, NaN) and the solver refuses it so. The solver's own
// knobs (the seed's limit, the line search, the regularization) are SolverKnobs, which the
// schema embeds whole as planner.solver and gives its defaults there.
#include <cmath>

#include "core/model/quad_model.hpp"
#include "core/slq/quadratic_costs.hpp"

namespace hoop::slq {

enum class Integrator { kConstantAcceleration, kRk4 };

struct SlqWeights {
  StateWeights q = StateWeights::Zero();    // running, about the goal
  InputWeights r = InputWeights::Zero();    // input, about hover
  StateWeights h = StateWeights::Zero();    // terminal, about the goal
  StateWeights w_p = StateWeights::Zero();  // waypoint
  double rho = NAN;                         // 1/s², waypoint time window sharpness
};

struct SolverKnobs {
  // The cold seed's LQR acts on the position error saturated to this many metres per axis:
  // LQR about hover is only meaningful near hover, and a far goal must not make it flip
  // (planner.solver.seed_position_error_limit).
  double seed_position_error_limit = NAN;
  // Line search: α = 1, then times `line_search_factor`, at most `line_search_steps` tries
  // (planner.solver.line_search_steps, .line_search_factor).
  int line_search_steps = 0;
  double line_search_factor = NAN;
  // Regularization of the backward pass's input Hessian, as a fraction of its largest diagonal
  // entry: 0 until a Cholesky fails or a line search finds no lower cost, then raised by
  // `regularization_growth` from `regularization_min` (and lowered again after successes);
  // past `regularization_max` the solve stops with no progress (planner.solver.regularization_*).
  double regularization_min = NAN;
  double regularization_growth = NAN;
  double regularization_max = NAN;
  bool operator==(const SolverKnobs&) const = default;
};

struct SlqSettings {
  int knots = 0;           // N: inputs u_0..u_{N-1}, states x_0..x_N (planner.horizon / step)
  double dt = NAN;         // s (planner.step)
  int max_iterations = 0;  // planner.iterations
  double tolerance = NAN;  // stop when |ΔJ| / J falls below this (planner.tolerance)
  Integrator integrator = Integrator{};  // planner.integrator
  SlqWeights weights;
  SolverKnobs solver;  // planner.solver
};

}  // namespace hoop::slq
