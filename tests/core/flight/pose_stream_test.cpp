// The external-pose stream's rule (core/flight/pose_stream.hpp): every frame by default, a grid of
// the configured rate otherwise, only fresh and valid quad poses, each at most once.

#include "core/flight/pose_stream.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "config/runtime_settings.hpp"

namespace hoop::flight {
namespace {

// The config's defaults (transports.pose_rate_hz 0: every frame; stream_pose on), at `rate_hz`.
PoseStreamSettings at_rate(double rate_hz = 0.0) {
  PoseStreamSettings p = config::pose_stream_settings(config::Config{});
  p.rate_hz = rate_hz;
  return p;
}

flight::BodyPose quad_at(double x, bool valid = true) {
  flight::BodyPose b;
  b.valid = valid;
  b.position = {x, 0.5, 1.0};
  return b;
}

// Mocap frames every `frame_dt` captured at k·frame_dt, arriving `latency` later; the stream
// asked every 1 ms (the radio thread's period) from `from` to `to`. Returns the send times.
std::vector<double> run(PoseStream& s, double frame_dt, double latency, double from, double to,
                        bool valid = true) {
  std::vector<double> sent;
  long next_frame = static_cast<long>(std::ceil(from / frame_dt - 1e-9));
  for (long ms = std::lround(from * 1000); ms <= std::lround(to * 1000); ++ms) {
    const double now = static_cast<double>(ms) * 1e-3;
    while (static_cast<double>(next_frame) * frame_dt + latency <= now + 1e-9) {
      const double capture = static_cast<double>(next_frame) * frame_dt;
      s.on_frame(capture, quad_at(capture, valid));
      ++next_frame;
    }
    if (const auto p = s.due(now)) {
      sent.push_back(now);
      EXPECT_LE(now - p->position.x(), 0.1 + 1e-9) << "a stale pose went out";
    }
  }
  return sent;
}

TEST(PoseStream, SwitchedOffNothingIsEverDue) {
  PoseStreamSettings off = at_rate();
  off.enabled = false;
  PoseStream s(off);
  EXPECT_TRUE(run(s, 1.0 / 120, 0.005, 0.0, 1.0).empty());
}

TEST(PoseStream, EveryFrameByDefault) {
  PoseStream s(at_rate());
  const auto sent = run(s, 1.0 / 120, 0.004, 0.0, 1.0);
  EXPECT_EQ(sent.size(), 120u);  // frames captured in [0, 0.996], arrived by 1.0
  EXPECT_EQ(s.sent(), 120u);
}

TEST(PoseStream, AConfiguredRateIsKeptOnAverageFromFasterMocap) {
  PoseStream s(at_rate(100.0));
  const auto sent = run(s, 1.0 / 120, 0.004, 0.0, 2.0);
  // 100 a second, not the 60 that "at least 10 ms apart" would give from 120 Hz frames.
  EXPECT_NEAR(static_cast<double>(sent.size()), 200.0, 2.0);
  for (std::size_t i = 1; i < sent.size(); ++i) {
    EXPECT_GE(sent[i] - sent[i - 1], 0.005) << "two poses in one burst at " << sent[i];
  }
}

TEST(PoseStream, NeverFasterThanTheFramesCome) {
  PoseStream s(at_rate(200.0));
  EXPECT_EQ(run(s, 0.01, 0.003, 0.0, 1.0).size(), 100u);  // 100 Hz mocap: each frame once
}

TEST(PoseStream, StopsWhenMocapStopsAndNeverRepeats) {
  PoseStream s(at_rate());
  ASSERT_FALSE(run(s, 0.01, 0.003, 0.0, 0.5).empty());
  // No frames from 0.5 on: nothing more goes out, however long it is asked.
  for (int ms = 501; ms < 1500; ++ms) EXPECT_FALSE(s.due(ms * 1e-3)) << ms;
  // The same frame given twice (a source that repeats) goes out once.
  s.on_frame(2.0, quad_at(2.0));
  EXPECT_TRUE(s.due(2.001));
  s.on_frame(2.0, quad_at(2.0));
  EXPECT_FALSE(s.due(2.002));
}

TEST(PoseStream, ALostBodyWithdrawsThePoseWaiting) {
  PoseStream s(at_rate(50.0));
  s.on_frame(0.0, quad_at(0.0));
  ASSERT_TRUE(s.due(0.001));
  s.on_frame(0.010, quad_at(0.010));  // waits for the next grid point (0.021)
  EXPECT_FALSE(s.due(0.015));
  s.on_frame(0.018, quad_at(0.018, /*valid=*/false));  // the body is lost in the next frame
  EXPECT_FALSE(s.due(0.021));
  EXPECT_TRUE(run(s, 0.01, 0.002, 0.1, 0.5, /*valid=*/false).empty());
}

TEST(PoseStream, AStalePoseIsDroppedNotSent) {
  PoseStreamSettings quick = at_rate();
  quick.max_age = 0.05;
  PoseStream s(quick);
  s.on_frame(1.0, quad_at(1.0));  // arrives (or is asked about) 80 ms after its capture
  EXPECT_FALSE(s.due(1.08));
  EXPECT_EQ(s.dropped_stale(), 1u);
  EXPECT_FALSE(s.due(1.09));
}

TEST(PoseStream, RatesBelowTheMinimumAreRefused) {
  EXPECT_THROW(PoseStream({.rate_hz = 49.0, .max_age = 0.1}), std::invalid_argument);
  EXPECT_EQ(PoseStream::kMinRateHz, 50.0);  // config/consistency.cpp refuses below the same
  EXPECT_NO_THROW(PoseStream({.rate_hz = PoseStream::kMinRateHz, .max_age = 0.1}));
}

// The age limit is the config's (transports.pose_max_age): unset or not above 0, refused.
TEST(PoseStream, AnAgeLimitLeftUnsetIsRefused) {
  EXPECT_THROW(PoseStream({.rate_hz = 0.0}), std::invalid_argument);
  EXPECT_THROW(PoseStream({.rate_hz = 0.0, .max_age = 0.0}), std::invalid_argument);
  config::Config c;
  c.transports.pose_max_age = 0.04;
  EXPECT_EQ(config::pose_stream_settings(c).max_age, 0.04);
}

}  // namespace
}  // namespace hoop::flight
