#include "io/link/crazyradio_protocol.hpp"

#include <cstdio>
#include <cstdlib>

namespace hoop::io::crazyradio {

namespace {

// cflib reads bcdDevice as float("<major hex>.<minor hex>"): 0x0053 is 0.53, 0x0004 is 0.4.
double cflib_version(std::uint16_t bcd) {
  const unsigned major = bcd >> 8;
  const unsigned minor = bcd & 0xFF;
  char text[16];
  std::snprintf(text, sizeof text, "%x.%x", major, minor);
  return std::strtod(text, nullptr);
}

std::string hex_version(std::uint16_t bcd) {
  char text[16];
  std::snprintf(text, sizeof text, "%x.%02x", static_cast<unsigned>(bcd >> 8),
                static_cast<unsigned>(bcd & 0xFF));
  return text;
}

}  // namespace

Identity identify(std::uint16_t bcd_device) {
  Identity id;
  id.bcd = bcd_device;
  id.model = (bcd_device >> 8) == 0 ? Model::kCrazyradioPa : Model::kCrazyradio2;
  id.firmware_supported = id.model == Model::kCrazyradio2 || cflib_version(bcd_device) >= 0.4;
  return id;
}

std::string describe(const Identity& identity) {
  if (identity.model == Model::kCrazyradio2) {
    return "Crazyradio 2.0 (bcdDevice " + hex_version(identity.bcd) + ")";
  }
  char text[16];
  std::snprintf(text, sizeof text, "%x", static_cast<unsigned>(identity.bcd & 0xFF));
  return std::string("Crazyradio PA (firmware 0.") + text + ")";
}

std::string check_supported(const Identity& identity, const uri::RadioEndpoint& endpoint) {
  if (!identity.firmware_supported) {
    return describe(identity) +
           " is too old: firmware 0.4 or newer is needed for the retry and ack settings; "
           "update it with the Crazyflie client (cfloader)";
  }
  if (identity.model != Model::kCrazyradio2) return "";
  if (endpoint.channel > 100) {
    return describe(identity) + " cannot use channel " + std::to_string(endpoint.channel) +
           ": its nRF52840 tunes 2400-2500 MHz only, so channels above 100 are never "
           "acknowledged; give the Crazyflie a channel in 0..100";
  }
  if (endpoint.rate == uri::RadioRate::k250K) {
    return describe(identity) +
           " cannot use 250K: its nRF52840 has no 250 kbit/s mode, so nothing would be "
           "acknowledged; use 1M or 2M";
  }
  return "";
}

}  // namespace hoop::io::crazyradio
