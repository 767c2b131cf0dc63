#pragma once
// A PNG encoder as a pure function over bytes, with no zlib: the image data goes into the zlib
// stream as *stored* (uncompressed) deflate blocks. The files are larger than compressed ones
// (about the raw pixel size), which is fine for a few figures, and the encoder stays small
// enough to check by reading.

#include <cstdint>
#include <span>
#include <vector>

#include "tools/hoopsim/plot/image.hpp"

namespace hoop::plot {

// The largest stored deflate block (its LEN field is 16 bits).
constexpr std::size_t kMaxStoredBlock = 65535;

// A whole PNG file of an 8-bit RGB image: signature, IHDR, one IDAT, IEND. `rgb` holds
// width * height * 3 bytes, row-major from the top-left.
std::vector<std::uint8_t> encode_png(int width, int height, std::span<const std::uint8_t> rgb);
inline std::vector<std::uint8_t> encode_png(const Image& image) {
  return encode_png(image.width(), image.height(), image.bytes());
}

// The zlib stream (RFC 1950) of `data` in stored deflate blocks (RFC 1951 section 3.2.4).
std::vector<std::uint8_t> zlib_stored(std::span<const std::uint8_t> data);

}  // namespace hoop::plot
