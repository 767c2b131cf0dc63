#pragma once
// Everything the flight pipeline needs, as core values. config::pipeline_settings() fills
// every field from the daemon's config, whose schema (config/schema.hpp, with its ranges in
// config/schema_visit.hpp) is the one declaration of each value's default, range and unit:
// nothing here repeats them. A number left unset is NaN (a count, 0) and the pipeline and the
// replanner refuse it when they are built (check_settings), naming the field. A choice (the
// crossing rule, the failsafe action) cannot be unset: it holds its type's first value until
// the config sets it, which is no claim about the default (the schema's). The nested core
// structs are unset in the same way: the schema embeds model::QuadParams and
// control::TrackingGains and gives their defaults where it does, and config::slq_settings()
// fills slq::SlqSettings from planner.*. Tests take the schema's defaults through config as
// well (tests/shipped_settings.hpp).

#include <Eigen/Core>
#include <cmath>
#include <optional>

#include "core/control/tracking_gains.hpp"
#include "core/firmware/thrust_map.hpp"
#include "core/flight/blind_descent.hpp"
#include "core/flight/crossing_time.hpp"
#include "core/model/quad_params.hpp"
#include "core/slq/slq_settings.hpp"
#include "core/trial/state_machine.hpp"

namespace hoop::flight {

struct PipelineSettings {
  static constexpr double kUnset = NAN;
  static inline const Eigen::Vector3d kUnsetPoint = Eigen::Vector3d::Constant(NAN);

  model::QuadParams vehicle;  // vehicle.model
  // What a thrust command gives on the vehicle's power path (nominal; a scale is learned):
  // vehicle.power_path over vehicle.rotor.thrust_coefficients. Unset, it gives no thrust.
  firmware::ThrustMap thrust_map{firmware::PowerPath::kRawDuty, kUnsetPoint};
  slq::SlqSettings planner;                    // planner.*, by config::slq_settings()
  double replan_period = kUnset;               // s: planner.replan_period
  int commit_after_replans = 0;                // planner.commit.after_replans
  double commit_window = kUnset;               // s before t_wp: planner.commit.window
  CrossingRule crossing = CrossingRule{};      // planner.crossing
  control::TrackingGains tracking;             // tracking.*
  double observer_cutoff_hz = kUnset;          // estimation.cutoff_hz
  double observer_max_gap = kUnset;            // s: estimation.max_gap
  double horizontal_velocity_factor = kUnset;  // estimation.horizontal_velocity_factor
  double pass_speed = kUnset;                  // m/s along the hoop's normal: planner.pass_speed
  double pass_speed_share = kUnset;            // of the steady arrival: planner.pass_speed_share
  double pass_speed_max = kUnset;              // m/s: planner.pass_speed_max
  double reach_delay = kUnset;                 // s: planner.reach_delay
  double hoop_velocity_match = kUnset;  // share of the hoop's in-plane velocity matched there
  double start_threshold = kUnset;      // m: trial.start_threshold
  double passage_height = kUnset;       // m: trial.passage_height
  Eigen::Vector3d start = kUnsetPoint;  // m: trial.start
  Eigen::Vector3d goal = kUnsetPoint;   // m: trial.goal
  Eigen::Vector3d geofence_min = kUnsetPoint;  // m: trial.geofence.min
  Eigen::Vector3d geofence_max = kUnsetPoint;  // m: trial.geofence.max
  // s: the quad's position older than this is not flown on (failsafes.mocap_stale)
  double mocap_stale = kUnset;
  double battery_arm_min = kUnset;    // V: arming needs at least this (failsafes.battery.arm_min)
  double battery_land = kUnset;       // V: in flight, below this is the failsafe (…battery.land)
  double throw_timeout = kUnset;      // s: trial.throw_timeout
  double takeoff_timeout = kUnset;    // s in TakingOff without settling (failsafes.takeoff_timeout)
  double landing_timeout = kUnset;    // s landing at the floor, not landed (…landing_timeout)
  double startup_hold = kUnset;       // s a start-up waits to know the vehicle (…startup_hold)
  BlindDescentProfile blind_descent;  // no config key: the profile is the failsafe's design
  trial::FailsafeAction failsafe = trial::FailsafeAction{};  // failsafes.action
  double control_period = kUnset;                            // s: 1 / scheduler.control_rate_hz
  // Learn the thrust scale in hover (core/estimation/thrust_scale.hpp):
  // estimation.learn_thrust_scale: unset until the config fills it, like every other field.
  std::optional<bool> learn_thrust_scale;
};

// Throws std::invalid_argument naming the first field left unset (NaN, a count of 0, a thrust
// map that gives no thrust, a planner of no knots) or out of its sense (a period not above 0,
// a geofence whose minimum is not below its maximum).
void check_settings(const PipelineSettings& settings);

}  // namespace hoop::flight
