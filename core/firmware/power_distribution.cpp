// The power path by release (core/firmware/power_distribution.hpp).

#include "core/firmware/power_distribution.hpp"

#include <algorithm>
#include <cmath>

#include "core/firmware/thrust_map.hpp"

namespace hoop::firmware {

double thrust_from_voltage(double v) {
  const Eigen::Vector4d& k = kThrustFromVoltage;
  return ((k[3] * v + k[2]) * v + k[1]) * v + k[0];
}

double voltage_for_thrust(double thrust) {
  // The fit rises monotonically on [0, 10] V: bisection is exact enough and never diverges.
  double lo = 0.0, hi = 10.0;
  if (thrust <= thrust_from_voltage(lo)) return lo;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (thrust_from_voltage(mid) < thrust ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double PowerDistribution::compensate(double command, double battery_v) const {
  switch (path_) {
    case PowerPath::kRawDuty:
      return command;
    case PowerPath::kBatteryScaled: {
      if (battery_v < kCompensationFloor) return command;
      const double grams = command / 65536.0 * 60.0;
      const double volts = -0.0006239 * grams * grams + 0.088 * grams;
      return firmware::kMotorCommandMax * volts / battery_v;
    }
    case PowerPath::kLinear1125:
    case PowerPath::kLinear120:
      break;
  }
  // Below 2 V the linear releases turn the motors off (motors.c: a damaged battery).
  if (filtered_v_ < kCompensationFloor) return 0.0;
  const firmware::LinearScale scale = firmware::linear_scale(path_);
  const double thrust = command / firmware::kMotorCommandMax * scale.full;
  if (thrust < scale.minimum) return 0.0;
  return firmware::kMotorCommandMax * voltage_for_thrust(thrust) / filtered_v_;
}

std::array<double, 4> PowerDistribution::duty(const std::array<double, 4>& mixer,
                                              double battery_v) {
  filtered_v_ += kFilterGain * (battery_v - filtered_v_);
  std::array<double, 4> d{};
  if (!cap_after_) {
    for (std::size_t i = 0; i < 4; ++i) {
      d[i] =
          std::clamp(compensate(std::clamp(mixer[i], 0.0, firmware::kMotorCommandMax), battery_v),
                     0.0, firmware::kMotorCommandMax);
    }
    return d;
  }
  for (std::size_t i = 0; i < 4; ++i) d[i] = compensate(mixer[i], battery_v);
  const double over = *std::max_element(d.begin(), d.end()) - firmware::kMotorCommandMax;
  for (double& di : d)
    di = std::clamp(over > 0.0 ? di - over : di, 0.0, firmware::kMotorCommandMax);
  return d;
}

}  // namespace hoop::firmware
