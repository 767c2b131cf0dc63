// CRTP localization codecs (io/wire/crtp_localization.hpp).

#include "io/wire/crtp_localization.hpp"

namespace hoop::io::wire {

using detail::PayloadReader;
using detail::PayloadWriter;

namespace {
bool on_channel(const CrtpPacket& p, std::uint8_t channel) {
  return p.port() == static_cast<std::uint8_t>(CrtpPort::kLocalization) && p.channel() == channel;
}
CrtpPacket generic(std::uint8_t type) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kLocalization, kLocChannelGeneric);
  PayloadWriter(p).u8(type);
  return p;
}
}  // namespace

CrtpPacket encode_external_position(const ExternalPosition& position) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kLocalization, kLocChannelExtPosition);
  PayloadWriter(p).f32(position.x).f32(position.y).f32(position.z);
  return p;
}

CrtpPacket encode_external_pose(const ExternalPose& pose) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kLocalization, kLocChannelGeneric);
  PayloadWriter(p)
      .u8(kLocTypeExtPose)
      .f32(pose.x)
      .f32(pose.y)
      .f32(pose.z)
      .f32(pose.qx)
      .f32(pose.qy)
      .f32(pose.qz)
      .f32(pose.qw);
  return p;
}

CrtpPacket encode_localization_emergency_stop() {
  return generic(kLocTypeEmergencyStop);
}
CrtpPacket encode_localization_emergency_stop_watchdog() {
  return generic(kLocTypeEmergencyStopWatchdog);
}

CrtpResult<ExternalPosition> decode_external_position(const CrtpPacket& packet) {
  if (!on_channel(packet, kLocChannelExtPosition)) {
    return crtp_error(packet, "not an external position (port 6 channel 0)");
  }
  ExternalPosition e;
  PayloadReader r(packet.data());
  if (!(r.f32(e.x) && r.f32(e.y) && r.f32(e.z))) {
    return crtp_error(packet, "external position shorter than 12 bytes", packet.size);
  }
  return e;
}

CrtpResult<std::uint8_t> decode_localization_type(const CrtpPacket& packet) {
  if (!on_channel(packet, kLocChannelGeneric)) {
    return crtp_error(packet, "not a generic localization packet (port 6 channel 1)");
  }
  if (packet.size < 1) return crtp_error(packet, "localization packet without a type byte");
  return packet.payload[0];
}

CrtpResult<ExternalPose> decode_external_pose(const CrtpPacket& packet) {
  auto type = decode_localization_type(packet);
  if (!type) return type.error();
  if (*type != kLocTypeExtPose) return crtp_error(packet, "not an external pose (type 8)", *type);
  ExternalPose e;
  PayloadReader r(packet.data());
  std::uint8_t skip = 0;
  r.u8(skip);
  if (!(r.f32(e.x) && r.f32(e.y) && r.f32(e.z) && r.f32(e.qx) && r.f32(e.qy) && r.f32(e.qz) &&
        r.f32(e.qw))) {
    return crtp_error(packet, "external pose shorter than 29 bytes", packet.size);
  }
  return e;
}

}  // namespace hoop::io::wire
