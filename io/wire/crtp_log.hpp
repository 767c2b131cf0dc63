#pragma once
// CRTP logging (port 5), version 2 of the TOC and control commands: enough to find a variable
// by walking the TOC, put it in a log block and receive the block's data. Facts:
// docs/protocols/crtp.md; log.c (logTOCProcess, logControlProcess, logRunBlock) and
// log.h (the type codes) in bitcraze/crazyflie-firmware; log.py and toc.py in cflib.
//
//   channel 0 (TOC):     [0x03]                 -> [0x03][count u16][crc u32][max blocks][max ops]
//                        [0x02][id u16]         -> [0x02][id u16][type][group\0][name\0]
//                                                  or [0x02] alone when id >= count
//   channel 1 (control): [0x06][block][{type u8, id u16}...]  create block v2
//                        [0x08][block][period_ms u16]         start block v2 (0 = once),
//                                                             2024.10 and later
//                        [0x03][block][period u8, 10 ms]      start block (every release)
//                        [0x04][block] stop, [0x02][block] delete, [0x05] reset
//                        -> every one answered [cmd][block][errno]
//   channel 2 (data):    [block][timestamp ms u24][values packed as the block lists them]

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/util/result.hpp"
#include "io/wire/crtp_codec.hpp"

namespace hoop::io::wire {

inline constexpr std::uint8_t kLogChannelToc = 0;
inline constexpr std::uint8_t kLogChannelControl = 1;
inline constexpr std::uint8_t kLogChannelData = 2;
inline constexpr std::uint8_t kLogTocGetItemV2 = 0x02;
inline constexpr std::uint8_t kLogTocGetInfoV2 = 0x03;
inline constexpr std::uint8_t kLogControlDeleteBlock = 0x02;
inline constexpr std::uint8_t kLogControlStartBlock = 0x03;
inline constexpr std::uint8_t kLogControlStopBlock = 0x04;
inline constexpr std::uint8_t kLogControlReset = 0x05;
inline constexpr std::uint8_t kLogControlCreateBlockV2 = 0x06;
inline constexpr std::uint8_t kLogControlStartBlockV2 = 0x08;
inline constexpr std::size_t kLogMaxValueBytes = 26;     // 30 less block id and timestamp
inline constexpr std::size_t kLogMaxBlockVariables = 9;  // (30 - 2) / 3 per create packet

enum class LogType : std::uint8_t {
  kUint8 = 1,
  kUint16 = 2,
  kUint32 = 3,
  kInt8 = 4,
  kInt16 = 5,
  kInt32 = 6,
  kFloat = 7,
  kFp16 = 8,
};
std::optional<LogType> log_type_from_byte(std::uint8_t byte);  // the low nibble's type
std::size_t log_type_size(LogType type);

struct LogVariable {
  LogType type = LogType::kFloat;  // fetched as (the firmware converts from its stored type)
  std::uint16_t id = 0;            // TOC id
  bool operator==(const LogVariable&) const = default;
};

// Requests.
CrtpPacket encode_log_toc_info_request();
CrtpPacket encode_log_toc_item_request(std::uint16_t id);
// Error when `variables` is empty or longer than kLogMaxBlockVariables.
Result<CrtpPacket> encode_log_create_block(std::uint8_t block,
                                           std::span<const LogVariable> variables);
CrtpPacket encode_log_start_block(std::uint8_t block, std::uint16_t period_ms);
// The original start, which every release knows: the period in 10 ms units, 1..255 (firmware
// before 2024.10 answers the v2 start with ENOEXEC). `period_ms` is rounded to the nearest
// unit and clamped to 10..2550 ms.
CrtpPacket encode_log_start_block_v1(std::uint8_t block, std::uint16_t period_ms);
CrtpPacket encode_log_stop_block(std::uint8_t block);
CrtpPacket encode_log_delete_block(std::uint8_t block);
CrtpPacket encode_log_reset();

// Replies.
struct LogTocInfo {
  std::uint16_t count = 0;
  std::uint32_t crc = 0;
  std::uint8_t max_blocks = 0;
  std::uint8_t max_ops = 0;
  bool operator==(const LogTocInfo&) const = default;
};
struct LogTocItem {
  bool found = false;  // false: the id was past the TOC's end (the 1-byte reply)
  std::uint16_t id = 0;
  std::uint8_t type = 0;  // the TOC's type byte (low nibble: LogType)
  CrtpText group;
  CrtpText name;
  bool operator==(const LogTocItem&) const = default;
};
struct LogControlReply {
  std::uint8_t command = 0;
  std::uint8_t block = 0;
  std::uint8_t error = 0;  // 0 or a crtp_errno
  bool operator==(const LogControlReply&) const = default;
};
struct LogData {
  std::uint8_t block = 0;
  std::uint32_t timestamp_ms = 0;  // ms since the Crazyflie started, 24 bits
  std::array<std::uint8_t, kLogMaxValueBytes> values{};
  std::uint8_t size = 0;
  std::span<const std::uint8_t> value_bytes() const { return {values.data(), size}; }
  bool operator==(const LogData& o) const {
    return block == o.block && timestamp_ms == o.timestamp_ms &&
           std::ranges::equal(value_bytes(), o.value_bytes());
  }
};

CrtpResult<LogTocInfo> decode_log_toc_info(const CrtpPacket& packet);
CrtpResult<LogTocItem> decode_log_toc_item(const CrtpPacket& packet);
CrtpResult<LogControlReply> decode_log_control_reply(const CrtpPacket& packet);
CrtpResult<LogData> decode_log_data(const CrtpPacket& packet);
// One value of a data packet: `offset` bytes into the values, as `type`. nullopt when it does
// not fit in the packet's values. FP16 is IEEE half precision.
std::optional<double> log_value(const LogData& data, std::size_t offset, LogType type);

// The Crazyflie's side (the emulator).
struct LogTocRequest {
  std::uint8_t command = 0;
  std::uint16_t id = 0;  // kLogTocGetItemV2
};
CrtpResult<LogTocRequest> decode_log_toc_request(const CrtpPacket& packet);
struct LogControlRequest {
  std::uint8_t command = 0;
  std::uint8_t block = 0;
  std::uint16_t period_ms = 0;                                 // start v2, start (x 10 ms)
  std::array<LogVariable, kLogMaxBlockVariables> variables{};  // create v2
  std::uint8_t variable_count = 0;
  // create v2: a variable's type byte that is no LogType (the firmware answers EINVAL-like).
  bool bad_type = false;
};
CrtpResult<LogControlRequest> decode_log_control_request(const CrtpPacket& packet);
CrtpPacket encode_log_toc_info_reply(const LogTocInfo& info);
// Error when group and name do not fit (4 + group + 1 + name + 1 > 30).
Result<CrtpPacket> encode_log_toc_item_reply(const LogTocItem& item);
CrtpPacket encode_log_control_reply(const LogControlReply& reply);
// Error when more than kLogMaxValueBytes of values.
Result<CrtpPacket> encode_log_data(std::uint8_t block, std::uint32_t timestamp_ms,
                                   std::span<const std::uint8_t> values);
// Appends `value` as `type` to `out` at `offset`; returns the bytes written (0 when it does
// not fit). Float to integer types rounds toward zero and saturates.
std::size_t put_log_value(LogType type, double value, std::span<std::uint8_t> out,
                          std::size_t offset);

}  // namespace hoop::io::wire
