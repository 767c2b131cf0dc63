#pragma once
// Which Crazyflie firmware a vehicle runs, and what that means for the two behaviours that
// changed between releases and that the ground station must follow
// (docs/protocols/crazyflie.md "Power path" and "Logging protocol versions"):
//   - the power path: what a legacy thrust command becomes at the motors;
//   - whether the log block's v2 start command is understood (2024.10 and later);
//   - smaller changes the firmware model follows: D on the measurement (2024.10), the
//     supervisor's lock (2023.06), the cap after the battery compensation (2022.12).
// Releases are named year.month, as Bitcraze tag them (2025.02, 2026.08.1, 2024.10-rc1).

#include <optional>
#include <string>
#include <string_view>

namespace hoop::firmware {

// A release as year and month; later releases compare greater.
struct Release {
  int year = 0;
  int month = 0;
  auto operator<=>(const Release&) const = default;
};

// The release a version string names: its leading "YYYY.MM" (the platform service's firmware
// version, e.g. "2026.08", "2024.10.2 +12", "2025.02+emulated"). nullopt when it does not start
// so (a development build, "dirty", an empty string).
std::optional<Release> parse_release(std::string_view version);
// "YYYY.MM", as the release is tagged.
std::string to_string(const Release& release);

// The power paths, oldest first (bitcraze/crazyflie-firmware motors.c, stabilizer.c,
// platform_defaults_cf2.h of the releases named).
enum class PowerPath {
  kRawDuty,        // up to 2015.1: the mixer output is the motor duty
  kBatteryScaled,  // 2015.08 to 2025.02: duty scaled by a grams-to-volts fit over the battery
  kLinear1125,     // 2025.09, 2025.12: thrust linear in the command, 0.1125 N per motor at full
  kLinear120,      // 2026.04 and later: the same with 0.120 N per motor at full scale
};

// The release the firmware model follows, and the default of every vehicle that names none
// (the simulated one, the emulator's, a scenario's): the newest it was checked against.
inline constexpr Release kModelledRelease{2026, 8};
// Its name as tagged, for the defaults that are strings; a test holds it to kModelledRelease.
inline constexpr std::string_view kModelledReleaseName = "2026.08";

// The power path a release runs with its defaults (battery compensation on, where it exists).
PowerPath power_path_of(const Release& release);

// The config's and the docs' name of a power path, and back.
std::string_view power_path_name(PowerPath path);
std::optional<PowerPath> parse_power_path(std::string_view name);

// The newest release of each power path's era, for the simulated vehicle and the emulator.
Release newest_release_with(PowerPath path);

// Every PID differentiates the measurement, not the error (pid.c, from 2024.10).
bool differentiates_measurement(const Release& release);
// The supervisor's state machine locks a vehicle whose setpoint stops in flight (2023.06);
// before, the commander nulled the setpoint after 2 s in any state, with no lock.
bool has_supervisor_lock(const Release& release);
// The 65535 cap applies to the compensated commands (2022.12); before, each motor was clamped
// on its own.
bool caps_after_compensation(const Release& release);

// The log block's v2 start command (period in ms) exists from 2024.10; older firmware answers
// it with ENOEXEC and only knows the original (period in 10 ms units).
bool has_log_start_v2(const Release& release);

}  // namespace hoop::firmware
