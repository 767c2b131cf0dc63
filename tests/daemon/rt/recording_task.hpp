#pragma once
// A scheduler task for tests that records what each run saw (its time, CPU, thread name and
// policy) into storage reserved up front, since a body must not allocate. Once full() it
// records nothing more, so a test may read what it recorded while the task goes on running.

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "daemon/rt/task.hpp"
#include "tests/daemon/rt/virtual_time.hpp"

namespace hoop::daemon::rt::testing {

class RecordingTask : public Task {
 public:
  RecordingTask(const char* name, double period, std::size_t capacity = 4096)
      : name_(name), period_(period), capacity_(capacity) {
    nows_.reserve(capacity);
    cpus_.reserve(capacity);
  }
  const char* name() const override { return name_; }
  double period() const override { return period_; }
  void run(double now) override {
    runs_.fetch_add(1, std::memory_order_relaxed);
    const std::size_t n = recorded_.load(std::memory_order_relaxed);
    if (n == capacity_) return;
    nows_.push_back(now);
    cpus_.push_back(sched_getcpu());
    if (n == 0) {
      pthread_getname_np(pthread_self(), thread_name_, sizeof thread_name_);
      sched_param param{};
      pthread_getschedparam(pthread_self(), &policy_, &param);
      priority_ = param.sched_priority;
    }
    if (n + 1 == stall_at_ && stall_time_) stall_time_->advance(stall_ns_);
    recorded_.store(n + 1, std::memory_order_release);
  }

  // The run with this (1-based) number spends `ns` of virtual time inside the body.
  void stall(std::size_t at_run, const VirtualTime& time, std::int64_t ns) {
    stall_at_ = at_run;
    stall_time_ = &time;
    stall_ns_ = ns;
  }
  // Every run so far, recorded or not.
  std::size_t runs() const { return runs_.load(std::memory_order_relaxed); }
  bool full() const { return recorded_.load(std::memory_order_acquire) == capacity_; }
  // Read once full(), or once the scheduler has stopped.
  const std::vector<double>& nows() const { return nows_; }
  const std::vector<int>& cpus() const { return cpus_; }
  const char* thread_name() const { return thread_name_; }
  int policy() const { return policy_; }
  int priority() const { return priority_; }

 private:
  const char* name_;
  double period_;
  std::size_t capacity_;
  std::vector<double> nows_;
  std::vector<int> cpus_;
  std::atomic<std::size_t> runs_{0}, recorded_{0};
  std::size_t stall_at_ = 0;
  const VirtualTime* stall_time_ = nullptr;
  std::int64_t stall_ns_ = 0;
  char thread_name_[16] = {};
  int policy_ = -1;
  int priority_ = -1;
};

}  // namespace hoop::daemon::rt::testing
