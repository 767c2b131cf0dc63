// CRTP logging codecs (io/wire/crtp_log.hpp).

#include "io/wire/crtp_log.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hoop::io::wire {

using detail::PayloadReader;
using detail::PayloadWriter;

std::optional<LogType> log_type_from_byte(std::uint8_t byte) {
  const std::uint8_t t = byte & 0x0F;
  if (t < 1 || t > 8) return std::nullopt;
  return static_cast<LogType>(t);
}

std::size_t log_type_size(LogType type) {
  switch (type) {
    case LogType::kUint8:
    case LogType::kInt8:
      return 1;
    case LogType::kUint16:
    case LogType::kInt16:
    case LogType::kFp16:
      return 2;
    case LogType::kUint32:
    case LogType::kInt32:
    case LogType::kFloat:
      return 4;
  }
  return 0;
}

namespace {

CrtpPacket log_packet(std::uint8_t channel) {
  CrtpPacket p;
  p.header = crtp_header(CrtpPort::kLog, channel);
  return p;
}
bool on_channel(const CrtpPacket& p, std::uint8_t channel) {
  return p.port() == static_cast<std::uint8_t>(CrtpPort::kLog) && p.channel() == channel;
}

// IEEE 754 half precision (the firmware's LOG_FP16).
double half_to_double(std::uint16_t h) {
  const int sign = (h >> 15) ? -1 : 1;
  const int exponent = (h >> 10) & 0x1F;
  const int mantissa = h & 0x3FF;
  if (exponent == 0) return sign * std::ldexp(mantissa, -24);  // zero, subnormal
  if (exponent == 31)
    return mantissa ? std::numeric_limits<double>::quiet_NaN()
                    : sign * std::numeric_limits<double>::infinity();
  return sign * std::ldexp(mantissa + 1024, exponent - 25);
}
std::uint16_t double_to_half(double v) {
  const std::uint16_t sign = std::signbit(v) ? 0x8000 : 0;
  v = std::fabs(v);
  if (std::isnan(v)) return 0x7E00;
  if (v >= 65520.0) return static_cast<std::uint16_t>(sign | 0x7C00);  // rounds to infinity
  if (v < std::ldexp(1.0, -24)) return sign;                           // underflows to zero
  int e = 0;
  std::frexp(v, &e);  // v = m * 2^e, m in [0.5, 1)
  if (e < -13) {      // subnormal: units of 2^-24
    return static_cast<std::uint16_t>(sign | static_cast<int>(std::nearbyint(std::ldexp(v, 24))));
  }
  const int m = static_cast<int>(std::nearbyint(std::ldexp(v, 11 - e)));  // 1024..2048
  int exponent = e + 14;
  int mantissa = m - 1024;
  if (m == 2048) {
    ++exponent;
    mantissa = 0;
  }
  if (exponent >= 31) return static_cast<std::uint16_t>(sign | 0x7C00);
  return static_cast<std::uint16_t>(sign | exponent << 10 | mantissa);
}

float to_float(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (std::isnan(v)) return std::numeric_limits<float>::quiet_NaN();
  if (v > kMax) return std::numeric_limits<float>::infinity();
  if (v < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}

template <class Int>
std::uint64_t saturate(double v) {
  if (std::isnan(v)) return 0;
  const double lo = static_cast<double>(std::numeric_limits<Int>::min());
  const double hi = static_cast<double>(std::numeric_limits<Int>::max());
  const Int i = v <= lo   ? std::numeric_limits<Int>::min()
                : v >= hi ? std::numeric_limits<Int>::max()
                          : static_cast<Int>(v);
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(i));
}

}  // namespace

CrtpPacket encode_log_toc_info_request() {
  CrtpPacket p = log_packet(kLogChannelToc);
  PayloadWriter(p).u8(kLogTocGetInfoV2);
  return p;
}

CrtpPacket encode_log_toc_item_request(std::uint16_t id) {
  CrtpPacket p = log_packet(kLogChannelToc);
  PayloadWriter(p).u8(kLogTocGetItemV2).u16(id);
  return p;
}

Result<CrtpPacket> encode_log_create_block(std::uint8_t block,
                                           std::span<const LogVariable> variables) {
  if (variables.empty() || variables.size() > kLogMaxBlockVariables) {
    return Error{"log create block: " + std::to_string(variables.size()) +
                 " variables, a packet holds 1 to 9"};
  }
  CrtpPacket p = log_packet(kLogChannelControl);
  PayloadWriter w(p);
  w.u8(kLogControlCreateBlockV2).u8(block);
  for (const LogVariable& v : variables) w.u8(static_cast<std::uint8_t>(v.type)).u16(v.id);
  return p;
}

CrtpPacket encode_log_start_block(std::uint8_t block, std::uint16_t period_ms) {
  CrtpPacket p = log_packet(kLogChannelControl);
  PayloadWriter(p).u8(kLogControlStartBlockV2).u8(block).u16(period_ms);
  return p;
}

CrtpPacket encode_log_start_block_v1(std::uint8_t block, std::uint16_t period_ms) {
  const int units = std::clamp((period_ms + 5) / 10, 1, 255);
  CrtpPacket p = log_packet(kLogChannelControl);
  PayloadWriter(p).u8(kLogControlStartBlock).u8(block).u8(static_cast<std::uint8_t>(units));
  return p;
}

CrtpPacket encode_log_stop_block(std::uint8_t block) {
  CrtpPacket p = log_packet(kLogChannelControl);
  PayloadWriter(p).u8(kLogControlStopBlock).u8(block);
  return p;
}

CrtpPacket encode_log_delete_block(std::uint8_t block) {
  CrtpPacket p = log_packet(kLogChannelControl);
  PayloadWriter(p).u8(kLogControlDeleteBlock).u8(block);
  return p;
}

CrtpPacket encode_log_reset() {
  CrtpPacket p = log_packet(kLogChannelControl);
  PayloadWriter(p).u8(kLogControlReset);
  return p;
}

CrtpResult<LogTocInfo> decode_log_toc_info(const CrtpPacket& packet) {
  if (!on_channel(packet, kLogChannelToc)) return crtp_error(packet, "not a log TOC packet");
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0;
  LogTocInfo info;
  if (!r.u8(cmd) || cmd != kLogTocGetInfoV2) return crtp_error(packet, "not a TOC info v2", cmd);
  if (!(r.u16(info.count) && r.u32(info.crc) && r.u8(info.max_blocks) && r.u8(info.max_ops))) {
    return crtp_error(packet, "log TOC info shorter than 9 bytes");
  }
  return info;
}

CrtpResult<LogTocItem> decode_log_toc_item(const CrtpPacket& packet) {
  if (!on_channel(packet, kLogChannelToc)) return crtp_error(packet, "not a log TOC packet");
  PayloadReader r(packet.data());
  std::uint8_t cmd = 0;
  LogTocItem item;
  if (!r.u8(cmd) || cmd != kLogTocGetItemV2) return crtp_error(packet, "not a TOC item v2", cmd);
  if (r.remaining() == 0) return item;  // past the end of the TOC
  std::string_view group, name;
  if (!(r.u16(item.id) && r.u8(item.type))) {
    return crtp_error(packet, "log TOC item shorter than its 4-byte head");
  }
  if (!log_type_from_byte(item.type)) return crtp_error(packet, "log TOC item type", item.type);
  if (!r.cstr(group)) return crtp_error(packet, "log TOC item: group without its NUL");
  if (!r.cstr(name)) return crtp_error(packet, "log TOC item: name without its NUL");
  item.found = true;
  item.group = CrtpText::from(group);
  item.name = CrtpText::from(name);
  return item;
}

CrtpResult<LogControlReply> decode_log_control_reply(const CrtpPacket& packet) {
  if (!on_channel(packet, kLogChannelControl)) {
    return crtp_error(packet, "not a log control packet");
  }
  PayloadReader r(packet.data());
  LogControlReply reply;
  if (!(r.u8(reply.command) && r.u8(reply.block) && r.u8(reply.error))) {
    return crtp_error(packet, "log control reply shorter than 3 bytes");
  }
  return reply;
}

CrtpResult<LogData> decode_log_data(const CrtpPacket& packet) {
  if (!on_channel(packet, kLogChannelData)) return crtp_error(packet, "not a log data packet");
  PayloadReader r(packet.data());
  LogData data;
  if (!(r.u8(data.block) && r.u24(data.timestamp_ms))) {
    return crtp_error(packet, "log data shorter than its 4-byte head");
  }
  const auto rest = r.rest();  // at most 26 bytes: the packet holds 30
  if (rest.size() > kLogMaxValueBytes) return crtp_error(packet, "log data longer than 30 bytes");
  data.size = static_cast<std::uint8_t>(rest.size());
  std::copy(rest.begin(), rest.end(), data.values.begin());
  return data;
}

std::optional<double> log_value(const LogData& data, std::size_t offset, LogType type) {
  const auto bytes = data.value_bytes();
  if (offset > bytes.size()) return std::nullopt;
  PayloadReader r(bytes.subspan(offset));
  std::uint64_t raw = 0;
  if (!r.uint(log_type_size(type), raw)) return std::nullopt;
  switch (type) {
    case LogType::kUint8:
    case LogType::kUint16:
    case LogType::kUint32:
      return static_cast<double>(raw);
    case LogType::kInt8:
      return static_cast<std::int8_t>(raw);
    case LogType::kInt16:
      return static_cast<std::int16_t>(raw);
    case LogType::kInt32:
      return static_cast<std::int32_t>(raw);
    case LogType::kFloat:
      return std::bit_cast<float>(static_cast<std::uint32_t>(raw));
    case LogType::kFp16:
      return half_to_double(static_cast<std::uint16_t>(raw));
  }
  return std::nullopt;
}

CrtpResult<LogTocRequest> decode_log_toc_request(const CrtpPacket& packet) {
  if (!on_channel(packet, kLogChannelToc)) return crtp_error(packet, "not a log TOC packet");
  PayloadReader r(packet.data());
  LogTocRequest req;
  if (!r.u8(req.command)) return crtp_error(packet, "log TOC request without a command byte");
  if (req.command == kLogTocGetItemV2 && !r.u16(req.id)) {
    return crtp_error(packet, "log TOC item request shorter than 3 bytes");
  }
  if (req.command != kLogTocGetItemV2 && req.command != kLogTocGetInfoV2) {
    return crtp_error(packet, "log TOC command not v2", req.command);
  }
  return req;
}

CrtpResult<LogControlRequest> decode_log_control_request(const CrtpPacket& packet) {
  if (!on_channel(packet, kLogChannelControl)) {
    return crtp_error(packet, "not a log control packet");
  }
  PayloadReader r(packet.data());
  LogControlRequest req;
  if (!r.u8(req.command)) return crtp_error(packet, "log control without a command byte");
  if (req.command == kLogControlReset) return req;
  if (!r.u8(req.block)) return crtp_error(packet, "log control without a block id");
  if (req.command == kLogControlStartBlockV2) {
    if (!r.u16(req.period_ms)) return crtp_error(packet, "log start v2 shorter than 4 bytes");
  } else if (req.command == kLogControlStartBlock) {
    std::uint8_t units = 0;
    if (!r.u8(units)) return crtp_error(packet, "log start shorter than 3 bytes");
    req.period_ms = static_cast<std::uint16_t>(units * 10);
  } else if (req.command == kLogControlCreateBlockV2) {
    // As the firmware: (size - 2) / 3 variables; a partial one at the end is ignored.
    std::uint8_t type = 0;
    std::uint16_t id = 0;
    while (r.remaining() >= 3 && req.variable_count < kLogMaxBlockVariables) {
      r.u8(type);
      r.u16(id);
      const auto t = log_type_from_byte(type);
      if (!t) req.bad_type = true;
      req.variables[req.variable_count++] = LogVariable{t.value_or(LogType::kUint8), id};
    }
  }
  return req;
}

CrtpPacket encode_log_toc_info_reply(const LogTocInfo& info) {
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kLog, kLogChannelToc);
  PayloadWriter(p)
      .u8(kLogTocGetInfoV2)
      .u16(info.count)
      .u32(info.crc)
      .u8(info.max_blocks)
      .u8(info.max_ops);
  return p;
}

Result<CrtpPacket> encode_log_toc_item_reply(const LogTocItem& item) {
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kLog, kLogChannelToc);
  PayloadWriter w(p);
  w.u8(kLogTocGetItemV2);
  if (!item.found) return p;
  w.u16(item.id).u8(item.type).cstr(item.group.view()).cstr(item.name.view());
  if (w.overflow()) return Error{"log TOC item: group and name do not fit a packet"};
  return p;
}

CrtpPacket encode_log_control_reply(const LogControlReply& reply) {
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kLog, kLogChannelControl);
  PayloadWriter(p).u8(reply.command).u8(reply.block).u8(reply.error);
  return p;
}

Result<CrtpPacket> encode_log_data(std::uint8_t block, std::uint32_t timestamp_ms,
                                   std::span<const std::uint8_t> values) {
  if (values.size() > kLogMaxValueBytes) {
    return Error{"log data: " + std::to_string(values.size()) + " value bytes, at most 26"};
  }
  CrtpPacket p;
  p.header = crtp_firmware_header(CrtpPort::kLog, kLogChannelData);
  PayloadWriter(p).u8(block).u24(timestamp_ms & 0xFFFFFF).bytes(values);
  return p;
}

std::size_t put_log_value(LogType type, double value, std::span<std::uint8_t> out,
                          std::size_t offset) {
  const std::size_t size = log_type_size(type);
  if (offset > out.size() || out.size() - offset < size) return 0;
  std::uint64_t raw = 0;
  switch (type) {
    case LogType::kUint8:
      raw = saturate<std::uint8_t>(value);
      break;
    case LogType::kUint16:
      raw = saturate<std::uint16_t>(value);
      break;
    case LogType::kUint32:
      raw = saturate<std::uint32_t>(value);
      break;
    case LogType::kInt8:
      raw = saturate<std::int8_t>(value);
      break;
    case LogType::kInt16:
      raw = saturate<std::int16_t>(value);
      break;
    case LogType::kInt32:
      raw = saturate<std::int32_t>(value);
      break;
    case LogType::kFloat:
      raw = std::bit_cast<std::uint32_t>(to_float(value));
      break;
    case LogType::kFp16:
      raw = double_to_half(value);
      break;
  }
  for (std::size_t i = 0; i < size; ++i)
    out[offset + i] = static_cast<std::uint8_t>(raw >> (8 * i));
  return size;
}

}  // namespace hoop::io::wire
