#pragma once
// A periodic activity of the daemon (DESIGN.md "Time"): a period and a body. The same task
// objects run under the virtual-time scheduler (one thread, deterministic, for simulation)
// and, with issue 5, under the real-time one (one thread per task).

namespace hoop::daemon {

class Task {
 public:
  virtual ~Task() = default;
  virtual const char* name() const = 0;
  virtual double period() const = 0;  // s
  // One run of the body at time `now` (s; virtual or monotonic).
  virtual void run(double now) = 0;
};

}  // namespace hoop::daemon
