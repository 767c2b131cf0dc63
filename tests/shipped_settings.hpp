#pragma once
// The flight pipeline's settings as the config's schema gives them (its defaults are the
// shipped config/sim.yaml's), for the site most tests fly: start (-1, 0, 2), goal (1, 0, 2),
// geofence (-3, -3, 0) to (3, 3, 3.5). Core's settings carry no defaults of their own
// (core/flight/pipeline_settings.hpp, and the structs the schema embeds: model::QuadParams,
// control::TrackingGains, slq::SolverKnobs): tests take them where the daemon does.

#include "config/planner_settings.hpp"
#include "config/schema.hpp"

namespace hoop::testing {

inline flight::PipelineSettings shipped_settings() {
  config::Config c;
  c.trial.start = {-1, 0, 2};
  c.trial.goal = {1, 0, 2};
  c.trial.geofence.min = {-3, -3, 0};
  c.trial.geofence.max = {3, 3, 3.5};
  return config::pipeline_settings(c);
}

// The simulated vehicle's nominal rotors, as the config's schema gives them.
inline sim::RotorParams shipped_rotors() {
  return config::rotor_params(config::VehicleConfig{});
}

// The nominal vehicle (vehicle.mass, .inertia, .drag, .gravity, .thrust_max, .thrust_min,
// .torque_max), as the config's schema gives it.
inline model::QuadParams shipped_vehicle() {
  return config::VehicleConfig{}.model;
}

// The position loop's gains (tracking.*), as the config's schema gives them.
inline control::TrackingGains shipped_gains() {
  return config::Config{}.tracking;
}

}  // namespace hoop::testing
