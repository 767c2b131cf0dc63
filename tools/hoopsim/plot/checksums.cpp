#include "tools/hoopsim/plot/checksums.hpp"

#include <array>

namespace hoop::plot {

namespace {

// The reflected polynomial 0xEDB88320, one table entry per byte value, built at compile time.
constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = make_crc_table();

constexpr std::uint32_t kAdlerModulus = 65521;  // the largest prime below 2^16
// The most bytes that can be summed before the 32-bit sums could overflow (RFC 1950's zlib
// uses the same bound), so the modulo is taken once per block instead of once per byte.
constexpr std::size_t kAdlerBlock = 5552;

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t previous) {
  std::uint32_t c = previous ^ 0xFFFFFFFFU;
  for (const std::uint8_t b : bytes) c = kCrcTable[(c ^ b) & 0xFFU] ^ (c >> 8);
  return c ^ 0xFFFFFFFFU;
}

std::uint32_t adler32(std::span<const std::uint8_t> bytes, std::uint32_t previous) {
  std::uint32_t a = previous & 0xFFFFU, b = previous >> 16;
  while (!bytes.empty()) {
    const std::size_t n = bytes.size() < kAdlerBlock ? bytes.size() : kAdlerBlock;
    for (const std::uint8_t byte : bytes.first(n)) {
      a += byte;
      b += a;
    }
    a %= kAdlerModulus;
    b %= kAdlerModulus;
    bytes = bytes.subspan(n);
  }
  return (b << 16) | a;
}

}  // namespace hoop::plot
