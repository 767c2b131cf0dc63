#include "core/flight/pass_speed.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hoop::flight {
namespace {

using Eigen::Vector3d;

// A hoop hanging still at (0, 0, 2) with its normal along x, crossed at t_wp = 1 s.
slq::ProjectileWaypoint::Params hanging(double t_wp = 1.0) {
  slq::ProjectileWaypoint::Params p;
  p.position = {0, 0, 2};
  p.gravity = 0.0;
  p.normal = {1, 0, 0};
  p.t_wp = t_wp;
  p.t_passage = t_wp;
  p.pass_speed = 1.5;
  return p;
}

model::State state(const Vector3d& position, const Vector3d& velocity) {
  model::State x = model::State::Zero();
  x.segment<3>(model::kPos) = position;
  x.segment<3>(model::kVel) = velocity;
  return x;
}

const PassSpeedRule kRule{1.0, 0.7, 4.0};

TEST(PassSpeed, IsAShareOfTheSteadyArrivalSpeed) {
  // From rest 1 m before the hoop with 1 s to go, a steady acceleration (2 m/s^2) arrives at
  // 2 m/s: 0.7 of it is 1.4.
  EXPECT_NEAR(pass_speed(state({-1, 0, 2}, {0, 0, 0}), 0.0, hanging(), kRule), 1.4, 1e-12);
  // Already moving at 1 m/s: 2 * 1 / 1 - 1 = 1 m/s, at a steady speed.
  EXPECT_NEAR(pass_speed(state({-1, 0, 2}, {1, 0, 0}), 0.0, hanging(), kRule), 1.0, 1e-12);
}

TEST(PassSpeed, StaysPutAlongASteadyAcceleration) {
  // Along the path from rest at -1.5 m accelerating at 3 m/s^2 for 1 s, every state asks the
  // same: 0.7 of its 3 m/s arrival.
  for (const double t : {0.0, 0.25, 0.5, 0.9}) {
    const model::State x = state({-1.5 + 1.5 * t * t, 0.3, 2.4}, {3.0 * t, 0, -0.2});
    EXPECT_NEAR(pass_speed(x, t, hanging(), kRule), 2.1, 1e-9) << "at t = " << t;
  }
}

TEST(PassSpeed, CountsOnlyTheDistanceAlongTheNormal) {
  // A hoop turned 90°: the normal is y, so the quad's 1 m along x is no part of its dash.
  auto turned = hanging();
  turned.normal = {0, 1, 0};
  EXPECT_NEAR(pass_speed(state({-1, -2, 2}, {0, 0, 0}), 0.0, turned, kRule), 2.8, 1e-12);
  // And a falling hoop is met where it will be: 1 m down at t_wp does not change the dash.
  auto falling = hanging();
  falling.velocity = {0, 0, -1};
  EXPECT_NEAR(pass_speed(state({-1, 0, 2}, {0, 0, 0}), 0.0, falling, kRule), 1.4, 1e-12);
  // Its drift along the normal does: 0.5 m further at t_wp is 3 m/s to arrive, 2.1 asked.
  auto drifting = hanging();
  drifting.velocity = {0.5, 0, 0};
  EXPECT_NEAR(pass_speed(state({-1, 0, 2}, {0, 0, 0}), 0.0, drifting, kRule), 2.1, 1e-12);
}

TEST(PassSpeed, IsKeptWithinItsLeastAndMost) {
  // 4 m in 1 s from rest is 8 m/s to arrive: 5.6 asked, held to 4.
  EXPECT_DOUBLE_EQ(pass_speed(state({-4, 0, 2}, {0, 0, 0}), 0.0, hanging(), kRule), 4.0);
  // 0.2 m in 1 s is 0.4 m/s to arrive: 0.28, raised to 1.
  EXPECT_DOUBLE_EQ(pass_speed(state({-0.2, 0, 2}, {0, 0, 0}), 0.0, hanging(), kRule), 1.0);
  // Past the hoop the arrival is negative: the least.
  EXPECT_DOUBLE_EQ(pass_speed(state({0.5, 0, 2}, {1, 0, 0}), 0.0, hanging(), kRule), 1.0);
  // A share of 0 asks the least of every crossing, as the paper did.
  EXPECT_DOUBLE_EQ(pass_speed(state({-3, 0, 2}, {0, 0, 0}), 0.0, hanging(), {1.5, 0.0, 4.0}), 1.5);
}

TEST(PassSpeed, WithNoTimeLeftOrNoNumberItIsTheLeast) {
  const model::State x = state({-1, 0, 2}, {0, 0, 0});
  EXPECT_DOUBLE_EQ(pass_speed(x, 1.0, hanging(), kRule), 1.0);     // at t_wp
  EXPECT_DOUBLE_EQ(pass_speed(x, 1.5, hanging(), kRule), 1.0);     // after it
  EXPECT_DOUBLE_EQ(pass_speed(x, 0.9995, hanging(), kRule), 1.0);  // under 1 ms before it
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(pass_speed(state({nan, 0, 2}, {0, 0, 0}), 0.0, hanging(), kRule), 1.0);
  EXPECT_DOUBLE_EQ(pass_speed(x, nan, hanging(), kRule), 1.0);
  EXPECT_DOUBLE_EQ(pass_speed(x, 0.0, hanging(nan), kRule), 1.0);
}

TEST(PassSpeed, RefusesARuleThatIsNoRule) {
  const model::State x = state({-1, 0, 2}, {0, 0, 0});
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT(
      [&] {
        pass_speed(x, 0.0, hanging(), {2.0, 0.7, 1.0});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("least 2, share 0.7, most 1")));
  EXPECT_THAT(
      [&] {
        pass_speed(x, 0.0, hanging(), {1.0, -0.1, 4.0});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("share -0.1")));
  EXPECT_THAT(
      [&] {
        pass_speed(x, 0.0, hanging(), {1.0, 0.7, INFINITY});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("most inf")));
}

// The share of the hoop's fall asked falls with the climb a steady acceleration arrives with,
// 2 Δz / T − v_z: none from kNoMatchClimb (2 m/s) up.
TEST(MatchedShare, FallsWithTheClimbTheArrivalNeeds) {
  const auto hoop = hanging();  // centre at 2 m, 1 s ahead
  const double match = 0.6;
  // Level with the centre, or above it (a descending arrival): all of it.
  EXPECT_DOUBLE_EQ(matched_share(state({-1, 0, 2.0}, {0, 0, 0}), 0.0, hoop, match), match);
  EXPECT_DOUBLE_EQ(matched_share(state({-1, 0, 2.5}, {0, 0, 0}), 0.0, hoop, match), match);
  // 0.5 m below from rest: arriving at 1 m/s up, half of it.
  EXPECT_NEAR(matched_share(state({-1, 0, 1.5}, {0, 0, 0}), 0.0, hoop, match), 0.3, 1e-12);
  // Already climbing at 0.5 m/s from there: arriving at 0.5 m/s up, three quarters.
  EXPECT_NEAR(matched_share(state({-1, 0, 1.5}, {0, 0, 0.5}), 0.0, hoop, match), 0.45, 1e-12);
  // 1 m below from rest: 2 m/s up on arrival, none; and more than that, still none.
  EXPECT_NEAR(matched_share(state({-1, 0, 1.0}, {0, 0, 0}), 0.0, hoop, match), 0.0, 1e-12);
  EXPECT_EQ(matched_share(state({-1, 0, 0.5}, {0, 0, 0}), 0.0, hoop, match), 0.0);
  // The same climb with more time needs less: 1 m in 2 s from rest arrives at 1 m/s up.
  EXPECT_NEAR(matched_share(state({-1, 0, 1.0}, {0, 0, 0}), -1.0, hoop, match), 0.3, 1e-12);
}

TEST(MatchedShare, WithNoTimeLeftOrANonFiniteStateItIsTheConfigs) {
  const auto hoop = hanging();
  EXPECT_EQ(matched_share(state({-1, 0, 1.0}, {0, 0, 0}), 1.0, hoop, 0.6), 0.6);
  EXPECT_EQ(matched_share(state({-1, 0, 1.0}, {0, 0, 0}), 2.0, hoop, 0.6), 0.6);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(matched_share(state({-1, 0, nan}, {0, 0, 0}), 0.0, hoop, 0.6), 0.6);
}

}  // namespace
}  // namespace hoop::flight
