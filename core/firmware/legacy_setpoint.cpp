#include "core/firmware/legacy_setpoint.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::firmware {

LegacyTarget from_legacy(const LegacySetpoint& s) {
  constexpr double kRad = M_PI / 180.0;
  LegacyTarget t;
  t.roll = s.roll_deg * kRad;
  t.pitch = -s.pitch_deg * kRad;
  t.yaw_rate = -s.yaw_rate_deg_s * kRad;
  t.motor_command =
      s.thrust < kLegacyThrustMin ? 0.0 : std::min<double>(s.thrust, kLegacyThrustMax);
  return t;
}

}  // namespace hoop::firmware
