// `hoopsim trials --sweep`: the spec's parser, its values, the table and the figure's axes.

#include "tools/hoopsim/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/tools/plot/raster.hpp"
#include "tools/hoopsim/plot/figures.hpp"

namespace hoop::tools {
namespace {

std::string error_of(std::string_view text) {
  const auto r = parse_sweep(text);
  return r ? std::string("parsed") : r.error().message;
}

TEST(Sweep, ParsesKeyRangeAndSteps) {
  const auto r = parse_sweep("vehicle.thrust_scale=0.85:1.15:7");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->key, "vehicle.thrust_scale");
  EXPECT_DOUBLE_EQ(r->from, 0.85);
  EXPECT_DOUBLE_EQ(r->to, 1.15);
  EXPECT_EQ(r->steps, 7);
  EXPECT_DOUBLE_EQ(r->value(0), 0.85);
  EXPECT_DOUBLE_EQ(r->value(3), 1.0);
  EXPECT_EQ(r->value(6), 1.15) << "the end exactly";
}

TEST(Sweep, RunsDownwardsAndTakesIndexedKeys) {
  const auto r = parse_sweep("hoop.release.position[2]=1.3:0.9:3");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->key, "hoop.release.position[2]");
  EXPECT_DOUBLE_EQ(r->value(1), 1.1);
  EXPECT_DOUBLE_EQ(r->value(2), 0.9);
}

TEST(Sweep, BadSpecsQuoteTheText) {
  EXPECT_EQ(error_of("mocap.rate_hz"),
            "--sweep 'mocap.rate_hz': expected KEY=FROM:TO:STEPS, found no '='");
  EXPECT_EQ(error_of("=1:2:3"),
            "--sweep '=1:2:3': expected KEY=FROM:TO:STEPS, found no key "
            "before '='");
  EXPECT_EQ(error_of("k=1:2"), "--sweep 'k=1:2': expected FROM:TO:STEPS after '=', found '1:2'");
  EXPECT_EQ(error_of("k=1:2:3:4"),
            "--sweep 'k=1:2:3:4': expected FROM:TO:STEPS after '=', found '1:2:3:4'");
  EXPECT_EQ(error_of("k=low:2:3"), "--sweep 'k=low:2:3': FROM: expected a number, found 'low'");
  EXPECT_EQ(error_of("k=1:2x:3"), "--sweep 'k=1:2x:3': TO: expected a number, found '2x'");
  EXPECT_EQ(error_of("k=1:2:2.5"),
            "--sweep 'k=1:2:2.5': STEPS: expected a whole number, found '2.5'");
  EXPECT_EQ(error_of("k=1:2:1"), "--sweep 'k=1:2:1': STEPS: expected 2 to 100 values, found 1");
  EXPECT_EQ(error_of("k=1:2:101"),
            "--sweep 'k=1:2:101': STEPS: expected 2 to 100 values, found 101");
  EXPECT_EQ(error_of("k=2:2:3"),
            "--sweep 'k=2:2:3': FROM and TO are the same value: nothing to sweep");
  EXPECT_EQ(error_of("k=nan:2:3"), "--sweep 'k=nan:2:3': FROM: expected a number, found 'nan'");
}

std::vector<SweepRow> rows() {
  std::vector<SweepRow> r(3);
  for (int i = 0; i < 3; ++i) {
    r[i].value = 0.05 * i;
    r[i].stats.count = 4;
    r[i].stats.outcomes[0] = 4 - i;
    r[i].stats.clean_rate = (4 - i) / 4.0;
    r[i].stats.crossed = i == 2 ? 0 : 4;
    r[i].stats.error_mean_cm = 2.0 + 3.0 * i;
  }
  return r;
}

TEST(Sweep, TheTableHasARowPerValueAndNoErrorWithoutCrossings) {
  const auto spec = parse_sweep("radio.loss_probability=0:0.1:3").value();
  const std::string table = sweep_table(spec, rows(), "paper");
  EXPECT_NE(table.find("sweep of radio.loss_probability over scenario paper: 3 values"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("           0     100.0             2.0        4       4"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("        0.05      75.0             5.0        4       4"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("         0.1      50.0               -        0       4"),
            std::string::npos)
      << table;
}

TEST(Sweep, TheFigureSpansTheRangeAndTheErrors) {
  const auto spec = parse_sweep("radio.loss_probability=0:0.1:3").value();
  const auto [clean, error] = plot::sweep_axes(spec, rows());
  EXPECT_LT(clean.x().lo, 0.0);
  EXPECT_GT(clean.x().hi, 0.1);
  EXPECT_LT(clean.y().lo, 0.0) << "a rate of 0 % clear of the frame";
  EXPECT_GT(clean.y().hi, 100.0) << "and one of 100 %";
  EXPECT_LT(clean.y().hi, 110.0);
  EXPECT_EQ(plot::ticks(clean.y(), 20.0).front(), 0.0) << "ticks from 0";
  EXPECT_EQ(plot::ticks(clean.y(), 20.0).back(), 100.0) << "to 100";
  EXPECT_DOUBLE_EQ(error.y().lo, 0.0);
  EXPECT_GE(error.y().hi, 5.0) << "the largest error of a row that crossed";
  EXPECT_LT(error.y().hi, 8.0) << "not the stale error of the row that did not";
  EXPECT_LT(clean.area().bottom(), error.area().y) << "clean rate above, error below";
  const auto image = plot::testing::pixels(plot::sweep_figure("paper", spec, rows()));
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_GE(image.height(), error.area().bottom());
  // Each value's markers where its numbers are: green clean rates, blue errors, and no error
  // for the value that did not cross.
  constexpr plot::Rgb kGreen{44, 160, 44}, kBlue{31, 119, 180};
  EXPECT_EQ(image.at(clean.pixel(0.05, 75.0)), kGreen);
  EXPECT_EQ(image.at(clean.pixel(0.1, 50.0)), kGreen);
  EXPECT_EQ(image.at(error.pixel(0.0, 2.0)), kBlue);
  EXPECT_EQ(image.at(error.pixel(0.05, 5.0)), kBlue);
  const int x = static_cast<int>(std::lround(error.pixel(0.1, 0).x));
  for (int y = error.area().y; y < error.area().bottom(); ++y) {
    const plot::Rgb c = image.at(x, y);
    ASSERT_FALSE(c.b > c.r + 60) << "blue at (" << x << ", " << y << ")";
  }
}

}  // namespace
}  // namespace hoop::tools
