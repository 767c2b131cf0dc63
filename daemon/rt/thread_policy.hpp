#pragma once
// How a daemon thread runs: its scheduling class and priority, and its CPU. The real-time
// scheduler's periodic threads and the daemon's blocking ones (mocap ingest on its socket,
// the control socket on poll) start through start_thread(), so the policy code exists once.

#include <functional>
#include <string>
#include <thread>

#include "core/util/result.hpp"

namespace hoop::daemon::rt {

struct ThreadPolicy {
  int priority = 0;  // SCHED_FIFO 1..99; 0 = SCHED_OTHER
  int cpu = -1;      // the one CPU to run on; -1 = any the process may use
};

// An Error naming the offending value for a priority outside 0..99 or a CPU this process may
// not run on (outside its affinity mask, or not there at all); true otherwise. The message
// says what is wrong, for the caller to say whose policy it is.
Result<bool> check_policy(const ThreadPolicy& policy);

struct StartedThread {
  std::thread thread;
  // Non-empty when SCHED_FIFO was asked for and permitted but the kernel refused it (e.g. a
  // priority above RLIMIT_RTPRIO): the thread runs under SCHED_OTHER. For the caller to log.
  std::string warning;
};

// Starts a thread named `name` (cut to the 15 characters Linux keeps) that takes `policy`,
// pre-faults its stack and then runs `body`. SCHED_FIFO only when `fifo_permitted` (from
// prepare_realtime) and policy.priority > 0; otherwise SCHED_OTHER, whatever the creator's
// class. Returns once the policy is in place, or an Error (and no thread) for a policy that
// check_policy() rejects or a CPU the kernel refuses.
Result<StartedThread> start_thread(const char* name, const ThreadPolicy& policy,
                                   bool fifo_permitted, std::function<void()> body);

}  // namespace hoop::daemon::rt
