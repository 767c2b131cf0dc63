// The canvas's shapes and text land on the pixels the figures expect: integer coordinates at
// pixel centres, the clip, text within its measured width, a finished canvas.

#include "tools/hoopsim/plot/cairo_canvas.hpp"

#include <gtest/gtest.h>

#include "tests/tools/plot/raster.hpp"

namespace hoop::plot {
namespace {

using testing::pixels;
using testing::Raster;

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{200, 30, 30};

// Pixels darker than mid grey in [x0, x1) x [y0, y1).
int ink(const Raster& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += img.at(x, y).g < 128;
  }
  return n;
}

TEST(Canvas, StartsWhiteAndPutsShapesOnPixelCentres) {
  Canvas c(40, 30);
  c.line({5, 10}, {30, 10}, kRed);  // one pixel wide on row 10: crisp
  c.disk({20, 20}, 3, kRed);
  c.fill_rect({0, 25, 4, 2}, kRed);
  const Raster img = pixels(c.finish());
  ASSERT_TRUE(img.ok()) << img.error();
  EXPECT_EQ(img.width(), 40);
  EXPECT_EQ(img.height(), 30);
  EXPECT_EQ(img.at(39, 0), kWhite);
  EXPECT_EQ(img.at(15, 10), kRed);
  EXPECT_EQ(img.at(15, 9), kWhite);
  EXPECT_EQ(img.at(15, 11), kWhite);
  EXPECT_EQ(img.at(20, 20), kRed);
  EXPECT_EQ(img.at(20, 24), kWhite);
  EXPECT_EQ(img.at(3, 26), kRed);  // pixels [0, 4) x [25, 27)
  EXPECT_EQ(img.at(4, 26), kWhite);
  EXPECT_EQ(img.at(3, 27), kWhite);
}

TEST(Canvas, TranslucentDisksMixWithWhatIsUnder) {
  Canvas c(20, 20);
  c.disk({10, 10}, 5, {0, 0, 0}, 0.5);
  const Raster img = pixels(c.finish());
  EXPECT_NEAR(img.at(10, 10).r, 128, 2);
}

TEST(Canvas, DrawingOutsideTheClipIsDropped) {
  Canvas c(40, 20);
  c.clip({10, 0, 10, 20});
  c.line({0, 5}, {39, 5}, kRed, 3);
  c.unclip();
  c.line({0, 15}, {39, 15}, kRed, 3);
  const Raster img = pixels(c.finish());
  EXPECT_EQ(img.at(9, 5), kWhite);
  EXPECT_EQ(img.at(10, 5), kRed);
  EXPECT_EQ(img.at(19, 5), kRed);
  EXPECT_EQ(img.at(20, 5), kWhite);
  EXPECT_EQ(img.at(2, 15), kRed);
  EXPECT_EQ(img.at(37, 15), kRed);
}

TEST(Canvas, TextLiesWithinItsMeasuredWidthAsAligned) {
  const std::string s = "Fig. 9 (cm)";
  const double w = text_width(s, kBodyFont);
  ASSERT_GT(w, 50);
  Canvas c(300, 60);
  c.text(10, 20, s, {0, 0, 0}, kBodyFont);                                   // left at 10
  c.text(290, 50, s, {0, 0, 0}, kBodyFont, Align::kRight, VAlign::kMiddle);  // right at 290
  const Raster img = pixels(c.finish());
  const int right = static_cast<int>(10 + w);
  EXPECT_GT(ink(img, 10, 4, right, 24), 20) << "glyphs above the baseline at 20";
  EXPECT_EQ(ink(img, right + 2, 0, 300, 30), 0);
  EXPECT_EQ(ink(img, 0, 0, 9, 30), 0);
  const int left = static_cast<int>(290 - w);
  EXPECT_GT(ink(img, left, 40, 290, 60), 20) << "capitals centred on 50";
  EXPECT_EQ(ink(img, 0, 35, left - 2, 60), 0);
  EXPECT_EQ(ink(img, 292, 35, 300, 60), 0);
}

TEST(Canvas, TextUpIsTallAndNarrow) {
  const std::string s = "mean error (cm)";
  const double w = text_width(s, kBodyFont);
  Canvas c(60, 200);
  c.text_up(20, 100, s, {0, 0, 0});
  const Raster img = pixels(c.finish());
  const int top = static_cast<int>(100 - w / 2), bottom = static_cast<int>(100 + w / 2);
  EXPECT_GT(ink(img, 18, top, 40, bottom + 1), 40);
  EXPECT_EQ(ink(img, 0, 0, 60, top - 2), 0);
  EXPECT_EQ(ink(img, 0, bottom + 2, 60, 200), 0);
  EXPECT_EQ(ink(img, 0, 0, 18, 200), 0) << "the capitals' tops at x = 20";
}

TEST(Canvas, AFinishedCanvasDrawsNoMore) {
  Canvas c(10, 10);
  const Figure f = c.finish();
  EXPECT_EQ(f.width(), 10);
  EXPECT_THROW(c.line({0, 0}, {5, 5}, kRed), std::invalid_argument);
}

// A scenario's name is free text: bytes that are not UTF-8 put a cairo context in an error
// state for good, which dropped everything drawn after them and zeroed every later width.
TEST(Canvas, TextThatIsNotUtf8IsDrawnAndSpoilsNothingAfterIt) {
  const std::string bad = "caf\xC3 \xFF\x80 run";
  EXPECT_GT(text_width(bad, kBodyFont), 20);
  EXPECT_NEAR(text_width("H", kBodyFont), text_width(std::string("H"), kBodyFont), 1e-9);
  EXPECT_GT(text_width("after", kBodyFont), 10) << "the measuring context still works";
  Canvas c(300, 60);
  c.text(10, 20, bad, {0, 0, 0}, kBodyFont);
  c.text_up(280, 30, bad, {0, 0, 0});
  c.line({0, 50}, {300, 50}, kRed);  // drawn after the bad text
  const Raster img = pixels(c.finish());
  EXPECT_GT(ink(img, 10, 4, 150, 24), 20) << "the text, its bad bytes as U+FFFD";
  EXPECT_GT(ink(img, 0, 48, 300, 52), 100) << "what came after it is drawn too";
}

}  // namespace
}  // namespace hoop::plot
