// Messages for CRTP decode errors (io/wire/crtp_codec.hpp). Only the error path formats text.

#include "io/wire/crtp_codec.hpp"

#include <cstdio>

namespace hoop::io::wire {

std::string describe(const CrtpDecodeError& error) {
  char head[64];
  std::snprintf(head, sizeof head, "CRTP port %u ch %u (header 0x%02X, %u bytes): ",
                static_cast<unsigned>(error.header >> 4), static_cast<unsigned>(error.header & 3),
                static_cast<unsigned>(error.header), static_cast<unsigned>(error.size));
  std::string out = head;
  out += error.reason;
  if (error.detail >= 0) out += " (value " + std::to_string(error.detail) + ")";
  return out;
}

}  // namespace hoop::io::wire
