#pragma once
// The NatNet version a fuzz input is decoded as: its first byte picks one of these (the
// supported layouts, a version after the newest, and two that must be refused).

#include <cstddef>
#include <cstdint>

#include "io/wire/natnet_message.hpp"

namespace hoop::io::wire {

inline NatnetVersion fuzz_version(std::uint8_t b) {
  constexpr NatnetVersion kVersions[8] = {{3, 0}, {3, 1}, {4, 0}, {4, 1},
                                          {4, 2}, {4, 3}, {2, 9}, {0, 0}};
  return kVersions[b % 8];
}

}  // namespace hoop::io::wire
