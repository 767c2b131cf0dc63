// The daemon's own score of a trial from mocap frames: the hoop carried between its frames on a
// projectile, and a crossing measured against a stale hoop pose reported as unscored.

#include "core/scoring/mocap_trial_scorer.hpp"

#include <gtest/gtest.h>

namespace hoop::scoring {
namespace {

constexpr double kG = 9.81;

// A hoop thrown straight up through x = 0 (normal +x) and a quad flying +x at 3 m/s through
// its centre at t = 0.5; frames every 1/120 s, the hoop's dropped from `drop_from` to
// `drop_to` (s).
TrialScore fly(double drop_from, double drop_to) {
  MocapTrialScorer scorer(0.44, 0.01, 0.065, kG);
  const double vz = 5.0;
  const double z0 = 2.0 - vz * 0.5 + 0.5 * kG * 0.25;  // at 2.0 m at t = 0.5
  for (int i = 0; i < 120; ++i) {
    const double t = i / 120.0;
    const Eigen::Vector3d hoop(0, 0, z0 + vz * t - 0.5 * kG * t * t);
    if (t < drop_from || t > drop_to) scorer.hoop(t, hoop, Eigen::Vector3d::UnitX());
    scorer.quad(t, {3.0 * (t - 0.5), 0.0, 2.0});
  }
  return scorer.score();
}

TEST(MocapTrialScorer, ACleanCrossingWithTheHoopTracked) {
  const TrialScore s = fly(2.0, 2.0);
  EXPECT_TRUE(s.scored);
  EXPECT_TRUE(s.score.crossed);
  EXPECT_EQ(s.score.outcome, scoring::Outcome::kClean);
  EXPECT_LT(s.score.error, 0.005);
  EXPECT_LT(s.hoop_age, 1.0 / 120.0 + 1e-9);
}

// Issue 13: with the hoop missing from the frames around the crossing, the old scorer compared
// nothing and said "miss, 0 cm". A few frames are bridged on the projectile and still scored.
TEST(MocapTrialScorer, AFewMissingHoopFramesAreBridgedOnTheProjectile) {
  const TrialScore s = fly(0.45, 0.52);  // 8 frames, 70 ms
  EXPECT_TRUE(s.scored);
  EXPECT_TRUE(s.score.crossed);
  EXPECT_EQ(s.score.outcome, scoring::Outcome::kClean);
  EXPECT_LT(s.score.error, 0.01) << "the projectile carries the hoop to within a centimetre";
}

TEST(MocapTrialScorer, ACrossingAgainstAStaleHoopIsUnscoredWithTheAge) {
  const TrialScore s = fly(0.3, 0.8);  // the hoop lost for 0.2 s before the crossing
  EXPECT_FALSE(s.scored);
  EXPECT_TRUE(s.score.crossed) << "the estimate is kept";
  EXPECT_GT(s.hoop_age, MocapTrialScorer::kHoopTrust);
}

TEST(MocapTrialScorer, NoHoopAtAllIsUnscoredAndAQuadThatStopsShortIsAMiss) {
  MocapTrialScorer none(0.44, 0.01, 0.065, kG);
  none.quad(0.0, {-1, 0, 2});
  EXPECT_FALSE(none.score().scored);

  MocapTrialScorer short_of_it(0.44, 0.01, 0.065, kG);
  for (int i = 0; i < 60; ++i) {
    const double t = i / 120.0;
    short_of_it.hoop(t, {0, 0, 2}, Eigen::Vector3d::UnitX());
    short_of_it.quad(t, {-1.0, 0, 2});
  }
  EXPECT_TRUE(short_of_it.score().scored);
  EXPECT_EQ(short_of_it.score().score.outcome, scoring::Outcome::kMiss);
  EXPECT_FALSE(short_of_it.score().score.crossed);
}

// The fault campaign's case: the hoop untracked from mid-trial and the quad short of the
// plane. After seconds on the projectile the plane is a guess, so "did not cross" is no more
// measured than a crossing would be: unscored, with the age at the end. Scored as a miss
// while the hoop is still seen.
TEST(MocapTrialScorer, NoCrossingWithTheHoopLostAtTheEndIsUnscored) {
  MocapTrialScorer lost(0.44, 0.01, 0.065, kG);
  MocapTrialScorer seen(0.44, 0.01, 0.065, kG);
  for (int i = 0; i < 240; ++i) {
    const double t = i / 120.0;
    if (t < 0.5) lost.hoop(t, {0, 0, 2}, Eigen::Vector3d::UnitX());
    seen.hoop(t, {0, 0, 2}, Eigen::Vector3d::UnitX());
    lost.quad(t, {-1.0, 0, 2});
    seen.quad(t, {-1.0, 0, 2});
  }
  EXPECT_FALSE(lost.score().scored);
  EXPECT_FALSE(lost.score().score.crossed);
  EXPECT_GT(lost.score().hoop_age, 1.4);
  EXPECT_TRUE(seen.score().scored);
  EXPECT_EQ(seen.score().score.outcome, scoring::Outcome::kMiss);
}

}  // namespace
}  // namespace hoop::scoring
