#include "core/flight/arming_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hoop::flight {

bool passes(ArmCheck check, const ArmingFacts& f, const ArmingLimits& limits) {
  switch (check) {
    case ArmCheck::kQuadTracked:
      return f.quad_tracked;
    case ArmCheck::kQuadOnGround:
      // A vehicle in the air is one a restarted hoopd found flying: it is taken over at
      // start-up and landed, never armed.
      return f.quad_on_ground;
    case ArmCheck::kHoopTracked:
      return f.hoop_tracked;
    case ArmCheck::kLinkUp:
      return f.vehicle.link_alive;
    case ArmCheck::kBatteryCharged:
      return std::isnan(f.vehicle.battery_v) || f.vehicle.battery_v >= limits.battery_arm_min;
    case ArmCheck::kFirmwareKnown:
      return !f.vehicle.firmware.pending;
    case ArmCheck::kFirmwarePowerPath:
      // A release of another power path would give another thrust for each command: the
      // controller's thrust map would be wrong.
      return !f.vehicle.firmware.release ||
             firmware::power_path_of(*f.vehicle.firmware.release) == limits.power_path;
  }
  return false;
}

std::optional<ArmCheck> first_failed(const ArmingFacts& facts, const ArmingLimits& limits) {
  for (const ArmCheck check : kArmChecks) {
    if (!passes(check, facts, limits)) return check;
  }
  return std::nullopt;
}

std::string_view describe(ArmCheck check) {
  switch (check) {
    case ArmCheck::kQuadTracked:
      return "the quad is not tracked by mocap";
    case ArmCheck::kQuadOnGround:
      return "the quad is in the air (above 0.2 m): arm it on the ground; a vehicle found flying "
             "is taken over and landed at start-up";
    case ArmCheck::kHoopTracked:
      return "the hoop is not tracked by mocap";
    case ArmCheck::kLinkUp:
      return "the link to the vehicle is down";
    case ArmCheck::kBatteryCharged:
      return "the battery is below failsafes.battery.arm_min";
    case ArmCheck::kFirmwareKnown:
      return "the vehicle's firmware release is not known yet (the link is connecting)";
    case ArmCheck::kFirmwarePowerPath:
      return "the vehicle's firmware runs another power path than vehicle.power_path";
  }
  return "?";
}

std::string_view word_refusal(ArmCheck check, const ArmingFacts& facts, const ArmingLimits& limits,
                              std::span<char> out) {
  const auto& release = facts.vehicle.firmware.release;
  if (check != ArmCheck::kFirmwarePowerPath || !release || out.empty()) return describe(check);
  const std::string_view runs = firmware::power_path_name(firmware::power_path_of(*release));
  const std::string_view says = firmware::power_path_name(limits.power_path);
  const int n = std::snprintf(out.data(), out.size(),
                              "firmware %04d.%02d runs %.*s; vehicle.power_path says %.*s",
                              release->year, release->month, static_cast<int>(runs.size()),
                              runs.data(), static_cast<int>(says.size()), says.data());
  return {out.data(),
          static_cast<std::size_t>(std::clamp<int>(n, 0, static_cast<int>(out.size()) - 1))};
}

}  // namespace hoop::flight
