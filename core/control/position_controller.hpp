#pragma once
// The 100 Hz position loop around the Crazyflie's onboard attitude loop (paper §IV-C): PID on
// altitude, PD on the horizontal error expressed in the yaw frame and mapped to roll and
// pitch, the plan's feed-forward thrust, roll and pitch, and a P term holding yaw. Outputs an
// attitude command in the planning model's convention (ZYX Euler angles, rad, thrust in N);
// encoding it as a Crazyflie setpoint is the wire layer's job. No allocation, no clocks.

#include <Eigen/Core>
#include <cmath>

#include "core/control/attitude_command.hpp"
#include "core/control/floor_guard.hpp"
#include "core/control/tracking_gains.hpp"
#include "core/slq/plan.hpp"

namespace hoop::control {

// What to track at this instant.
struct Reference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double thrust = 0.0;  // feed-forward collective thrust, N
  double roll = 0.0;    // feed-forward, rad
  double pitch = 0.0;   // feed-forward, rad
  double yaw = 0.0;     // rad
  // rad: the tilt a saturated thrust still leaves the horizontal loop (the height is what is
  // given up beyond it). 10° loses 1.5 % of the thrust: in the dash the height comes first (a
  // climbing dash crossed the hoop low). Past the crossing the fence comes first
  // (kBrakingTilt).
  double least_tilt = kHeightFirstTilt;

  static constexpr double kHeightFirstTilt = 10.0 * M_PI / 180.0;
  // 30° (13 % of the thrust): a 4 m/s crossing into a dive, on mocap 50 ms late, braked at
  // under 3 m/s² for 0.3 s with 10° and the landing after it left a 3 m fence; with 30° it
  // stopped inside (tests/faults "delayed_50ms"). Raised in the dash too, it cost mixed_climb
  // 4 points of clean crossings (docs/performance.md, the change table).
  static constexpr double kBrakingTilt = 30.0 * M_PI / 180.0;
};

// What the observers say.
struct Measurement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();  // φ θ ψ
};

// Hover at a point: the reference a hover state tracks.
Reference hover_reference(const Eigen::Vector3d& position, double yaw, double hover_thrust);

// The plan's reference at absolute time t, interpolated between knots; held at the last knot
// past the end and at the first before the start.
Reference reference_at(const slq::Plan& plan, double t);

class PositionController {
 public:
  // `thrust_limit` is what the vehicle can really give (N, collective): the rotors at the
  // legacy setpoint's cap, above the planner's own limit so that feedback has headroom.
  // Height comes first: a tilt whose vertical share of the limit would not give the vertical
  // force asked for is reduced until it does (the lateral error waits, the height does not).
  // `thrust_floor` (N) is the least thrust commanded (vehicle.thrust_min: with none, a quad
  // above its reference is sent the firmware's motor cut, and its attitude loop stops).
  // Throws std::invalid_argument for negative gains or limits, a floor at or above the limit,
  // or a tilt limit outside (0, 90) degrees.
  PositionController(const TrackingGains& gains, double thrust_limit, double thrust_floor = 0.0);

  // One tick of dt seconds.
  AttitudeCommand update(const Measurement& measured, const Reference& reference, double dt);
  void reset() { integral_ = 0.0; }
  // The vehicle's limit in the loop's own (nominal) newtons: with a learned thrust scale k
  // the rotors' cap is reached at thrust_limit / k (core/estimation/thrust_scale.hpp).
  void set_thrust_limit(double thrust_limit);
  // The floor for the next ticks (0: none; a bad value keeps the last good one).
  void set_thrust_floor(double thrust_floor);
  // The height to stop above for the next ticks (NaN: none), braking with the margin of the
  // thrust limit over `hover_thrust` (N, nominal) under `gravity`: a fall that the guard says
  // must brake gets the whole limit upright (core/control/floor_guard.hpp). Never throws.
  void set_floor_guard(double floor_height, double hover_thrust, double gravity);
  double thrust_limit() const { return thrust_max_; }
  double integral() const { return integral_; }
  // Sets the altitude integral (N), clamped to its limit; a value that is not finite is
  // ignored (called on the 100 Hz path, where nothing may throw).
  void set_integral(double integral);
  const TrackingGains& gains() const { return gains_; }

 private:
  TrackingGains gains_;
  double thrust_max_;
  double thrust_min_;
  double max_tilt_;
  double guard_floor_ = NAN;    // m
  double guard_hover_ = 0.0;    // N
  double guard_gravity_ = 0.0;  // m/s²
  double integral_ = 0.0;       // N, the altitude PID's integral term (already times ki)
};

}  // namespace hoop::control
