#include "tools/hoopsim/plot/checksums.hpp"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace hoop::plot {
namespace {

std::span<const std::uint8_t> bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// Published check values: the CRC-32 catalogue's "123456789" entry (CRC-32/ISO-HDLC) and the
// Adler-32 example of Wikipedia's article, with the empty inputs' start values.
TEST(Checksums, Crc32MatchesThePublishedCheckValue) {
  EXPECT_EQ(crc32(bytes("123456789")), 0xCBF43926U);
  EXPECT_EQ(crc32(bytes("")), 0x00000000U);
  EXPECT_EQ(crc32(bytes("The quick brown fox jumps over the lazy dog")), 0x414FA339U);
}

TEST(Checksums, Adler32MatchesThePublishedCheckValue) {
  EXPECT_EQ(adler32(bytes("Wikipedia")), 0x11E60398U);
  EXPECT_EQ(adler32(bytes("")), 1U);
}

TEST(Checksums, BothContinueFromAPreviousValue) {
  EXPECT_EQ(crc32(bytes("6789"), crc32(bytes("12345"))), 0xCBF43926U);
  EXPECT_EQ(adler32(bytes("pedia"), adler32(bytes("Wiki"))), 0x11E60398U);
}

// The encoder sums blocks of 5552 bytes before each modulo; all-0xFF input is the case that
// would overflow a longer block. Checked against the definition, one modulo per byte.
TEST(Checksums, Adler32OfLongInputMatchesTheDefinition) {
  const std::vector<std::uint8_t> data(200000, 0xFF);
  std::uint32_t a = 1, b = 0;
  for (const std::uint8_t x : data) {
    a = (a + x) % 65521;
    b = (b + a) % 65521;
  }
  EXPECT_EQ(adler32(data), (b << 16) | a);
}

}  // namespace
}  // namespace hoop::plot
