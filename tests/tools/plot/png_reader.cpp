#include "png_reader.hpp"

#include <span>

#include "tools/hoopsim/plot/checksums.hpp"

namespace hoop::plot::testing {

namespace {

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

}  // namespace

std::vector<std::uint8_t> inflate_stored(const std::vector<std::uint8_t>& z,
                                         std::vector<std::size_t>& block_sizes, bool& adler_ok,
                                         std::string& error) {
  std::vector<std::uint8_t> out;
  if (z.size() < 6) {
    error = "zlib stream too short";
    return out;
  }
  if ((z[0] & 0x0F) != 8 || ((z[0] << 8) | z[1]) % 31 != 0 || (z[1] & 0x20)) {
    error = "bad zlib header";
    return out;
  }
  std::size_t at = 2;
  for (bool last = false; !last;) {
    if (at + 5 > z.size()) {
      error = "truncated block header";
      return out;
    }
    last = (z[at] & 1) != 0;
    if (((z[at] >> 1) & 3) != 0) {
      error = "not a stored block";
      return out;
    }
    const std::size_t len = z[at + 1] | (z[at + 2] << 8);
    const std::size_t nlen = z[at + 3] | (z[at + 4] << 8);
    if ((len ^ 0xFFFF) != nlen) {
      error = "NLEN is not the complement of LEN";
      return out;
    }
    at += 5;
    if (at + len > z.size()) {
      error = "truncated block";
      return out;
    }
    out.insert(out.end(), z.begin() + static_cast<std::ptrdiff_t>(at),
               z.begin() + static_cast<std::ptrdiff_t>(at + len));
    block_sizes.push_back(len);
    at += len;
  }
  if (at + 4 != z.size()) {
    error = "the Adler-32 is not the stream's last 4 bytes";
    return out;
  }
  adler_ok = be32(&z[at]) == adler32(out);
  return out;
}

DecodedPng decode_png(const std::vector<std::uint8_t>& f) {
  DecodedPng png;
  const std::uint8_t signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (f.size() < 8 || !std::equal(signature, signature + 8, f.begin())) {
    png.error = "bad signature";
    return png;
  }
  std::vector<std::uint8_t> idat;
  for (std::size_t at = 8; at < f.size();) {
    if (at + 12 > f.size()) {
      png.error = "truncated chunk";
      return png;
    }
    const std::size_t len = be32(&f[at]);
    if (at + 12 + len > f.size()) {
      png.error = "chunk runs past the end";
      return png;
    }
    Chunk c;
    c.type.assign(f.begin() + static_cast<std::ptrdiff_t>(at + 4),
                  f.begin() + static_cast<std::ptrdiff_t>(at + 8));
    c.data.assign(f.begin() + static_cast<std::ptrdiff_t>(at + 8),
                  f.begin() + static_cast<std::ptrdiff_t>(at + 8 + len));
    c.crc_ok = be32(&f[at + 8 + len]) == crc32(std::span(f).subspan(at + 4, len + 4));
    if (c.type == "IDAT") idat.insert(idat.end(), c.data.begin(), c.data.end());
    png.chunks.push_back(std::move(c));
    at += 12 + len;
  }
  if (png.chunks.empty() || png.chunks.front().type != "IHDR" ||
      png.chunks.front().data.size() != 13 || png.chunks.back().type != "IEND") {
    png.error = "IHDR must come first (13 bytes) and IEND last";
    return png;
  }
  const auto& h = png.chunks.front().data;
  png.width = be32(&h[0]);
  png.height = be32(&h[4]);
  png.bit_depth = h[8];
  png.colour_type = h[9];
  png.compression = h[10];
  png.filter = h[11];
  png.interlace = h[12];
  const std::vector<std::uint8_t> lines =
      inflate_stored(idat, png.stored_block_sizes, png.adler_ok, png.error);
  if (!png.error.empty()) return png;
  const std::size_t row = std::size_t{png.width} * 3;
  if (lines.size() != (row + 1) * png.height) {
    png.error = "scanline bytes do not match the size";
    return png;
  }
  for (std::size_t y = 0; y < png.height; ++y) {
    if (lines[y * (row + 1)] != 0) {
      png.error = "a scanline with a filter other than none";
      return png;
    }
    const auto begin = lines.begin() + static_cast<std::ptrdiff_t>(y * (row + 1) + 1);
    png.rgb.insert(png.rgb.end(), begin, begin + static_cast<std::ptrdiff_t>(row));
  }
  return png;
}

}  // namespace hoop::plot::testing
