// How well the real-time scheduler keeps time on this machine, on the system's clock: the
// interval between runs, the lateness of timer wake-ups, the latency of a wake word and of
// stop(). Reported, never asserted (tests/timing/report.hpp); the logic these figures come
// from is tested exactly, in virtual time, in tests/daemon/rt/.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "daemon/rt/realtime_scheduler.hpp"
#include "daemon/rt/rt_setup.hpp"
#include "daemon/rt/wake.hpp"
#include "tests/daemon/rt/recording_task.hpp"
#include "tests/timing/report.hpp"
#include "tests/wait_until.hpp"

namespace hoop::daemon::rt {
namespace {

using hoop::testing::report_timing;
using hoop::testing::wait_until;

bool fifo_permitted() {
  static const bool permitted =
      prepare_realtime({.lock_memory = false, .max_priority = 80}).value().fifo_permitted;
  return permitted;
}

void report(const std::string& what, const DurationSummary& d) {
  report_timing(what + ".p50", d.p50_us, "us");
  report_timing(what + ".p99", d.p99_us, "us");
  report_timing(what + ".max", d.max_us, "us");
}

TEST(SchedulerTiming, A100HzTaskAndA1kHzTaskFor300Runs) {
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, fifo_permitted());
  testing::RecordingTask control("control", 0.010, 300), radio("radio", 0.001, 3000);
  scheduler.add(control, {.priority = 60});
  scheduler.add(radio, {.priority = 50});
  ASSERT_TRUE(scheduler.start().ok());
  ASSERT_TRUE(wait_until([&] { return control.full() && radio.full(); }));
  scheduler.stop();
  for (std::size_t i = 0; i < 2; ++i) {
    const TaskStatsSummary s = scheduler.stats(i);
    const std::string name = std::string("scheduler.") + s.name;
    EXPECT_GT(s.runs, 0u);
    report(name + ".interval", s.interval);
    report(name + ".wake_late", s.wake);
    report(name + ".run", s.run);
    report_timing(name + ".overruns", static_cast<double>(s.overruns), "grid points");
  }
  report_timing("scheduler.fifo", fifo_permitted() ? 1.0 : 0.0, "(1 = SCHED_FIFO)");
}

// A task with a long period, woken by its word: how long from wake() to its run.
class WokenTask final : public Task {
 public:
  const char* name() const override { return "woken"; }
  double period() const override { return 60.0; }
  void run(double) override {
    ran_ns.store(monotonic_ns(), std::memory_order_release);
    runs.fetch_add(1, std::memory_order_release);
  }
  const std::atomic<std::uint32_t>* wake_word() const override { return &word; }
  mutable std::atomic<std::uint32_t> word{0};
  std::atomic<int> runs{0};
  std::atomic<std::int64_t> ran_ns{0};
};

TEST(SchedulerTiming, FromAWakeWordToTheRunAndFromStopToTheJoin) {
  WokenTask task;
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, fifo_permitted());
  scheduler.add(task, {.priority = 60});
  ASSERT_TRUE(scheduler.start().ok());
  Histogram latency;
  for (int i = 0; i < 200; ++i) {
    const std::int64_t sent = monotonic_ns();
    wake(task.word);
    ASSERT_TRUE(wait_until([&] { return task.runs.load() == i + 1; }));
    latency.record(task.ran_ns.load() - sent);
  }
  report("scheduler.wake_word_to_run", summarize(latency));
  // stop() is noticed at the next wake-up, which is 60 s away: a wake-up after asking.
  const auto before = std::chrono::steady_clock::now();
  std::atomic<bool> stopped{false};
  std::thread stopper([&] {
    scheduler.stop();
    stopped = true;
  });
  EXPECT_TRUE(wait_until([&] {
    wake(task.word);
    return stopped.load();
  }));
  stopper.join();
  report_timing(
      "scheduler.stop_to_join",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count(),
      "ms");
}

}  // namespace
}  // namespace hoop::daemon::rt
