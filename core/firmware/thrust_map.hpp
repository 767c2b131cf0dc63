#pragma once
// What the flight software believes a legacy thrust command gives, per motor: the nominal map
// of the vehicle's power path (core/firmware/release.hpp, docs/protocols/crazyflie.md "Power
// path"). The truth differs (the simulated vehicle's rotors, a battery, wear): the pipeline
// learns a scale on top of this map in hover.
//   - raw_duty, battery_scaled: the command is a motor duty (normalised to a charged battery on
//     battery_scaled), and thrust = a p² + b p + c (Förster 2015, identified on raw duty);
//   - linear_0.1125, linear_0.120: thrust = full × p / 65535, and a request below the
//     firmware's minimum motor thrust turns the motor off (its dead zone).

#include <Eigen/Core>

#include "core/firmware/legacy_setpoint.hpp"
#include "core/firmware/release.hpp"

namespace hoop::firmware {

// The legacy commander caps the thrust command at kLegacyThrustMax, 60000
// (docs/protocols/crtp.md "Setpoints").
inline constexpr double kMotorCommandMax = 65535.0;

// Thrust of one motor (N) at command p on the quadratic map [a, b, c] (a >= 0).
inline double motor_thrust(const Eigen::Vector3d& coefficients, double p) {
  return (coefficients[0] * p + coefficients[1]) * p + coefficients[2];
}

// The command that gives `thrust` newtons on the quadratic map, clamped to [0, command_max].
// Below the map's offset c no command helps, so 0.
double motor_command(const Eigen::Vector3d& coefficients, double thrust,
                     double command_max = kLegacyThrustMax);

// Full-scale thrust and dead zone of the linear power paths, per motor (N), as the firmware
// of those releases defines them (platform_defaults_cf2.h, THRUST_MAX and THRUST_MIN).
struct LinearScale {
  double full = 0.0;
  double minimum = 0.0;
};
LinearScale linear_scale(firmware::PowerPath path);  // {0, 0} for the duty paths

class ThrustMap {
 public:
  ThrustMap(firmware::PowerPath path, const Eigen::Vector3d& duty_coefficients);

  firmware::PowerPath path() const { return path_; }
  // N per motor at command p in [0, 65535].
  double thrust(double command) const;
  // The command for `thrust` N on one motor, in [0, 60000]; 0 below what any command gives.
  double command(double thrust) const;
  // The collective thrust at the legacy cap of 60000 (N): the most the vehicle will give.
  double collective_max() const { return 4.0 * thrust(kLegacyThrustMax); }

 private:
  firmware::PowerPath path_;
  Eigen::Vector3d duty_;
  LinearScale linear_;
};

}  // namespace hoop::firmware
