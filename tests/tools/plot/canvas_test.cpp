#include "tools/hoopsim/plot/canvas.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tools/hoopsim/plot/font.hpp"

namespace hoop::plot {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{200, 0, 0};

int count_not(const Image& img, Rgb background) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) n += img.at(x, y) != background;
  }
  return n;
}

TEST(Canvas, LineColoursItsEndPointsAndThePixelsBetween) {
  Canvas c(80, 60);
  c.line({10, 20}, {50, 35}, kRed);
  EXPECT_EQ(c.image().at(10, 20), kRed);
  EXPECT_EQ(c.image().at(50, 35), kRed);
  // On the line at x = 30 the line is at y = 27.5: the two pixels either side share it.
  EXPECT_NE(c.image().at(30, 27), kWhite);
  EXPECT_NE(c.image().at(30, 28), kWhite);
  EXPECT_EQ(c.image().at(30, 20), kWhite);
  EXPECT_EQ(c.image().at(55, 37), kWhite);  // past the end
}

TEST(Canvas, HorizontalLineOfWidthThreeIsThreeRowsThick) {
  Canvas c(40, 40);
  c.line({5, 20}, {30, 20}, kRed, 3.0);
  for (int y = 19; y <= 21; ++y) EXPECT_EQ(c.image().at(15, y), kRed) << y;
  EXPECT_EQ(c.image().at(15, 17), kWhite);
  EXPECT_EQ(c.image().at(15, 23), kWhite);
}

TEST(Canvas, RingPixelsLieAtTheRadius) {
  Canvas c(100, 100);
  const Point o{50, 50};
  c.ring(o, 30, 2.0, kRed);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      if (c.image().at(x, y) == kWhite) continue;
      EXPECT_NEAR(std::hypot(x - o.x, y - o.y), 30.0, 2.0) << x << ", " << y;
    }
  }
  for (const auto& [x, y] : {std::pair{80, 50}, {20, 50}, {50, 80}, {50, 20}}) {
    EXPECT_EQ(c.image().at(x, y), kRed) << x << ", " << y;
  }
  EXPECT_EQ(c.image().at(50, 50), kWhite);
}

TEST(Canvas, DashedRingLeavesGapsOnTheCircle) {
  Canvas solid(100, 100), dashed(100, 100);
  solid.ring({50, 50}, 30, 2.0, kRed);
  dashed.dashed_ring({50, 50}, 30, 2.0, kRed, 8, 8);
  const int all = count_not(solid.image(), kWhite), some = count_not(dashed.image(), kWhite);
  EXPECT_GT(some, all / 4);
  EXPECT_LT(some, 3 * all / 4);
}

TEST(Canvas, DiskFillsInsideItsRadiusOnly) {
  Canvas c(40, 40);
  c.disk({20, 20}, 5, kRed);
  EXPECT_EQ(c.image().at(20, 20), kRed);
  EXPECT_EQ(c.image().at(24, 20), kRed);
  EXPECT_EQ(c.image().at(27, 20), kWhite);
  EXPECT_EQ(c.image().at(24, 24), kWhite);  // 5.7 px away
}

TEST(Canvas, HalfAlphaMixesHalfway) {
  Canvas c(4, 4, {0, 0, 0});
  c.blend(1, 1, {200, 100, 50}, 0.5);
  EXPECT_EQ(c.image().at(1, 1), (Rgb{100, 50, 25}));
  c.blend(9, 9, kRed, 1.0);  // outside: ignored, not a crash
}

TEST(Canvas, RectanglesCoverExactlyTheirPixels) {
  Canvas c(20, 20);
  c.fill_rect({2, 3, 4, 5}, kRed);
  EXPECT_EQ(count_not(c.image(), kWhite), 20);
  EXPECT_EQ(c.image().at(2, 3), kRed);
  EXPECT_EQ(c.image().at(5, 7), kRed);
  EXPECT_EQ(c.image().at(6, 7), kWhite);
  Canvas s(20, 20);
  s.stroke_rect({2, 2, 10, 10}, kRed, 1);
  EXPECT_EQ(count_not(s.image(), kWhite), 36);
  EXPECT_EQ(s.image().at(6, 6), kWhite);
}

TEST(Canvas, ClipKeepsDrawingInside) {
  Canvas c(40, 40);
  c.clip({10, 10, 10, 10});
  c.line({0, 15}, {39, 15}, kRed);
  EXPECT_EQ(c.image().at(5, 15), kWhite);
  EXPECT_EQ(c.image().at(15, 15), kRed);
  EXPECT_EQ(c.image().at(25, 15), kWhite);
  c.unclip();
  c.line({0, 30}, {39, 30}, kRed);
  EXPECT_EQ(c.image().at(5, 30), kRed);
}

// The glyph '1' at scale 1: its column of ink in the middle, its foot three wide.
TEST(Canvas, TextDrawsTheGlyphBitsAtTheirPlace) {
  Canvas c(20, 20);
  c.text(2, 3, "1", kRed, 1);
  for (int row = 0; row < font::kHeight; ++row) {
    for (int col = 0; col < font::kWidth; ++col) {
      const bool ink = font::glyph('1')[static_cast<std::size_t>(row)] & (1U << (4 - col));
      EXPECT_EQ(c.image().at(2 + col, 3 + row) == kRed, ink) << row << ", " << col;
    }
  }
  EXPECT_EQ(c.image().at(4, 4), kRed);          // the stem
  EXPECT_EQ(c.image().at(3, 9), kRed);          // the foot
  EXPECT_EQ(count_not(c.image(), kWhite), 10);  // nothing else
  Canvas big(40, 40);
  big.text(20, 0, "1", kRed, 2, Align::kCentre);
  EXPECT_EQ(count_not(big.image(), kWhite), 40);                              // 4 px per bit
  EXPECT_EQ(big.image().at(20 - font::text_width("1", 2) / 2 + 4, 2), kRed);  // stem, row 1
}

TEST(Canvas, UpwardTextTurnsAHyphenIntoAVerticalBar) {
  Canvas c(30, 30);
  c.text_up(10, 15, "-", kRed, 1);
  // '-' is ink in row 3, columns 0-4: upwards, that is column x + 3, five pixels tall.
  int column = 0;
  for (int y = 0; y < 30; ++y) column += c.image().at(13, y) == kRed;
  EXPECT_EQ(column, 5);
  EXPECT_EQ(count_not(c.image(), kWhite), 5);
}

}  // namespace
}  // namespace hoop::plot
