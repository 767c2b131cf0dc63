#pragma once
// CLOCK_MONOTONIC as integer nanoseconds: the one clock that every layer above core reads
// (the daemon's time base is seconds since an epoch on it, daemon/rt/clock.hpp). Transports
// stamp what they receive with it, so a frame's age is comparable with a control tick's time.

#include <cstdint>
#include <ctime>

namespace hoop::io {

// Never steps with NTP or the wall clock, and it is the clock clock_nanosleep(TIMER_ABSTIME)
// sleeps against, so deadlines and readings agree.
inline std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Seconds since `epoch_ns` on CLOCK_MONOTONIC: the daemon's seconds, for transports that
// report times (a frame's capture time) to the pipeline.
struct TimeBase {
  std::int64_t epoch_ns = 0;
  double seconds(std::int64_t ns) const { return static_cast<double>(ns - epoch_ns) * 1e-9; }
};

}  // namespace hoop::io
