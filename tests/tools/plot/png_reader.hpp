#pragma once
// A test-side PNG reader for what encode_png writes (8-bit RGB, zlib with stored blocks only):
// it checks every structural rule on the way and records what it found, so that the tests can
// assert on the file's layout as well as get the pixels back. Independent of the encoder
// except for the checksums, which their own tests pin to published check values.

#include <cstdint>
#include <string>
#include <vector>

namespace hoop::plot::testing {

struct Chunk {
  std::string type;
  std::vector<std::uint8_t> data;
  bool crc_ok = false;
};

struct DecodedPng {
  std::string error;  // empty when the file decoded
  std::vector<Chunk> chunks;
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, colour_type = -1, compression = -1, filter = -1, interlace = -1;
  std::vector<std::size_t> stored_block_sizes;
  bool adler_ok = false;
  std::vector<std::uint8_t> rgb;  // width * height * 3, when decoded
};

DecodedPng decode_png(const std::vector<std::uint8_t>& file);

// The payload of a zlib stream of stored blocks, with the block sizes; sets `error` when the
// stream breaks a rule.
std::vector<std::uint8_t> inflate_stored(const std::vector<std::uint8_t>& zlib,
                                         std::vector<std::size_t>& block_sizes, bool& adler_ok,
                                         std::string& error);

}  // namespace hoop::plot::testing
