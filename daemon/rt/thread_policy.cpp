#include "daemon/rt/thread_policy.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstddef>
#include <cstring>
#include <future>
#include <sstream>
#include <utility>

namespace hoop::daemon::rt {
namespace {

// Deep enough for a control body's frames (Eigen temporaries included); touching it once
// means the first runs do not take the page faults.
constexpr std::size_t kPrefaultBytes = 256 * 1024;

[[gnu::noinline]] void prefault_stack() {
  [[maybe_unused]] volatile char block[kPrefaultBytes];  // volatile: the stores must happen
  for (std::size_t i = 0; i < kPrefaultBytes; i += 4096) block[i] = 0;
  block[kPrefaultBytes - 1] = 0;
}

std::string cpu_list(const cpu_set_t& set) {
  std::ostringstream out;
  const char* separator = "";
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &set)) continue;
    int last = cpu;
    while (last + 1 < CPU_SETSIZE && CPU_ISSET(last + 1, &set)) ++last;
    out << separator << cpu;
    if (last > cpu) out << "-" << last;
    separator = ",";
    cpu = last;
  }
  return out.str();
}

struct Outcome {
  std::string error;    // the thread gave up before its body
  std::string warning;  // it runs, not as asked
};

Outcome apply(const char* name, const ThreadPolicy& policy, bool fifo_permitted) {
  Outcome outcome;
  char short_name[16] = {};
  std::strncpy(short_name, name, sizeof short_name - 1);
  pthread_setname_np(pthread_self(), short_name);

  if (policy.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(policy.cpu), &set);
    if (const int e = pthread_setaffinity_np(pthread_self(), sizeof set, &set); e != 0) {
      outcome.error = std::string("thread ") + name + ": cannot pin to CPU " +
                      std::to_string(policy.cpu) + ": " + std::strerror(e);
      return outcome;
    }
  }

  const bool fifo = fifo_permitted && policy.priority > 0;
  sched_param param{};
  param.sched_priority = fifo ? policy.priority : 0;
  if (const int e = pthread_setschedparam(pthread_self(), fifo ? SCHED_FIFO : SCHED_OTHER, &param);
      e != 0 && fifo) {
    outcome.warning = std::string("thread ") + name + ": SCHED_FIFO priority " +
                      std::to_string(policy.priority) + " refused (" + std::strerror(e) +
                      "); it runs under SCHED_OTHER";
    // What the thread inherited from its creator may be a real-time class; drop it.
    param.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
  }
  prefault_stack();
  return outcome;
}

}  // namespace

Result<bool> check_policy(const ThreadPolicy& policy) {
  const int highest = sched_get_priority_max(SCHED_FIFO);
  if (policy.priority < 0 || policy.priority > highest) {
    return Error{"priority " + std::to_string(policy.priority) + " is outside 0 (SCHED_OTHER) .. " +
                 std::to_string(highest) + " (SCHED_FIFO)"};
  }
  if (policy.cpu < -1) {
    return Error{"CPU " + std::to_string(policy.cpu) + " is not a CPU (-1 means any)"};
  }
  if (policy.cpu >= 0) {
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    sched_getaffinity(0, sizeof allowed, &allowed);
    if (policy.cpu >= CPU_SETSIZE || !CPU_ISSET(static_cast<std::size_t>(policy.cpu), &allowed)) {
      return Error{"CPU " + std::to_string(policy.cpu) +
                   " is not one this process may run on (allowed: " + cpu_list(allowed) + ")"};
    }
  }
  return true;
}

Result<StartedThread> start_thread(const char* name, const ThreadPolicy& policy,
                                   bool fifo_permitted, std::function<void()> body) {
  if (auto checked = check_policy(policy); !checked) {
    return Error{std::string("thread ") + name + ": " + checked.error().message};
  }
  std::promise<Outcome> applied;
  std::future<Outcome> outcome = applied.get_future();
  // The promise moves into the thread: the creator's frame may be gone as soon as the value
  // arrives, while set_value() may still be finishing.
  std::thread thread([name = std::string(name), policy, fifo_permitted,
                      applied = std::move(applied), body = std::move(body)]() mutable {
    Outcome result = apply(name.c_str(), policy, fifo_permitted);
    const bool go = result.error.empty();
    applied.set_value(std::move(result));
    if (go) body();
  });
  Outcome result = outcome.get();
  if (!result.error.empty()) {
    thread.join();
    return Error{result.error};
  }
  return StartedThread{std::move(thread), std::move(result.warning)};
}

}  // namespace hoop::daemon::rt
