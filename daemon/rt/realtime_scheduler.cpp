#include "daemon/rt/realtime_scheduler.hpp"

#include <time.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <utility>

#include "core/util/check.hpp"
#include "daemon/rt/wake.hpp"

namespace hoop::daemon::rt {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

void sleep_until(std::int64_t ns) {
  timespec until{};
  until.tv_sec = static_cast<time_t>(ns / kNsPerS);
  until.tv_nsec = static_cast<long>(ns % kNsPerS);
  // TIMER_ABSTIME: a signal that interrupts the sleep does not move the deadline.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
  }
}

// The index of the first grid point epoch + k·period strictly after `t`.
std::int64_t first_grid_after(std::int64_t t, std::int64_t epoch, std::int64_t period) {
  if (t < epoch) return 0;
  return (t - epoch) / period + 1;
}

}  // namespace

RealtimeScheduler::RealtimeScheduler(const DaemonClock& clock, bool fifo_permitted)
    : clock_(clock), fifo_permitted_(fifo_permitted) {}

RealtimeScheduler::~RealtimeScheduler() {
  stop();
}

void RealtimeScheduler::add(Task& task, ThreadPolicy policy) {
  HOOP_CHECK(!started_, "task " << task.name() << " added after start()");
  const double p = task.period();
  HOOP_CHECK(std::isfinite(p) && p > 0.0, "task " << task.name() << " has period " << p);
  const std::int64_t period_ns = std::llround(p * 1e9);
  HOOP_CHECK(period_ns > 0, "task " << task.name() << " has period " << p << " s, under 1 ns");
  auto entry = std::make_unique<Entry>();
  entry->task = &task;
  entry->policy = policy;
  entry->period_ns = period_ns;
  if (const auto* word = task.wake_word()) entry->wake_seen = word->load(std::memory_order_acquire);
  TaskStatsSummary initial;
  std::strncpy(initial.name, task.name(), sizeof initial.name - 1);
  initial.period_s = p;
  entry->stats.store(initial);
  entries_.push_back(std::move(entry));
}

Result<std::vector<std::string>> RealtimeScheduler::start() {
  HOOP_CHECK(!started_, "start() twice");
  // Every policy first, so that a bad one leaves nothing running.
  for (const auto& entry : entries_) {
    if (auto checked = check_policy(entry->policy); !checked) {
      return Error{"task " + std::string(entry->task->name()) + ": " + checked.error().message};
    }
  }
  started_ = true;
  std::vector<std::string> warnings;
  for (const auto& entry : entries_) {
    Entry* e = entry.get();
    auto started =
        start_thread(e->task->name(), e->policy, fifo_permitted_, [this, e] { loop(*e); });
    if (!started) {
      stop();
      return started.error();
    }
    if (!started->warning.empty()) warnings.push_back(started->warning);
    threads_.push_back(std::move(started).value().thread);
  }
  return warnings;
}

void RealtimeScheduler::stop() {
  stopping_.store(true, std::memory_order_relaxed);
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

TaskStatsSummary RealtimeScheduler::stats(std::size_t i) const {
  HOOP_CHECK(i < entries_.size(), "task " << i << " of " << entries_.size());
  return entries_[i]->stats.load();
}

void RealtimeScheduler::loop(Entry& entry) {
  const std::int64_t epoch = clock_.epoch_ns();
  const std::int64_t period = entry.period_ns;
  const std::atomic<std::uint32_t>* word = entry.task->wake_word();
  // This thread's alone; only the summaries leave it.
  Histogram run;
  Histogram wake;
  Histogram interval;
  TaskStatsSummary summary = entry.stats.load();
  std::int64_t previous_start = 0;
  std::uint32_t seen = entry.wake_seen;

  // Grid points epoch + k·period; a wake-up by the task's word restarts the grid at that run.
  std::int64_t target = epoch + first_grid_after(monotonic_ns(), epoch, period) * period;
  for (;;) {
    bool woken = false;
    if (word) {
      woken = wait_for_wake(*word, seen, target);
    } else {
      sleep_until(target);
    }
    if (stopping_.load(std::memory_order_relaxed)) break;

    const std::int64_t start = monotonic_ns();
    if (word) seen = word->load(std::memory_order_acquire);
    entry.task->run(clock_.seconds(start));
    const std::int64_t end = monotonic_ns();

    // A wake-up by the word had no intended time: only the timer's are late or not.
    if (woken) {
      ++summary.woken;
    } else {
      wake.record(start - target);
    }
    if (summary.runs > 0) interval.record(start - previous_start);
    run.record(end - start);
    previous_start = start;
    ++summary.runs;

    std::int64_t next = (woken ? start : target) + period;
    if (next <= end) {
      const std::int64_t skipped = (end - next) / period + 1;
      summary.overruns += static_cast<std::uint64_t>(skipped);
      next += skipped * period;
    }
    target = next;

    summary.run = summarize(run);
    summary.wake = summarize(wake);
    summary.interval = summarize(interval);
    entry.stats.store(summary);
  }
}

}  // namespace hoop::daemon::rt
