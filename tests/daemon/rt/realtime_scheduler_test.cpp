#include "daemon/rt/realtime_scheduler.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "daemon/rt/rt_setup.hpp"

namespace hoop::daemon::rt {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

// As the daemon does it: real-time where the process may, ordinary otherwise. The assertions
// hold either way.
bool fifo_permitted() {
  static const bool permitted = prepare_realtime({.lock_memory = false}).value().fifo_permitted;
  return permitted;
}

// Records what each run saw, into storage reserved up front (a body must not allocate).
class RecordingTask : public Task {
 public:
  RecordingTask(const char* name, double period, std::size_t capacity = 4096)
      : name_(name), period_(period) {
    nows_.reserve(capacity);
    cpus_.reserve(capacity);
  }
  const char* name() const override { return name_; }
  double period() const override { return period_; }
  void run(double now) override {
    if (nows_.size() == nows_.capacity()) return;
    nows_.push_back(now);
    cpus_.push_back(sched_getcpu());
    if (nows_.size() == 1) {
      pthread_getname_np(pthread_self(), thread_name_, sizeof thread_name_);
      sched_param param{};
      pthread_getschedparam(pthread_self(), &policy_, &param);
      priority_ = param.sched_priority;
    }
    if (nows_.size() == stall_at_) std::this_thread::sleep_for(stall_);
  }

  // The run with this (1-based) number sleeps `how_long` inside the body.
  void stall(std::size_t at_run, std::chrono::microseconds how_long) {
    stall_at_ = at_run;
    stall_ = how_long;
  }
  const std::vector<double>& nows() const { return nows_; }
  const std::vector<int>& cpus() const { return cpus_; }
  const char* thread_name() const { return thread_name_; }
  int policy() const { return policy_; }
  int priority() const { return priority_; }

 private:
  const char* name_;
  double period_;
  std::vector<double> nows_;
  std::vector<int> cpus_;
  std::size_t stall_at_ = 0;
  std::chrono::microseconds stall_{0};
  char thread_name_[16] = {};
  int policy_ = -1;
  int priority_ = -1;
};

TEST(RealtimeScheduler, RunsEachTaskOnceForEveryGridPoint) {
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, fifo_permitted());
  RecordingTask fast("fast", 0.001);
  RecordingTask slow("slow", 0.010);
  scheduler.add(fast, {.priority = 60});
  scheduler.add(slow, {.priority = 50});
  EXPECT_EQ(scheduler.size(), 2u);

  const double begin = clock.now();
  auto started = scheduler.start();
  ASSERT_TRUE(started.ok()) << started.error().message;
  EXPECT_TRUE(started->empty());
  // Read the statistics while the tasks publish them: counts only grow.
  std::uint64_t last_runs = 0, went_backwards = 0;
  for (auto until = std::chrono::steady_clock::now() + 300ms;
       std::chrono::steady_clock::now() < until;) {
    const TaskStatsSummary s = scheduler.stats(0);
    went_backwards += s.runs < last_runs ? 1 : 0;
    last_runs = s.runs;
    std::this_thread::sleep_for(1ms);
  }
  scheduler.stop();
  const double end = clock.now();
  EXPECT_EQ(went_backwards, 0u);

  for (std::size_t i = 0; i < 2; ++i) {
    const RecordingTask& task = i == 0 ? fast : slow;
    const TaskStatsSummary s = scheduler.stats(i);
    const double period = task.period();
    SCOPED_TRACE(task.name());
    EXPECT_STREQ(s.name, task.name());
    EXPECT_EQ(s.period_s, period);
    ASSERT_EQ(s.runs, task.nows().size());
    const std::vector<double>& nows = task.nows();
    EXPECT_GE(nows.front(), begin);
    EXPECT_LT(nows.front() - begin, 0.25);  // thread start-up, on a loaded machine under TSan
    EXPECT_LE(nows.back(), end);
    // Every grid point from the first run to the last is either a run or a counted overrun
    // (the last run's overruns may reach a grid point beyond it).
    const double first_to_last = std::round((nows.back() - nows.front()) / period) + 1;
    EXPECT_GE(static_cast<double>(s.runs + s.overruns), first_to_last);
    EXPECT_LE(static_cast<double>(s.runs + s.overruns), first_to_last + 2);
    EXPECT_GE(static_cast<double>(s.runs), 0.7 * first_to_last);  // few skipped

    EXPECT_TRUE(std::adjacent_find(nows.begin(), nows.end(), std::greater_equal<>()) == nows.end())
        << "now went backwards or stood still";
    // Woken just after grid points k·period of the daemon's clock, not at a drifting phase.
    std::vector<double> phase;
    for (double now : nows) phase.push_back(now - period * std::floor(now / period));
    std::nth_element(phase.begin(), phase.begin() + phase.size() / 2, phase.end());
    EXPECT_LT(phase[phase.size() / 2], 0.25 * period);

    const double period_us = period * 1e6;
    EXPECT_NEAR(s.interval.p50_us, period_us, 0.2 * period_us);
    EXPECT_GE(s.wake.min_us, 0.0);
    EXPECT_LE(s.wake.min_us, s.wake.p50_us);
    EXPECT_LE(s.wake.p50_us, s.wake.p99_us);
    EXPECT_LE(s.wake.p99_us, s.wake.max_us);
    EXPECT_GT(s.run.max_us, 0.0);
    EXPECT_LT(s.run.p50_us, 0.1 * period_us);
  }
}

TEST(RealtimeScheduler, AnOverrunSkipsAheadAndCountsTheSkippedGridPoints) {
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, fifo_permitted());
  RecordingTask task("stall", 0.010);
  task.stall(5, 35ms);  // 3.5 periods: the next three grid points pass during the run
  scheduler.add(task, {.priority = 60});
  ASSERT_TRUE(scheduler.start().ok());
  for (auto until = std::chrono::steady_clock::now() + 2s;
       scheduler.stats(0).runs < 10 && std::chrono::steady_clock::now() < until;) {
    std::this_thread::sleep_for(5ms);
  }
  scheduler.stop();
  const TaskStatsSummary s = scheduler.stats(0);
  const std::vector<double>& nows = task.nows();
  ASSERT_GE(nows.size(), 8u);
  EXPECT_EQ(s.overruns, 3u);
  EXPECT_GE(s.run.max_us, 35'000.0);
  // The stalled run started at grid point k; the next starts at k + 4, not at once.
  EXPECT_NEAR(nows[5] - nows[4], 0.040, 0.004);
  // No catch-up burst after it: the following runs keep the period.
  EXPECT_GE(nows[6] - nows[5], 0.005);
  EXPECT_GE(nows[7] - nows[6], 0.005);
}

TEST(RealtimeScheduler, StopReturnsWithinAboutOnePeriod) {
  const DaemonClock clock;
  RealtimeScheduler scheduler(clock, fifo_permitted());
  RecordingTask task("slowish", 0.050);
  scheduler.add(task);
  ASSERT_TRUE(scheduler.start().ok());
  EXPECT_TRUE(scheduler.running());
  std::this_thread::sleep_for(120ms);
  const auto before = std::chrono::steady_clock::now();
  scheduler.stop();
  const auto took = std::chrono::steady_clock::now() - before;
  EXPECT_LT(took, 50ms + 25ms);
  EXPECT_FALSE(scheduler.running());
  const std::size_t runs = task.nows().size();
  EXPECT_GE(runs, 2u);
  std::this_thread::sleep_for(60ms);
  EXPECT_EQ(task.nows().size(), runs);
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
  RecordingTask a("pin_first", 0.002);
  RecordingTask b("pin_last", 0.002);
  scheduler.add(a, {.cpu = first});
  scheduler.add(b, {.cpu = last});
  ASSERT_TRUE(scheduler.start().ok());
  std::this_thread::sleep_for(50ms);
  scheduler.stop();
  ASSERT_FALSE(a.cpus().empty());
  ASSERT_FALSE(b.cpus().empty());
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
  EXPECT_FALSE(scheduler.running());
  std::this_thread::sleep_for(5ms);
  EXPECT_TRUE(good.nows().empty());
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
  RecordingTask control("position_control_100hz", 0.002);
  RecordingTask other("other_task", 0.002);
  {
    RealtimeScheduler scheduler(clock, fifo_permitted());
    scheduler.add(control, {.priority = 70});
    scheduler.add(other, {.priority = 0});
    auto started = scheduler.start();
    ASSERT_TRUE(started.ok()) << started.error().message;
    EXPECT_TRUE(started->empty());
    std::this_thread::sleep_for(20ms);
    EXPECT_STREQ(scheduler.stats(0).name, "position_contro");
  }  // the destructor stops
  ASSERT_FALSE(control.nows().empty());
  EXPECT_STREQ(control.thread_name(), "position_contro");
  EXPECT_EQ(control.policy(), fifo_permitted() ? SCHED_FIFO : SCHED_OTHER);
  EXPECT_EQ(control.priority(), fifo_permitted() ? 70 : 0);
  EXPECT_EQ(other.policy(), SCHED_OTHER);

  // Not permitted: ordinary scheduling whatever the policy says, and no warning about it.
  RecordingTask unprivileged("unprivileged", 0.002);
  RealtimeScheduler scheduler(clock, false);
  scheduler.add(unprivileged, {.priority = 70});
  auto started = scheduler.start();
  ASSERT_TRUE(started.ok());
  EXPECT_TRUE(started->empty());
  std::this_thread::sleep_for(20ms);
  scheduler.stop();
  ASSERT_FALSE(unprivileged.nows().empty());
  EXPECT_EQ(unprivileged.policy(), SCHED_OTHER);
}

}  // namespace
}  // namespace hoop::daemon::rt
