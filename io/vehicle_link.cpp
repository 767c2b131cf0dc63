// The link's view of the vehicle's firmware (io/vehicle_link.hpp).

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

}  // namespace hoop::io
