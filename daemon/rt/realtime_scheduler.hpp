#pragma once
// Real time (docs/design.md "Time"): the same daemon::Task objects the virtual scheduler runs,
// each on its own thread, woken at the grid points epoch + k·period of the daemon's clock
// (clock_nanosleep(TIMER_ABSTIME) on the system's time source). The timing rule, overruns and
// skips included, is TaskTimer's (daemon/rt/task_timing.hpp); the clock and the waits are the
// DaemonClock's TimeSource, so tests run this scheduler in virtual time. Each thread publishes
// its statistics after every run; stats() reads them lock-free from any thread.
//
// After start() a task's thread allocates nothing, takes no lock and does no I/O of its own.
// A task handles its own errors (the flight tasks' failsafes, daemon/flight_tasks.hpp); an
// exception that still leaves a body is caught here rather than ending the process
// (std::terminate, mid-flight): it is counted in the task's statistics, reported to the
// task's ExceptionSink when it has one, and the task runs again at its next grid point.

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/util/result.hpp"
#include "daemon/rt/clock.hpp"
#include "daemon/rt/latest_value.hpp"
#include "daemon/rt/task.hpp"
#include "daemon/rt/task_stats.hpp"
#include "daemon/rt/thread_policy.hpp"

namespace hoop::daemon::rt {

class RealtimeScheduler {
 public:
  // `fifo_permitted` is RtReport::fifo_permitted: without it every thread runs under
  // SCHED_OTHER whatever its policy asks. The clock (and its time source) must outlive the
  // scheduler.
  RealtimeScheduler(const DaemonClock& clock, bool fifo_permitted);
  ~RealtimeScheduler();  // stop()s
  RealtimeScheduler(const RealtimeScheduler&) = delete;
  RealtimeScheduler& operator=(const RealtimeScheduler&) = delete;

  // Before start() only. The task (and `sink`, when given) must outlive the scheduler. Throws
  // std::invalid_argument for a period that is not positive and finite, as
  // VirtualScheduler::add does. `sink` hears of an exception that left the task's body.
  void add(Task& task, ThreadPolicy policy = {}, ExceptionSink* sink = nullptr);

  // Starts one thread per task, once per scheduler. The value: one warning per thread whose
  // SCHED_FIFO priority the kernel refused (it runs under SCHED_OTHER). An Error, with no
  // thread left running, for a policy check_policy() rejects (an invalid CPU, a priority
  // outside 0..99).
  Result<std::vector<std::string>> start();
  // Each thread finishes its current run and exits at its next wake-up, so this returns
  // within about one period of the slowest task (plus its run). Idempotent.
  void stop();
  bool running() const { return !threads_.empty(); }

  std::size_t size() const { return entries_.size(); }
  // Any thread, any time (zeros but name and period before the first run).
  TaskStatsSummary stats(std::size_t i) const;

 private:
  struct Entry {
    Task* task;
    ThreadPolicy policy;
    std::int64_t period_ns;
    // The wake word as add() found it: a wake-up between add() and the thread's first wait
    // is not lost.
    std::uint32_t wake_seen = 0;
    ExceptionSink* sink = nullptr;
    LatestValue<TaskStatsSummary> stats;
  };
  void loop(Entry& entry);

  const DaemonClock& clock_;
  bool fifo_permitted_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::vector<std::thread> threads_;
  bool started_ = false;
  std::atomic<bool> stopping_{false};
};

}  // namespace hoop::daemon::rt
