#pragma once
// The simulated Crazyflie's battery for `hoopsim serve`: a simple discharge, so that a ground
// station's battery checks see a falling voltage. Full at 4.15 V, 0.1 V lower per minute of
// motors running (a 250 mAh cell lasts some minutes in the air), never below 3.0 V; resting
// motors hold the voltage (no recovery, no sag under load).

#include <algorithm>

namespace hoop::tools {

class BatteryModel {
 public:
  static constexpr double kFullV = 4.15;
  static constexpr double kDropPerMinuteV = 0.1;
  static constexpr double kFloorV = 3.0;

  // dt seconds passed with the motors running or not.
  void advance(double dt, bool motors_running) {
    if (motors_running && dt > 0.0) volts_ = std::max(kFloorV, volts_ - kDropPerMinuteV * dt / 60);
  }
  double volts() const { return volts_; }

 private:
  double volts_ = kFullV;
};

}  // namespace hoop::tools
