#pragma once
// When the daemon may tell systemd it is alive. A thread that pinged on its own timer would
// keep pinging while the control loop is stuck (a deadlock, a priority inversion, a blocked
// radio write), and systemd would never restart a daemon that no longer flies. So the control
// thread beats a heartbeat once per tick and the main thread pings only when that heartbeat
// has moved since its last ping and the last beat is recent.
//
// Before the control loop starts there is no heartbeat to judge: during start-up the main
// thread pings directly (or the unit's WatchdogSec must cover the start).

#include <atomic>
#include <cstdint>
#include <optional>

namespace hoop::daemon {

// Written by the control thread once per tick, read by the main thread: two atomics, so the
// tick never waits on the reader. The pair is not read as one snapshot; it need not be, since
// either a moved count or a fresh time alone is a sign of life and the gate asks for both.
struct LoopHeartbeat {
  std::atomic<std::uint64_t> ticks{0};
  std::atomic<double> last_tick_s{0.0};  // monotonic time of the last tick

  static_assert(std::atomic<double>::is_always_lock_free,
                "the control tick must not take a lock to beat the heartbeat");

  void beat(double now) {
    last_tick_s.store(now, std::memory_order_relaxed);
    ticks.fetch_add(1, std::memory_order_release);
  }
};

class WatchdogGate {
 public:
  // stale_after_s: how old the last tick may be for the loop to count as running, a few
  // control periods (3 at 100 Hz: 30 ms). Throws std::invalid_argument unless positive and
  // finite.
  explicit WatchdogGate(double stale_after_s);

  // Whether to send WATCHDOG=1 now: the heartbeat differs from the one at the previous ping
  // (at the first call, from zero: a loop that never ticked is not alive) and the tick at
  // last_tick_s is at most stale_after_s old. Times are seconds on one monotonic clock. A
  // true answer counts as a ping.
  bool should_ping(double now, std::uint64_t heartbeat, double last_tick_s);
  bool should_ping(double now, const LoopHeartbeat& heartbeat);

  double stale_after_s() const { return stale_after_s_; }

 private:
  double stale_after_s_;
  std::uint64_t pinged_heartbeat_ = 0;
};

}  // namespace hoop::daemon
