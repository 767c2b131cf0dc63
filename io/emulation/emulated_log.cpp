// The emulated Crazyflie's log subsystem (io/emulation/emulated_log.hpp).

#include "io/emulation/emulated_log.hpp"

namespace hoop::io {

using wire::LogType;
namespace crtp_errno = wire::crtp_errno;

namespace {
constexpr std::array<EmulatedLogEntry, kEmulatedLogVarCount> kToc{{
    {"stabilizer", "roll", LogType::kFloat},
    {"stabilizer", "pitch", LogType::kFloat},
    {"stabilizer", "yaw", LogType::kFloat},
    {"stabilizer", "thrust", LogType::kFloat},
    {"pm", "state", LogType::kInt8},
    {"pm", "vbat", LogType::kFloat},
    {"supervisor", "info", LogType::kUint16},
    {"locSrv", "x", LogType::kFloat},
    {"locSrv", "y", LogType::kFloat},
    {"locSrv", "z", LogType::kFloat},
}};

// A fingerprint of the TOC (the firmware chains a CRC32 over its entries; any stable number
// serves a client that caches by it): FNV-1a over the names and types.
constexpr std::uint32_t toc_crc() {
  std::uint32_t h = 2166136261u;
  auto mix = [&h](std::uint8_t b) { h = (h ^ b) * 16777619u; };
  for (const auto& e : kToc) {
    for (char c : e.group) mix(static_cast<std::uint8_t>(c));
    for (char c : e.name) mix(static_cast<std::uint8_t>(c));
    mix(static_cast<std::uint8_t>(e.type));
  }
  return h;
}
}  // namespace

std::span<const EmulatedLogEntry> emulated_log_toc() {
  return kToc;
}

bool EmulatedLog::handle_toc(const wire::LogTocRequest& request, wire::CrtpPacket& reply) const {
  if (request.command == wire::kLogTocGetInfoV2) {
    reply = wire::encode_log_toc_info_reply(
        wire::LogTocInfo{static_cast<std::uint16_t>(kToc.size()), toc_crc(), kMaxBlocks, kMaxOps});
    return true;
  }
  wire::LogTocItem item;
  if (request.id < kToc.size()) {
    const auto& e = kToc[request.id];
    item = wire::LogTocItem{true, request.id, static_cast<std::uint8_t>(e.type),
                            wire::CrtpText::from(e.group), wire::CrtpText::from(e.name)};
  }
  auto p = wire::encode_log_toc_item_reply(item);  // the TOC's names fit by construction
  if (!p) return false;
  reply = *p;
  return true;
}

EmulatedLog::Block* EmulatedLog::find(std::uint8_t id) {
  for (Block& b : blocks_) {
    if (b.used && b.id == id) return &b;
  }
  return nullptr;
}

std::size_t EmulatedLog::ops_in_use() const {
  std::size_t n = 0;
  for (const Block& b : blocks_) n += b.used ? b.var_count : 0;
  return n;
}

std::uint8_t EmulatedLog::append(Block& block, const wire::LogControlRequest& request) {
  // As logAppendBlockV2: variables are added one by one until one fails.
  if (request.bad_type) return crtp_errno::kInvalid;
  for (std::uint8_t i = 0; i < request.variable_count; ++i) {
    const wire::LogVariable& v = request.variables[i];
    if (block.bytes + wire::log_type_size(v.type) > wire::kLogMaxValueBytes) {
      return crtp_errno::kTooBig;
    }
    if (ops_in_use() >= kMaxOps) return crtp_errno::kNoMemory;
    if (v.id >= kToc.size()) return crtp_errno::kNoEntry;  // also 0xFFFF: memory variables
    block.vars[block.var_count++] = v;
    block.bytes += wire::log_type_size(v.type);
  }
  return crtp_errno::kOk;
}

bool EmulatedLog::handle_control(const wire::LogControlRequest& request, double t,
                                 wire::CrtpPacket& reply) {
  std::uint8_t error = crtp_errno::kOk;
  Block* block = find(request.block);
  switch (request.command) {
    case wire::kLogControlCreateBlockV2: {
      if (block != nullptr) {
        error = crtp_errno::kExists;
        break;
      }
      for (Block& b : blocks_) {
        if (!b.used) {
          block = &b;
          break;
        }
      }
      if (block == nullptr) {
        error = crtp_errno::kNoMemory;
        break;
      }
      *block = Block{};
      block->used = true;
      block->id = request.block;
      error = append(*block, request);
      break;
    }
    case 0x07:  // append block v2
      error = block == nullptr ? crtp_errno::kNoEntry : append(*block, request);
      break;
    case wire::kLogControlStartBlockV2:
      if (!start_v2_) {
        error = crtp_errno::kNoExec;  // before 2024.10: an unknown command
        break;
      }
      [[fallthrough]];
    case wire::kLogControlStartBlock:  // the period arrives in ms either way (decoded)
      if (block == nullptr) {
        error = crtp_errno::kNoEntry;
        break;
      }
      block->started = true;
      block->once = request.period_ms == 0;
      block->period_s = request.period_ms * 1e-3;
      // A timer's first expiry is one period away; a one-shot run goes out at once.
      block->due = block->once ? t : t + block->period_s;
      break;
    case wire::kLogControlStopBlock:
      if (block == nullptr) {
        error = crtp_errno::kNoEntry;
      } else {
        block->started = false;
      }
      break;
    case wire::kLogControlDeleteBlock:
      if (block == nullptr) {
        error = crtp_errno::kNoEntry;
      } else {
        *block = Block{};
      }
      break;
    case wire::kLogControlReset:
      blocks_.fill(Block{});
      break;
    default:
      error = crtp_errno::kNoExec;
      break;
  }
  reply = wire::encode_log_control_reply({request.command, request.block, error});
  return true;
}

std::size_t EmulatedLog::next_due(double t, std::size_t from,
                                  const std::array<double, kEmulatedLogVarCount>& values,
                                  std::uint32_t timestamp_ms, wire::CrtpPacket& out) {
  for (std::size_t i = from; i < kMaxBlocks; ++i) {
    Block& b = blocks_[i];
    // 1 µs of slack: due times are sums of periods in floating point, and a poll at the exact
    // tick must not miss by a rounding error (the firmware's timers tick at 1 ms anyway).
    if (!b.used || !b.started || t + 1e-6 < b.due) continue;
    std::array<std::uint8_t, wire::kLogMaxValueBytes> bytes{};
    std::size_t n = 0;
    for (std::uint8_t k = 0; k < b.var_count; ++k) {
      n += wire::put_log_value(b.vars[k].type, values[b.vars[k].id], bytes, n);
    }
    auto p = wire::encode_log_data(b.id, timestamp_ms, std::span(bytes).first(n));
    if (b.once) {
      b.started = false;
    } else {
      // A periodic timer: the next expiry one period on; a late poll does not make a burst.
      b.due += b.period_s;
      if (b.due <= t) b.due = t + b.period_s;
    }
    if (!p) continue;  // cannot happen: blocks hold at most 26 bytes
    out = *p;
    return i + 1;
  }
  return kMaxBlocks;
}

std::size_t EmulatedLog::blocks_in_use() const {
  std::size_t n = 0;
  for (const Block& b : blocks_) n += b.used ? 1 : 0;
  return n;
}

std::size_t EmulatedLog::blocks_started() const {
  std::size_t n = 0;
  for (const Block& b : blocks_) n += (b.used && b.started) ? 1 : 0;
  return n;
}

}  // namespace hoop::io
