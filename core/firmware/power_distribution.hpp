#pragma once
// From the mixer's motor commands to the motor duty, by power path
// (core/firmware/release.hpp; docs/protocols/crazyflie.md "Power path"). Per stabilizer tick:
//   raw_duty        the command is the duty;
//   battery_scaled  (2015.08-2025.02, motors.c) the command is read as grams, 60 g at full
//                   scale, turned into volts by -0.0006239 t² + 0.088 t and divided by the
//                   battery voltage as measured (unfiltered);
//   linear_*        (2025.09 and later) the command is N per motor, full × p / 65535; a request
//                   below the minimum motor thrust turns the motor off (the dead zone); the
//                   motor voltage for it is the inverse of the firmware's cubic thrust-voltage
//                   fit, divided by the battery voltage through a first-order filter
//                   (b = 0.01 per 1 kHz tick, from 4.2 V at boot; stabilizer.c).
// Then the cap (after compensation from 2022.12, powerDistributionCap): the excess of the
// highest motor over 65535 is taken off all four, and none goes below 0. Before 2022.12 each
// motor was clamped to 0-65535 on its own, before the compensation. Below 2 V (a damaged
// battery) battery_scaled passes the command uncompensated and the linear paths turn the
// motors off, as motors.c of those releases does.

#include <Eigen/Core>
#include <array>

#include "core/firmware/release.hpp"

namespace hoop::firmware {

// The firmware's cubic fit of per-motor thrust (N) to motor voltage (V) for the stock
// Crazyflie 2.1+ propellers (platform_defaults_cf2.h, VMOTOR2THRUST0..3, 2025.09 to 2026.08).
inline const Eigen::Vector4d kThrustFromVoltage{-0.02476537915958403, 0.06523793527519485,
                                                -0.026792504967750107, 0.006776789303971145};
double thrust_from_voltage(double volts);  // N per motor, by kThrustFromVoltage
double voltage_for_thrust(double thrust);  // its inverse on [0, 10] V

class PowerDistribution {
 public:
  static constexpr double kFilterGain = 0.01;  // per tick
  static constexpr double kBootVoltage = 4.2;
  static constexpr double kCompensationFloor = 2.0;  // V

  explicit PowerDistribution(PowerPath path, bool cap_after_compensation = true)
      : path_(path), cap_after_(cap_after_compensation) {}
  void reset() { filtered_v_ = kBootVoltage; }
  PowerPath path() const { return path_; }

  // One tick: the mixer's commands (uncapped) and the battery voltage as the firmware measures
  // it. Returns each motor's duty in [0, 65535].
  std::array<double, 4> duty(const std::array<double, 4>& mixer, double battery_v);

 private:
  double compensate(double command, double battery_v) const;

  PowerPath path_;
  bool cap_after_;
  double filtered_v_ = kBootVoltage;
};

}  // namespace hoop::firmware
