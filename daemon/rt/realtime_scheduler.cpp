#include "daemon/rt/realtime_scheduler.hpp"

#include <cmath>
#include <cstring>
#include <utility>

#include "core/util/check.hpp"
#include "daemon/rt/task_timing.hpp"

namespace hoop::daemon::rt {

RealtimeScheduler::RealtimeScheduler(const DaemonClock& clock, bool fifo_permitted)
    : clock_(clock), fifo_permitted_(fifo_permitted) {}

RealtimeScheduler::~RealtimeScheduler() {
  stop();
}

void RealtimeScheduler::add(Task& task, ThreadPolicy policy, ExceptionSink* sink) {
  HOOP_CHECK(!started_, "task " << task.name() << " added after start()");
  const double p = task.period();
  HOOP_CHECK(std::isfinite(p) && p > 0.0, "task " << task.name() << " has period " << p);
  const std::int64_t period_ns = std::llround(p * 1e9);
  HOOP_CHECK(period_ns > 0, "task " << task.name() << " has period " << p << " s, under 1 ns");
  auto entry = std::make_unique<Entry>();
  entry->task = &task;
  entry->policy = policy;
  entry->period_ns = period_ns;
  entry->sink = sink;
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
  const TimeSource& time = clock_.source();
  const std::atomic<std::uint32_t>* word = entry.task->wake_word();
  // This thread's alone; only the summaries leave it.
  TaskTimer timer(clock_.epoch_ns(), entry.period_ns, entry.stats.load());
  std::uint32_t seen = entry.wake_seen;
  std::uint64_t escaped = 0;

  std::int64_t target = timer.first_target(time.now_ns());
  for (;;) {
    bool woken = false;
    if (word) {
      woken = time.wait_for_wake(*word, seen, target);
    } else {
      time.sleep_until(target);
    }
    if (stopping_.load(std::memory_order_relaxed)) break;

    const std::int64_t start = time.now_ns();
    if (word) seen = word->load(std::memory_order_acquire);
    const double now = clock_.seconds(start);
    if (!run_guarded([&] { entry.task->run(now); }, entry.task->name(), now, entry.sink)) {
      ++escaped;  // caught rather than std::terminate; the task runs again at its next point
    }
    target = timer.after_run(target, start, time.now_ns(), woken);
    TaskStatsSummary summary = timer.summary();
    summary.exceptions = escaped;
    entry.stats.store(summary);
  }
}

}  // namespace hoop::daemon::rt
