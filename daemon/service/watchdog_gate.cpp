#include "daemon/service/watchdog_gate.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::daemon {

WatchdogGate::WatchdogGate(double stale_after_s) : stale_after_s_(stale_after_s) {
  HOOP_CHECK(std::isfinite(stale_after_s) && stale_after_s > 0.0,
             "stale_after_s = " << stale_after_s);
}

bool WatchdogGate::should_ping(double now, std::uint64_t heartbeat, double last_tick_s) {
  // Inequality, not "greater": what matters is that the loop moved, and a counter that
  // wrapped has moved too.
  if (heartbeat == pinged_heartbeat_) return false;
  // A tick stamped after `now` was read is as fresh as can be, hence no lower bound; a NaN
  // time fails the comparison and so counts as stale.
  const double age = now - last_tick_s;
  if (!(age <= stale_after_s_)) return false;
  pinged_heartbeat_ = heartbeat;
  return true;
}

bool WatchdogGate::should_ping(double now, const LoopHeartbeat& heartbeat) {
  // Count first, with acquire: the time it pairs with is then at least as new as that tick's.
  const std::uint64_t ticks = heartbeat.ticks.load(std::memory_order_acquire);
  return should_ping(now, ticks, heartbeat.last_tick_s.load(std::memory_order_relaxed));
}

}  // namespace hoop::daemon
