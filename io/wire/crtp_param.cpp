// CRTP parameter codecs (io/wire/crtp_param.hpp).

#include "io/wire/crtp_param.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace hoop::io::wire {

using detail::PayloadReader;
using detail::PayloadWriter;

std::optional<ParamType> param_type_from_byte(std::uint8_t byte) {
  switch (byte) {
    case 0x00:
    case 0x01:
    case 0x02:
    case 0x03:
    case 0x06:
    case 0x08:
    case 0x09:
    case 0x0A:
      return static_cast<ParamType>(byte);
    default:
      return std::nullopt;
  }
}

std::size_t param_type_size(ParamType type) {
  return std::size_t{1} << (static_cast<std::uint8_t>(type) & 0x03);
}

std::string_view param_type_name(ParamType type) {
  switch (type) {
    case ParamType::kInt8:
      return "i8";
    case ParamType::kInt16:
      return "i16";
    case ParamType::kInt32:
      return "i32";
    case ParamType::kInt64:
      return "i64";
    case ParamType::kFloat:
      return "float";
    case ParamType::kUint8:
      return "u8";
    case ParamType::kUint16:
      return "u16";
    case ParamType::kUint32:
      return "u32";
  }
  return "?";
}

namespace {

bool is_unsigned(ParamType t) {
  return (static_cast<std::uint8_t>(t) & 0x08) != 0;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

Result<bool> check_name(std::string_view what, std::string_view s) {
  if (s.empty()) return Error{"param set by name: empty " + std::string(what)};
  if (s.find('\0') != std::string_view::npos || s.find('.') != std::string_view::npos) {
    return Error{"param set by name: " + std::string(what) + " '" + std::string(s) +
                 "' contains a NUL or '.'"};
  }
  return true;
}

}  // namespace

Result<std::size_t> encode_param_value(ParamType type, double value,
                                       std::span<std::uint8_t, 8> out) {
  const std::size_t size = param_type_size(type);
  if (type == ParamType::kFloat) {
    if (!std::isfinite(value) || std::fabs(value) > std::numeric_limits<float>::max()) {
      return Error{"param value " + number(value) + " is not a finite float"};
    }
    const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(value));
    for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(bits >> (8 * i));
    return size;
  }
  const int bits = static_cast<int>(8 * size);
  const double lo = is_unsigned(type) ? 0.0 : -std::ldexp(1.0, bits - 1);
  const double hi = is_unsigned(type) ? std::ldexp(1.0, bits) : std::ldexp(1.0, bits - 1);
  if (!std::isfinite(value) || value != std::trunc(value) || value < lo || value >= hi) {
    return Error{"param value " + number(value) + " does not fit type " +
                 std::string(param_type_name(type))};
  }
  // Two's complement of the (in-range) value: the low `size` bytes.
  const auto raw = static_cast<std::uint64_t>(static_cast<std::int64_t>(value));
  for (std::size_t i = 0; i < size; ++i) out[i] = static_cast<std::uint8_t>(raw >> (8 * i));
  return size;
}

std::optional<double> decode_param_value(ParamType type, std::span<const std::uint8_t> bytes) {
  const std::size_t size = param_type_size(type);
  PayloadReader r(bytes);
  std::uint64_t raw = 0;
  if (!r.uint(size, raw)) return std::nullopt;
  if (type == ParamType::kFloat) return std::bit_cast<float>(static_cast<std::uint32_t>(raw));
  if (is_unsigned(type)) return static_cast<double>(raw);
  // Sign-extend from `size` bytes.
  const int shift = static_cast<int>(64 - 8 * size);
  return static_cast<double>(static_cast<std::int64_t>(raw << shift) >> shift);
}

Result<CrtpPacket> encode_param_set_by_name(std::string_view group, std::string_view name,
                                            ParamType type, double value) {
  if (auto ok = check_name("group", group); !ok) return ok.error();
  if (auto ok = check_name("name", name); !ok) return ok.error();
  std::array<std::uint8_t, 8> bytes{};
  auto size = encode_param_value(type, value, bytes);
  if (!size) return size.error();
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kParam, kParamChannelMisc);
  PayloadWriter w(p);
  w.u8(kParamMiscSetByName)
      .cstr(group)
      .cstr(name)
      .u8(static_cast<std::uint8_t>(type))
      .bytes(std::span<const std::uint8_t>(bytes.data(), *size));
  if (w.overflow()) {
    return Error{"param set by name: '" + std::string(group) + "." + std::string(name) +
                 "' needs " + std::to_string(4 + group.size() + name.size() + *size) +
                 " bytes, a packet holds 30"};
  }
  return p;
}

CrtpResult<ParamSetReply> decode_param_set_reply(const CrtpPacket& packet) {
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0;
  std::string_view group, name;
  ParamSetReply reply;
  if (!r.u8(cmd) || cmd != kParamMiscSetByName) {
    return crtp_error(packet, "not a param set-by-name reply", cmd);
  }
  if (!r.cstr(group)) return crtp_error(packet, "param set reply: group without its NUL");
  if (!r.cstr(name)) return crtp_error(packet, "param set reply: name without its NUL");
  if (!r.u8(reply.error)) return crtp_error(packet, "param set reply without its errno byte");
  reply.group = CrtpText::from(group);
  reply.name = CrtpText::from(name);
  return reply;
}

CrtpResult<ParamValueUpdated> decode_param_value_updated(const CrtpPacket& packet) {
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0;
  ParamValueUpdated u;
  if (!r.u8(cmd) || cmd != kParamMiscValueUpdated) {
    return crtp_error(packet, "not a param value-updated notice", cmd);
  }
  if (!r.u16(u.id)) return crtp_error(packet, "param value-updated shorter than 3 bytes");
  u.value = CrtpBytes::from(r.rest());
  return u;
}

CrtpResult<ParamSetByNameRequest> decode_param_set_by_name(const CrtpPacket& packet) {
  if (packet.port() != static_cast<std::uint8_t>(CrtpPort::kParam) ||
      packet.channel() != kParamChannelMisc) {
    return crtp_error(packet, "not a param misc command (port 2 channel 3)");
  }
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0;
  ParamSetByNameRequest req;
  if (!r.u8(cmd) || cmd != kParamMiscSetByName) {
    return crtp_error(packet, "not a param set-by-name command", cmd);
  }
  if (!r.cstr(req.group)) return crtp_error(packet, "param set by name: group without its NUL");
  if (!r.cstr(req.name)) return crtp_error(packet, "param set by name: name without its NUL");
  if (!r.u8(req.type)) return crtp_error(packet, "param set by name without its type byte");
  req.value = r.rest();
  return req;
}

Result<CrtpPacket> encode_param_set_reply(std::string_view group, std::string_view name,
                                          std::uint8_t error) {
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kParam, kParamChannelMisc);
  PayloadWriter w(p);
  w.u8(kParamMiscSetByName).cstr(group).cstr(name).u8(error);
  if (w.overflow()) return Error{"param set reply does not fit a packet"};
  return p;
}

}  // namespace hoop::io::wire
