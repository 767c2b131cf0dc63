// The pipeline's estimation unit (core/flight/mocap_estimator.hpp): what it believes of the
// quad and the hoop from frames, and when a body counts as fresh, seen or plannable.

#include "core/flight/mocap_estimator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hoop::flight {
namespace {

MocapFrame frame(double t, const Eigen::Vector3d& quad, bool hoop = true,
                 const Eigen::Vector3d& hoop_at = {0, 0, 1}) {
  MocapFrame f;
  f.capture_time = t;
  f.quad.valid = true;
  f.quad.position = quad;
  f.hoop.valid = hoop;
  f.hoop.position = hoop_at;
  return f;
}

constexpr MocapEstimatorSettings kSettings{10.0, 0.1, 0.25, 9.81};

// The settings carry no values of their own (the schema's are the defaults): unset is refused.
TEST(MocapEstimator, ASettingLeftUnsetIsRefusedByName) {
  EXPECT_THROW(MocapEstimator{MocapEstimatorSettings{}}, std::invalid_argument);
  for (int i = 0; i < 4; ++i) {
    MocapEstimatorSettings s = kSettings;
    double* fields[] = {&s.cutoff_hz, &s.max_gap, &s.mocap_stale, &s.gravity};
    const char* names[] = {"cutoff_hz", "max_gap", "mocap_stale", "gravity"};
    *fields[i] = NAN;
    EXPECT_THAT([&] { MocapEstimator e(s); },
                ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(names[i])));
  }
}

TEST(MocapEstimator, AOneFrameMarkerSwapIsNotBelieved) {
  MocapEstimator e(kSettings);
  double t = 0.0;
  for (; t < 0.5; t += 1.0 / 120) e.on_mocap(frame(t, {0.01 * t, 0, 1}));
  e.on_mocap(frame(t, {0.4, 0.3, 1}));  // another marker, 50 cm away, for one frame
  EXPECT_EQ(e.outliers(), 1);
  EXPECT_NEAR(e.quad_position().value().y(), 0.0, 0.01) << "not moved towards the swap";
  EXPECT_NEAR(e.quad_position().value().x(), 0.005, 0.01);
  t += 1.0 / 120;
  e.on_mocap(frame(t, {0.01 * t, 0, 1}));
  EXPECT_EQ(e.outliers(), 1);
  EXPECT_NEAR(e.quad_position().value().x(), 0.01 * t, 0.01);
}

TEST(MocapEstimator, ThreeSamplesInARowAreBelievedAsAMove) {
  MocapEstimator e(kSettings);
  double t = 0.0;
  for (; t < 0.5; t += 1.0 / 120) e.on_mocap(frame(t, {0, 0, 1}));
  for (int i = 0; i < 4; ++i, t += 1.0 / 120) e.on_mocap(frame(t, {0.5, 0, 1}));
  EXPECT_NEAR(e.quad_position().value().x(), 0.5, 0.05) << "re-anchored where it now is";
}

TEST(MocapEstimator, TheQuadIsFreshUntilMocapStaleAndItsStateIsCarriedThatFarAtMost) {
  MocapEstimator e(kSettings);
  double t = 0.0;
  for (; t <= 0.5 + 1e-9; t += 0.01) e.on_mocap(frame(t, {t, 0, 1}));  // 1 m/s along x
  const double last = t - 0.01;
  EXPECT_TRUE(e.quad_tracked());
  EXPECT_TRUE(e.quad_fresh(last + 0.25));
  EXPECT_FALSE(e.quad_fresh(last + 0.26));
  const model::State ahead = e.quad_state(last + 0.1);
  EXPECT_NEAR(ahead[model::kPos], last + 0.1, 0.03) << "carried forward on its velocity";
  const model::State far = e.quad_state(last + 5.0);
  EXPECT_NEAR(far[model::kPos], last + 0.25, 0.03) << "never further than the stale limit";
}

TEST(MocapEstimator, AHoopIsSeenLongerThanItCanBePlannedOn) {
  MocapEstimator e(kSettings);
  EXPECT_FALSE(e.hoop_seen(0.0));
  EXPECT_FALSE(e.hoop_fresh(0.0));
  double t = 0.0;
  for (; t <= 0.3; t += 0.01) e.on_mocap(frame(t, {0, 0, 0}));
  const double last = t - 0.01;
  EXPECT_TRUE(e.hoop_fresh(last + 0.05));
  EXPECT_FALSE(e.hoop_fresh(last + 0.15)) << "beyond the observer's max gap";
  EXPECT_TRUE(e.hoop_seen(last + 0.15)) << "still seen for arming";
  EXPECT_FALSE(e.hoop_seen(last + 0.3));
  // Frames without the hoop leave it as it was.
  e.on_mocap(frame(last + 0.01, {0, 0, 0}, false));
  EXPECT_FALSE(e.hoop_seen(last + 0.3));
}

// A hoop held still at 1.0 m, then thrown up at 4.5 m/s (120 Hz): its fit passes a threshold
// 0.2 m above the hand within two frames of the truth, at the throw's speed. A fit that kept
// the hand's samples saw it about 80 ms late (docs/design.md "Seeing the throw").
TEST(MocapEstimator, TheThrowIsSeenAsItLeavesTheHand) {
  MocapEstimator e(kSettings);
  const double release = 1.0, threshold = 1.2, vz = 4.5, g = kSettings.gravity;
  const auto height = [&](double t) {
    const double s = std::max(0.0, t - release);
    return 1.0 + vz * s - 0.5 * g * s * s;
  };
  double passed = NAN, seen = NAN;
  for (int i = 0; i < 240 && std::isnan(seen); ++i) {
    const double t = i / 120.0;
    e.on_mocap(frame(t, {-1, 0, 2}, true, {0, 0, height(t)}));
    if (std::isnan(passed) && height(t) > threshold) passed = t;
    const auto& fit = e.hoop_motion();
    if (fit.valid() && fit.position()[2] > threshold && fit.velocity()[2] > 0) {
      seen = t;
      EXPECT_NEAR(fit.velocity()[2], vz - g * (t - release), 0.01);
    }
  }
  ASSERT_FALSE(std::isnan(seen));
  EXPECT_LE(seen - passed, 2.5 / 120.0) << "s after the hoop passed the threshold";
}

}  // namespace
}  // namespace hoop::flight
