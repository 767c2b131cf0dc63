#pragma once
// One thrown-hoop task for the simulated world, as a scenario file describes it
// (scenarios/README.md): where the quad waits and ends, how the hoop is thrown (as
// distributions drawn per trial), how the true vehicle differs from the config's nominal one,
// and how mocap and radio misbehave. SI units; Z-up world.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>

#include "core/firmware/release.hpp"
#include "core/sim/distribution.hpp"
#include "core/sim/fault_injection.hpp"

namespace hoop::sim {

struct Scenario {
  std::string name;
  struct Quad {
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    Eigen::Vector3d goal = Eigen::Vector3d::Zero();
    double radius = NAN;  // m; the scenario's quad.radius (required), or the config's
  } quad;
  struct Hoop {
    double radius = NAN;       // m (hoop.radius, required)
    double tube_radius = NAN;  // m (hoop.tube_radius, required)
    struct Release {
      Distribution3 position;
      Distribution apex_height;
      Distribution velocity_in_plane;
      Distribution velocity_normal;
      Distribution yaw_deg;
      Distribution3 spin_deg_s;
    } release;
  } hoop;
  struct Task {
    double start_threshold = NAN;  // m (task.start_threshold, required)
    double passage_height = NAN;   // m (task.passage_height, required)
  } task;
  struct Mocap {
    double rate_hz = 120.0;
    Distribution latency_s;
    Distribution position_noise;
    Distribution attitude_noise_deg;
    double dropout_probability = 0.0;
    double degraded_above = 1e9;
    double degraded_dropout_probability = 0.0;
  } mocap;
  struct Radio {
    Distribution latency_s;
    double loss_probability = 0.0;
  } radio;
  // The vehicle as it truly is, drawn per trial (core/sim/vehicle_truth.hpp); the flight
  // software flies the config's nominal vehicle. The defaults are no mismatch.
  struct Vehicle {
    Distribution mass_factor = Distribution::fixed(1.0);   // true mass over the nominal
    Distribution thrust_scale = Distribution::fixed(1.0);  // true thrust over the nominal
    std::optional<Distribution> motor_lag_s;  // first-order time constant, s; none: nominal
    Distribution inertia_factor = Distribution::fixed(1.0);
    // The mocap body's origin from the centre of mass, body frame, m.
    Distribution3 marker_offset{Distribution::fixed(0.0), Distribution::fixed(0.0),
                                Distribution::fixed(0.0)};
    std::string firmware{firmware::kModelledReleaseName};    // as firmware::parse_release reads it
    Distribution battery_charge = Distribution::fixed(1.0);  // state of charge at the start, 0..1
  } vehicle;
  // One fault injected into every trial (none by default): what the failsafes must handle.
  FaultSpec fault;
};

}  // namespace hoop::sim
