#include <gtest/gtest.h>

#include <cmath>

#include "core/scoring/crossing_scorer.hpp"
#include "core/sim/hoop.hpp"

namespace hoop::sim {
namespace {

using Eigen::Vector3d;
using scoring::CrossingScorer;
using scoring::MissReason;
using scoring::Outcome;
using scoring::Score;

constexpr double kG = 9.81;

Scenario::Hoop::Release fixed_release() {
  Scenario::Hoop::Release r;
  r.position = {Distribution::fixed(0.1), Distribution::fixed(-0.2), Distribution::fixed(1.1)};
  r.apex_height = Distribution::fixed(2.5);
  r.velocity_in_plane = Distribution::fixed(0.3);
  r.velocity_normal = Distribution::fixed(-0.1);
  r.yaw_deg = Distribution::fixed(90);
  r.spin_deg_s = {Distribution::fixed(0), Distribution::fixed(0), Distribution::fixed(30)};
  return r;
}

TEST(HoopThrow, PeaksAtTheDrawnApexWithTheDrawnHorizontalSpeeds) {
  Rng rng(1);
  const HoopThrow t = draw_throw(fixed_release(), kG, rng);
  const FlyingHoop hoop(t, 0.44, kG);
  const double t_apex = t.velocity[2] / kG;
  EXPECT_NEAR(hoop.centre(t_apex)[2], 2.5, 1e-12);
  EXPECT_NEAR(hoop.velocity(t_apex)[2], 0.0, 1e-12);
  // Yaw 90°: the normal is +y, the plane's horizontal direction −x.
  EXPECT_NEAR(t.velocity[0], -0.3, 1e-12);
  EXPECT_NEAR(t.velocity[1], -0.1, 1e-12);
  EXPECT_LT((hoop.normal(0.0) - Vector3d(0, 1, 0)).norm(), 1e-12);
  // 30°/s about its own z for 1 s turns the normal by 30° in the horizontal plane.
  EXPECT_NEAR(std::atan2(hoop.normal(1.0)[1], hoop.normal(1.0)[0]), (90 + 30) * M_PI / 180, 1e-9);
  EXPECT_NEAR(hoop.centre(hoop.landing_time())[2], 0.44, 1e-9);
}

TEST(HoopThrow, AnApexBelowTheReleaseGivesNoRise) {
  Scenario::Hoop::Release r = fixed_release();
  r.apex_height = Distribution::fixed(0.5);
  Rng rng(1);
  EXPECT_EQ(draw_throw(r, kG, rng).velocity[2], 0.0);
}

// A quad flying along +x at height z through a still hoop at the origin facing +x.
Score fly_through(double y, double z, double speed = 2.0) {
  CrossingScorer scorer(0.44, 0.01, 0.065);
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 0.001;
    scorer.update(t, Vector3d(-1.0 + speed * t, y, z), Vector3d(0, 0, 0), Vector3d(1, 0, 0));
  }
  return scorer.score();
}

TEST(CrossingScorer, ScoresThePaperFourOutcomes) {
  const Score centre = fly_through(0, 0);
  EXPECT_EQ(centre.outcome, Outcome::kClean);
  EXPECT_NEAR(centre.error, 0.0, 1e-12);
  EXPECT_NEAR(centre.time, 0.5, 1e-9);

  const Score off = fly_through(0.3, 0);
  EXPECT_EQ(off.outcome, Outcome::kClean);
  EXPECT_NEAR(off.error, 0.3, 1e-12);
  EXPECT_NEAR(std::abs(off.point[0]), 0.3, 1e-12) << "sideways is 'across'";

  const Score high = fly_through(0, 0.2);
  EXPECT_NEAR(high.point[1], 0.2, 1e-12) << "up is 'up'";

  EXPECT_EQ(fly_through(0.40, 0).outcome, Outcome::kClippedThrough);  // 4 cm from the rim
  EXPECT_EQ(fly_through(0.47, 0).outcome, Outcome::kClippedMiss);
  const Score wide = fly_through(0.7, 0);
  EXPECT_EQ(wide.outcome, Outcome::kMiss);
  EXPECT_EQ(wide.reason, MissReason::kOutsideTheRing);
}

TEST(CrossingScorer, NeverReachingThePlaneIsAMissWithThatReason) {
  CrossingScorer scorer(0.44, 0.01, 0.065);
  for (int i = 0; i < 100; ++i) {
    scorer.update(i * 0.01, Vector3d(-1, 0, 0), Vector3d::Zero(), Vector3d::UnitX());
  }
  const Score s = scorer.score();
  EXPECT_EQ(s.outcome, Outcome::kMiss);
  EXPECT_EQ(s.reason, MissReason::kNeverReachedThePlane);
  EXPECT_STREQ(to_string(s.reason), "never reached the hoop's plane");
}

TEST(CrossingScorer, AHoopFallingOntoTheQuadIsContactWithoutAPass) {
  // The quad hovers where the falling ring's lowest point comes down on it.
  CrossingScorer scorer(0.44, 0.01, 0.065);
  for (int i = 0; i < 1000; ++i) {
    const double t = i * 0.001;
    const Vector3d centre(0, 0, 3.0 - 0.5 * kG * t * t);
    scorer.update(t, Vector3d(0.02, 0, 2.0), centre, Vector3d::UnitX());
  }
  const Score s = scorer.score();
  EXPECT_TRUE(s.contact);
  EXPECT_LT(s.min_clearance, 0.0);
  EXPECT_EQ(s.outcome, Outcome::kClippedMiss);
}

}  // namespace
}  // namespace hoop::sim
