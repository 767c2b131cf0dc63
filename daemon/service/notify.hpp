#pragma once
// The daemon's side of the service manager's notify protocol (sd_notify(3)). With
// Type=notify systemd counts hoopd as started only once it says READY=1, so a unit that
// depends on it never sees a daemon that has not yet bound its socket; WATCHDOG=1 proves the
// daemon is alive (see watchdog_gate.hpp for when it may say so).
//
// Started by hand or under a test runner, NOTIFY_SOCKET is unset and every call is a no-op
// that returns false: the daemon runs the same code either way.

#include <atomic>
#include <string_view>

namespace hoop::daemon {

class ServiceNotifier {
 public:
  // Reads NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID once: they describe how this process
  // was started and do not change while it runs.
  ServiceNotifier();

  // Each returns true when the message was handed to the service manager, false when there is
  // none (NOTIFY_SOCKET unset) or the send failed (last_error() then says why). Safe to call
  // from any thread of the process.
  bool ready();
  // Starts a reload (SIGHUP); say ready() again once the new config is in force.
  bool reloading();
  bool stopping();
  // One line of free text that `systemctl status hoopd` shows; line breaks become spaces,
  // since a newline would start another assignment of the protocol.
  bool status(std::string_view text);
  bool watchdog();

  // Whether a service manager listens (NOTIFY_SOCKET set).
  bool supervised() const { return supervised_; }
  // Whether the manager expects WATCHDOG=1, and how often it must arrive at the latest (s;
  // 0 when it does not). Ping at a fraction of it, a quarter say, so that one late ping
  // does not kill a healthy daemon.
  bool watchdog_enabled() const { return watchdog_interval_s_ > 0.0; }
  double watchdog_interval_s() const { return watchdog_interval_s_; }

  // The negative errno of the last failed send, 0 when none has failed.
  int last_error() const { return last_error_.load(std::memory_order_relaxed); }

 private:
  bool send(const char* state);

  bool supervised_ = false;
  double watchdog_interval_s_ = 0.0;
  std::atomic<int> last_error_{0};
};

}  // namespace hoop::daemon
