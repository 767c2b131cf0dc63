#include "core/flight/replanner.hpp"

#include <cmath>

#include "core/control/floor_guard.hpp"

namespace hoop::flight {

estimation::HoopPredictorSettings predictor_settings(const PipelineSettings& s) {
  estimation::HoopPredictorSettings p;
  p.gravity = s.vehicle.gravity;
  p.horizontal_velocity_factor = s.horizontal_velocity_factor;
  p.passage_height = s.passage_height;
  p.pass_speed = s.pass_speed;
  p.velocity_match = s.hoop_velocity_match;
  // The pipeline observes the hoop by a ballistic least-squares fit (MotionWindow), whose
  // velocity is that of the newest sample: no low-pass lag to take out.
  p.velocity_lag = 0.0;
  p.travel_direction = s.goal - s.start;
  if (p.travel_direction.head<2>().norm() < 1e-6) p.travel_direction = {1, 0, 0};
  return p;
}

ReachEnvelope reach_envelope(const PipelineSettings& s) {
  ReachEnvelope e;
  e.mass = s.vehicle.mass;
  e.gravity = s.vehicle.gravity;
  e.thrust_max = s.vehicle.thrust_max;
  e.thrust_min = s.vehicle.thrust_min;
  e.max_tilt = s.tracking.max_tilt_deg * M_PI / 180.0;
  e.delay = s.reach_delay;
  e.floor = control::FloorGuard::floor_over(s.geofence_min[2]);
  e.thrust_cap = s.thrust_map.collective_max();
  return e;
}

Replanner::Replanner(const PipelineSettings& s, slq::SlqSolver::Clock clock)
    : goal_((check_settings(s), model::QuadModel::hover_state(s.goal))),
      predictor_(predictor_settings(s)),
      crossing_(reach_envelope(s), s.start[2], s.passage_height),
      rule_(s.crossing),
      pass_{s.pass_speed, s.pass_speed_share, s.pass_speed_max},
      solver_(s.vehicle, s.planner) {
  solver_.set_clock(clock);
}

PlanOutcome Replanner::solve(const PlanRequest& request) {
  PlanOutcome out;
  out.requested_at = request.t;
  const auto predicted = predictor_.predict(request.hoop);
  if (!predicted) return out;  // kNoCrossing
  out.waypoint = *predicted;
  if (rule_ == CrossingRule::kReachable) {
    out.waypoint.t_wp =
        crossing_.choose(request.x0, request.t, *predicted, request.thrust_max, request.cold);
  }
  out.waypoint.pass_speed = pass_speed(request.x0, request.t, out.waypoint, pass_);
  out.waypoint.velocity_match =
      matched_share(request.x0, request.t, out.waypoint, out.waypoint.velocity_match);
  waypoint_.emplace(out.waypoint);
  slq::SlqProblem problem;
  problem.x0 = request.x0;
  problem.t0 = request.t;
  problem.goal = goal_;
  problem.waypoint = &*waypoint_;
  problem.thrust_max = request.thrust_max;
  const auto report = solver_.solve(problem, request.cold ? slq::Start::kCold : slq::Start::kWarm);
  out.status = report ? PlanStatus::kSolved : PlanStatus::kRefused;
  if (report) out.solve_ns = report->total_ns;
  return out;
}

}  // namespace hoop::flight
