#pragma once
// The two checksums a PNG file carries: CRC-32 (ISO 3309, the polynomial of zlib and gzip) over
// each chunk's type and data, and Adler-32 (RFC 1950) over the uncompressed zlib payload.
// Both continue from a previous value, so a checksum can be run over several pieces.

#include <cstdint>
#include <span>

namespace hoop::plot {

// crc32(b, crc32(a)) == crc32(a followed by b); the start value is 0.
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t previous = 0);

// adler32(b, adler32(a)) == adler32(a followed by b); the start value is 1.
std::uint32_t adler32(std::span<const std::uint8_t> bytes, std::uint32_t previous = 1);

}  // namespace hoop::plot
