#include "core/estimation/motion_window.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/estimation/velocity_observer.hpp"

namespace hoop::estimation {
namespace {

using Eigen::Vector3d;

TEST(MotionWindow, AProjectileIsFittedExactlyWithJitteredSpacing) {
  const Vector3d g(0, 0, -9.81), p0(0.1, -0.2, 1.1), v0(0.3, 0.1, 5.0);
  MotionWindow w(0.1, 0.1, 5, g);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> spacing(0.004, 0.013);
  double t = 0.0;
  for (int i = 0; i < 60; ++i, t += spacing(rng)) {
    w.update(t, p0 + v0 * t + 0.5 * t * t * g);
    if (i + 1 < 5) {
      EXPECT_FALSE(w.valid());
      continue;
    }
    ASSERT_TRUE(w.valid());
    EXPECT_LT((w.velocity() - (v0 + g * t)).norm(), 1e-9);
    EXPECT_LT((w.position() - (p0 + v0 * t + 0.5 * t * t * g)).norm(), 1e-9);
    EXPECT_LE(w.samples(), 26) << "the window keeps 0.1 s of frames at least 4 ms apart";
  }
}

// The failure it is there for: a still quad under 1 mm of noise per axis. The low-passed
// finite difference reads a speed far above the 0.1 m/s a settle asks; the fit does not, and
// holds at 3 mm.
TEST(MotionWindow, AStillBodyUnderMocapNoiseReadsStill) {
  for (const double sigma : {0.001, 0.003}) {
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, sigma);
    std::uniform_real_distribution<double> jitter(-0.002, 0.002);
    MotionWindow w(0.25, 0.1, 8);
    VelocityObserver observer(10.0, 0.1);
    double worst_fit = 0.0, worst_offset = 0.0;
    int observer_fast = 0;
    int n = 0;
    for (int i = 0; i < 1200; ++i) {
      const double t = i / 120.0 + jitter(rng);
      const Vector3d p = Vector3d(-1, 0, 2) + Vector3d(noise(rng), noise(rng), noise(rng));
      w.update(t, p);
      observer.update(t, p);
      if (i < 60) continue;
      worst_fit = std::max(worst_fit, w.velocity().norm());
      worst_offset = std::max(worst_offset, (w.position() - Vector3d(-1, 0, 2)).norm());
      if (observer.velocity().norm() > 0.1) ++observer_fast;
      ++n;
    }
    EXPECT_LT(worst_fit, 0.05) << "sigma " << sigma;
    EXPECT_LT(worst_offset, 0.01) << "sigma " << sigma;
    // One frame in five over the threshold: 36 frames (0.3 s) in a row below it are rare.
    EXPECT_GT(observer_fast, n / 5) << "sigma " << sigma << ": the observer alone would settle";
  }
}

TEST(MotionWindow, AGapStartsAgain) {
  MotionWindow w(0.25, 0.1, 3);
  for (int i = 0; i < 10; ++i) w.update(i * 0.01, Vector3d(i * 0.01, 0, 0));
  ASSERT_TRUE(w.valid());
  EXPECT_NEAR(w.velocity()[0], 1.0, 1e-9);
  w.update(0.5, Vector3d(5, 0, 0));  // 0.41 s later: nothing before it counts
  EXPECT_FALSE(w.valid());
  EXPECT_EQ(w.samples(), 1);
  w.update(0.49, Vector3d(0, 0, 0));  // older: ignored
  EXPECT_EQ(w.samples(), 1);
  w.update(0.51, Vector3d(5, 0, 0));
  w.update(0.52, Vector3d(5, 0, 0));
  ASSERT_TRUE(w.valid());
  EXPECT_NEAR(w.velocity().norm(), 0.0, 1e-9);
}

TEST(MotionWindow, RefusesANonsenseWindow) {
  EXPECT_THROW(MotionWindow(0.0, 0.1, 5), std::invalid_argument);
  EXPECT_THROW(MotionWindow(0.1, 0.1, 2), std::invalid_argument);
  EXPECT_THROW(MotionWindow(0.1, -1, 5), std::invalid_argument);
}

}  // namespace
}  // namespace hoop::estimation
