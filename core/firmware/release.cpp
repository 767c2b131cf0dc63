// Firmware releases and their power paths (core/firmware/release.hpp).

#include "core/firmware/release.hpp"

#include <array>
#include <charconv>
#include <utility>

namespace hoop::firmware {

namespace {

constexpr std::array<std::pair<std::string_view, PowerPath>, 4> kPathNames{{
    {"raw_duty", PowerPath::kRawDuty},
    {"battery_scaled", PowerPath::kBatteryScaled},
    {"linear_0.1125", PowerPath::kLinear1125},
    {"linear_0.120", PowerPath::kLinear120},
}};

// Digits at the front of `s`, exactly `count` of them; -1 when not.
int leading_number(std::string_view s, std::size_t count) {
  if (s.size() < count) return -1;
  int value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + count, value);
  return ec == std::errc() && end == s.data() + count ? value : -1;
}

}  // namespace

std::optional<Release> parse_release(std::string_view version) {
  const int year = leading_number(version, 4);
  if (year < 2013 || version.size() < 6 || version[4] != '.') return std::nullopt;
  // The month has two digits ("2026.08"), or one in the early tags ("2015.1", January 2015).
  const bool two = version.size() >= 7 && version[6] >= '0' && version[6] <= '9';
  const int month = leading_number(version.substr(5), two ? 2 : 1);
  if (month < 1 || month > 12) return std::nullopt;
  // "2026.081" is not a release: after the month comes the end, a dot, a dash or a space/plus.
  const std::size_t after = two ? 7 : 6;
  if (version.size() > after) {
    const char next = version[after];
    if (next >= '0' && next <= '9') return std::nullopt;
  }
  return Release{year, month};
}

std::string to_string(const Release& r) {
  std::string s = std::to_string(r.year) + ".";
  if (r.month < 10) s += "0";
  return s + std::to_string(r.month);
}

PowerPath power_path_of(const Release& r) {
  if (r >= Release{2026, 4}) return PowerPath::kLinear120;
  if (r >= Release{2025, 9}) return PowerPath::kLinear1125;
  if (r >= Release{2015, 8}) return PowerPath::kBatteryScaled;
  return PowerPath::kRawDuty;
}

std::string_view power_path_name(PowerPath path) {
  for (const auto& [name, p] : kPathNames) {
    if (p == path) return name;
  }
  return "unknown";
}

std::optional<PowerPath> parse_power_path(std::string_view name) {
  for (const auto& [n, p] : kPathNames) {
    if (n == name) return p;
  }
  return std::nullopt;
}

Release newest_release_with(PowerPath path) {
  switch (path) {
    case PowerPath::kRawDuty:
      return {2015, 1};
    case PowerPath::kBatteryScaled:
      return {2025, 2};
    case PowerPath::kLinear1125:
      return {2025, 12};
    case PowerPath::kLinear120:
      break;
  }
  return kModelledRelease;
}

bool differentiates_measurement(const Release& r) {
  return r >= Release{2024, 10};
}

bool has_supervisor_lock(const Release& r) {
  return r >= Release{2023, 6};
}

bool caps_after_compensation(const Release& r) {
  return r >= Release{2022, 12};
}

bool has_log_start_v2(const Release& r) {
  return r >= Release{2024, 10};
}

}  // namespace hoop::firmware
