// Waking a task before its grid point: the futex word (daemon/rt/wake.hpp) and the real-time
// scheduler's use of it (Task::wake_word).

#include "daemon/rt/wake.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "daemon/rt/clock.hpp"
#include "daemon/rt/realtime_scheduler.hpp"

namespace hoop::daemon::rt {
namespace {

using namespace std::chrono_literals;

TEST(Wake, WaitReturnsAtTheDeadlineWhenNothingChanges) {
  std::atomic<std::uint32_t> word{7};
  const std::int64_t start = monotonic_ns();
  EXPECT_FALSE(wait_for_wake(word, 7, start + 20'000'000));
  const std::int64_t waited = monotonic_ns() - start;
  EXPECT_GE(waited, 20'000'000);
  EXPECT_LT(waited, 2'000'000'000) << "returned at the deadline, not never";
}

TEST(Wake, AChangeBeforeTheWaitIsNotLost) {
  std::atomic<std::uint32_t> word{0};
  const std::uint32_t seen = word.load();
  wake(word);  // between the waiter's read and its wait
  EXPECT_TRUE(wait_for_wake(word, seen, monotonic_ns() + 5'000'000'000));
}

TEST(Wake, AnotherThreadWakesTheWaiterLongBeforeItsDeadline) {
  std::atomic<std::uint32_t> word{0};
  std::int64_t woke = 0;
  std::thread waiter([&] {
    EXPECT_TRUE(wait_for_wake(word, 0, monotonic_ns() + 10'000'000'000));
    woke = monotonic_ns();
  });
  std::this_thread::sleep_for(20ms);
  const std::int64_t sent = monotonic_ns();
  wake(word);
  waiter.join();
  EXPECT_GE(woke, sent);
  EXPECT_LT(woke - sent, 2'000'000'000) << "woken, not timed out after 10 s";
}

// A task with a long period that is woken by its word.
class WokenTask final : public Task {
 public:
  const char* name() const override { return "woken"; }
  double period() const override { return 10.0; }
  void run(double) override { runs.fetch_add(1); }
  const std::atomic<std::uint32_t>* wake_word() const override { return &word; }
  mutable std::atomic<std::uint32_t> word{0};
  std::atomic<int> runs{0};
};

TEST(RealtimeScheduler, AWakeWordRunsTheTaskAtOnceAndRestartsItsPeriod) {
  WokenTask task;
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, false);
  scheduler.add(task);
  ASSERT_TRUE(scheduler.start());
  // Its first grid point is 10 s away: every run before it is a wake-up.
  for (int i = 0; i < 5; ++i) {
    const int before = task.runs.load();
    wake(task.word);
    for (int j = 0; j < 2000 && task.runs.load() == before; ++j) std::this_thread::sleep_for(1ms);
    EXPECT_EQ(task.runs.load(), before + 1) << "wake-up " << i;
  }
  const TaskStatsSummary stats = scheduler.stats(0);
  EXPECT_EQ(stats.runs, 5u);
  EXPECT_EQ(stats.woken, 5u);
  EXPECT_EQ(stats.overruns, 0u);
  EXPECT_EQ(stats.wake.max_us, 0.0) << "no timer wake-up to be late";
  // stop() is noticed at the task's next wake-up, which would be 10 s away: wake it once
  // more after asking, so that the test ends now.
  std::thread stopper([&] { scheduler.stop(); });
  std::this_thread::sleep_for(10ms);
  wake(task.word);
  stopper.join();
}

}  // namespace
}  // namespace hoop::daemon::rt
