#include "core/flight/dead_reckoning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hoop::flight {
namespace {

using Eigen::Vector3d;

constexpr double kMass = 0.032, kG = 9.81;  // the shipped vehicle's
constexpr double kDegree = M_PI / 180.0;

model::State at(const Vector3d& velocity, const Vector3d& euler) {
  model::State x = model::State::Zero();
  x.segment<3>(model::kVel) = velocity;
  x.segment<3>(model::kEuler) = euler;
  return x;
}

control::AttitudeCommand tilted(double pitch) {
  control::AttitudeCommand c;
  c.pitch = pitch;
  c.thrust = kMass * kG / std::cos(pitch);  // level flight at that tilt, once reached
  return c;
}

// Flown in the loop's 10 ms ticks.
void fly(DeadReckoning& r, const control::AttitudeCommand& c, double seconds) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.01)); ++i)
    r.advance(c, 0.01, kMass * kG);
}

TEST(DeadReckoning, StartsFromTheSampleItIsResetTo) {
  DeadReckoning r(kMass, kG, Vector3d::Zero());
  model::State x = at({3.0, -0.5, 0.2}, {0.1, -0.4, 1.0});
  x.segment<3>(model::kPos) = Vector3d(-1.0, 0.5, 2.0);
  r.reset(x);
  EXPECT_EQ(r.position(), Vector3d(-1.0, 0.5, 2.0));
  EXPECT_EQ(r.velocity(), Vector3d(3.0, -0.5, 0.2));
  EXPECT_EQ(r.euler(), Vector3d(0.1, -0.4, 1.0));
}

// The position follows the velocity: at hover thrust, level, 0.5 s at 0.8 m/s up covers 0.4 m;
// with no thrust the quad falls g t² / 2 on top of its climb.
TEST(DeadReckoning, ThePositionIsCarriedOnByTheVelocity) {
  control::AttitudeCommand hover;
  hover.thrust = kMass * kG;
  DeadReckoning r(kMass, kG, Vector3d::Zero());
  model::State x = at({0.0, 0.0, 0.8}, Vector3d::Zero());
  x.segment<3>(model::kPos) = Vector3d(0.0, 0.0, 0.3);
  r.reset(x);
  fly(r, hover, 0.5);
  EXPECT_NEAR(r.position().z(), 0.3 + 0.4, 1e-9);
  r.reset(x);
  fly(r, control::AttitudeCommand{}, 0.5);
  EXPECT_NEAR(r.position().z(), 0.3 + 0.4 - 0.5 * kG * 0.25, 5e-3);
}

// Level at the hover thrust with no drag nothing changes; with drag the velocity decays as
// e^(−k t), k = drag / mass.
TEST(DeadReckoning, LevelAtHoverKeepsTheVelocityButForDrag) {
  control::AttitudeCommand hover;
  hover.thrust = kMass * kG;
  DeadReckoning still(kMass, kG, Vector3d::Zero());
  still.reset(at({2.0, 0.0, 0.0}, Vector3d::Zero()));
  fly(still, hover, 1.0);
  EXPECT_NEAR((still.velocity() - Vector3d(2.0, 0.0, 0.0)).norm(), 0.0, 1e-12);
  const Vector3d drag(7.5e-3, 7.5e-3, 8.5e-3);
  DeadReckoning dragged(kMass, kG, drag);
  dragged.reset(at({2.0, 0.0, 0.0}, Vector3d::Zero()));
  fly(dragged, hover, 1.0);
  EXPECT_NEAR(dragged.velocity().x(), 2.0 * std::exp(-drag.x() / kMass), 5e-3);
}

// The attitude follows a step through the fitted onboard loop: well on the way after 0.16 s,
// settled after 1 s, and behind the command by 0.16 s of the step in all (the sum of the fit's
// time constants, 40 / 250), near the 0.15 s the blind brake's levelling time counts on.
TEST(DeadReckoning, TheAttitudeFollowsAStepThroughTheOnboardLoop) {
  DeadReckoning r(kMass, kG, Vector3d::Zero());
  r.reset(at(Vector3d::Zero(), Vector3d::Zero()));
  const double step = 20.0 * kDegree;
  double lag = 0.0;  // ∫ (command − attitude) dt
  for (int i = 0; i < 100; ++i) {
    r.advance(tilted(step), 0.01, kMass * kG);
    lag += (step - r.euler()[1]) * 0.01;
    if (i == 15) {
      EXPECT_GT(r.euler()[1], 0.5 * step);
      EXPECT_LT(r.euler()[1], 0.9 * step);
    }
  }
  EXPECT_NEAR(r.euler()[1], step, 1e-3 * step);
  EXPECT_NEAR(lag / step, DeadReckoning::kDamping / DeadReckoning::kStiffness, 0.01);
  EXPECT_NEAR(r.euler()[0], 0.0, 1e-12) << "roll not commanded";
}

// Tilted at level-flight thrust, the quad gains g·tan(θ) per second once the tilt is reached:
// after 1 s, g·tan(θ)·(1 − 0.16 s) within the tilt's nonlinearity, and no height.
TEST(DeadReckoning, ATiltCarriesTheVelocityOnAsTheVehicleWouldFlyIt) {
  DeadReckoning r(kMass, kG, Vector3d::Zero());
  r.reset(at({1.0, 0.0, 0.0}, Vector3d::Zero()));
  const double pitch = -25.0 * kDegree;  // braking a dash towards +x
  fly(r, tilted(pitch), 1.0);
  const double expected = 1.0 + kG * std::tan(pitch) * (1.0 - 0.16);
  EXPECT_NEAR(r.velocity().x(), expected, 0.08);
  EXPECT_LT(r.velocity().x(), 0.0) << "braked through to backwards";
  // The thrust for the final tilt lifts it a little while that tilt is reached.
  EXPECT_GT(r.velocity().z(), 0.0);
  EXPECT_LT(r.velocity().z(), 0.3);
  EXPECT_NEAR(r.velocity().y(), 0.0, 1e-12);
}

TEST(DeadReckoning, ANonFiniteOrNonPositiveInputIsIgnored) {
  DeadReckoning r(kMass, kG, Vector3d::Zero());
  r.reset(at({1.0, 2.0, 3.0}, {0.1, 0.2, 0.3}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.advance(tilted(0.5), 0.0, kMass * kG);
  r.advance(tilted(0.5), -0.01, kMass * kG);
  r.advance(tilted(0.5), nan, kMass * kG);
  r.advance(tilted(0.5), 0.01, 0.0);
  r.advance(tilted(0.5), 0.01, nan);
  control::AttitudeCommand broken = tilted(0.5);
  broken.pitch = nan;
  r.advance(broken, 0.01, kMass * kG);
  broken = tilted(0.5);
  broken.thrust = std::numeric_limits<double>::infinity();
  r.advance(broken, 0.01, kMass * kG);
  model::State unknown = at({nan, 0.0, 0.0}, Vector3d::Zero());
  r.reset(unknown);
  EXPECT_EQ(r.velocity(), Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(r.euler(), Vector3d(0.1, 0.2, 0.3));
}

// A stalled caller's hour counts as kLongestStep: the estimate stays finite and is what a
// second of the command gives.
TEST(DeadReckoning, AVeryLongStepCountsAsTheLongest) {
  control::AttitudeCommand hover;
  hover.thrust = kMass * kG;
  hover.pitch = 0.1;
  DeadReckoning once(kMass, kG, Vector3d::Zero()), capped(kMass, kG, Vector3d::Zero());
  once.reset(at(Vector3d::Zero(), Vector3d::Zero()));
  capped.reset(at(Vector3d::Zero(), Vector3d::Zero()));
  once.advance(hover, DeadReckoning::kLongestStep, kMass * kG);
  capped.advance(hover, 3600.0, kMass * kG);
  EXPECT_TRUE(capped.velocity().allFinite());
  EXPECT_EQ(capped.velocity(), once.velocity());
}

TEST(DeadReckoning, AnUnsetVehicleIsRefusedWithItsValues) {
  try {
    DeadReckoning r(std::numeric_limits<double>::quiet_NaN(), kG, Vector3d::Zero());
    FAIL() << "an unset mass was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass nan"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DeadReckoning(kMass, 0.0, Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(DeadReckoning(kMass, kG, Vector3d(-1e-3, 0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace hoop::flight
