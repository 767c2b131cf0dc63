// The real-time scheduler's logic in virtual time (tests/daemon/rt/virtual_time.hpp): the
// grid, overruns and skips, wake-ups and stop, exactly and whatever the machine's load. Its
// threads (names, policies, CPUs, refused policies) on the system's clock, asserting nothing
// about time. How well it keeps time on this machine is measured, not asserted, under the
// `timing` label (tests/timing/scheduler_timing_test.cpp).

#include "daemon/rt/realtime_scheduler.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "daemon/rt/rt_setup.hpp"
#include "daemon/rt/wake.hpp"
#include "tests/daemon/rt/recording_task.hpp"
#include "tests/daemon/rt/virtual_time.hpp"
#include "tests/wait_until.hpp"

namespace hoop::daemon::rt {
namespace {

using hoop::testing::wait_until;
using ::testing::HasSubstr;
using testing::RecordingTask;
using testing::VirtualTime;

// As the daemon does it: real-time where the process may, ordinary otherwise. The assertions
// hold either way.
bool fifo_permitted() {
  static const bool permitted =
      prepare_realtime({.lock_memory = false, .max_priority = 80}).value().fifo_permitted;
  return permitted;
}

// Runs `task` alone on a scheduler in free-running virtual time until it has recorded all it
// can, then stops. The statistics are those at the stop (the task may have run on unrecorded).
TaskStatsSummary run_until_full(RecordingTask& task, const VirtualTime& time) {
  const DaemonClock clock(time);
  RealtimeScheduler scheduler(clock, false);
  scheduler.add(task);
  EXPECT_TRUE(scheduler.start().ok());
  EXPECT_TRUE(wait_until([&] { return task.full(); }));
  scheduler.stop();
  return scheduler.stats(0);
}

TEST(RealtimeScheduler, RunsAtEveryGridPointOfTheDaemonClock) {
  VirtualTime time;
  RecordingTask task("grid", 0.010, 50);
  const TaskStatsSummary s = run_until_full(task, time);
  ASSERT_EQ(task.nows().size(), 50u);
  // The epoch is when the clock was made; the first grid point after it is one period later.
  for (std::size_t k = 0; k < task.nows().size(); ++k) {
    EXPECT_NEAR(task.nows()[k], 0.010 * static_cast<double>(k + 1), 1e-12) << "run " << k;
  }
  EXPECT_GE(s.runs, 50u);
  EXPECT_EQ(s.overruns, 0u);
  EXPECT_EQ(s.woken, 0u);
  EXPECT_EQ(s.wake.max_us, 0.0) << "every run started at its grid point";
  EXPECT_EQ(s.interval.min_us, 10'000.0);
  EXPECT_EQ(s.interval.max_us, 10'000.0);
  EXPECT_STREQ(s.name, "grid");
  EXPECT_EQ(s.period_s, 0.010);
}

TEST(RealtimeScheduler, AnOverrunSkipsAheadAndCountsTheSkippedGridPoints) {
  VirtualTime time;
  RecordingTask task("stall", 0.010, 10);
  task.stall(5, time, 35'000'000);  // 3.5 periods: the next three grid points pass in the run
  const TaskStatsSummary s = run_until_full(task, time);
  const std::vector<double>& nows = task.nows();
  ASSERT_EQ(nows.size(), 10u);
  EXPECT_EQ(s.overruns, 3u);
  EXPECT_EQ(s.run.max_us, 35'000.0);
  // The stalled run started at grid point 5; the next at grid point 9, not at once.
  EXPECT_NEAR(nows[4], 0.050, 1e-12);
  EXPECT_NEAR(nows[5], 0.090, 1e-12);
  // No catch-up burst after it: the following runs keep the period and the grid.
  EXPECT_NEAR(nows[6], 0.100, 1e-12);
  EXPECT_NEAR(nows[7], 0.110, 1e-12);
  EXPECT_EQ(s.wake.max_us, 0.0);
}

TEST(RealtimeScheduler, ARunThatEndsBeforeTheNextGridPointSkipsNothing) {
  VirtualTime time;
  RecordingTask task("busy", 0.010, 8);
  task.stall(3, time, 9'999'999);  // 1 ns short of the next grid point
  const TaskStatsSummary s = run_until_full(task, time);
  EXPECT_EQ(s.overruns, 0u);
  EXPECT_NEAR(task.nows()[3], 0.040, 1e-12);
}

TEST(RealtimeScheduler, ARunThatEndsExactlyOnTheNextGridPointSkipsIt) {
  VirtualTime time;
  RecordingTask task("late", 0.010, 8);
  task.stall(3, time, 10'000'000);  // ends on grid point 4: it is gone, not run late
  const TaskStatsSummary s = run_until_full(task, time);
  EXPECT_EQ(s.overruns, 1u);
  EXPECT_NEAR(task.nows()[3], 0.050, 1e-12);
}

// A task with a long period that is woken by its word.
class WokenTask final : public Task {
 public:
  const char* name() const override { return "woken"; }
  double period() const override { return 10.0; }
  void run(double now) override {
    if (count_.load() < kRuns) nows_[static_cast<std::size_t>(count_.load())] = now;
    count_.fetch_add(1);
  }
  const std::atomic<std::uint32_t>* wake_word() const override { return &word; }
  int runs() const { return count_.load(); }
  double now(int i) const { return nows_[static_cast<std::size_t>(i)]; }
  mutable std::atomic<std::uint32_t> word{0};

 private:
  static constexpr int kRuns = 16;
  std::array<double, kRuns> nows_{};
  std::atomic<int> count_{0};
};

TEST(RealtimeScheduler, AWakeWordRunsTheTaskAtOnceAndRestartsItsGrid) {
  VirtualTime time;
  time.hold();  // the clock moves only when this test says
  WokenTask task;
  const DaemonClock clock(time);
  RealtimeScheduler scheduler(clock, false);
  scheduler.add(task);
  ASSERT_TRUE(scheduler.start());
  // Its first grid point is 10 s away: each run before it is a wake-up, at the time it came.
  for (int i = 0; i < 3; ++i) {
    time.advance(1'000'000'000);  // 1 s
    wake(task.word);
    ASSERT_TRUE(wait_until([&] { return task.runs() == i + 1; })) << "wake-up " << i;
    EXPECT_DOUBLE_EQ(task.now(i), 1.0 + i);
  }
  // The last wake-up was at 3 s: the timer's next run is one period after it, at 13 s, not at
  // the old grid point 10 s.
  time.advance_to(clock.to_ns(12.5));
  wake(task.word);  // a fourth wake-up at 12.5 s moves it again, to 22.5 s
  ASSERT_TRUE(wait_until([&] { return task.runs() == 4; }));
  time.advance_to(clock.to_ns(22.5));
  ASSERT_TRUE(wait_until([&] { return task.runs() == 5; }));
  EXPECT_DOUBLE_EQ(task.now(3), 12.5);
  EXPECT_DOUBLE_EQ(task.now(4), 22.5);
  // The scheduler counts a run after its body returns: wait for the count, not only the run.
  ASSERT_TRUE(wait_until([&] { return scheduler.stats(0).runs == 5; }));
  const TaskStatsSummary stats = scheduler.stats(0);
  EXPECT_EQ(stats.runs, 5u);
  EXPECT_EQ(stats.woken, 4u);
  EXPECT_EQ(stats.overruns, 0u);
  EXPECT_EQ(stats.wake.max_us, 0.0) << "the one timer run was on time";
  // stop() is noticed at the task's next wake-up: let the clock run free so that it comes.
  time.run_free();
  scheduler.stop();
  EXPECT_FALSE(scheduler.running());
}

TEST(RealtimeScheduler, StopEndsEveryThreadAndNothingRunsAfterIt) {
  VirtualTime time;
  RecordingTask a("a", 0.001, 100'000), b("b", 0.003, 100'000);
  const DaemonClock clock(time);
  RealtimeScheduler scheduler(clock, false);
  scheduler.add(a);
  scheduler.add(b);
  ASSERT_TRUE(scheduler.start());
  EXPECT_TRUE(scheduler.running());
  ASSERT_TRUE(wait_until([&] { return a.runs() > 10 && b.runs() > 10; }));
  scheduler.stop();
  EXPECT_FALSE(scheduler.running());
  const std::size_t after_a = a.runs(), after_b = b.runs();
  time.advance(1'000'000'000);
  EXPECT_EQ(a.runs(), after_a);
  EXPECT_EQ(b.runs(), after_b);
  EXPECT_EQ(scheduler.stats(0).runs, after_a);
  scheduler.stop();  // again: nothing to do
}

TEST(RealtimeScheduler, PinsEachThreadToItsCpu) {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
  int first = -1, last = -1;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &allowed)) continue;
    if (first < 0) first = cpu;
    last = cpu;
  }
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, fifo_permitted());
  RecordingTask a("pin_first", 0.002, 20);
  RecordingTask b("pin_last", 0.002, 20);
  scheduler.add(a, {.cpu = first});
  scheduler.add(b, {.cpu = last});
  ASSERT_TRUE(scheduler.start().ok());
  ASSERT_TRUE(wait_until([&] { return a.full() && b.full(); }));
  scheduler.stop();
  EXPECT_EQ(std::count(a.cpus().begin(), a.cpus().end(), first), std::ssize(a.cpus()));
  EXPECT_EQ(std::count(b.cpus().begin(), b.cpus().end(), last), std::ssize(b.cpus()));
}

TEST(RealtimeScheduler, AnInvalidCpuIsAnErrorNamingItAndNothingRuns) {
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, fifo_permitted());
  RecordingTask good("good", 0.001);
  RecordingTask pinned("pinned", 0.001);
  scheduler.add(good);
  scheduler.add(pinned, {.cpu = 4096});
  auto started = scheduler.start();
  ASSERT_FALSE(started.ok());
  EXPECT_THAT(started.error().message, HasSubstr("task pinned"));
  EXPECT_THAT(started.error().message, HasSubstr("CPU 4096"));
  // Every policy is checked before any thread starts: none ran, none is left running.
  EXPECT_FALSE(scheduler.running());
  EXPECT_EQ(good.runs(), 0u);
}

TEST(RealtimeScheduler, APeriodThatIsNotPositiveIsRejectedNamingTaskAndPeriod) {
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, false);
  for (double period : {0.0, -0.01, std::nan("")}) {
    RecordingTask task("broken", period);
    try {
      scheduler.add(task);
      ADD_FAILURE() << "period " << period << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("task broken has period"));
    }
  }
  EXPECT_EQ(scheduler.size(), 0u);
}

TEST(RealtimeScheduler, NamesThreadsAfterTasksAndFollowsThePolicyWherePermitted) {
  const DaemonClock clock;
  RecordingTask control("position_control_100hz", 0.002, 4);
  RecordingTask other("other_task", 0.002, 4);
  {
    RealtimeScheduler scheduler(clock, fifo_permitted());
    scheduler.add(control, {.priority = 70});
    scheduler.add(other, {.priority = 0});
    auto started = scheduler.start();
    ASSERT_TRUE(started.ok()) << started.error().message;
    EXPECT_TRUE(started->empty());
    ASSERT_TRUE(wait_until([&] { return control.full() && other.full(); }));
    EXPECT_STREQ(scheduler.stats(0).name, "position_contro");
  }  // the destructor stops
  EXPECT_STREQ(control.thread_name(), "position_contro");
  EXPECT_EQ(control.policy(), fifo_permitted() ? SCHED_FIFO : SCHED_OTHER);
  EXPECT_EQ(control.priority(), fifo_permitted() ? 70 : 0);
  EXPECT_EQ(other.policy(), SCHED_OTHER);

  // Not permitted: ordinary scheduling whatever the policy says, and no warning about it.
  RecordingTask unprivileged("unprivileged", 0.002, 4);
  RealtimeScheduler scheduler(clock, false);
  scheduler.add(unprivileged, {.priority = 70});
  auto started = scheduler.start();
  ASSERT_TRUE(started.ok());
  EXPECT_TRUE(started->empty());
  ASSERT_TRUE(wait_until([&] { return unprivileged.full(); }));
  scheduler.stop();
  EXPECT_EQ(unprivileged.policy(), SCHED_OTHER);
}

// A body that lets an exception out would end the process (std::terminate) on a real-time
// thread, mid-flight. The scheduler catches it, counts it, tells the task's sink, and runs the
// task again at its next grid point.
class ThrowingTask final : public Task {
 public:
  const char* name() const override { return "thrower"; }
  double period() const override { return 0.010; }
  void run(double) override {
    const int n = runs_.fetch_add(1, std::memory_order_relaxed) + 1;
    if (n == 2) throw std::runtime_error("run 2 failed");
    if (n == 3) throw 42;  // not a std::exception
  }
  int runs() const { return runs_.load(std::memory_order_relaxed); }

 private:
  std::atomic<int> runs_{0};
};

struct HeardExceptions final : ExceptionSink {
  void on_exception(const char* task, double now, const char* what,
                    bool stopped) noexcept override {
    if (count.load() < 2) {
      tasks[count.load()] = task;
      texts[count.load()] = what;
      times[count.load()] = now;
    }
    stopped_any = stopped_any || stopped;
    count.fetch_add(1);
  }
  std::atomic<int> count{0};
  std::string tasks[2], texts[2];
  double times[2] = {};
  bool stopped_any = false;
};

TEST(RealtimeScheduler, AnExceptionThatLeavesABodyIsCaughtCountedAndReported) {
  VirtualTime time;
  const DaemonClock clock(time);
  ThrowingTask task;
  HeardExceptions heard;
  RealtimeScheduler scheduler(clock, false);
  scheduler.add(task, {}, &heard);
  ASSERT_TRUE(scheduler.start().ok());
  ASSERT_TRUE(wait_until([&] { return task.runs() >= 10; })) << "the task runs on";
  scheduler.stop();
  EXPECT_EQ(scheduler.stats(0).exceptions, 2u);
  ASSERT_EQ(heard.count.load(), 2);
  EXPECT_EQ(heard.tasks[0], "thrower");
  EXPECT_EQ(heard.texts[0], "run 2 failed");
  EXPECT_NEAR(heard.times[0], 0.020, 1e-9) << "the run's own time";
  EXPECT_EQ(heard.texts[1], "an exception that is not a std::exception");
  EXPECT_FALSE(heard.stopped_any);
}

}  // namespace
}  // namespace hoop::daemon::rt
