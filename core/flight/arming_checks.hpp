#pragma once
// The preflight checks an arm command must pass (docs/failsafes.md "Arming"), one unit each,
// in the order an operator would fix them: the quad seen, on the ground, the hoop seen, the
// link up, the battery charged, the firmware's release known and running the power path the
// config's thrust map is for. Pure functions of typed facts, so that the daemon and the
// virtual-time trials refuse the same arm for the same reason.

#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string_view>

#include "core/firmware/release.hpp"
#include "core/flight/vehicle_health.hpp"

namespace hoop::flight {

enum class ArmCheck {
  kQuadTracked,
  kQuadOnGround,
  kHoopTracked,
  kLinkUp,
  kBatteryCharged,
  kFirmwareKnown,
  kFirmwarePowerPath,
};
inline constexpr std::array kArmChecks{ArmCheck::kQuadTracked,      ArmCheck::kQuadOnGround,
                                       ArmCheck::kHoopTracked,      ArmCheck::kLinkUp,
                                       ArmCheck::kBatteryCharged,   ArmCheck::kFirmwareKnown,
                                       ArmCheck::kFirmwarePowerPath};

struct ArmingFacts {
  bool quad_tracked = false;    // the quad's observers valid and its last pose fresh
  bool quad_on_ground = false;  // its last position below FlightPipeline::kGroundHeight
  bool hoop_tracked = false;    // the hoop's last sample within failsafes.mocap_stale
  VehicleHealth vehicle;
};

// The config's values; none of their own beside the schema's (a battery limit left unset, NaN,
// refuses every arm whose battery is known).
struct ArmingLimits {
  double battery_arm_min = NAN;  // V (failsafes.battery.arm_min)
  // What a thrust command must mean on the vehicle (vehicle.power_path).
  firmware::PowerPath power_path = firmware::PowerPath{};
};

// Whether `facts` pass `check`. An unknown battery passes (a link that reports none, sim://);
// so does a firmware that named no release (a development build) or never answered: the
// config's vehicle.power_path is then trusted (docs/operating.md "Firmware release").
bool passes(ArmCheck check, const ArmingFacts& facts, const ArmingLimits& limits);

// The first check that fails, in kArmChecks' order; none when arming may go ahead.
std::optional<ArmCheck> first_failed(const ArmingFacts& facts, const ArmingLimits& limits);

// Why an arm is refused, for the operator: "the hoop is not tracked by mocap", ...
std::string_view describe(ArmCheck check);

// The refusal by `check` on `facts` as the operator reads it: describe(check), but for
// kFirmwarePowerPath with the release found and what the config says, "firmware 2025.02 runs
// battery_scaled; vehicle.power_path says linear_0.120", written into `out` (cut to its size;
// the view points into it). Allocation-free: an arm is taken on the control thread.
std::string_view word_refusal(ArmCheck check, const ArmingFacts& facts, const ArmingLimits& limits,
                              std::span<char> out);

}  // namespace hoop::flight
