#pragma once
// The vehicle a trial truly flies, drawn from the scenario's vehicle section around the
// config's nominal vehicle. Only the world sees it: the flight software keeps the nominal
// values, as in a lab where the mass, the motors and the marker placement are never exactly
// what the config says.

#include <Eigen/Core>

#include "core/firmware/release.hpp"
#include "core/model/quad_params.hpp"
#include "core/sim/crazyflie_plant.hpp"
#include "core/sim/distribution.hpp"
#include "core/sim/scenario.hpp"

namespace hoop::sim {

struct VehicleTruth {
  // Drawn around the nominal vehicle and rotors; unset (NaN) until draw_vehicle_truth fills them.
  model::QuadParams body;
  RotorParams rotors;
  Eigen::Vector3d marker_offset = Eigen::Vector3d::Zero();  // body frame, m
  firmware::Release release = firmware::kModelledRelease;
  double battery_charge = 1.0;  // state of charge, 0..1
};

inline constexpr double kMinFactor = 0.1;

// Draws in a fixed order (mass, thrust, lag, inertia, offset x y z, charge); fixed
// distributions draw nothing from `rng`, so the default section leaves the trial's other
// draws as they were. Factors are floored at kMinFactor, the lag at 0 and the charge clamped
// to [0, 1], so that a wide normal cannot make a body of negative mass. The scenario's
// firmware must be a release (the loader refuses any other string).
VehicleTruth draw_vehicle_truth(const Scenario::Vehicle& vehicle, const model::QuadParams& nominal,
                                const RotorParams& nominal_rotors, Rng& rng);

}  // namespace hoop::sim
