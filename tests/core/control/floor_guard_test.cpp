#include "core/control/floor_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hoop::control {
namespace {

// The shipped vehicle: linear_0.120's 0.4395 N against the 0.314 N hover of 32 g.
constexpr double kBrake = (0.4395 - 0.32 * 0.981) / 0.032;  // about 3.9 m/s²
constexpr double kFloor = 0.3;

TEST(FloorGuard, AFallTheMarginCannotStopAboveTheFloorMustBrake) {
  const FloorGuard guard(kFloor, kBrake);
  ASSERT_TRUE(guard.active());
  // descent.yaml's crossing: 3 m/s down at 1.5 m leaves 1.5 − 0.9 − 0.3 = 0.3 m to stop in,
  // where 3² / (2 × 0.65 × 3.9) = 1.8 m are needed.
  EXPECT_TRUE(guard.must_brake(1.5, -3.0));
  // 1 m/s down there needs 0.20 m of the 0.9 m left.
  EXPECT_FALSE(guard.must_brake(1.5, -1.0));
  // Climbing or still, never; below the floor's height already, always while falling faster
  // than a touchdown.
  EXPECT_FALSE(guard.must_brake(0.1, 0.5));
  EXPECT_FALSE(guard.must_brake(0.1, 0.0));
  EXPECT_TRUE(guard.must_brake(0.2, -0.3));
  EXPECT_FALSE(guard.must_brake(0.2, -0.1));  // a hover's noise, or a landing's last metres
}

TEST(FloorGuard, TheThresholdIsTheStoppingDistanceAfterTheReaction) {
  const FloorGuard guard(kFloor, kBrake);
  const double vz = -2.0;
  const double stop = vz * vz / (2.0 * FloorGuard::kBrakeShare * kBrake);
  const double z = kFloor - vz * FloorGuard::kReactionTime + stop;  // exactly enough room
  EXPECT_FALSE(guard.must_brake(z + 0.01, vz));
  EXPECT_TRUE(guard.must_brake(z - 0.01, vz));
}

TEST(FloorGuard, ItsUsageIsTheBrakingNeededOverTheShareCountedOn) {
  const FloorGuard guard(kFloor, kBrake);
  const double room = 1.5 - 2.0 * FloorGuard::kReactionTime - kFloor;
  EXPECT_DOUBLE_EQ(guard.usage(1.5, -2.0), 4.0 / (2.0 * FloorGuard::kBrakeShare * kBrake * room));
  EXPECT_EQ(guard.usage(1.5, 0.3), 0.0);
  EXPECT_EQ(guard.usage(0.2, -1.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(FloorGuard().usage(0.2, -1.0), 0.0);
}

TEST(FloorGuard, TheBrakingIsTheLimitsMarginOverTheHoverAndTheFloorIsAboveTheGround) {
  EXPECT_NEAR(FloorGuard::braking(0.4395, 0.32 * 0.981, 9.81), kBrake, 1e-12);
  EXPECT_EQ(FloorGuard::braking(0.4395, 0.0, 9.81), 0.0);
  EXPECT_DOUBLE_EQ(FloorGuard::floor_over(0.0), FloorGuard::kClearance);
  EXPECT_DOUBLE_EQ(FloorGuard::floor_over(-1.0), FloorGuard::kClearance - 1.0);
}

TEST(FloorGuard, WithoutAFloorOrAMarginItIsOff) {
  EXPECT_FALSE(FloorGuard().active());
  EXPECT_FALSE(FloorGuard().must_brake(0.1, -5.0));
  EXPECT_FALSE(FloorGuard(NAN, kBrake).must_brake(0.1, -5.0));
  EXPECT_FALSE(FloorGuard(kFloor, 0.0).must_brake(0.1, -5.0));
  EXPECT_FALSE(FloorGuard(kFloor, -1.0).must_brake(0.1, -5.0));
  // A non-finite measurement is not a reason to brake, nor to throw.
  EXPECT_FALSE(FloorGuard(kFloor, kBrake).must_brake(1.0, NAN));
  EXPECT_FALSE(FloorGuard(kFloor, kBrake).must_brake(NAN, -3.0));
}

}  // namespace
}  // namespace hoop::control
