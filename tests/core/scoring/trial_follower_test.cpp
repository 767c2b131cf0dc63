// A real trial followed from its trigger to its record (core/scoring/trial_follower.hpp): when a
// trial ends, what it records, and what it leaves alone (a throw that never came, frames
// outside a trial, a dry run whose hoop has not come down yet).

#include "core/scoring/trial_follower.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hoop::scoring {
namespace {

using trial::State;

constexpr double kG = 9.81;
const TrialFollowerSettings kSettings{0.44, 0.01, 0.065, kG, 2.0};

// A hoop thrown straight up through x = 0 (normal +x), at 2.0 m at t = 0.5 just below its apex
// and back down through 2.0 m at kPassage; a quad flying +x at 3 m/s through its centre at
// t = 0.5. Frames every 1/120 s from t0 to t1.
constexpr double kPassage = 2 * 5.0 / kG - 0.5;
void frames(TrialFollower& f, double t0, double t1, bool quad = true) {
  const double vz = 5.0;
  const double z0 = 2.0 - vz * 0.5 + 0.5 * kG * 0.25;
  for (int i = static_cast<int>(std::lround(t0 * 120)); i <= std::lround(t1 * 120); ++i) {
    const double t = i / 120.0;
    f.hoop(t, {0, 0, z0 + vz * t - 0.5 * kG * t * t}, Eigen::Vector3d::UnitX());
    if (quad) f.quad(t, {3.0 * (t - 0.5), 0.0, 2.0});
  }
}

TEST(TrialFollower, AFlownTrialIsRecordedWhenTheCrossingIsBehindTheQuad) {
  TrialFollower f(kSettings);
  TrialRecord r;
  r.number = 4;  // the trials before
  f.begin(false);
  EXPECT_FALSE(f.follow(State::kWaitingForThrow, 0.0, 0, r));
  EXPECT_FALSE(f.follow(State::kTracking, 0.1, 3, r));
  frames(f, 0.0, 0.45);
  EXPECT_FALSE(f.follow(State::kCommitted, 0.45, 7, r));
  frames(f, 0.46, 0.7);
  ASSERT_TRUE(f.follow(State::kGoalHover, 0.7, 8, r));
  EXPECT_FALSE(f.active());
  EXPECT_EQ(r.number, 5u);
  EXPECT_EQ(r.outcome, static_cast<int>(Outcome::kClean));
  EXPECT_TRUE(r.crossed);
  EXPECT_TRUE(r.scored);
  EXPECT_LT(r.error, 0.005);
  EXPECT_NEAR(r.crossing_time, 0.5, 0.01);
  EXPECT_EQ(r.replans, 8);
  EXPECT_DOUBLE_EQ(r.ended_at, 0.7);
  EXPECT_FALSE(r.dry);
  EXPECT_FALSE(f.follow(State::kGoalHover, 0.8, 8, r)) << "recorded once";
  EXPECT_EQ(r.number, 5u);
}

TEST(TrialFollower, AThrowThatNeverCameIsNoTrialAndFramesOutsideOneAreIgnored) {
  TrialFollower f(kSettings);
  TrialRecord r;
  frames(f, 0.0, 0.7);  // no trial: nothing is scored
  EXPECT_FALSE(f.follow(State::kHovering, 0.7, 0, r));
  f.begin(false);
  EXPECT_FALSE(f.follow(State::kWaitingForThrow, 1.0, 0, r));
  EXPECT_FALSE(f.follow(State::kHovering, 31.0, 0, r)) << "the throw timed out: not flown";
  EXPECT_FALSE(f.active());
  EXPECT_EQ(r.number, 0u);

  // A trial begun after the frames above scores only its own: the quad never met the plane.
  f.begin(false);
  EXPECT_FALSE(f.follow(State::kTracking, 1.1, 1, r));
  ASSERT_TRUE(f.follow(State::kLanding, 1.2, 1, r)) << "a failsafe ends the trial";
  EXPECT_FALSE(r.crossed);
  EXPECT_EQ(r.number, 1u);
}

TEST(TrialFollower, ADryRunWaitsForTheHoopsPassageAndScoresTheForecasts) {
  TrialFollower f(kSettings);
  TrialRecord r;
  f.begin(true);
  EXPECT_FALSE(f.follow(State::kTracking, 0.0, 1, r));
  f.forecast(0.0, kPassage + 0.02, {0, 0, 2.0});  // 20 ms late
  f.forecast(0.1, kPassage, {0.0, 0.03, 2.0});    // 3 cm aside
  frames(f, 0.0, 0.3, false);
  EXPECT_FALSE(f.follow(State::kGoalHover, 0.3, 2, r)) << "the hoop has not come down yet";
  frames(f, 0.31, 0.6, false);
  ASSERT_TRUE(f.follow(State::kGoalHover, 0.6, 2, r));
  EXPECT_TRUE(r.dry);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(r.passage_time, kPassage, 0.005);
  ASSERT_EQ(r.forecasts, 2);
  EXPECT_NEAR(std::abs(r.forecast[0].time_error), 0.02, 0.005);
  EXPECT_NEAR(r.forecast[1].position_error, 0.03, 0.005);
}

TEST(TrialFollower, ASettingLeftUnsetIsRefusedByName) {
  const char* names[] = {"hoop_radius", "tube_radius", "quad_radius", "gravity", "passage_height"};
  for (int i = 0; i < 5; ++i) {
    TrialFollowerSettings s = kSettings;
    double* fields[] = {&s.hoop_radius, &s.tube_radius, &s.quad_radius, &s.gravity,
                        &s.passage_height};
    *fields[i] = NAN;
    EXPECT_THAT([&] { TrialFollower f(s); },
                ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(names[i])));
  }
}

}  // namespace
}  // namespace hoop::scoring
