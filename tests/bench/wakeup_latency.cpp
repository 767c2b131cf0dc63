// Wake-up latency of a periodic task on the real-time scheduler, measured the way cyclictest
// measures its own (tools/dev latency runs both at once): a task at a fixed interval and
// SCHED_FIFO priority, each wake-up's lateness against its absolute deadline. A soak, not a
// Google Benchmark: the figure of merit is the tail over a long run, not a mean of repeats.
//
// Prints one line of key=value pairs on stdout; warnings (missing real-time rights) go to
// stderr.

#include <chrono>
#include <cstdio>
#include <thread>

#include <CLI/CLI.hpp>

#include "daemon/rt/clock.hpp"
#include "daemon/rt/realtime_scheduler.hpp"
#include "daemon/rt/rt_setup.hpp"
#include "daemon/rt/task.hpp"

namespace {

// Nothing to compute: what is measured is the scheduler's wake-up alone, as cyclictest's
// loop does nothing but take the time.
class IdleTask : public hoop::daemon::Task {
 public:
  explicit IdleTask(double period) : period_(period) {}
  const char* name() const override { return "latency_probe"; }
  double period() const override { return period_; }
  void run(double) override {}

 private:
  double period_;
};

}  // namespace

int main(int argc, char** argv) {
  namespace rt = hoop::daemon::rt;
  double seconds = 60.0;
  int priority = 80;
  int interval_us = 10'000;
  CLI::App app{"Wake-up latency of a periodic task on hoopd's real-time scheduler"};
  app.add_option("--seconds", seconds, "how long to run")->check(CLI::PositiveNumber);
  app.add_option("--priority", priority, "SCHED_FIFO priority (0: SCHED_OTHER)")
      ->check(CLI::Range(0, 99));
  app.add_option("--interval-us", interval_us, "the task's period in microseconds")
      ->check(CLI::Range(100, 10'000'000));
  CLI11_PARSE(app, argc, argv);

  const auto rights =
      rt::prepare_realtime({.lock_memory = true, .max_priority = priority > 0 ? priority : 1});
  if (!rights) {
    std::fprintf(stderr, "wakeup_latency: %s\n", rights.error().message.c_str());
    return 1;
  }
  for (const auto& w : rights->warnings) std::fprintf(stderr, "wakeup_latency: %s\n", w.c_str());

  const rt::DaemonClock clock;
  IdleTask task(interval_us * 1e-6);
  rt::RealtimeScheduler scheduler(clock, rights->fifo_permitted);
  scheduler.add(task, {.priority = priority});
  const auto started = scheduler.start();
  if (!started) {
    std::fprintf(stderr, "wakeup_latency: %s\n", started.error().message.c_str());
    return 1;
  }
  for (const auto& w : *started) std::fprintf(stderr, "wakeup_latency: %s\n", w.c_str());
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  scheduler.stop();

  const rt::TaskStatsSummary s = scheduler.stats(0);
  std::printf(
      "wakeup_latency seconds=%g interval_us=%d priority=%d fifo=%d memory_locked=%d runs=%llu "
      "overruns=%llu p50_us=%.1f p99_us=%.1f max_us=%.1f\n",
      seconds, interval_us, priority,
      rights->fifo_permitted && priority > 0 && started->empty() ? 1 : 0,
      rights->memory_locked ? 1 : 0, static_cast<unsigned long long>(s.runs),
      static_cast<unsigned long long>(s.overruns), s.wake.p50_us, s.wake.p99_us, s.wake.max_us);
  return 0;
}
