#include "core/slq/slq_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/util/check.hpp"

namespace hoop::slq {

using model::Input;
using model::InputMatrix;
using model::Jacobians;
using model::State;
using model::StateMatrix;

namespace {

std::size_t at(int k) {
  return static_cast<std::size_t>(k);
}

std::optional<SolveError> first_non_finite(const State& x, SolveErrorCode code) {
  for (int i = 0; i < model::kStateDim; ++i) {
    if (!std::isfinite(x[i])) return SolveError{code, i, x[i]};
  }
  return std::nullopt;
}

}  // namespace

std::string SolveError::describe() const {
  std::ostringstream out;
  switch (code) {
    case SolveErrorCode::kNonFiniteState:
      out << "initial state x0[" << index << "] is " << value;
      break;
    case SolveErrorCode::kNonFiniteGoal:
      out << "goal[" << index << "] is " << value;
      break;
    case SolveErrorCode::kNonFiniteTime:
      out << "start time t0 is " << value;
      break;
    case SolveErrorCode::kNonFiniteWaypoint:
      if (index < 0) {
        out << "waypoint crossing time is " << value;
      } else {
        out << "waypoint at knot " << index << " has a component " << value;
      }
      break;
    case SolveErrorCode::kNonFiniteWeights:
      out << "cost weight #" << index << " (Q 0-11, R 12-15, H 16-27, W_p 28-39, rho 40) is "
          << value << "; weights must be finite and non-negative (R and rho positive)";
      break;
    case SolveErrorCode::kDiverged:
      out << "the rollout diverged at knot " << index;
      break;
    case SolveErrorCode::kNoSeed:
      out << "no LQR seed: the discrete Riccati equation did not converge for these weights";
      break;
  }
  return out.str();
}

std::optional<SolveError> SlqSolver::validate_weights(const SlqWeights& w) {
  auto check = [](const auto& v, int offset, bool strictly_positive) -> std::optional<SolveError> {
    for (int i = 0; i < static_cast<int>(v.size()); ++i) {
      const double x = v[i];
      if (!std::isfinite(x) || x < 0.0 || (strictly_positive && x == 0.0)) {
        return SolveError{SolveErrorCode::kNonFiniteWeights, offset + i, x};
      }
    }
    return std::nullopt;
  };
  if (auto e = check(w.q, 0, false)) return e;
  if (auto e = check(w.r, 12, true)) return e;
  if (auto e = check(w.h, 16, false)) return e;
  if (auto e = check(w.w_p, 28, false)) return e;
  if (!std::isfinite(w.rho) || w.rho <= 0.0) {
    return SolveError{SolveErrorCode::kNonFiniteWeights, 40, w.rho};
  }
  return std::nullopt;
}

SlqSolver::SlqSolver(const model::QuadParams& params, const SlqSettings& settings)
    : model_(params),
      settings_(settings),
      n_(settings.knots),
      dt_(settings.dt),
      goal_cost_(settings.weights.q, settings.weights.h),
      input_cost_(settings.weights.r),
      waypoint_cost_(settings.weights.w_p, std::max(settings.weights.rho, 1e-12),
                     std::max(settings.knots, 1)),
      plan_(std::max(settings.knots, 1)) {
  HOOP_CHECK(settings.knots >= 2 && settings.knots <= 100000, "knots = " << settings.knots);
  HOOP_CHECK(std::isfinite(settings.dt) && settings.dt > 0.0, "dt = " << settings.dt);
  HOOP_CHECK(settings.max_iterations >= 1, "max_iterations = " << settings.max_iterations);
  HOOP_CHECK(settings.tolerance >= 0.0, "tolerance = " << settings.tolerance);
  HOOP_CHECK(std::isfinite(settings.weights.rho) && settings.weights.rho > 0.0,
             "rho = " << settings.weights.rho);
  HOOP_CHECK(settings.solver.line_search_steps >= 1,
             "line_search_steps = " << settings.solver.line_search_steps);
  HOOP_CHECK(settings.solver.line_search_factor > 0.0 && settings.solver.line_search_factor < 1.0,
             "line_search_factor = " << settings.solver.line_search_factor);
  HOOP_CHECK(settings.solver.seed_position_error_limit > 0.0,
             "seed_position_error_limit = " << settings.solver.seed_position_error_limit);
  HOOP_CHECK(
      settings.solver.regularization_min > 0.0 &&
          settings.solver.regularization_max >= settings.solver.regularization_min,
      "regularization_min = " << settings.solver.regularization_min
                              << ", regularization_max = " << settings.solver.regularization_max);
  HOOP_CHECK(settings.solver.regularization_growth > 1.0,
             "regularization_growth = " << settings.solver.regularization_growth);
  if (const auto e = validate_weights(settings.weights)) {
    HOOP_CHECK(false, e->describe());
  }

  u_hover_ = model_.hover_input();
  // model_ has validated params: 0 <= thrust_min < hover < thrust_max.
  u_min_ << params.thrust_min, -params.torque_max;
  u_max_ << params.thrust_max, params.torque_max;
  thrust_max_ = params.thrust_max;
  input_cost_.set_reference(u_hover_);
  terms_[0] = &goal_cost_;
  terms_[1] = &input_cost_;
  terms_[2] = &waypoint_cost_;
  term_count_ = 3;

  const std::size_t n = at(n_);
  x_nom_.assign(n + 1, State::Zero());
  x_cand_.assign(n + 1, State::Zero());
  u_nom_.assign(n, u_hover_);
  u_cand_.assign(n, u_hover_);
  gains_.k.assign(n, FeedbackGain::Zero());
  gains_.l.assign(n, Input::Zero());
  a_.assign(n, StateMatrix::Identity());
  b_.assign(n, InputMatrix::Zero());
  expansion_.resize(n + 1);
  plan_.dt = dt_;
  HOOP_CHECK(update_lqr(0.0), "no LQR seed for these weights (the Riccati equation diverged)");
}

std::optional<SolveError> SlqSolver::set_weights(const SlqWeights& weights) {
  if (auto e = validate_weights(weights)) return e;
  const SlqWeights previous = settings_.weights;
  settings_.weights = weights;
  goal_cost_ = GoalCost(weights.q, weights.h);
  input_cost_ = InputCost(weights.r);
  input_cost_.set_reference(u_hover_);
  waypoint_cost_.set_weights(weights.w_p, weights.rho);
  if (!update_lqr(lqr_yaw_)) {
    settings_.weights = previous;
    goal_cost_ = GoalCost(previous.q, previous.h);
    input_cost_ = InputCost(previous.r);
    input_cost_.set_reference(u_hover_);
    waypoint_cost_.set_weights(previous.w_p, previous.rho);
    update_lqr(lqr_yaw_);
    return SolveError{SolveErrorCode::kNoSeed, 0, 0.0};
  }
  return std::nullopt;
}

void SlqSolver::add_term(CostTerm* term) {
  HOOP_CHECK(term != nullptr, "null cost term");
  HOOP_CHECK(term_count_ < static_cast<int>(terms_.size()),
             "at most " << kMaxExtraTerms << " extra cost terms");
  terms_[at(term_count_++)] = term;
}

State SlqSolver::step(const State& x, const Input& u) const {
  return settings_.integrator == Integrator::kRk4 ? model_.step(x, u, dt_)
                                                  : model_.step_constant_acceleration(x, u, dt_);
}

State SlqSolver::step(const State& x, const Input& u, Jacobians& jac) const {
  return settings_.integrator == Integrator::kRk4
             ? model_.step(x, u, dt_, jac)
             : model_.step_constant_acceleration(x, u, dt_, jac);
}

Input SlqSolver::clamp(const Input& u) const {
  return u.cwiseMax(u_min_).cwiseMin(u_max_);
}

double SlqSolver::stage_cost(const Knot& knot, const State& x, const Input& u) const {
  double cost = 0.0;
  for (int i = 0; i < term_count_; ++i) cost += terms_[at(i)]->value(knot, x, u);
  return cost;
}

// The seed's gain: DARE about a level hover with the goal's yaw, on the solver's own
// discretization, with Q lifted slightly so that unweighted modes (yaw, say) stay detectable.
bool SlqSolver::update_lqr(double yaw) {
  Jacobians jac;
  const State hover = model::QuadModel::hover_state(Eigen::Vector3d::Zero(), yaw);
  step(hover, u_hover_, jac);
  const State& q = settings_.weights.q;
  const State q_lifted = q.array() + 1e-6 * std::max(q.maxCoeff(), 1e-6);
  const auto lqr = solve_dare(jac.a, jac.b, q_lifted, settings_.weights.r);
  if (!lqr) return false;
  lqr_gain_ = lqr->gain;
  lqr_yaw_ = yaw;
  lqr_valid_ = true;
  return true;
}

void SlqSolver::seed_references(Start start, double t0) {
  const State& goal = goal_cost_.goal();
  const bool warm = start == Start::kWarm && plan_.valid;
  const int old_n = plan_.knots();
  for (int k = 0; k < n_; ++k) {
    // Where knot k of the new horizon falls in the old one.
    const double s = warm ? (t0 + k * dt_ - plan_.t0) / dt_ : -1.0;
    if (warm && s >= 0.0 && s <= old_n - 1) {
      const int i = std::min(static_cast<int>(s), old_n - 2);
      const double f = s - i;
      const auto i0 = at(i), i1 = at(i + 1);
      u_nom_[at(k)] = (1.0 - f) * plan_.inputs[i0] + f * plan_.inputs[i1];
      x_nom_[at(k)] = (1.0 - f) * plan_.states[i0] + f * plan_.states[i1];
      gains_.k[at(k)] = (1.0 - f) * plan_.gains[i0] + f * plan_.gains[i1];
    } else {
      u_nom_[at(k)] = u_hover_;
      x_nom_[at(k)] = goal;
      gains_.k[at(k)] = -lqr_gain_;
    }
    gains_.l[at(k)].setZero();
  }
  x_nom_[at(n_)] = goal;
}

Result<double, SolveError> SlqSolver::begin(const SlqProblem& problem, Start start) {
  if (auto e = first_non_finite(problem.x0, SolveErrorCode::kNonFiniteState)) return *e;
  if (auto e = first_non_finite(problem.goal, SolveErrorCode::kNonFiniteGoal)) return *e;
  if (!std::isfinite(problem.t0)) return SolveError{SolveErrorCode::kNonFiniteTime, 0, problem.t0};
  if (problem.waypoint != nullptr && !std::isfinite(problem.waypoint->crossing_time())) {
    return SolveError{SolveErrorCode::kNonFiniteWaypoint, -1, problem.waypoint->crossing_time()};
  }
  goal_cost_.set_goal(problem.goal);
  waypoint_cost_.set_trajectory(problem.waypoint);
  u_max_[0] = problem.thrust_max > 0.0
                  ? std::clamp(problem.thrust_max, 1.01 * u_hover_[0], thrust_max_)
                  : thrust_max_;
  for (int i = 0; i < term_count_; ++i) terms_[at(i)]->prepare(problem.t0, dt_, n_);
  for (int k = 0; k <= n_; ++k) {
    if (waypoint_cost_.time_weight(k) == 0.0) continue;
    if (auto e = first_non_finite(waypoint_cost_.target(k), SolveErrorCode::kNonFiniteWaypoint)) {
      return SolveError{SolveErrorCode::kNonFiniteWaypoint, k, e->value};
    }
  }
  const double yaw = problem.goal[model::kEuler + 2];
  if ((!lqr_valid_ || yaw != lqr_yaw_) && !update_lqr(yaw)) {
    return SolveError{SolveErrorCode::kNoSeed, 0, yaw};
  }

  x0_ = problem.x0;
  t0_ = problem.t0;
  // The seed is the rollout of the references under their feedback (α = 0, l = 0).
  cold_seed_ = start == Start::kCold || !plan_.valid;
  seed_references(cold_seed_ ? Start::kCold : Start::kWarm, problem.t0);
  double cost = rollout(0.0);
  warm_fell_back_ = false;
  if (!std::isfinite(cost) && !cold_seed_) {
    // The last plan's feedback, applied from a state far off that plan (a quad that could not
    // follow it), can tip the model past the Euler singularity: the replan would fail, and go
    // on failing while the quad stays off the plan. The LQR seed from x0 is bounded.
    warm_fell_back_ = true;
    cold_seed_ = true;
    seed_references(Start::kCold, problem.t0);
    cost = rollout(0.0);
  }
  cold_seed_ = false;
  if (!std::isfinite(cost)) {
    for (int k = 0; k <= n_; ++k) {
      if (!x_cand_[at(k)].allFinite()) return SolveError{SolveErrorCode::kDiverged, k, 0.0};
    }
    return SolveError{SolveErrorCode::kDiverged, n_, cost};
  }
  accept();
  nominal_cost_ = cost;
  regularization_ = 0.0;
  return cost;
}

double SlqSolver::rollout(double alpha) {
  x_cand_[0] = x0_;
  double cost = 0.0;
  for (int k = 0; k < n_; ++k) {
    const auto i = at(k);
    const State& x = x_cand_[i];
    State dx = x - x_nom_[i];
    if (cold_seed_) {
      const double limit = settings_.solver.seed_position_error_limit;
      dx.segment<3>(model::kPos) = dx.segment<3>(model::kPos).cwiseMax(-limit).cwiseMin(limit);
    }
    const Input u = clamp(u_nom_[i] + alpha * gains_.l[i] + gains_.k[i] * dx);
    u_cand_[i] = u;
    cost += stage_cost(Knot{k, t0_ + k * dt_, false}, x, u);
    x_cand_[i + 1] = step(x, u);
    if (!std::isfinite(cost)) return std::numeric_limits<double>::infinity();
  }
  cost += stage_cost(Knot{n_, t0_ + n_ * dt_, true}, x_cand_[at(n_)], u_hover_);
  if (!std::isfinite(cost) || !x_cand_[at(n_)].allFinite()) {
    return std::numeric_limits<double>::infinity();
  }
  return cost;
}

void SlqSolver::accept() {
  // Swap, not copy: the candidate buffers become scratch for the next rollout.
  x_nom_.swap(x_cand_);
  u_nom_.swap(u_cand_);
  linearized_ = false;
}

void SlqSolver::linearize() {
  Jacobians jac;
  for (int k = 0; k < n_; ++k) {
    const auto i = at(k);
    step(x_nom_[i], u_nom_[i], jac);
    a_[i] = jac.a;
    b_[i] = jac.b;
    KnotExpansion& e = expansion_[i];
    e.set_zero();
    const Knot knot{k, t0_ + k * dt_, false};
    for (int t = 0; t < term_count_; ++t) terms_[at(t)]->expand(knot, x_nom_[i], u_nom_[i], e);
  }
  KnotExpansion& terminal = expansion_[at(n_)];
  terminal.set_zero();
  const Knot knot{n_, t0_ + n_ * dt_, true};
  for (int t = 0; t < term_count_; ++t) {
    terms_[at(t)]->expand(knot, x_nom_[at(n_)], u_hover_, terminal);
  }
  linearized_ = true;
}

bool SlqSolver::backward() {
  using InputHessianLlt = Eigen::LLT<InputHessian>;
  while (true) {
    State vx = expansion_[at(n_)].lx;
    StateMatrix vxx = expansion_[at(n_)].lxx;
    double d1 = 0.0, d2 = 0.0;
    bool ok = true;
    for (int k = n_ - 1; k >= 0; --k) {
      const auto i = at(k);
      const StateMatrix& a = a_[i];
      const InputMatrix& b = b_[i];
      const KnotExpansion& e = expansion_[i];
      // Every product here is small and fixed-size: lazyProduct keeps Eigen on its unrolled
      // coefficient kernels instead of the packing GEMM path, several times faster at 12 x 12.
      // Position enters neither discretization (translation invariance), so A's first three
      // columns are unit columns: V A and Aᵀ (V A) need only the other nine.
      constexpr int kRest = model::kStateDim - 3;
      const auto a_rest = a.rightCols<kRest>();
      StateMatrix vxx_a;
      vxx_a.leftCols<3>() = vxx.leftCols<3>();
      vxx_a.rightCols<kRest>() = vxx.lazyProduct(a_rest);
      StateMatrix qxx = e.lxx;
      qxx.topRows<3>() += vxx_a.topRows<3>();
      qxx.bottomRows<kRest>() += a_rest.transpose().lazyProduct(vxx_a);
      const InputMatrix vxx_b = vxx.lazyProduct(b);
      const State qx = e.lx + a.transpose() * vx;
      const Input qu = e.lu + b.transpose() * vx;
      const InputStateHessian qux = e.lux + b.transpose().lazyProduct(vxx_a);
      const InputHessian quu = e.luu + b.transpose().lazyProduct(vxx_b);
      InputHessian shifted = quu;
      if (regularization_ > 0.0) {
        shifted.diagonal().array() += regularization_ * quu.diagonal().maxCoeff();
      }
      // Cholesky decides positive definiteness; the 4 x 4 inverse (Eigen's closed form) then
      // serves the thirteen right-hand sides faster than triangular solves would.
      if (InputHessianLlt(shifted).info() != Eigen::Success) {
        ok = false;
        break;
      }
      const InputHessian quu_inv = shifted.inverse();
      const Input l = -(quu_inv * qu);
      const FeedbackGain kk = -quu_inv.lazyProduct(qux);
      gains_.l[i] = l;
      gains_.k[i] = kk;
      if (regularization_ == 0.0) {
        // With the exact Q_uu, K = −Q_uu⁻¹ Q_ux makes the general update collapse to this.
        vx = qx + qux.transpose() * l;
        vxx = qxx + qux.transpose().lazyProduct(kk);
      } else {
        const InputStateHessian quu_k = quu.lazyProduct(kk);
        vx = qx + kk.transpose() * (quu * l + qu) + qux.transpose() * l;
        vxx = qxx + kk.transpose().lazyProduct(quu_k) + kk.transpose().lazyProduct(qux) +
              qux.transpose().lazyProduct(kk);
      }
      vxx = 0.5 * (vxx + vxx.transpose()).eval();
      d1 += l.dot(qu);
      d2 += 0.5 * l.dot(quu * l);
    }
    if (ok) {
      expected_first_order_ = d1;
      expected_second_order_ = d2;
      return true;
    }
    regularization_ = std::max(regularization_ * settings_.solver.regularization_growth,
                               settings_.solver.regularization_min);
    if (regularization_ > settings_.solver.regularization_max) return false;
  }
}

Result<SolveReport, SolveError> SlqSolver::solve(const SlqProblem& problem, Start start) {
  SolveReport report;
  const std::int64_t t_start = now();
  const auto seed = begin(problem, start);
  if (!seed) return seed.error();
  std::int64_t t_mark = now();
  report.seed_ns = t_mark - t_start;
  report.warm_fell_back = warm_fell_back_;
  report.cost[0] = *seed;

  double cost = *seed;
  for (int it = 1; it <= settings_.max_iterations; ++it) {
    report.iterations = it;
    if (!linearized_) linearize();
    std::int64_t t = now();
    report.linearize_ns += t - t_mark;
    t_mark = t;
    const bool have_step = backward();
    t = now();
    report.backward_ns += t - t_mark;
    t_mark = t;
    if (!have_step) {
      report.status = SolveStatus::kNoProgress;
      break;
    }
    double alpha = 1.0;
    bool accepted = false;
    for (int s = 0; s < settings_.solver.line_search_steps;
         ++s, alpha *= settings_.solver.line_search_factor) {
      const double candidate = rollout(alpha);
      if (candidate < cost) {
        accept();
        const double relative = (cost - candidate) / std::max(std::abs(cost), 1e-300);
        cost = candidate;
        accepted = true;
        report.last_alpha = alpha;
        if (relative < settings_.tolerance) report.status = SolveStatus::kConverged;
        break;
      }
    }
    t = now();
    report.line_search_ns += t - t_mark;
    t_mark = t;
    if (it < SolveReport::kMaxRecorded) report.cost[at(it)] = cost;
    if (accepted) {
      regularization_ /= settings_.solver.regularization_growth;
      if (regularization_ < settings_.solver.regularization_min) regularization_ = 0.0;
      if (report.status == SolveStatus::kConverged) break;
    } else {
      // No lower cost along this direction: the nominal is (locally) optimal for the model, or
      // the quadratic model is poor; a larger shift takes a shorter, more careful step.
      ++report.rejected_line_searches;
      regularization_ = std::max(regularization_ * settings_.solver.regularization_growth,
                                 settings_.solver.regularization_min);
      if (regularization_ > settings_.solver.regularization_max) {
        report.status = SolveStatus::kNoProgress;
        break;
      }
    }
  }
  nominal_cost_ = cost;
  report.final_cost = cost;
  report.regularization = regularization_;

  plan_.t0 = t0_;
  plan_.dt = dt_;
  std::copy(x_nom_.begin(), x_nom_.end(), plan_.states.begin());
  std::copy(u_nom_.begin(), u_nom_.end(), plan_.inputs.begin());
  std::copy(gains_.k.begin(), gains_.k.end(), plan_.gains.begin());
  plan_.cost = cost;
  plan_.valid = true;
  report.total_ns = now() - t_start;
  return report;
}

}  // namespace hoop::slq
