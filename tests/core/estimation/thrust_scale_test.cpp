#include "core/estimation/thrust_scale.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hoop::estimation {
namespace {

// A vehicle with 12 % less thrust than nominal, held at height by a loop whose output is
// scaled: the loop's correction is whatever the scale has not yet learned. Closing that loop
// through the estimator, the scale reaches 1 / 0.88 and the correction goes to nothing.
TEST(ThrustScale, ConvergesToTheRatioTheLoopNeeds) {
  const double hover = 0.314, truth = 0.88, dt = 0.01;
  ThrustScale scale(0.4, 0.7, 1.4);
  double loop = hover / truth;  // nominal newtons the loop sends at first: all correction
  for (int i = 0; i < 300; ++i) {
    scale.update(dt, scale.scale() * loop, hover);
    loop = hover / (truth * scale.scale());  // what holds height now
  }
  EXPECT_NEAR(scale.scale(), 1.0 / truth, 1e-3);
  EXPECT_NEAR(loop, hover, 1e-3);
}

TEST(ThrustScale, FollowsAFirstOrderFilterAndIsBounded) {
  ThrustScale scale(0.4, 0.7, 1.4);
  scale.update(0.4, 1.2 * 0.314, 0.314);  // one time constant: 63 % of the way
  EXPECT_NEAR(scale.scale(), 1.0 + 0.2 * (1.0 - std::exp(-1.0)), 1e-9);
  for (int i = 0; i < 100; ++i) scale.update(0.1, 3.0 * 0.314, 0.314);
  EXPECT_DOUBLE_EQ(scale.scale(), 1.4);
  for (int i = 0; i < 100; ++i) scale.update(0.1, 0.0, 0.314);
  EXPECT_DOUBLE_EQ(scale.scale(), 0.7);
  scale.update(0.1, NAN, 0.314);
  scale.update(-1.0, 0.314, 0.314);
  scale.update(0.1, 0.314, 0.0);
  EXPECT_DOUBLE_EQ(scale.scale(), 0.7) << "nonsense does not move it";
  scale.reset();
  EXPECT_DOUBLE_EQ(scale.scale(), 1.0);
}

TEST(ThrustScale, RefusesBoundsThatExcludeTheNominal) {
  EXPECT_THROW(ThrustScale(0.0, 0.7, 1.4), std::invalid_argument);
  EXPECT_THROW(ThrustScale(0.4, 1.1, 1.4), std::invalid_argument);
  EXPECT_THROW(ThrustScale(0.4, 0.7, 0.9), std::invalid_argument);
}

}  // namespace
}  // namespace hoop::estimation
