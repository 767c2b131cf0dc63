#pragma once
// A periodic activity of the daemon (docs/design.md "Time"): a period and a body. The same task
// objects run under the virtual-time scheduler (one thread, deterministic, for simulation)
// and under the real-time one (one thread per task).

#include <atomic>
#include <cstdint>
#include <exception>

namespace hoop::daemon {

class Task {
 public:
  virtual ~Task() = default;
  virtual const char* name() const = 0;
  virtual double period() const = 0;  // s
  // One run of the body at time `now` (s; virtual or monotonic).
  virtual void run(double now) = 0;
  // A word that another thread changes, with rt::wake(), when the task has work before its
  // next grid point (a mocap frame for the control task, a setpoint for the radio task). The
  // real-time scheduler then runs the task at once and restarts its period from that run, so
  // the period is the longest wait; the virtual-time scheduler ignores it. Null: timer only.
  virtual const std::atomic<std::uint32_t>* wake_word() const { return nullptr; }
};

// Where a task reports an exception from its body. An exception that leaves a real-time
// thread calls std::terminate: the daemon would end mid-flight and the vehicle keep its last
// setpoint until its own watchdog (level at 0.5 s, motors off at 2 s). So the tasks catch
// every exception, act on it (the failsafe: flight_tasks.hpp), and report it here; the
// flight runtime logs it (FlightRuntime::exceptions). Called on the task's thread.
class ExceptionSink {
 public:
  virtual ~ExceptionSink() = default;
  // `task`: its name; `what`: the exception's text, valid only for the call; `stopped`: the
  // failsafe stopped the motors (the control task's second exception in a row).
  virtual void on_exception(const char* task, double now, const char* what,
                            bool stopped) noexcept = 0;
};

// Runs `body`, catching whatever it throws; the text goes to `sink` (when given) as `task`'s
// at `now`. False when it threw. For bodies whose exception has no failsafe of its own to take
// (the scheduler's last resort, the simulated world).
template <class Body>
bool run_guarded(Body&& body, const char* task, double now, ExceptionSink* sink) noexcept {
  try {
    body();
    return true;
  } catch (const std::exception& e) {
    if (sink) sink->on_exception(task, now, e.what(), false);
  } catch (...) {
    if (sink) sink->on_exception(task, now, "an exception that is not a std::exception", false);
  }
  return false;
}

}  // namespace hoop::daemon
