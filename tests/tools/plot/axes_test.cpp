#include "tools/hoopsim/plot/axes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/tools/plot/raster.hpp"
#include "tools/hoopsim/plot/titles.hpp"

namespace hoop::plot {
namespace {

TEST(Axes, TickStepsAreOneTwoFiveAndFarEnoughApart) {
  EXPECT_DOUBLE_EQ(tick_step({0, 10}, 500, 45), 1.0);  // 1 unit = 50 px
  EXPECT_DOUBLE_EQ(tick_step({0, 10}, 200, 45), 5.0);  // 2 units = 40 px: too close
  EXPECT_DOUBLE_EQ(tick_step({-53, 53}, 640, 45), 10.0);
  EXPECT_DOUBLE_EQ(tick_step({1.1, 2.55}, 580, 45), 0.2);
  EXPECT_NEAR(next_step(0.2), 0.5, 1e-15);
  EXPECT_NEAR(next_step(0.5), 1.0, 1e-15);
  EXPECT_NEAR(next_step(1.0), 2.0, 1e-15);
}

TEST(Axes, TicksAreTheStepMultiplesInsideTheRange) {
  EXPECT_EQ(ticks({-0.3, 1.05}, 0.5), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(ticks({0, 1}, 0.5), (std::vector<double>{0.0, 0.5, 1.0}));  // ends included
}

TEST(Axes, TickLabelsHaveTheStepsDecimalsAndNoNegativeZero) {
  EXPECT_EQ(tick_label(20, 10), "20");
  EXPECT_EQ(tick_label(1.5, 0.5), "1.5");
  EXPECT_EQ(tick_label(2, 0.05), "2.00");
  EXPECT_EQ(tick_label(-1e-17, 0.1), "0.0");
  EXPECT_EQ(tick_label(-0.5, 0.5), "-0.5");
}

TEST(Axes, DataMapsOntoTheAreaWithYUp) {
  const Axes a({100, 50, 201, 101}, {0, 10}, {-1, 1});
  EXPECT_DOUBLE_EQ(a.pixel(0, 1).x, 100);
  EXPECT_DOUBLE_EQ(a.pixel(0, 1).y, 50);
  EXPECT_DOUBLE_EQ(a.pixel(10, -1).x, 300);
  EXPECT_DOUBLE_EQ(a.pixel(10, -1).y, 150);
  EXPECT_DOUBLE_EQ(a.pixel(5, 0).y, 100);
  EXPECT_DOUBLE_EQ(a.x_scale(), 20);
}

TEST(Axes, EqualAspectGrowsTheTighterAxisAboutItsCentre) {
  Range x{0, 10}, y{0, 2};
  equal_aspect({0, 0, 200, 100}, x, y);  // 0.05 vs 0.02 units per px: y grows to 5 units
  EXPECT_DOUBLE_EQ(x.lo, 0);
  EXPECT_DOUBLE_EQ(x.hi, 10);
  EXPECT_DOUBLE_EQ(y.lo, -1.5);
  EXPECT_DOUBLE_EQ(y.hi, 3.5);
}

TEST(Axes, ExtentPadsAndSurvivesASinglePoint) {
  Extent e;
  EXPECT_TRUE(e.empty());
  e.include(2);
  EXPECT_DOUBLE_EQ(e.padded(0.1).span(), 1.0);
  e.include(4);
  e.include(std::nan(""));
  EXPECT_DOUBLE_EQ(e.padded(0.1).lo, 1.8);
  EXPECT_DOUBLE_EQ(e.padded(0.1).hi, 4.2);
}

TEST(Axes, XTickNumbersAreFarEnoughApartForTheirWidth) {
  // 0..1000 over 300 px: 45 px would allow a step of 200, but "1000" and its gap need more.
  const Axes a({0, 0, 300, 100}, {0, 1000}, {0, 1});
  const double step = a.pixel(ticks(a.x(), 200)[1], 0).x - a.pixel(0, 0).x;
  const double widest = text_width("1000", Axes::kTickFont) + Axes::kLabelGap;
  EXPECT_LT(step, widest) << "the test needs numbers wider than 200's spacing";
  Canvas c(300, 100);
  a.grid(c);  // draws at the chosen ticks: at 0, and nothing at 200 when the step is larger
  const auto img = testing::pixels(c.finish());
  EXPECT_NE(img.at(a.pixel(0, 0.25)), (Rgb{255, 255, 255}));
  EXPECT_EQ(img.at(a.pixel(200, 0.25)), (Rgb{255, 255, 255}));
}

TEST(Axes, FrameDrawsTickNumbersAndLabelsOutsideTheArea) {
  Canvas c(400, 300);
  const Axes a({80, 20, 300, 200}, {0, 10}, {0, 5});
  a.frame(c, "x", "y");
  const auto img = testing::pixels(c.finish());
  ASSERT_TRUE(img.ok()) << img.error();
  auto ink = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) n += img.at(x, y).r < 128;
    }
    return n;
  };
  EXPECT_EQ(ink(85, 25, 375, 215), 0) << "inside the area nothing is drawn";
  EXPECT_GT(ink(72, 226, 88, 250), 0) << "below it, under the tick at 0, its number";
  EXPECT_GT(ink(40, 50, 72, 70), 0) << "left of it, beside the tick at 4, its number";
  EXPECT_GT(ink(215, 250, 245, 290), 0) << "the x label, centred below the numbers";
  EXPECT_GT(ink(0, 100, 45, 140), 0) << "the y label, left of the numbers";
  EXPECT_EQ(ink(300, 250, 400, 300), 0) << "the x label is short and centred";
}

TEST(Titles, LongNamesLoseTheirMiddle) {
  EXPECT_EQ(shortened("paper", 10), "paper");
  EXPECT_EQ(shortened("abcdefghijkl", 9), "abc...jkl");
  EXPECT_EQ(shortened("abcdefghijkl", 8).size(), 8U);
  // Characters, not bytes: "é" is two bytes and one character, and is never cut in half.
  EXPECT_EQ(shortened("\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9", 5),
            "\xC3\xA9...\xC3\xA9");
  EXPECT_EQ(shortened("caf\xC3\xA9", 4), "caf\xC3\xA9");
  EXPECT_EQ(shortened("ab\xFF"
                      "cd",
                      10),
            "ab\xEF\xBF\xBD"
            "cd")
      << "not UTF-8: U+FFFD";
}

}  // namespace
}  // namespace hoop::plot
