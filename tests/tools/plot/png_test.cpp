#include "tools/hoopsim/plot/png.hpp"

#include <gtest/gtest.h>

#include "png_reader.hpp"

namespace hoop::plot {
namespace {

using testing::decode_png;

// A pattern in which every pixel differs from its neighbours, so that a pixel out of place or a
// byte dropped at a block boundary changes the image.
Image pattern(int w, int h) {
  Image img(w, h, {0, 0, 0});
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.set(x, y,
              {static_cast<std::uint8_t>(x * 7 + y), static_cast<std::uint8_t>(y * 13 + x),
               static_cast<std::uint8_t>((x ^ y) * 3)});
    }
  }
  return img;
}

TEST(Png, SmallImageHasTheDocumentedChunksAndFields) {
  const Image img = pattern(3, 2);
  const auto png = decode_png(encode_png(img));
  ASSERT_EQ(png.error, "");
  ASSERT_EQ(png.chunks.size(), 3U);
  EXPECT_EQ(png.chunks[0].type, "IHDR");
  EXPECT_EQ(png.chunks[1].type, "IDAT");
  EXPECT_EQ(png.chunks[2].type, "IEND");
  EXPECT_TRUE(png.chunks[2].data.empty());
  for (const auto& c : png.chunks) EXPECT_TRUE(c.crc_ok) << c.type;
  EXPECT_EQ(png.width, 3U);
  EXPECT_EQ(png.height, 2U);
  EXPECT_EQ(png.bit_depth, 8);
  EXPECT_EQ(png.colour_type, 2);
  EXPECT_EQ(png.compression, 0);
  EXPECT_EQ(png.filter, 0);
  EXPECT_EQ(png.interlace, 0);
  EXPECT_TRUE(png.adler_ok);
  EXPECT_EQ(png.rgb, img.bytes());
}

// The IHDR of a 1 x 1 8-bit RGB image and the empty IEND are the same bytes in every such
// file; their CRCs are the well-known 90 77 53 DE and AE 42 60 82.
TEST(Png, OnePixelFileHasTheKnownHeaderAndTrailerBytes) {
  const auto file = encode_png(Image(1, 1, {255, 0, 0}));
  const std::vector<std::uint8_t> head{0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00,
                                       0x00, 0x00, 0x0D, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
                                       0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00,
                                       0x00, 0x00, 0x90, 0x77, 0x53, 0xDE};
  const std::vector<std::uint8_t> tail{0x00, 0x00, 0x00, 0x00, 0x49, 0x45,
                                       0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};
  ASSERT_GT(file.size(), head.size() + tail.size());
  EXPECT_TRUE(std::equal(head.begin(), head.end(), file.begin()));
  EXPECT_TRUE(std::equal(tail.begin(), tail.end(), file.end() - 12));
  EXPECT_EQ(decode_png(file).rgb, (std::vector<std::uint8_t>{255, 0, 0}));
}

// 300 x 200 RGB is 200 scanlines of 901 bytes: 180200 bytes, three stored blocks.
TEST(Png, LargeImageNeedsSeveralStoredBlocksAndComesBackExactly) {
  const Image img = pattern(300, 200);
  const auto png = decode_png(encode_png(img));
  ASSERT_EQ(png.error, "");
  EXPECT_EQ(png.stored_block_sizes,
            (std::vector<std::size_t>{kMaxStoredBlock, kMaxStoredBlock, 180200 - 2 * 65535}));
  EXPECT_TRUE(png.adler_ok);
  for (const auto& c : png.chunks) EXPECT_TRUE(c.crc_ok) << c.type;
  EXPECT_EQ(png.rgb, img.bytes());
}

TEST(Png, ZlibStoredSplitsAtTheBlockLimitAndMarksOnlyTheLastFinal) {
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, kMaxStoredBlock, kMaxStoredBlock + 1,
                              2 * kMaxStoredBlock}) {
    std::vector<std::uint8_t> data(n);
    for (std::size_t i = 0; i < n; ++i) data[i] = static_cast<std::uint8_t>(i * 31 + i / 256);
    const auto z = zlib_stored(data);
    std::vector<std::size_t> sizes;
    bool adler_ok = false;
    std::string error;
    EXPECT_EQ(testing::inflate_stored(z, sizes, adler_ok, error), data) << n;
    EXPECT_EQ(error, "") << n;
    EXPECT_TRUE(adler_ok) << n;
    // As many blocks as needed and no more; one (empty) block for no data.
    EXPECT_EQ(sizes.size(), n == 0 ? 1 : (n + kMaxStoredBlock - 1) / kMaxStoredBlock) << n;
    EXPECT_EQ(z.size(), 2 + 5 * sizes.size() + n + 4) << n;
  }
}

TEST(Png, RejectsPixelDataOfTheWrongSize) {
  const std::vector<std::uint8_t> rgb(3 * 4 * 5 - 1);
  EXPECT_THROW((void)encode_png(4, 5, rgb), std::invalid_argument);
  EXPECT_THROW((void)encode_png(0, 5, {}), std::invalid_argument);
}

}  // namespace
}  // namespace hoop::plot
