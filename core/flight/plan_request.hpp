#pragma once
// What crosses between the control task and the planner task (docs/design.md "Time"): a request to
// replan from a state at a time, and the outcome that comes back. Fixed-size values, so that
// the real-time daemon can pass them through lock-free boards; the plan itself stays in the
// planner's preallocated storage until it is delivered.

#include <cstdint>

#include "core/estimation/hoop_predictor.hpp"
#include "core/model/quad_model.hpp"
#include "core/slq/waypoint.hpp"

namespace hoop::flight {

struct PlanRequest {
  double t = 0.0;  // s: the state's time; the plan starts here
  model::State x0 = model::State::Zero();
  estimation::HoopObservation hoop;
  bool cold = false;  // no earlier plan of this trial to warm-start from
  // The collective thrust the plan may use (N, nominal): the vehicle's thrust_max, or less
  // when the thrust scale learned in hover says the vehicle cannot give it.
  double thrust_max = 0.0;
};

enum class PlanStatus {
  kSolved,
  kNoCrossing,  // the hoop, as observed, will not come down through the passage height
  kRefused,     // the solver refused (non-finite inputs, or a rollout that diverged)
};

struct PlanOutcome {
  PlanStatus status = PlanStatus::kNoCrossing;
  double requested_at = 0.0;                 // the request's t
  slq::ProjectileWaypoint::Params waypoint;  // the prediction the plan was made for
  std::int64_t solve_ns = 0;                 // 0 without a clock
};

}  // namespace hoop::flight
