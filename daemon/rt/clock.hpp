#pragma once
// The daemon's one time base (DESIGN.md "Time"): CLOCK_MONOTONIC read as integer nanoseconds,
// and reported everywhere else as seconds since the daemon's epoch, so that a log line, a
// mocap frame and a control tick can be compared without knowing who took the time.

#include <cmath>
#include <cstdint>

#include "io/monotonic_clock.hpp"

namespace hoop::daemon::rt {

using io::monotonic_ns;

class DaemonClock {
 public:
  explicit DaemonClock(std::int64_t epoch_ns = monotonic_ns()) : epoch_ns_(epoch_ns) {}

  // Seconds since the epoch of a monotonic reading. A double resolves a nanosecond for the
  // first 50 days after the epoch, far beyond one flight session.
  double seconds(std::int64_t ns) const { return static_cast<double>(ns - epoch_ns_) * 1e-9; }
  // The monotonic reading that `s` seconds since the epoch stands for (rounded to 1 ns).
  std::int64_t to_ns(double s) const { return epoch_ns_ + std::llround(s * 1e9); }
  double now() const { return seconds(monotonic_ns()); }
  std::int64_t epoch_ns() const { return epoch_ns_; }

 private:
  std::int64_t epoch_ns_;
};

}  // namespace hoop::daemon::rt
