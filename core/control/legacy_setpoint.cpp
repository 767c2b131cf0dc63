#include "core/control/legacy_setpoint.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::control {

namespace {
constexpr double kDeg = 180.0 / M_PI;
}

LegacySetpoint to_legacy(const AttitudeCommand& c, const model::ThrustMap& map) {
  LegacySetpoint s;
  s.roll_deg = static_cast<float>(c.roll * kDeg);
  s.pitch_deg = static_cast<float>(-c.pitch * kDeg);
  s.yaw_rate_deg_s = static_cast<float>(-c.yaw_rate * kDeg);
  const double command = std::min(map.command(c.thrust / 4.0), double{kLegacyThrustMax});
  s.thrust = static_cast<std::uint16_t>(std::lround(command));
  return s;
}

LegacyTarget from_legacy(const LegacySetpoint& s) {
  LegacyTarget t;
  t.roll = s.roll_deg / kDeg;
  t.pitch = -s.pitch_deg / kDeg;
  t.yaw_rate = -s.yaw_rate_deg_s / kDeg;
  t.motor_command =
      s.thrust < kLegacyThrustMin ? 0.0 : std::min<double>(s.thrust, kLegacyThrustMax);
  return t;
}

}  // namespace hoop::control
