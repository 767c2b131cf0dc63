#include "core/flight/pipeline_settings.hpp"

#include <sstream>

#include "core/util/check.hpp"

namespace hoop::flight {

void check_settings(const PipelineSettings& s) {
  const auto set = [](double v) { return std::isfinite(v); };
  // The flown plan's storage is sized by the knots: none would make the first plan allocate.
  HOOP_CHECK(s.planner.knots >= 2 && set(s.planner.dt) && s.planner.dt > 0,
             "planner knots = " << s.planner.knots << ", dt = " << s.planner.dt);
  HOOP_CHECK(set(s.replan_period) && s.replan_period > 0, "replan_period = " << s.replan_period);
  HOOP_CHECK(s.commit_after_replans > 0, "commit_after_replans = " << s.commit_after_replans);
  HOOP_CHECK(set(s.commit_window), "commit_window = " << s.commit_window);
  HOOP_CHECK(set(s.observer_cutoff_hz) && s.observer_cutoff_hz > 0,
             "observer_cutoff_hz = " << s.observer_cutoff_hz);
  HOOP_CHECK(set(s.observer_max_gap) && s.observer_max_gap > 0,
             "observer_max_gap = " << s.observer_max_gap);
  HOOP_CHECK(set(s.horizontal_velocity_factor),
             "horizontal_velocity_factor = " << s.horizontal_velocity_factor);
  // The replanner asks pass_speed() (core/flight/pass_speed.hpp) with these at every solve:
  // refused here, a bad rule never reaches it.
  HOOP_CHECK(set(s.pass_speed) && s.pass_speed >= 0, "pass_speed = " << s.pass_speed);
  HOOP_CHECK(set(s.pass_speed_share) && s.pass_speed_share >= 0,
             "pass_speed_share = " << s.pass_speed_share);
  HOOP_CHECK(set(s.pass_speed_max) && s.pass_speed_max >= s.pass_speed,
             "pass_speed_max = " << s.pass_speed_max << " (pass_speed " << s.pass_speed << ")");
  HOOP_CHECK(set(s.hoop_velocity_match), "hoop_velocity_match = " << s.hoop_velocity_match);
  HOOP_CHECK(set(s.reach_delay) && s.reach_delay >= 0, "reach_delay = " << s.reach_delay);
  // The position loop checks its gains when it is built; the reference generator, which looks
  // ahead into the plan by these, does not.
  HOOP_CHECK(set(s.tracking.lookahead) && s.tracking.lookahead >= 0,
             "tracking.lookahead = " << s.tracking.lookahead);
  HOOP_CHECK(set(s.tracking.feedforward_lookahead) && s.tracking.feedforward_lookahead >= 0,
             "tracking.feedforward_lookahead = " << s.tracking.feedforward_lookahead);
  HOOP_CHECK(set(s.start_threshold), "start_threshold = " << s.start_threshold);
  HOOP_CHECK(set(s.passage_height), "passage_height = " << s.passage_height);
  HOOP_CHECK(s.start.allFinite(), "start = " << s.start.transpose());
  HOOP_CHECK(s.goal.allFinite(), "goal = " << s.goal.transpose());
  HOOP_CHECK(s.geofence_min.allFinite() && s.geofence_max.allFinite() &&
                 (s.geofence_min.array() < s.geofence_max.array()).all(),
             "geofence " << s.geofence_min.transpose() << " to " << s.geofence_max.transpose());
  HOOP_CHECK(set(s.mocap_stale) && s.mocap_stale > 0, "mocap_stale = " << s.mocap_stale);
  HOOP_CHECK(set(s.battery_arm_min), "battery_arm_min = " << s.battery_arm_min);
  HOOP_CHECK(set(s.battery_land), "battery_land = " << s.battery_land);
  HOOP_CHECK(set(s.throw_timeout) && s.throw_timeout > 0, "throw_timeout = " << s.throw_timeout);
  HOOP_CHECK(set(s.takeoff_timeout) && s.takeoff_timeout > 0,
             "takeoff_timeout = " << s.takeoff_timeout);
  HOOP_CHECK(s.learn_thrust_scale.has_value(), "learn_thrust_scale is unset");
  HOOP_CHECK(set(s.landing_timeout) && s.landing_timeout > 0,
             "landing_timeout = " << s.landing_timeout);
  HOOP_CHECK(set(s.startup_hold) && s.startup_hold > 0, "startup_hold = " << s.startup_hold);
  HOOP_CHECK(set(s.control_period) && s.control_period > 0,
             "control_period = " << s.control_period);
  // The vehicle's invariants, which the loop's thrust floor, the references' hover thrust and
  // the estimator's gravity count on: every problem at once, as the model names them.
  const std::vector<model::ParamProblem> problems = model::validate(s.vehicle);
  std::ostringstream vehicle;
  for (const model::ParamProblem& p : problems) {
    vehicle << (&p == &problems.front() ? "" : "; ") << p.message;
  }
  HOOP_CHECK(problems.empty(), "vehicle: " << vehicle.str());
  const double most = s.thrust_map.collective_max();
  HOOP_CHECK(set(most) && most > 0, "thrust_map gives " << most << " N at its cap");
}

}  // namespace hoop::flight
