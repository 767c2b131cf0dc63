#pragma once
// The planner task's computation: predict the hoop from the request's observation, choose
// when to cross it (crossing_time.hpp), solve the SLQ problem from the request's state towards
// the goal through that waypoint, warm-started from the previous solve. Sized at construction;
// solve() allocates nothing.

#include "core/estimation/hoop_predictor.hpp"
#include "core/flight/crossing_time.hpp"
#include "core/flight/pass_speed.hpp"
#include "core/flight/pipeline_settings.hpp"
#include "core/flight/plan_request.hpp"
#include "core/slq/slq_solver.hpp"

namespace hoop::flight {

// What the planner task calls: a request in, its outcome and plan out. Replanner is the
// one the flight software uses; the seam lets a test give the task a solve that fails.
class PlanSolver {
 public:
  virtual ~PlanSolver() = default;
  // The plan is plan() until the next solve() (valid when the outcome is kSolved).
  virtual PlanOutcome solve(const PlanRequest& request) = 0;
  virtual const slq::Plan& plan() const = 0;
};

class Replanner final : public PlanSolver {
 public:
  explicit Replanner(const PipelineSettings& settings, slq::SlqSolver::Clock clock = nullptr);

  PlanOutcome solve(const PlanRequest& request) override;
  const slq::Plan& plan() const override { return solver_.plan(); }

 private:
  model::State goal_;
  estimation::HoopPredictor predictor_;
  CrossingTime crossing_;
  CrossingRule rule_;
  PassSpeedRule pass_;
  std::optional<slq::ProjectileWaypoint> waypoint_;
  slq::SlqSolver solver_;
};

// The predictor's settings for a pipeline's (exposed for tests).
estimation::HoopPredictorSettings predictor_settings(const PipelineSettings& settings);
// What the crossing time may count on: the nominal vehicle and the loop's tilt limit.
ReachEnvelope reach_envelope(const PipelineSettings& settings);

}  // namespace hoop::flight
