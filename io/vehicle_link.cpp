// The link's view of the vehicle's firmware, and what the flight software takes from its
// status (io/vehicle_link.hpp).

#include "io/vehicle_link.hpp"

#include <algorithm>

namespace hoop::io {

std::string_view firmware_query_name(FirmwareQuery query) {
  switch (query) {
    case FirmwareQuery::kNotAsked:
      return "not asked";
    case FirmwareQuery::kPending:
      return "pending";
    case FirmwareQuery::kNoAnswer:
      return "no answer";
    case FirmwareQuery::kAnswered:
      return "answered";
  }
  return "?";
}

FirmwareInfo firmware_answered(std::string_view version) {
  FirmwareInfo f;
  f.query = FirmwareQuery::kAnswered;
  // The firmware strncpy's its tag: a NUL inside the payload ends it.
  version = version.substr(0, std::min(version.find('\0'), version.size()));
  f.size = static_cast<std::uint8_t>(std::min(version.size(), FirmwareInfo::kMaxText));
  std::copy_n(version.begin(), f.size, f.text.begin());
  if (const auto r = firmware::parse_release(f.version())) {
    f.has_release = true;
    f.release = *r;
  }
  return f;
}

flight::VehicleHealth vehicle_health(const LinkStatus& link) {
  flight::VehicleHealth h;
  h.link_alive = link.alive;
  h.battery_v = link.battery_v;
  h.firmware.pending = link.firmware.query == FirmwareQuery::kPending;
  h.firmware.release = link.firmware.known_release();
  return h;
}

}  // namespace hoop::io
