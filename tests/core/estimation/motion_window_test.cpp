#include "core/estimation/motion_window.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/estimation/velocity_observer.hpp"

namespace hoop::estimation {
namespace {

using Eigen::Vector3d;

// The hoop's (core/flight/mocap_estimator.cpp).
constexpr double kDeparture = 0.03;  // m
constexpr int kDepartures = 3;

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

// A hoop held still, then released at 4.5 m/s up (120 Hz frames, 1 mm of noise). Without the
// restart the fit five frames after the release still mixes in the hand's samples and reads
// the throw slow and low; with it, it has only the flight's.
TEST(MotionWindow, ARestartOnDepartureSeesTheReleaseAtOnce) {
  const Vector3d g(0, 0, -9.81), hand(0, 0, 1.0), v0(0.1, 0.0, 4.5);
  const double release = 1.0;
  const auto truth = [&](double t) -> Vector3d {
    const double s = std::max(0.0, t - release);
    return hand + v0 * s + 0.5 * s * s * g;
  };
  double plain_error = 0, restarted_error = 0, restarted_lag = 0;
  for (const bool restart : {false, true}) {
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.001);
    MotionWindow w(0.1, 0.1, 5, g);
    if (restart) w.restart_on_departure(kDeparture, kDepartures);
    int frames_after = 0;
    for (int i = 0; frames_after < 5; ++i) {
      const double t = i / 120.0;
      w.update(t, truth(t) + Vector3d(noise(rng), noise(rng), noise(rng)));
      if (t > release) ++frames_after;
      if (t < release) {
        ASSERT_TRUE(i < 5 || w.valid()) << "still samples keep the fit valid, t = " << t;
      }
    }
    const double t = w.last_time();
    const double error = (w.velocity() - (v0 + g * (t - release))).norm();
    (restart ? restarted_error : plain_error) = error;
    if (restart) restarted_lag = (w.position() - truth(t)).norm();
    if (restart) {
      EXPECT_TRUE(w.valid());
      EXPECT_EQ(w.samples(), 5) << "only the flight's samples";
    }
  }
  EXPECT_LT(restarted_error, 0.3) << "m/s";
  EXPECT_LT(restarted_lag, 0.005) << "m";
  EXPECT_GT(plain_error, 1.0) << "m/s: the hand's samples drag the plain fit";
}

// The restart must not fire on noise: 3 mm per axis, on a still hoop and on a flying one (both
// fitted with gravity taken out, as the hoop's fit is), keeps the whole window through 10 s of
// jittered frames.
TEST(MotionWindow, NoiseDoesNotRestartIt) {
  const Vector3d g(0, 0, -9.81);
  for (const double vz : {0.0, 5.0}) {
    const Vector3d fall = vz > 0 ? g : Vector3d::Zero();
    std::mt19937 rng(9);
    std::normal_distribution<double> noise(0.0, 0.003);
    std::uniform_real_distribution<double> jitter(-0.002, 0.002);
    MotionWindow w(0.1, 0.1, 5, g);
    w.restart_on_departure(kDeparture, kDepartures);
    int smallest = MotionWindow::kCapacity;
    for (int i = 0; i < 1200; ++i) {
      const double t = i / 120.0 + jitter(rng);
      w.update(t, Vector3d(0, 0, 1 + vz * t) + 0.5 * t * t * fall +
                      Vector3d(noise(rng), noise(rng), noise(rng)));
      if (i >= 20) smallest = std::min(smallest, w.samples());
    }
    EXPECT_GE(smallest, 11) << "vz " << vz << ": 0.1 s of 120 Hz frames, jittered";
  }
}

// Nor on a one-frame glitch that the outlier gate lets through (up to 12 cm at 120 Hz), in any
// direction, on a still hoop or a flying one; and the glitch leaves the fit once the next
// sample is back on the line (refitted through it, the line leaned towards it, and the samples
// after seemed to leave it: the restart kept them and dropped the whole window).
TEST(MotionWindow, AGlitchTheGateLetsThroughDoesNotRestartIt) {
  const Vector3d g(0, 0, -9.81);
  for (const double vz : {0.0, 5.0}) {
    for (const double size : {0.04, 0.06, 0.09, 0.12}) {
      for (const Vector3d& direction : {Vector3d(0, 0, -1), Vector3d(0, 0, 1), Vector3d(1, 0, 0)}) {
        MotionWindow w(0.1, 0.1, 5, g), clean(0.1, 0.1, 5, g);
        w.restart_on_departure(kDeparture, kDepartures);
        clean.restart_on_departure(kDeparture, kDepartures);
        const auto at = [&](double t) -> Vector3d {
          return Vector3d(0, 0, 1 + vz * t) + (vz > 0 ? 0.5 * t * t : 0.0) * g;
        };
        int smallest = MotionWindow::kCapacity;
        for (int i = 0; i < 60; ++i) {
          const double t = i / 120.0;
          w.update(t, at(t) + (i == 30 ? Vector3d(size * direction) : Vector3d::Zero()));
          clean.update(t, at(t));
          if (i >= 20) smallest = std::min(smallest, w.samples());
          // One under the 3 cm (with the still fit's 1 cm lean) is noise to the fit, as before.
          if (i >= 31 && size >= 0.06) {
            ASSERT_LT((w.velocity() - clean.velocity()).norm(), 0.05)
                << "m/s at frame " << i << ", vz " << vz << ", a " << size << " m glitch";
          }
        }
        EXPECT_GE(smallest, 11) << "vz " << vz << ", a " << size << " m glitch along "
                                << direction.transpose();
      }
    }
  }
}

TEST(MotionWindow, RefusesANonsenseRestart) {
  MotionWindow w(0.1, 0.1, 5);
  EXPECT_THROW(w.restart_on_departure(0.0, 2), std::invalid_argument);
  EXPECT_THROW(w.restart_on_departure(NAN, 2), std::invalid_argument);
  EXPECT_THROW(w.restart_on_departure(0.03, 0), std::invalid_argument);
  EXPECT_THROW(w.restart_on_departure(0.03, 6), std::invalid_argument);
}

TEST(MotionWindow, RefusesANonsenseWindow) {
  EXPECT_THROW(MotionWindow(0.0, 0.1, 5), std::invalid_argument);
  EXPECT_THROW(MotionWindow(0.1, 0.1, 2), std::invalid_argument);
  EXPECT_THROW(MotionWindow(0.1, -1, 5), std::invalid_argument);
}

}  // namespace
}  // namespace hoop::estimation
