#include "tools/hoopsim/plot/png.hpp"

#include <algorithm>

#include "tools/hoopsim/plot/checksums.hpp"

namespace hoop::plot {

namespace {

void put_u32_be(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void put_u16_le(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFFU));
  out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFFU));
}

// Length, type, data, and the CRC-32 of type and data (PNG spec section 5.3).
void put_chunk(std::vector<std::uint8_t>& out, const char (&type)[5],
               std::span<const std::uint8_t> data) {
  HOOP_CHECK(data.size() <= 0x7FFFFFFFU, "chunk of " << data.size() << " bytes");
  put_u32_be(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put_u32_be(out, crc32(std::span<const std::uint8_t>(out).subspan(type_at)));
}

}  // namespace

std::vector<std::uint8_t> zlib_stored(std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> out;
  const std::size_t blocks =
      data.empty() ? 1 : (data.size() + kMaxStoredBlock - 1) / kMaxStoredBlock;
  out.reserve(2 + data.size() + 5 * blocks + 4);
  // CMF 0x78: deflate with a 32 KiB window; FLG 0x01 makes CMF * 256 + FLG a multiple of 31,
  // with no preset dictionary and "fastest" as the (informative) level.
  out.push_back(0x78);
  out.push_back(0x01);
  std::size_t at = 0;
  do {
    const std::size_t n = std::min(kMaxStoredBlock, data.size() - at);
    const bool last = at + n == data.size();
    out.push_back(last ? 0x01 : 0x00);  // BFINAL in bit 0, BTYPE 00 (stored), then byte-aligned
    put_u16_le(out, static_cast<std::uint32_t>(n));
    put_u16_le(out, static_cast<std::uint32_t>(~n & 0xFFFFU));
    out.insert(out.end(), data.begin() + static_cast<std::ptrdiff_t>(at),
               data.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
  } while (at < data.size());
  put_u32_be(out, adler32(data));
  return out;
}

std::vector<std::uint8_t> encode_png(int width, int height, std::span<const std::uint8_t> rgb) {
  HOOP_CHECK(width > 0 && height > 0, width << " x " << height);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  HOOP_CHECK(rgb.size() == row * static_cast<std::size_t>(height),
             rgb.size() << " bytes for " << width << " x " << height << " RGB");

  // Each scanline is preceded by its filter type; 0 (none) keeps the bytes as they are.
  std::vector<std::uint8_t> scanlines;
  scanlines.reserve((row + 1) * static_cast<std::size_t>(height));
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
    scanlines.push_back(0);
    const auto line = rgb.subspan(y * row, row);
    scanlines.insert(scanlines.end(), line.begin(), line.end());
  }

  std::vector<std::uint8_t> ihdr;
  put_u32_be(ihdr, static_cast<std::uint32_t>(width));
  put_u32_be(ihdr, static_cast<std::uint32_t>(height));
  // Bit depth 8, colour type 2 (RGB), compression 0, filter method 0, no interlace.
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});

  const std::vector<std::uint8_t> idat = zlib_stored(scanlines);
  std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  out.reserve(8 + 25 + 12 + idat.size() + 12);
  put_chunk(out, "IHDR", ihdr);
  put_chunk(out, "IDAT", idat);
  put_chunk(out, "IEND", {});
  return out;
}

}  // namespace hoop::plot
