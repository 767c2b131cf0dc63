#pragma once
// Test helpers for the CRTP codecs: a packet as its bytes on the wire (header, then payload)
// and back, so golden bytes read as the reference writes them.

#include <cstdint>
#include <initializer_list>
#include <vector>

#include "io/wire/crtp_packet.hpp"

namespace hoop::io::wire::testing {

inline std::vector<std::uint8_t> wire_bytes(const CrtpPacket& p) {
  std::vector<std::uint8_t> out{p.header};
  out.insert(out.end(), p.payload.begin(), p.payload.begin() + p.size);
  return out;
}

// bytes[0] is the header; at most 30 payload bytes follow (more are cut: tests of the size
// check set .size themselves).
inline CrtpPacket packet_of(std::initializer_list<std::uint8_t> bytes) {
  CrtpPacket p;
  auto it = bytes.begin();
  if (it == bytes.end()) return p;
  p.header = *it++;
  for (; it != bytes.end() && p.size < kCrtpMaxPayload; ++it) p.payload[p.size++] = *it;
  return p;
}

using Bytes = std::vector<std::uint8_t>;

}  // namespace hoop::io::wire::testing
