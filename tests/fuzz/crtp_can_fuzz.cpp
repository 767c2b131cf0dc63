// libFuzzer target of the CRTP-over-CAN reassembler (io/wire/crtp_can.hpp): the input is cut
// into a sequence of frames, each
//
//   [kind][len][len data bytes]
//   kind bit 0: CAN FD; bit 1: another id; bit 2: extended format; len is taken modulo 9
//   (classic) or 65 (FD), so that lengths beyond what a frame holds are fed too (len 8 or 64
//   pass through as 8 and 64; 0xFF means "one more than the frame holds")
//
// and fed to one reassembler. Whatever it delivers must be a valid packet (payload <= 30),
// and after any garbage it must still deliver two freshly encoded packets in a row (the
// second one at least: the first may meet the sequence number the garbage used last).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "io/wire/crtp_can.hpp"

using hoop::io::wire::CanAddress;
using hoop::io::wire::CanFrameData;
using hoop::io::wire::CrtpCanEncoder;
using hoop::io::wire::CrtpCanReassembler;
using hoop::io::wire::CrtpPacket;
using hoop::io::wire::kCrtpMaxPayload;

namespace {

constexpr CanAddress kLink{0x123, false};

void check(const std::optional<CrtpPacket>& packet) {
  if (packet && packet->size > kCrtpMaxPayload) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CrtpCanReassembler reassembler(kLink);
  std::size_t at = 0;
  while (at + 2 <= size) {
    const std::uint8_t kind = data[at];
    const std::uint8_t len_byte = data[at + 1];
    at += 2;
    CanFrameData frame;
    frame.fd = (kind & 0x01) != 0;
    frame.extended = (kind & 0x04) != 0;
    frame.id = (kind & 0x02) != 0 ? kLink.id + 1 : kLink.id;
    const std::size_t capacity = frame.fd ? 64 : 8;
    const std::size_t len = len_byte == 0xFF ? capacity + 1 : len_byte % (capacity + 1);
    // The claimed length may exceed the data array's capacity by one: only the claim is fed,
    // the copied bytes stay within it.
    const std::size_t copy = std::min({len, capacity, size - at});
    std::copy_n(data + at, copy, frame.data.begin());
    at += copy;
    frame.len = static_cast<std::uint8_t>(len);
    check(reassembler.feed(frame));
  }
  const auto before = reassembler.counters().packets;

  // Recovery: two packets built from the input's tail.
  CrtpPacket packet;
  packet.header = size > 0 ? data[0] : 0;
  packet.size = static_cast<std::uint8_t>(size % (kCrtpMaxPayload + 1));
  for (std::size_t i = 0; i < packet.size; ++i) packet.payload[i] = data[(i * 7) % size];
  const bool fd = size % 2 == 1;
  CrtpCanEncoder encoder(kLink, fd, static_cast<std::uint8_t>(size));
  std::optional<CrtpPacket> last;
  for (int round = 0; round < 2; ++round) {
    last.reset();
    const auto frames = encoder.encode(packet);  // the list outlives the loop over its view
    for (const CanFrameData& frame : frames.view()) {
      auto got = reassembler.feed(frame);
      check(got);
      if (got) last = got;
    }
  }
  if (!last || !(*last == packet)) std::abort();
  if (reassembler.counters().packets < before + 1) std::abort();
  return 0;
}
