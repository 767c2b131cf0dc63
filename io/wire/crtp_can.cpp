// CRTP over CAN: segmentation and reassembly (the framing is documented in crtp_can.hpp).

#include "io/wire/crtp_can.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/util/check.hpp"

namespace hoop::io::wire {
namespace {

constexpr std::uint8_t kLastFlag = 0x08;
constexpr std::uint8_t kIndexMask = 0x07;
constexpr std::size_t kClassicSegment = kCanClassicMaxData - 1;  // after the control byte
constexpr std::uint8_t kMaxPacketBytes = 1 + kCrtpMaxPayload;    // n: header + payload

std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%X", static_cast<unsigned>(value));
  return text;
}

// The smallest data length a CAN FD frame can have that holds `bytes` (ISO 11898-1 DLC table).
std::uint8_t fd_length_for(std::size_t bytes) {
  static constexpr std::uint8_t kLengths[] = {0, 1,  2,  3,  4,  5,  6,  7,
                                              8, 12, 16, 20, 24, 32, 48, 64};
  for (const std::uint8_t length : kLengths) {
    if (length >= bytes) return length;
  }
  return 64;
}

std::uint8_t control_byte(std::uint8_t sequence, bool last, std::size_t index) {
  return static_cast<std::uint8_t>((sequence & 0x0F) << 4 | (last ? kLastFlag : 0) |
                                   (index & kIndexMask));
}

}  // namespace

Result<CanLinkIds> can_link_ids(std::uint32_t id) {
  if (id > kCanExtendedIdMax) {
    return Error{"CAN id " + hex(id) + " does not fit 29 bits (at most 0x1FFFFFFF)"};
  }
  const bool extended = id > kCanStandardIdMax;
  if (!extended && id == kCanStandardIdMax) {
    return Error{
        "CAN id 0x7FF is an 11-bit id, and the vehicle's replies go on id+1 = 0x800, "
        "which does not fit 11 bits: use 0x0..0x7FE, or an extended id 0x800 and up"};
  }
  if (extended && id == kCanExtendedIdMax) {
    return Error{
        "CAN id 0x1FFFFFFF: the vehicle's replies go on id+1 = 0x20000000, which does "
        "not fit 29 bits: use at most 0x1FFFFFFE"};
  }
  return CanLinkIds{CanAddress{id, extended}, CanAddress{id + 1, extended}};
}

CanFrameList encode_crtp_can(const CrtpPacket& packet, CanAddress to, bool fd,
                             std::uint8_t sequence) {
  HOOP_CHECK(packet.size <= kCrtpMaxPayload, "CRTP payload of " << int{packet.size} << " bytes");
  // The stream [n][header][payload...].
  std::array<std::uint8_t, 2 + kCrtpMaxPayload> stream{};
  const std::size_t n = 1 + packet.size;
  stream[0] = static_cast<std::uint8_t>(n);
  stream[1] = packet.header;
  std::copy_n(packet.payload.begin(), packet.size, stream.begin() + 2);
  const std::size_t stream_size = n + 1;

  CanFrameList list;
  if (fd) {
    CanFrameData& frame = list.frames[0];
    frame.id = to.id;
    frame.extended = to.extended;
    frame.fd = true;
    frame.len = fd_length_for(1 + stream_size);
    frame.data[0] = control_byte(sequence, true, 0);
    std::copy_n(stream.begin(), stream_size, frame.data.begin() + 1);  // the rest stays 0x00
    list.count = 1;
    return list;
  }
  for (std::size_t offset = 0; offset < stream_size; offset += kClassicSegment) {
    const std::size_t chunk = std::min(kClassicSegment, stream_size - offset);
    const bool last = offset + chunk == stream_size;
    CanFrameData& frame = list.frames[list.count];
    frame.id = to.id;
    frame.extended = to.extended;
    frame.fd = false;
    frame.len = static_cast<std::uint8_t>(1 + chunk);
    frame.data[0] = control_byte(sequence, last, list.count);
    std::copy_n(stream.begin() + offset, chunk, frame.data.begin() + 1);
    ++list.count;
  }
  return list;
}

CanFrameList CrtpCanEncoder::encode(const CrtpPacket& packet) {
  CanFrameList list = encode_crtp_can(packet, to_, fd_, sequence_);
  sequence_ = static_cast<std::uint8_t>((sequence_ + 1) & 0x0F);
  return list;
}

std::optional<CrtpPacket> CrtpCanReassembler::feed(const CanFrameData& frame) {
  if (frame.id != from_.id || frame.extended != from_.extended) {
    ++counters_.foreign_frames;
    return std::nullopt;
  }
  const std::size_t capacity = frame.fd ? kCanFdMaxData : kCanClassicMaxData;
  // At least the control byte and one byte of the stream.
  if (frame.len < 2 || frame.len > capacity) return refuse();
  const std::uint8_t control = frame.data[0];
  const auto sequence = static_cast<std::uint8_t>(control >> 4);
  const bool last = (control & kLastFlag) != 0;
  const auto index = static_cast<std::uint8_t>(control & kIndexMask);
  if (index == 0) return start(frame, sequence, last);
  return resume(frame, sequence, last, index);
}

std::optional<CrtpPacket> CrtpCanReassembler::start(const CanFrameData& frame,
                                                    std::uint8_t sequence, bool last) {
  // A repeated start is a duplicated frame, never a new packet (see the header).
  if (last_start_ == sequence) return refuse();
  abandon();  // a packet still in progress lost its tail
  const std::uint8_t n = frame.data[1];
  if (n < 1 || n > kMaxPacketBytes) return refuse();
  const std::size_t stream_size = std::size_t{n} + 1;
  if (frame.fd) {
    // The whole packet, then padding.
    if (!last || frame.len < 1 + stream_size) return refuse();
  } else if (stream_size <= kClassicSegment) {
    if (!last || frame.len != 1 + stream_size) return refuse();
  } else {
    if (last || frame.len != kCanClassicMaxData) return refuse();
  }
  last_start_ = sequence;
  sequence_ = sequence;
  total_ = n;
  have_ = static_cast<std::uint8_t>(std::min<std::size_t>(n, frame.len - 2u));
  std::copy_n(frame.data.begin() + 2, have_, bytes_.begin());
  if (have_ == total_) return deliver();
  in_progress_ = true;
  next_index_ = 1;
  return std::nullopt;
}

std::optional<CrtpPacket> CrtpCanReassembler::resume(const CanFrameData& frame,
                                                     std::uint8_t sequence, bool last,
                                                     std::uint8_t index) {
  // FD frames carry whole packets: one with a later index belongs to none.
  if (frame.fd || !in_progress_ || sequence != sequence_ || index != next_index_) {
    return refuse();
  }
  const std::size_t remaining = std::size_t{total_} - have_;
  const bool completes = remaining <= kClassicSegment;
  const std::size_t chunk = completes ? remaining : kClassicSegment;
  if (last != completes || frame.len != 1 + chunk) return refuse();
  std::copy_n(frame.data.begin() + 1, chunk, bytes_.begin() + have_);
  have_ = static_cast<std::uint8_t>(have_ + chunk);
  if (completes) return deliver();
  ++next_index_;
  return std::nullopt;
}

std::optional<CrtpPacket> CrtpCanReassembler::deliver() {
  in_progress_ = false;
  CrtpPacket packet;
  packet.header = bytes_[0];
  packet.size = static_cast<std::uint8_t>(total_ - 1);
  std::copy_n(bytes_.begin() + 1, packet.size, packet.payload.begin());
  ++counters_.packets;
  return packet;
}

std::optional<CrtpPacket> CrtpCanReassembler::refuse() {
  abandon();
  ++counters_.stray_frames;
  return std::nullopt;
}

void CrtpCanReassembler::abandon() {
  if (!in_progress_) return;
  in_progress_ = false;
  ++counters_.dropped_packets;
}

void CrtpCanReassembler::reset() {
  in_progress_ = false;
  last_start_.reset();
}

}  // namespace hoop::io::wire
