#pragma once
// SLQ-MPC (sequential linear-quadratic, iLQR family; paper §II, §IV-A). One iteration:
//   linearize the discretized model along the nominal trajectory (analytic Jacobians),
//   expand the cost to second order, run the backward Riccati pass (Cholesky of the input
//   Hessian, with a shift that grows when it is not positive definite or a line search found
//   no lower cost, and shrinks after successes), then a forward
//   line search over u = u_nom + α l + K (x − x_nom) with input limits, accepting only a lower
//   cost. The seed is the infinite-horizon LQR about hover at the goal rolled out from x0; a
//   warm start shifts the previous plan by the elapsed time and pads it with the goal hover.
//
// Everything is sized at construction; solve() does not allocate, lock or read a clock
// (a clock may be injected for the timing figures). Same inputs, same plan, bit for bit.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/quad_model.hpp"
#include "core/slq/cost_term.hpp"
#include "core/slq/lqr.hpp"
#include "core/slq/plan.hpp"
#include "core/slq/quadratic_costs.hpp"
#include "core/slq/slq_settings.hpp"
#include "core/slq/waypoint.hpp"
#include "core/util/result.hpp"

namespace hoop::slq {

struct SlqProblem {
  model::State x0;
  double t0 = 0.0;  // absolute time of x0 (s); a warm start shifts by the change in t0
  model::State goal;
  const WaypointTrajectory* waypoint = nullptr;  // none: fly to the goal
  // The collective thrust this plan may use (N, the model's units): what the vehicle can give
  // as the flight software has learned it. 0: the vehicle's thrust_max. It is kept within
  // [1.01 × hover, thrust_max].
  double thrust_max = 0.0;
};

enum class Start { kCold, kWarm };
enum class SolveStatus { kConverged, kIterationLimit, kNoProgress };

enum class SolveErrorCode {
  kNonFiniteState,     // x0[index] = value
  kNonFiniteGoal,      // goal[index] = value
  kNonFiniteTime,      // t0 = value
  kNonFiniteWaypoint,  // the waypoint at knot `index` (or its crossing time, index -1)
  kNonFiniteWeights,   // weight entry `index` (Q 0-11, R 12-15, H 16-27, W_p 28-39, rho 40)
  kDiverged,           // the rollout left the finite numbers at knot `index`
  kNoSeed,             // the LQR seed could not be computed (weights make it ill-posed)
};

// Allocation-free on the solver's path; describe() formats it for humans (it allocates).
struct SolveError {
  SolveErrorCode code;
  int index = 0;
  double value = 0.0;
  std::string describe() const;
};

struct SolveReport {
  static constexpr int kMaxRecorded = 64;
  SolveStatus status = SolveStatus::kIterationLimit;
  int iterations = 0;  // iterations run (each: linearize, backward, line search)
  // cost[0]: the seed; cost[i]: after iteration i (recorded up to kMaxRecorded - 1).
  std::array<double, kMaxRecorded> cost{};
  double final_cost = 0.0;
  double last_alpha = 0.0;      // step of the last accepted line search
  double regularization = 0.0;  // shift in force at the end
  int rejected_line_searches = 0;
  bool warm_fell_back = false;  // asked warm, but the warm seed diverged: seeded cold
  // Nanoseconds per phase, summed over the solve; zero without a clock.
  std::int64_t seed_ns = 0, linearize_ns = 0, backward_ns = 0, line_search_ns = 0, total_ns = 0;
};

class SlqSolver {
 public:
  using Clock = std::int64_t (*)();  // monotonic nanoseconds
  static constexpr int kMaxExtraTerms = 8;

  // Throws std::invalid_argument naming the offending setting (see validate()).
  SlqSolver(const model::QuadParams& params, const SlqSettings& settings);

  // The first problem with the weights, or nothing.
  static std::optional<SolveError> validate_weights(const SlqWeights& weights);

  Result<SolveReport, SolveError> solve(const SlqProblem& problem, Start start);
  const Plan& plan() const { return plan_; }

  // Replaces the weights (and the LQR seed gain); refuses non-finite or negative ones.
  std::optional<SolveError> set_weights(const SlqWeights& weights);
  // An extra cost term (non-owning), e.g. an obstacle; at most kMaxExtraTerms.
  void add_term(CostTerm* term);
  void set_clock(Clock clock) { clock_ = clock; }

  const SlqSettings& settings() const { return settings_; }
  const model::QuadModel& model() const { return model_; }
  const model::Input& input_min() const { return u_min_; }
  const model::Input& input_max() const { return u_max_; }
  const LqrGain& lqr_gain() const { return lqr_gain_; }

  // The iteration's steps, public for tests and diagnostics; solve() is begin() followed by
  // iterations of linearize(), backward(), rollout() / accept().
  Result<double, SolveError> begin(const SlqProblem& problem, Start start);  // seed cost
  void linearize();
  bool backward();  // false when no shift makes the input Hessian positive definite
  // Expected change of the cost along α, to first order: Σ lᵀ Q_u (negative for descent).
  double expected_first_order() const { return expected_first_order_; }
  double expected_second_order() const { return expected_second_order_; }
  // Rolls out the candidate for step α; returns its cost (+inf when it diverges).
  double rollout(double alpha);
  void accept();  // the candidate becomes the nominal
  double nominal_cost() const { return nominal_cost_; }
  const std::vector<model::State>& nominal_states() const { return x_nom_; }
  const std::vector<model::Input>& nominal_inputs() const { return u_nom_; }

 private:
  struct Gains {
    std::vector<FeedbackGain> k;
    std::vector<model::Input> l;
  };

  model::State step(const model::State& x, const model::Input& u) const;
  model::State step(const model::State& x, const model::Input& u, model::Jacobians& jac) const;
  model::Input clamp(const model::Input& u) const;
  double stage_cost(const Knot& knot, const model::State& x, const model::Input& u) const;
  void seed_references(Start start, double t0);
  bool update_lqr(double yaw);
  std::int64_t now() const { return clock_ ? clock_() : 0; }

  model::QuadModel model_;
  SlqSettings settings_;
  int n_;
  double dt_;
  model::Input u_min_, u_max_, u_hover_;
  double thrust_max_ = 0.0;  // the vehicle's: the most any problem may ask for

  GoalCost goal_cost_;
  InputCost input_cost_;
  WaypointCost waypoint_cost_;
  std::array<CostTerm*, 3 + kMaxExtraTerms> terms_{};
  int term_count_ = 0;

  LqrGain lqr_gain_ = LqrGain::Zero();
  double lqr_yaw_ = 0.0;
  bool lqr_valid_ = false;

  double t0_ = 0.0;
  model::State x0_;
  std::vector<model::State> x_nom_, x_cand_;
  std::vector<model::Input> u_nom_, u_cand_;
  Gains gains_;
  std::vector<model::StateMatrix> a_;
  std::vector<model::InputMatrix> b_;
  std::vector<KnotExpansion> expansion_;
  double nominal_cost_ = 0.0;
  double expected_first_order_ = 0.0;
  double expected_second_order_ = 0.0;
  double regularization_ = 0.0;
  bool linearized_ = false;
  bool cold_seed_ = false;       // the rollout in progress is the cold seed (saturated LQR error)
  bool warm_fell_back_ = false;  // the last begin() was asked warm and seeded cold

  Plan plan_;
  Clock clock_ = nullptr;
};

}  // namespace hoop::slq
