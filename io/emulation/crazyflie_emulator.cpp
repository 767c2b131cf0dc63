// The packet-level Crazyflie (io/emulation/crazyflie_emulator.hpp).

#include "io/emulation/crazyflie_emulator.hpp"

#include <algorithm>

#include "core/firmware/release.hpp"
#include "io/wire/crtp_commander.hpp"
#include "io/wire/crtp_link_bits.hpp"
#include "io/wire/crtp_param.hpp"
#include "io/wire/crtp_platform.hpp"
#include "io/wire/crtp_supervisor.hpp"

namespace hoop::io {

using wire::CrtpPacket;
using wire::CrtpPort;

namespace {
bool knows_log_start_v2(std::string_view version) {
  const auto release = firmware::parse_release(version);
  return !release || firmware::has_log_start_v2(*release);
}

firmware::FirmwareSettings own_firmware(const CrazyflieEmulatorOptions& options) {
  firmware::FirmwareSettings s;
  s.requires_arming = options.requires_arming;
  // The firmware of its own runs the release it reports (an unparsable one: the newest).
  if (const auto r = firmware::parse_release(options.firmware_version)) s.release = *r;
  return s;
}

}  // namespace

CrazyflieEmulator::CrazyflieEmulator(const CrazyflieEmulatorOptions& options,
                                     firmware::CrazyflieFirmware* vehicle)
    : options_(options),
      firmware_version_(
          wire::CrtpText::from(options.firmware_version.substr(0, wire::kCrtpMaxPayload - 1))),
      log_(knows_log_start_v2(options.firmware_version)),
      battery_v_(options.battery_v),
      own_(own_firmware(options)),
      vehicle_(vehicle != nullptr ? vehicle : &own_) {
  options_.firmware_version = {};  // not kept: the caller's text may go
}

float CrazyflieEmulator::battery() const {
  return vehicle_ == &own_ ? battery_v_ : static_cast<float>(vehicle_->battery_voltage());
}

void CrazyflieEmulator::handle(const CrtpPacket& in, double t, Replies& out) {
  advance(t);
  ++counters_.packets;
  if (wire::is_safelink_request(in)) {
    out.push(in);  // the nRF51 echoes the handshake
    return;
  }
  if (in.size > wire::kCrtpMaxPayload) {
    ++counters_.malformed;
    return;
  }
  if (wire::is_null_header(in.header)) return;  // a poll: the radio acks it, nothing more
  switch (static_cast<CrtpPort>(in.port())) {
    case CrtpPort::kCommander:
    case CrtpPort::kGenericSetpoint:
      handle_setpoint_port(in, t);
      break;
    case CrtpPort::kLocalization:
      handle_localization(in, t);
      break;
    case CrtpPort::kSupervisor:
      handle_supervisor(in, t, out);
      break;
    case CrtpPort::kParam:
      handle_param(in, out);
      break;
    case CrtpPort::kLog:
      handle_log(in, t, out);
      break;
    case CrtpPort::kPlatform:
      handle_platform(in, out);
      break;
    case CrtpPort::kLink:
      handle_link(in, out);
      break;
    default:
      ++counters_.ignored;
      break;
  }
}

void CrazyflieEmulator::poll(double t, Replies& out) {
  advance(t);
  std::array<double, kEmulatedLogVarCount> values{};
  const firmware::LegacySetpoint s = setpoint_in_effect(t);
  const auto var = [&values](EmulatedLogVar v) -> double& {
    return values[static_cast<std::size_t>(v)];
  };
  var(EmulatedLogVar::kRoll) = s.roll_deg;
  var(EmulatedLogVar::kPitch) = s.pitch_deg;
  var(EmulatedLogVar::kThrust) = s.thrust;
  var(EmulatedLogVar::kVbat) = battery();
  var(EmulatedLogVar::kSupervisorInfo) = supervisor_bits(t);
  if (last_pose_) {
    var(EmulatedLogVar::kLocX) = last_pose_->x;
    var(EmulatedLogVar::kLocY) = last_pose_->y;
    var(EmulatedLogVar::kLocZ) = last_pose_->z;
  }
  const double ms = std::max(0.0, (t - options_.boot_time) * 1000.0);
  const auto timestamp = static_cast<std::uint32_t>(std::fmod(ms, 16777216.0));
  CrtpPacket p;
  for (std::size_t i = log_.next_due(t, 0, values, timestamp, p); i < EmulatedLog::kMaxBlocks;
       i = log_.next_due(t, i, values, timestamp, p)) {
    out.push(p);
    ++counters_.log_data;
  }
}

std::uint16_t CrazyflieEmulator::supervisor_bits(double t) const {
  const firmware::Commander& c = commander();
  const bool down = c.locked() || c.emergency_stopped();
  std::uint16_t bits = 0;
  if (!down && !c.crashed()) bits |= wire::kSupervisorBitCanBeArmed;
  if (c.armed()) bits |= wire::kSupervisorBitArmed;
  if (!c.requires_arming()) bits |= wire::kSupervisorBitAutoArmed;
  if (c.armed() && !down && !c.crashed()) bits |= wire::kSupervisorBitCanFly;
  if (setpoint_in_effect(t).thrust > 0) bits |= wire::kSupervisorBitFlying;
  if (c.crashed()) bits |= wire::kSupervisorBitCrashed;
  if (down) bits |= wire::kSupervisorBitLocked;
  return bits;
}

void CrazyflieEmulator::handle_setpoint_port(const CrtpPacket& in, double t) {
  firmware::Commander& c = vehicle_->commander();
  if (in.port() == static_cast<std::uint8_t>(CrtpPort::kCommander)) {
    auto s = wire::decode_legacy_setpoint(in);
    if (!s) {
      ++counters_.malformed;
      return;
    }
    ++counters_.legacy_setpoints;
    c.legacy(*s, t);
    return;
  }
  if (in.channel() == wire::kGenericChannelMeta) {
    auto ms = wire::decode_notify_setpoint_stop(in);
    if (!ms) {
      ++counters_.malformed;
      return;
    }
    c.notify_stop(*ms * 1e-3, t);
    return;
  }
  auto type = wire::decode_generic_setpoint_type(in);
  if (!type) {
    ++counters_.malformed;
    return;
  }
  if (*type == wire::kGenericTypeStop) {
    ++counters_.stops;
    c.generic_stop(t);
  } else {
    ++counters_.other_setpoints;
    c.generic_other(t);
  }
}

void CrazyflieEmulator::handle_localization(const CrtpPacket& in, double t) {
  firmware::Commander& c = vehicle_->commander();
  if (in.channel() == wire::kLocChannelExtPosition) {
    auto p = wire::decode_external_position(in);
    if (!p) {
      ++counters_.malformed;
      return;
    }
    ++counters_.poses;
    last_position_ = *p;
    wire::ExternalPose pose = last_pose_.value_or(wire::ExternalPose{});
    pose.x = p->x;
    pose.y = p->y;
    pose.z = p->z;
    last_pose_ = pose;
    vehicle_->receive_pose(
        {Eigen::Vector3d(p->x, p->y, p->z), Eigen::Quaterniond::Identity(), false}, t);
    return;
  }
  auto type = wire::decode_localization_type(in);
  if (!type) {
    ++counters_.malformed;
    return;
  }
  switch (*type) {
    case wire::kLocTypeEmergencyStop:
      c.emergency_stop();
      break;
    case wire::kLocTypeEmergencyStopWatchdog:
      c.kick_emergency_stop_watchdog(t);
      break;
    case wire::kLocTypeExtPose: {
      auto pose = wire::decode_external_pose(in);
      if (!pose) {
        ++counters_.malformed;
        return;
      }
      ++counters_.poses;
      last_pose_ = *pose;
      vehicle_->receive_pose({Eigen::Vector3d(pose->x, pose->y, pose->z),
                              Eigen::Quaterniond(pose->qw, pose->qx, pose->qy, pose->qz), true},
                             t);
      break;
    }
    default:
      ++counters_.ignored;
      break;
  }
}

void CrazyflieEmulator::handle_supervisor(const CrtpPacket& in, double t, Replies& out) {
  // Firmware before protocol 12 has no supervisor port: such packets go nowhere.
  if (options_.protocol_version < 12 || in.size == 0) {
    ++counters_.ignored;
    return;
  }
  const std::uint8_t cmd = in.payload[0];
  firmware::Commander& c = vehicle_->commander();
  if (in.channel() == wire::kSupervisorChannelInfo) {
    if (cmd == 0 || cmd > wire::kSupervisorQueryBitfield) {
      ++counters_.ignored;
      return;
    }
    const std::uint16_t bits = supervisor_bits(t);
    const std::uint16_t value = cmd == wire::kSupervisorQueryBitfield
                                    ? bits
                                    : static_cast<std::uint16_t>((bits >> (cmd - 1)) & 1);
    out.push(wire::encode_supervisor_state_reply({cmd, value}));
    return;
  }
  if (in.channel() != wire::kSupervisorChannelCommand) {
    ++counters_.ignored;
    return;
  }
  switch (static_cast<wire::SupervisorCommand>(cmd)) {
    case wire::SupervisorCommand::kArm: {
      if (in.size < 2) {
        ++counters_.malformed;
        return;
      }
      const bool success = c.request_arming(in.payload[1] != 0);
      out.push(wire::encode_supervisor_command_reply(
          {wire::SupervisorCommand::kArm, success, c.armed()}));
      return;
    }
    case wire::SupervisorCommand::kRecover: {
      // A locked or emergency-stopped vehicle stays so; a crashed one recovers when upright.
      const bool success = c.request_recovery();
      out.push(wire::encode_supervisor_command_reply(
          {wire::SupervisorCommand::kRecover, success, !c.crashed() && success}));
      return;
    }
    case wire::SupervisorCommand::kEmergencyStop:
      c.emergency_stop();
      return;
    case wire::SupervisorCommand::kEmergencyStopWatchdog:
      c.kick_emergency_stop_watchdog(t);
      return;
  }
  ++counters_.ignored;
}

void CrazyflieEmulator::handle_param(const CrtpPacket& in, Replies& out) {
  if (in.channel() != wire::kParamChannelMisc) {
    ++counters_.ignored;  // TOC, read and write by id: not emulated
    return;
  }
  auto req = wire::decode_param_set_by_name(in);
  if (!req) {
    ++counters_.malformed;  // the firmware, too, answers nothing it cannot parse
    return;
  }
  const std::uint8_t error = params_.set_by_name(*req);
  if (error == 0 && req->group == "stabilizer" && req->name == "estimator") {
    vehicle_->select_estimator(params_.estimator());  // the firmware switches at its next tick
  }
  auto reply = wire::encode_param_set_reply(req->group, req->name, error);
  if (reply) out.push(*reply);
}

void CrazyflieEmulator::handle_log(const CrtpPacket& in, double t, Replies& out) {
  CrtpPacket reply;
  if (in.channel() == wire::kLogChannelToc) {
    auto req = wire::decode_log_toc_request(in);
    if (!req) {
      ++counters_.malformed;
      return;
    }
    if (log_.handle_toc(*req, reply)) out.push(reply);
    return;
  }
  if (in.channel() == wire::kLogChannelControl) {
    auto req = wire::decode_log_control_request(in);
    if (!req) {
      ++counters_.malformed;
      return;
    }
    if (log_.handle_control(*req, t, reply)) {
      // The firmware answers reset with whatever byte 1 held: the request's, or 0 here.
      out.push(reply);
    }
    return;
  }
  ++counters_.ignored;
}

void CrazyflieEmulator::handle_platform(const CrtpPacket& in, Replies& out) {
  if (in.channel() != wire::kPlatformChannelVersion || in.size == 0) {
    ++counters_.ignored;
    return;
  }
  switch (in.payload[0]) {
    case wire::kVersionGetProtocol:
      if (options_.protocol_version >= 0) {
        out.push(wire::encode_protocol_version_reply(options_.protocol_version));
      }
      return;
    case wire::kVersionGetFirmware:
      out.push(wire::encode_firmware_version_reply(firmware_version_.view()));
      return;
    default:
      ++counters_.ignored;
      return;
  }
}

void CrazyflieEmulator::handle_link(const CrtpPacket& in, Replies& out) {
  CrtpPacket reply = in;
  reply.header = wire::crtp_firmware_header(CrtpPort::kLink, in.channel());
  switch (in.channel()) {
    case wire::kCrtpLinkChannelEcho:
      out.push(reply);
      return;
    case wire::kCrtpLinkChannelSource: {
      // cflib's probe for protocol versioning: the magic text, zero-padded to 30 bytes.
      constexpr std::string_view kMagic = "Bitcraze Crazyflie";
      reply.payload.fill(0);
      std::copy(kMagic.begin(), kMagic.end(), reply.payload.begin());
      reply.size = wire::kCrtpMaxPayload;
      out.push(reply);
      return;
    }
    default:
      ++counters_.ignored;
      return;  // the sink swallows
  }
}

}  // namespace hoop::io
