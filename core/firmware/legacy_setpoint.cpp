#include "core/firmware/legacy_setpoint.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::firmware {

LegacyTarget from_legacy(const LegacySetpoint& s) {
  constexpr double kDeg = 180.0 / M_PI;  // divided by, as the firmware model always has
  LegacyTarget t;
  t.roll = s.roll_deg / kDeg;
  t.pitch = -s.pitch_deg / kDeg;
  t.yaw_rate = -s.yaw_rate_deg_s / kDeg;
  t.motor_command =
      s.thrust < kLegacyThrustMin ? 0.0 : std::min<double>(s.thrust, kLegacyThrustMax);
  return t;
}

}  // namespace hoop::firmware
