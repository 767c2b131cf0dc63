#pragma once
// SIGTERM (systemctl stop), SIGINT (Ctrl-C) and SIGHUP (systemctl reload) as events the main
// thread reads when it is ready for them, not as handlers that interrupt whatever a thread was
// doing: an asynchronous handler may call almost nothing, and in a real-time thread it would
// also steal time from the tick.
//
// Construct the watcher in main before any thread starts. It blocks the three signals in the
// calling thread, and threads started afterwards inherit that mask, so no thread takes the
// default action (death) and the signals wait, pending, until wait() reads them. A thread
// started earlier does not block them and would die by SIGTERM in the watcher's place.

#include <optional>

namespace hoop::daemon {

class SignalWatcher {
 public:
  // Blocks SIGTERM, SIGINT and SIGHUP in the calling thread and ignores SIGPIPE in the whole
  // process (a write to a socket whose peer left, a hoopctl that quit, must return EPIPE, not
  // kill the daemon). Throws std::system_error when the kernel refuses. One per process: two
  // would take signals from each other.
  SignalWatcher();
  // Closes the descriptor but leaves the signals blocked: unblocking them during shutdown
  // would let a second Ctrl-C kill the process halfway through its teardown (trial logs not
  // flushed, motors not stopped).
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

  // The next of the three signals (SIGTERM, SIGINT or SIGHUP), waiting at most timeout_s
  // seconds (0: only look; infinity: no limit); nullopt when none came in time. Several sent
  // before a call come one per call, except that the kernel keeps one of each kind pending.
  std::optional<int> wait(double timeout_s);

  // A descriptor that turns readable when a signal is pending, for poll() alongside the
  // control socket; wait(0) then reads it.
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

}  // namespace hoop::daemon
