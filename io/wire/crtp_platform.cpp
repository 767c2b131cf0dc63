// CRTP platform version codecs (io/wire/crtp_platform.hpp).

#include "io/wire/crtp_platform.hpp"

namespace hoop::io::wire {

using detail::PayloadReader;
using detail::PayloadWriter;

namespace {
CrtpPacket version_packet(std::uint8_t command) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kPlatform, kPlatformChannelVersion);
  PayloadWriter(p).u8(command);
  return p;
}
bool on_version_channel(const CrtpPacket& p) {
  return p.port() == static_cast<std::uint8_t>(CrtpPort::kPlatform) &&
         p.channel() == kPlatformChannelVersion;
}
}  // namespace

CrtpPacket encode_protocol_version_request() {
  return version_packet(kVersionGetProtocol);
}
CrtpPacket encode_firmware_version_request() {
  return version_packet(kVersionGetFirmware);
}

CrtpResult<PlatformProtocolVersion> decode_protocol_version(const CrtpPacket& packet) {
  if (!on_version_channel(packet)) return crtp_error(packet, "not a platform version packet");
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0;
  if (!r.u8(cmd) || cmd != kVersionGetProtocol) {
    return crtp_error(packet, "not a protocol version reply", cmd);
  }
  if (r.remaining() >= 4) {
    std::uint32_t v = 0;
    r.u32(v);
    const auto version = static_cast<std::int32_t>(v);
    if (version < 0) return crtp_error(packet, "negative protocol version", version);
    return PlatformProtocolVersion{version};
  }
  std::uint8_t v = 0;
  if (!r.u8(v)) return crtp_error(packet, "protocol version reply without the version");
  return PlatformProtocolVersion{v};
}

CrtpResult<PlatformFirmwareVersion> decode_firmware_version(const CrtpPacket& packet) {
  if (!on_version_channel(packet)) return crtp_error(packet, "not a platform version packet");
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0;
  if (!r.u8(cmd) || cmd != kVersionGetFirmware) {
    return crtp_error(packet, "not a firmware version reply", cmd);
  }
  const auto rest = r.rest();
  const auto nul = std::find(rest.begin(), rest.end(), std::uint8_t{0});
  PlatformFirmwareVersion v;
  v.tag.size = static_cast<std::uint8_t>(nul - rest.begin());
  std::copy(rest.begin(), nul, v.tag.chars.begin());
  return v;
}

CrtpPacket encode_protocol_version_reply(int version) {
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kPlatform, kPlatformChannelVersion);
  PayloadWriter(p).u8(kVersionGetProtocol).u32(static_cast<std::uint32_t>(version));
  return p;
}

CrtpPacket encode_firmware_version_reply(std::string_view tag) {
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kPlatform, kPlatformChannelVersion);
  // As the firmware: the characters without a NUL (size = 1 + length, at most 30).
  const auto chars = tag.substr(0, kCrtpMaxPayload - 1);
  PayloadWriter w(p);
  w.u8(kVersionGetFirmware);
  for (char c : chars) w.u8(static_cast<std::uint8_t>(c));
  return p;
}

}  // namespace hoop::io::wire
