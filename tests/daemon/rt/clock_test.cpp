#include "daemon/rt/clock.hpp"

#include <gtest/gtest.h>

#include <time.h>

#include <cstdint>

namespace hoop::daemon::rt {
namespace {

TEST(DaemonClock, CountsSecondsFromItsEpoch) {
  const DaemonClock clock(5'000'000'000);
  EXPECT_EQ(clock.epoch_ns(), 5'000'000'000);
  EXPECT_DOUBLE_EQ(clock.seconds(5'000'000'000), 0.0);
  EXPECT_DOUBLE_EQ(clock.seconds(6'500'000'000), 1.5);
  EXPECT_DOUBLE_EQ(clock.seconds(4'750'000'000), -0.25);
  EXPECT_EQ(clock.to_ns(1.5), 6'500'000'000);
}

TEST(DaemonClock, RoundTripsToTheNanosecondOverDaysOfUptime) {
  const DaemonClock clock(123'456'789);
  for (std::int64_t ns : {std::int64_t{123'456'790}, std::int64_t{86'400'000'000'123},
                          std::int64_t{10} * 86'400'000'000'000 + 7}) {
    EXPECT_EQ(clock.to_ns(clock.seconds(ns)), ns);
  }
}

TEST(DaemonClock, ReadsCLOCK_MONOTONIC) {
  const DaemonClock clock;  // epoch: now
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  const std::int64_t raw = std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
  const std::int64_t mine = monotonic_ns();
  EXPECT_GE(mine, raw);
  EXPECT_LT(mine - raw, 50'000'000);
  const double a = clock.now();
  const double b = clock.now();
  EXPECT_GE(a, 0.0);
  EXPECT_LT(a, 1.0);
  EXPECT_GE(b, a);
}

}  // namespace
}  // namespace hoop::daemon::rt
