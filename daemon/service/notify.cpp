#include "daemon/service/notify.hpp"

#include <systemd/sd-daemon.h>
#include <time.h>

#include <cstdint>
#include <cstdlib>
#include <string>

namespace hoop::daemon {

ServiceNotifier::ServiceNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  supervised_ = socket != nullptr && socket[0] != '\0';
  std::uint64_t usec = 0;
  // sd_watchdog_enabled also checks WATCHDOG_PID, so a child that inherited the environment
  // of a supervised parent does not take the parent's watchdog for its own.
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_interval_s_ = static_cast<double>(usec) * 1e-6;
}

bool ServiceNotifier::send(const char* state) {
  const int r = sd_notify(0, state);
  if (r < 0) {
    last_error_.store(r, std::memory_order_relaxed);
    return false;
  }
  return r > 0;
}

bool ServiceNotifier::ready() {
  return send("READY=1");
}

bool ServiceNotifier::reloading() {
  // systemd 253's Type=notify-reload wants the monotonic time with RELOADING=1 to tell this
  // reload from an earlier one; older managers ignore the extra line.
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  const auto usec = static_cast<std::uint64_t>(ts.tv_sec) * 1000000U +
                    static_cast<std::uint64_t>(ts.tv_nsec) / 1000U;
  const std::string state = "RELOADING=1\nMONOTONIC_USEC=" + std::to_string(usec);
  return send(state.c_str());
}

bool ServiceNotifier::stopping() {
  return send("STOPPING=1");
}

bool ServiceNotifier::status(std::string_view text) {
  std::string state = "STATUS=";
  state.reserve(state.size() + text.size());
  for (const char c : text) {
    // A NUL would cut the C string short; a line break would smuggle in another assignment.
    state.push_back(c == '\n' || c == '\r' || c == '\0' ? ' ' : c);
  }
  return send(state.c_str());
}

bool ServiceNotifier::watchdog() {
  return send("WATCHDOG=1");
}

}  // namespace hoop::daemon
