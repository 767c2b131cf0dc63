// CRTP setpoint codecs (io/wire/crtp_commander.hpp).

#include "io/wire/crtp_commander.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::io::wire {

using detail::PayloadReader;
using detail::PayloadWriter;

firmware::LegacySetpoint to_legacy(const control::AttitudeCommand& c,
                                   const firmware::ThrustMap& map) {
  constexpr double kDeg = 180.0 / M_PI;
  firmware::LegacySetpoint s;
  s.roll_deg = static_cast<float>(c.roll * kDeg);
  s.pitch_deg = static_cast<float>(-c.pitch * kDeg);
  s.yaw_rate_deg_s = static_cast<float>(-c.yaw_rate * kDeg);
  const double command = std::min(map.command(c.thrust / 4.0), double{firmware::kLegacyThrustMax});
  s.thrust = static_cast<std::uint16_t>(std::lround(command));
  return s;
}

CrtpPacket encode_legacy_setpoint(const firmware::LegacySetpoint& setpoint) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kCommander, kCommanderChannelSetpoint);
  PayloadWriter(p)
      .f32(setpoint.roll_deg)
      .f32(setpoint.pitch_deg)
      .f32(setpoint.yaw_rate_deg_s)
      .u16(setpoint.thrust);
  return p;
}

CrtpResult<firmware::LegacySetpoint> decode_legacy_setpoint(const CrtpPacket& packet) {
  if (packet.port() != static_cast<std::uint8_t>(CrtpPort::kCommander) ||
      packet.channel() != kCommanderChannelSetpoint) {
    return crtp_error(packet, "not a legacy setpoint (port 3 channel 0)");
  }
  if (packet.size != kLegacySetpointSize) {
    return crtp_error(packet, "legacy setpoint is not 14 bytes", packet.size);
  }
  firmware::LegacySetpoint s;
  PayloadReader r(packet.data());
  r.f32(s.roll_deg);
  r.f32(s.pitch_deg);
  r.f32(s.yaw_rate_deg_s);
  r.u16(s.thrust);
  return s;
}

CrtpPacket encode_stop_setpoint() {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kGenericSetpoint, kGenericChannelSetpoint);
  PayloadWriter(p).u8(kGenericTypeStop);
  return p;
}

CrtpPacket encode_notify_setpoint_stop(std::uint32_t remain_valid_ms) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kGenericSetpoint, kGenericChannelMeta);
  PayloadWriter(p).u8(kMetaNotifySetpointsStop).u32(remain_valid_ms);
  return p;
}

CrtpResult<std::uint8_t> decode_generic_setpoint_type(const CrtpPacket& packet) {
  if (packet.port() != static_cast<std::uint8_t>(CrtpPort::kGenericSetpoint) ||
      packet.channel() != kGenericChannelSetpoint) {
    return crtp_error(packet, "not a generic setpoint (port 7 channel 0)");
  }
  if (packet.size < 1) return crtp_error(packet, "generic setpoint without a type byte");
  return packet.payload[0];
}

CrtpResult<std::uint32_t> decode_notify_setpoint_stop(const CrtpPacket& packet) {
  if (packet.port() != static_cast<std::uint8_t>(CrtpPort::kGenericSetpoint) ||
      packet.channel() != kGenericChannelMeta) {
    return crtp_error(packet, "not a setpoint meta command (port 7 channel 1)");
  }
  PayloadReader r(packet.data());
  std::uint8_t type = 0;
  std::uint32_t ms = 0;
  if (!r.u8(type)) return crtp_error(packet, "meta command without a type byte");
  if (type != kMetaNotifySetpointsStop) return crtp_error(packet, "unknown meta command", type);
  if (!r.u32(ms)) return crtp_error(packet, "notify-setpoint-stop shorter than 5 bytes");
  return ms;
}

}  // namespace hoop::io::wire
