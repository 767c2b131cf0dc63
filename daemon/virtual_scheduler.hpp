#pragma once
// Virtual time: one thread advances the clock and runs the tasks that are due, in the order
// they were added, on a fixed grid k·period from time zero. Nothing sleeps and nothing reads a
// clock, so a run is reproducible; the caller steps its simulated world in between (finer
// than the shortest period, so that no grid point is passed unseen).

#include <vector>

#include "daemon/rt/task.hpp"

namespace hoop::daemon {

class VirtualScheduler {
 public:
  // The task must outlive the scheduler. Throws std::invalid_argument for a period that is
  // not positive and finite.
  void add(Task& task);
  // Runs, at `now`, every task whose next grid point is at or before `now`, once: a task
  // that several grid points passed runs once and its next point skips ahead, as the
  // real-time scheduler does after an overrun (never a burst of catch-up runs).
  void run_due(double now);
  // Grid points skipped so far (zero when the caller steps finely enough).
  long skipped() const { return skipped_; }
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    Task* task;
    long next = 0;  // index of the next grid point
  };
  std::vector<Entry> entries_;
  long skipped_ = 0;
};

}  // namespace hoop::daemon
