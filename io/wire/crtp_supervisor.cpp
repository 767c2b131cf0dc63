// CRTP supervisor codecs (io/wire/crtp_supervisor.hpp).

#include "io/wire/crtp_supervisor.hpp"

namespace hoop::io::wire {

using detail::PayloadReader;
using detail::PayloadWriter;

namespace {
CrtpPacket command(SupervisorCommand cmd) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kSupervisor, kSupervisorChannelCommand);
  PayloadWriter(p).u8(static_cast<std::uint8_t>(cmd));
  return p;
}
bool on_channel(const CrtpPacket& p, std::uint8_t channel) {
  return p.port() == static_cast<std::uint8_t>(CrtpPort::kSupervisor) && p.channel() == channel;
}
}  // namespace

CrtpPacket encode_supervisor_arm(bool arm) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kSupervisor, kSupervisorChannelCommand);
  PayloadWriter(p).u8(static_cast<std::uint8_t>(SupervisorCommand::kArm)).u8(arm ? 1 : 0);
  return p;
}
CrtpPacket encode_supervisor_recover() {
  return command(SupervisorCommand::kRecover);
}
CrtpPacket encode_supervisor_emergency_stop() {
  return command(SupervisorCommand::kEmergencyStop);
}
CrtpPacket encode_supervisor_emergency_stop_watchdog() {
  return command(SupervisorCommand::kEmergencyStopWatchdog);
}
CrtpPacket encode_supervisor_query(std::uint8_t query) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kSupervisor, kSupervisorChannelInfo);
  PayloadWriter(p).u8(query);
  return p;
}

CrtpResult<SupervisorCommandReply> decode_supervisor_command_reply(const CrtpPacket& packet) {
  if (!on_channel(packet, kSupervisorChannelCommand)) {
    return crtp_error(packet, "not a supervisor command reply (port 9 channel 1)");
  }
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0, success = 0, state = 0;
  if (!r.u8(cmd)) return crtp_error(packet, "supervisor reply without a command byte");
  if ((cmd & kSupervisorReplyBit) == 0) {
    return crtp_error(packet, "supervisor command byte without the reply bit 0x80", cmd);
  }
  const std::uint8_t base = cmd & 0x7F;
  if (base != static_cast<std::uint8_t>(SupervisorCommand::kArm) &&
      base != static_cast<std::uint8_t>(SupervisorCommand::kRecover)) {
    return crtp_error(packet, "supervisor reply to a command that has none", cmd);
  }
  if (!(r.u8(success) && r.u8(state))) {
    return crtp_error(packet, "supervisor command reply shorter than 3 bytes");
  }
  return SupervisorCommandReply{static_cast<SupervisorCommand>(base), success != 0, state != 0};
}

CrtpResult<SupervisorStateReply> decode_supervisor_state_reply(const CrtpPacket& packet) {
  if (!on_channel(packet, kSupervisorChannelInfo)) {
    return crtp_error(packet, "not a supervisor state reply (port 9 channel 0)");
  }
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0;
  if (!r.u8(cmd)) return crtp_error(packet, "supervisor reply without a command byte");
  if ((cmd & kSupervisorReplyBit) == 0) {
    return crtp_error(packet, "supervisor query byte without the reply bit 0x80", cmd);
  }
  const std::uint8_t query = cmd & 0x7F;
  SupervisorStateReply reply{query, 0};
  if (query == kSupervisorQueryBitfield) {
    if (!r.u16(reply.value)) return crtp_error(packet, "supervisor bitfield shorter than 3 bytes");
  } else if (query >= 0x01 && query < kSupervisorQueryBitfield) {
    std::uint8_t flag = 0;
    if (!r.u8(flag)) return crtp_error(packet, "supervisor flag reply shorter than 2 bytes");
    reply.value = flag;
  } else {
    return crtp_error(packet, "unknown supervisor query", query);
  }
  return reply;
}

CrtpPacket encode_supervisor_command_reply(const SupervisorCommandReply& reply) {
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kSupervisor, kSupervisorChannelCommand);
  PayloadWriter(p)
      .u8(static_cast<std::uint8_t>(static_cast<std::uint8_t>(reply.command) | kSupervisorReplyBit))
      .u8(reply.success ? 1 : 0)
      .u8(reply.state ? 1 : 0);
  return p;
}

CrtpPacket encode_supervisor_state_reply(const SupervisorStateReply& reply) {
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kSupervisor, kSupervisorChannelInfo);
  PayloadWriter w(p);
  w.u8(static_cast<std::uint8_t>(reply.query | kSupervisorReplyBit));
  if (reply.query == kSupervisorQueryBitfield) {
    w.u16(reply.value);
  } else {
    w.u8(static_cast<std::uint8_t>(reply.value != 0));
  }
  return p;
}

}  // namespace hoop::io::wire
