// The simulated LiPo (core/sim/battery.hpp).

#include "core/sim/battery.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::sim {

namespace {

// Open-circuit voltage at 0 %, 10 %, ..., 100 % charge: a generic single-cell LiPo curve.
constexpr std::array<double, 11> kOcv{3.30, 3.60, 3.69, 3.73, 3.76, 3.80,
                                      3.84, 3.90, 3.98, 4.08, 4.20};

}  // namespace

Battery::Battery(const BatteryParams& params, double charge) : p_(params) {
  set_charge(charge);
}

double Battery::open_circuit_voltage(double charge) {
  const double x = std::clamp(charge, 0.0, 1.0) * 10.0;
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(x), kOcv.size() - 2);
  const double f = x - static_cast<double>(i);
  return kOcv[i] + f * (kOcv[i + 1] - kOcv[i]);
}

void Battery::set_charge(double charge) {
  charge_ = std::clamp(charge, 0.0, 1.0);
  settle(0.0);
}

void Battery::settle(double power) {
  // V = E - I R with I = P / V: the larger root of V² - E V + P R = 0. A load beyond what the
  // cell can give collapses the voltage to E / 2 (the most power it delivers).
  const double e = open_circuit_voltage(charge_);
  const double disc = e * e - 4.0 * power * p_.internal_resistance;
  volts_ = disc > 0.0 ? 0.5 * (e + std::sqrt(disc)) : 0.5 * e;
  amps_ = (e - volts_) / p_.internal_resistance;
}

void Battery::advance(double dt, const std::array<double, 4>& thrusts) {
  double power = 0.0;
  for (double f : thrusts) power += p_.power_coefficient * std::pow(std::max(0.0, f), 1.5);
  settle(power);
  charge_ = std::max(0.0, charge_ - amps_ * dt / (p_.capacity_ah * 3600.0));
}

}  // namespace hoop::sim
