// libFuzzer target for the CRTP decoders: the input's first byte is a packet's header, the
// rest (up to 30 bytes) its payload, for wire::decode_downlink (the link's reader of every
// downlink packet). The same bytes, read as a sequence of packets [n][header][n-1 payload
// bytes]..., drive a fresh CrazyflieEmulator's handle() and poll() (its uplink parsers and
// its state). Any crash, sanitizer report or broken invariant is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <variant>

#include "io/emulation/crazyflie_emulator.hpp"
#include "io/wire/crtp_downlink.hpp"

namespace {

using hoop::io::wire::CrtpPacket;

CrtpPacket packet_from(const std::uint8_t* data, std::size_t size) {
  CrtpPacket p;
  if (size == 0) return p;
  p.header = data[0];
  p.size = static_cast<std::uint8_t>(std::min(size - 1, hoop::io::wire::kCrtpMaxPayload));
  std::copy(data + 1, data + 1 + p.size, p.payload.begin());
  return p;
}

void check(bool ok) {
  if (!ok) std::abort();
}

void decode(const CrtpPacket& p) {
  namespace wire = hoop::io::wire;
  auto r = wire::decode_downlink(p);
  if (!r) {
    check(!r.error().reason.empty());
    check(!wire::describe(r.error()).empty());
    return;
  }
  if (const auto* data = std::get_if<wire::LogData>(&*r)) {
    check(data->size <= wire::kLogMaxValueBytes);
    for (std::size_t offset = 0; offset <= wire::kLogMaxValueBytes + 1; ++offset) {
      for (std::uint8_t type = 1; type <= 8; ++type) {
        const auto t = static_cast<wire::LogType>(type);
        const auto v = wire::log_value(*data, offset, t);
        check(v.has_value() == (offset + wire::log_type_size(t) <= data->size));
      }
    }
  }
  if (const auto* item = std::get_if<wire::LogTocItem>(&*r)) {
    check(item->group.size + item->name.size <= wire::kCrtpMaxPayload);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  decode(packet_from(data, size));

  hoop::io::CrazyflieEmulator cf;
  hoop::io::CrazyflieEmulator::Replies out;
  double t = 0;
  for (std::size_t i = 0; i < size;) {
    const std::size_t n = std::min<std::size_t>(data[i] % 32, size - i - 1);
    const CrtpPacket p = packet_from(data + i + 1, n);
    t += 0.05 * (data[i] >> 5);  // 0..0.35 s between packets: the watchdogs get their turn
    cf.handle(p, t, out);
    cf.poll(t, out);
    for (const CrtpPacket& reply : out.packets()) {
      check(reply.size <= hoop::io::wire::kCrtpMaxPayload);
      decode(reply);  // what the emulator answers decodes (or is refused) cleanly too
    }
    out.clear();
    i += n + 1;
  }
  check(cf.setpoint_in_effect(t).thrust <= hoop::firmware::kLegacyThrustMax);
  return 0;
}
