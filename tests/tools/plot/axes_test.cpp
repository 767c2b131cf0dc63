#include "tools/hoopsim/plot/axes.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Axes, FrameDrawsTickNumbersOutsideTheArea) {
  Canvas c(400, 300);
  const Axes a({80, 20, 300, 200}, {0, 10}, {0, 5});
  a.frame(c, "x", "y");
  // Inside the area nothing is drawn; below it, under the tick at 0, the number is.
  bool below = false;
  for (int y = 225; y < 260; ++y) below |= c.image().at(80, y) != Rgb{255, 255, 255};
  EXPECT_TRUE(below);
  EXPECT_EQ(c.image().at(200, 100), (Rgb{255, 255, 255}));
}

TEST(Titles, LongNamesLoseTheirMiddle) {
  EXPECT_EQ(shortened("paper", 10), "paper");
  EXPECT_EQ(shortened("abcdefghijkl", 9), "abc...jkl");
  EXPECT_EQ(shortened("abcdefghijkl", 8).size(), 8U);
}

}  // namespace
}  // namespace hoop::plot
