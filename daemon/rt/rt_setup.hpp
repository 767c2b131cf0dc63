#pragma once
// The process's real-time rights, found out once at start-up: whether its threads may run
// under SCHED_FIFO, and whether its memory can be locked against page faults. A missing right
// is not fatal unless asked: the daemon then runs with ordinary scheduling, and says so.

#include <string>
#include <vector>

#include "core/util/result.hpp"

namespace hoop::daemon::rt {

// The config's (scheduler.lock_memory, scheduler.require_realtime, and the highest of the
// tasks' scheduler.*.priority), none of its own: the flags read false until the session sets
// them, and a most of 0 is refused.
struct RtRequest {
  bool lock_memory = false;       // mlockall(MCL_CURRENT | MCL_FUTURE) when permitted
  bool require_realtime = false;  // a missing right is an error, not a warning
  int max_priority = 0;           // the highest SCHED_FIFO priority a thread will ask for
};

struct RtReport {
  bool fifo_permitted = false;  // threads may take SCHED_FIFO up to max_priority
  bool memory_locked = false;
  // One per missing right: which right, the current limit, and how to grant it. For the
  // caller to log; nothing here prints.
  std::vector<std::string> warnings;
};

// An Error (listing every missing right) only with require_realtime. Throws
// std::invalid_argument for a max_priority outside SCHED_FIFO's 1..99.
Result<RtReport> prepare_realtime(const RtRequest& request);

}  // namespace hoop::daemon::rt
