#pragma once
// The planner task's computation: predict the hoop from the request's observation, choose
// when to cross it (crossing_time.hpp), solve the SLQ problem from the request's state towards
// the goal through that waypoint, warm-started from the previous solve. Sized at construction;
// solve() allocates nothing.

#include "core/estimation/hoop_predictor.hpp"
#include "core/flight/crossing_time.hpp"
#include "core/flight/pipeline_settings.hpp"
#include "core/flight/plan_request.hpp"
#include "core/slq/slq_solver.hpp"

namespace hoop::flight {

class Replanner {
 public:
  explicit Replanner(const PipelineSettings& settings, slq::SlqSolver::Clock clock = nullptr);

  // The plan is plan() until the next solve() (valid when the outcome is kSolved).
  PlanOutcome solve(const PlanRequest& request);
  const slq::Plan& plan() const { return solver_.plan(); }

 private:
  model::State goal_;
  estimation::HoopPredictor predictor_;
  CrossingTime crossing_;
  CrossingRule rule_;
  std::optional<slq::ProjectileWaypoint> waypoint_;
  slq::SlqSolver solver_;
};

// The predictor's settings for a pipeline's (exposed for tests).
estimation::HoopPredictorSettings predictor_settings(const PipelineSettings& settings);
// What the crossing time may count on: the nominal vehicle and the loop's tilt limit.
ReachEnvelope reach_envelope(const PipelineSettings& settings);

}  // namespace hoop::flight
