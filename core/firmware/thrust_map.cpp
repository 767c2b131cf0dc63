#include "core/firmware/thrust_map.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::firmware {

double motor_command(const Eigen::Vector3d& k, double thrust, double command_max) {
  if (!(thrust > k[2])) return 0.0;  // also catches NaN
  // a p² + b p + (c − f) = 0, the positive root; with a = 0 the map is linear.
  const double a = k[0], b = k[1], c = k[2] - thrust;
  const double p = a > 0.0 ? (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a) : -c / b;
  return std::clamp(p, 0.0, command_max);
}

LinearScale linear_scale(firmware::PowerPath path) {
  switch (path) {
    case firmware::PowerPath::kLinear1125:
      return {0.1125, 0.02};  // 2025.09 and 2025.12
    case firmware::PowerPath::kLinear120:
      return {0.120, 0.012817578393224994};  // 2026.04 and later
    case firmware::PowerPath::kRawDuty:
    case firmware::PowerPath::kBatteryScaled:
      break;
  }
  return {};
}

ThrustMap::ThrustMap(firmware::PowerPath path, const Eigen::Vector3d& duty_coefficients)
    : path_(path), duty_(duty_coefficients), linear_(linear_scale(path)) {}

double ThrustMap::thrust(double command) const {
  if (!(command > 0.0)) return 0.0;
  if (linear_.full <= 0.0) return motor_thrust(duty_, command);
  const double f = linear_.full * command / kMotorCommandMax;
  return f < linear_.minimum ? 0.0 : f;
}

double ThrustMap::command(double thrust) const {
  if (linear_.full <= 0.0) return motor_command(duty_, thrust);
  if (!(thrust >= linear_.minimum)) return 0.0;  // also catches NaN
  return std::clamp(thrust / linear_.full * kMotorCommandMax, 0.0, double{kLegacyThrustMax});
}

}  // namespace hoop::firmware
