#pragma once
// The simulated Crazyflie's single-cell LiPo: an open-circuit voltage that falls with the
// charge drawn, and a sag under load through its internal resistance. The motors' electrical
// power follows momentum theory, P = k f^1.5 per motor, with k set so that a 32 g hover
// (0.0785 N per motor) draws about 7.6 W, i.e. 2 A at 3.8 V: a 250 mAh cell then lasts about
// 7 minutes, as Bitcraze quote for a Crazyflie 2.1. The figures are assumed (no
// identification of them is published); they give a hover sag of about 0.4 V, as a
// Crazyflie's logged pm.vbat shows when its motors spin up.

#include <array>

namespace hoop::sim {

struct BatteryParams {
  double capacity_ah = 0.25;         // Ah
  double internal_resistance = 0.2;  // ohm
  double power_coefficient = 86.0;   // W per N^1.5 per motor
};

class Battery {
 public:
  explicit Battery(const BatteryParams& params = {}, double charge = 1.0);

  // The open-circuit voltage at a state of charge in [0, 1] (a generic LiPo curve).
  static double open_circuit_voltage(double charge);

  // dt seconds with the motors giving `thrusts` (N): the load's voltage and the charge drawn.
  void advance(double dt, const std::array<double, 4>& thrusts);
  void set_charge(double charge);

  double voltage() const { return volts_; }  // at the terminals, under the present load
  double current() const { return amps_; }
  double charge() const { return charge_; }

 private:
  void settle(double power);

  BatteryParams p_;
  double charge_ = 1.0;
  double volts_ = 0.0;
  double amps_ = 0.0;
};

}  // namespace hoop::sim
