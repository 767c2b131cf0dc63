#pragma once
// When the simulated Crazyflie's setpoint in effect goes to the world's plant, in `hoopsim
// serve`. The emulator (io/emulation/crazyflie_emulator.hpp) is the firmware: its thrust lock,
// stops and commander watchdog decide what the motors get. The world's plant has a watchdog
// of its own (level at 0.5 s, a cut-off at 2 s that lasts until reset), which must never act
// on its own here, or an idle minute before take-off would leave the plant cut off while the
// emulator flies. So the setpoint in effect goes to the world
//   - for every setpoint packet that arrived (each one then meets the world's radio latency
//     and loss, as the daemon's sim:// setpoints do),
//   - whenever it changes without one (the emulator's watchdog levelling out or cutting),
//   - and at least every kRefreshS, which keeps the plant's watchdog quiet.

#include <cmath>

#include "core/control/legacy_setpoint.hpp"

namespace hoop::tools {

class SetpointRelay {
 public:
  static constexpr double kRefreshS = 0.2;

  // True when `in_effect` is to be sent to the world at t; `last_setpoint_time` is the
  // emulator's (NaN before the first setpoint).
  bool due(double t, const control::LegacySetpoint& in_effect, double last_setpoint_time) {
    const bool arrived = !std::isnan(last_setpoint_time) &&
                         (std::isnan(last_arrival_) || last_setpoint_time != last_arrival_);
    const bool send =
        arrived || !sent_any_ || !(in_effect == last_sent_) || t - last_sent_t_ >= kRefreshS;
    if (!std::isnan(last_setpoint_time)) last_arrival_ = last_setpoint_time;
    if (send) {
      sent_any_ = true;
      last_sent_ = in_effect;
      last_sent_t_ = t;
    }
    return send;
  }

 private:
  bool sent_any_ = false;
  control::LegacySetpoint last_sent_{};
  double last_sent_t_ = 0.0;
  double last_arrival_ = NAN;
};

}  // namespace hoop::tools
