// The downlink dispatcher (io/wire/crtp_downlink.hpp): port and channel, then the command
// byte, to the per-port decoders.

#include "io/wire/crtp_downlink.hpp"

#include "io/wire/crtp_link_bits.hpp"

namespace hoop::io::wire {

namespace {

// Wraps a per-port decoder's result into the variant.
template <class T>
CrtpResult<Downlink> wrap(CrtpResult<T> r) {
  if (!r) return r.error();
  return Downlink{std::move(r).value()};
}

std::uint8_t first_byte(const CrtpPacket& p) {
  return p.size > 0 ? p.payload[0] : 0;
}

CrtpResult<Downlink> decode_param(const CrtpPacket& p) {
  if (p.channel() != kParamChannelMisc) {
    return crtp_error(p, "param TOC, read and write replies are not decoded (set by name only)");
  }
  if (p.size == 0) return crtp_error(p, "param misc reply without a command byte");
  switch (first_byte(p)) {
    case kParamMiscSetByName:
      return wrap(decode_param_set_reply(p));
    case kParamMiscValueUpdated:
      return wrap(decode_param_value_updated(p));
    default:
      return crtp_error(p, "param misc reply not decoded", first_byte(p));
  }
}

CrtpResult<Downlink> decode_log(const CrtpPacket& p) {
  switch (p.channel()) {
    case kLogChannelToc:
      if (p.size == 0) return crtp_error(p, "log TOC reply without a command byte");
      if (first_byte(p) == kLogTocGetInfoV2) return wrap(decode_log_toc_info(p));
      if (first_byte(p) == kLogTocGetItemV2) return wrap(decode_log_toc_item(p));
      return crtp_error(p, "log TOC reply not v2", first_byte(p));
    case kLogChannelControl:
      return wrap(decode_log_control_reply(p));
    case kLogChannelData:
      return wrap(decode_log_data(p));
    default:
      return crtp_error(p, "log channel 3 carries nothing");
  }
}

CrtpResult<Downlink> decode_supervisor(const CrtpPacket& p) {
  if (p.channel() == kSupervisorChannelInfo) return wrap(decode_supervisor_state_reply(p));
  if (p.channel() == kSupervisorChannelCommand) return wrap(decode_supervisor_command_reply(p));
  return crtp_error(p, "supervisor channel carries nothing", p.channel());
}

CrtpResult<Downlink> decode_platform(const CrtpPacket& p) {
  if (p.channel() != kPlatformChannelVersion) {
    return crtp_error(p, "platform channel not decoded (version commands only)", p.channel());
  }
  if (p.size == 0) return crtp_error(p, "platform version reply without a command byte");
  if (first_byte(p) == kVersionGetProtocol) return wrap(decode_protocol_version(p));
  if (first_byte(p) == kVersionGetFirmware) return wrap(decode_firmware_version(p));
  return crtp_error(p, "platform version command not decoded", first_byte(p));
}

}  // namespace

CrtpResult<Downlink> decode_downlink(const CrtpPacket& packet) {
  if (packet.size > kCrtpMaxPayload) {
    return crtp_error(packet, "payload size over 30 bytes", packet.size);
  }
  if (is_null_header(packet.header)) return Downlink{NullPacket{}};
  switch (static_cast<CrtpPort>(packet.port())) {
    case CrtpPort::kConsole:
      if (packet.channel() != 0) return crtp_error(packet, "console channel", packet.channel());
      return Downlink{ConsoleText{CrtpText::from(
          std::string_view(reinterpret_cast<const char*>(packet.payload.data()), packet.size))}};
    case CrtpPort::kParam:
      return decode_param(packet);
    case CrtpPort::kLog:
      return decode_log(packet);
    case CrtpPort::kSupervisor:
      return decode_supervisor(packet);
    case CrtpPort::kPlatform:
      return decode_platform(packet);
    case CrtpPort::kLink:
      if (packet.channel() == kCrtpLinkChannelEcho) {
        return Downlink{LinkEcho{CrtpBytes::from(packet.data())}};
      }
      return crtp_error(packet, "link channel not decoded", packet.channel());
    default:
      return crtp_error(packet, "port carries nothing a ground station decodes", packet.port());
  }
}

}  // namespace hoop::io::wire
