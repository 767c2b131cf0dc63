#pragma once
// Everything the flight pipeline needs, as core values. config::pipeline_settings() fills
// every field from the daemon's config; the initializers here only keep a default-built
// value sane (the shipped defaults are config/sim.yaml's).

#include <Eigen/Core>

#include "core/control/tracking_gains.hpp"
#include "core/flight/blind_descent.hpp"
#include "core/flight/crossing_time.hpp"
#include "core/model/quad_params.hpp"
#include "core/model/thrust_map.hpp"
#include "core/slq/slq_settings.hpp"
#include "core/trial/state_machine.hpp"

namespace hoop::flight {

struct PipelineSettings {
  model::QuadParams vehicle;
  // What a thrust command gives on the vehicle's power path (nominal; a scale is learned).
  model::ThrustMap thrust_map{firmware::PowerPath::kLinear120,
                              {2.130295e-11, 1.032633e-6, 5.484560e-4}};
  slq::SlqSettings planner;
  double replan_period = 0.05;  // s
  int commit_after_replans = 20;
  double commit_window = 0.05;  // s before t_wp
  CrossingRule crossing = CrossingRule::kReachable;
  control::TrackingGains tracking;
  double observer_cutoff_hz = 10.0;
  double observer_max_gap = 0.1;
  double horizontal_velocity_factor = 1.0;
  double pass_speed = 1.5;           // m/s: planner.pass_speed's default (config/schema.hpp)
  double hoop_velocity_match = 0.6;  // fraction of the hoop's in-plane velocity matched there
  double start_threshold = 1.5;
  double passage_height = 2.0;
  Eigen::Vector3d start{-1, 0, 2};
  Eigen::Vector3d goal{1, 0, 2};
  Eigen::Vector3d geofence_min{-3, -3, 0};
  Eigen::Vector3d geofence_max{3, 3, 3.5};
  // s: the quad's position older than this is not flown on (docs/failsafes.md)
  double mocap_stale = 0.25;
  double battery_arm_min = 3.8;   // V: arming needs at least this (failsafes.battery.arm_min)
  double battery_land = 3.4;      // V: in flight, below this is the failsafe (…battery.land)
  double throw_timeout = 30.0;    // s: trial.throw_timeout's default (config/schema.hpp)
  double takeoff_timeout = 10.0;  // s in TakingOff without settling at the hover point
  BlindDescentProfile blind_descent;
  trial::FailsafeAction failsafe = trial::FailsafeAction::kLand;
  double control_period = 0.01;  // s
  // Learn the thrust scale in hover (core/estimation/thrust_scale.hpp). Off only in the tests
  // that measure what it buys; the config has no key for it.
  bool learn_thrust_scale = true;
};

}  // namespace hoop::flight
