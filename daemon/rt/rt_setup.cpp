#include "daemon/rt/rt_setup.hpp"

#include <linux/capability.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <thread>

#include "core/util/check.hpp"

namespace hoop::daemon::rt {
namespace {

// A finite memlock limit at least this large was raised on purpose, for a process like this.
constexpr rlim_t kMemlockEnough = rlim_t{1} << 30;

bool has_capability(int capability) {
  __user_cap_header_struct header{};
  header.version = _LINUX_CAPABILITY_VERSION_3;
  header.pid = 0;
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3] = {};
  if (syscall(SYS_capget, &header, data) != 0) return false;
  const auto word = static_cast<unsigned>(capability) / 32;
  const auto bit = std::uint32_t{1} << (static_cast<unsigned>(capability) % 32);
  return (data[word].effective & bit) != 0;
}

rlimit limit_of(int resource) {
  rlimit limit{};
  getrlimit(resource, &limit);
  return limit;
}

std::string limit_text(rlim_t value, bool bytes) {
  if (value == RLIM_INFINITY) return "unlimited";
  std::ostringstream out;
  if (bytes && value >= 1024 * 1024 && value % (1024 * 1024) == 0) {
    out << value / (1024 * 1024) << " MiB";
  } else if (bytes && value >= 1024 && value % 1024 == 0) {
    out << value / 1024 << " KiB";
  } else {
    out << value << (bytes ? " bytes" : "");
  }
  return out.str();
}

// The kernel's verdict, not a prediction from limits and capabilities: a cgroup without a
// real-time budget refuses SCHED_FIFO to root too. Asked on a short-lived thread of its own,
// so that asking leaves the caller's scheduling as it was.
int try_fifo(int priority) {
  int result = 0;
  std::thread probe([&] {
    sched_param param{};
    param.sched_priority = priority;
    result = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  });
  probe.join();
  return result;
}

std::string fifo_warning(int priority, int probe_error) {
  const rlim_t rtprio = limit_of(RLIMIT_RTPRIO).rlim_cur;
  const bool nice = has_capability(CAP_SYS_NICE);
  std::ostringstream out;
  out << "no SCHED_FIFO at priority " << priority << ": ";
  const bool limit_allows = rtprio == RLIM_INFINITY || rtprio >= static_cast<rlim_t>(priority);
  if (nice || limit_allows) {
    out << "the kernel refused it (" << std::strerror(probe_error) << ") although "
        << (nice ? "CAP_SYS_NICE is held" : "RLIMIT_RTPRIO is " + limit_text(rtprio, false))
        << "; tasks run under SCHED_OTHER. A cgroup without a real-time budget does this "
           "(cpu.rt_runtime_us under CONFIG_RT_GROUP_SCHED): run hoopd in the root cgroup or "
           "give its cgroup a budget";
  } else {
    out << "RLIMIT_RTPRIO is " << limit_text(rtprio, false)
        << " and CAP_SYS_NICE is not held; tasks run under SCHED_OTHER. Run under "
           "systemd/hoopd.service (LimitRTPRIO="
        << priority << ", AmbientCapabilities=CAP_SYS_NICE) or raise rtprio to at least "
        << priority << " in /etc/security/limits.d";
  }
  return out.str();
}

// mlockall(MCL_FUTURE) under a finite limit is worse than no lock: once the locked total
// reaches the limit, every later mmap fails, and with it malloc and thread creation.
bool memlock_permitted(std::string& warning) {
  const rlim_t memlock = limit_of(RLIMIT_MEMLOCK).rlim_cur;
  if (has_capability(CAP_IPC_LOCK) || memlock == RLIM_INFINITY || memlock >= kMemlockEnough) {
    return true;
  }
  warning = "memory not locked: RLIMIT_MEMLOCK is " + limit_text(memlock, true) +
            " and CAP_IPC_LOCK is not held; page faults can delay tasks. Run under "
            "systemd/hoopd.service (LimitMEMLOCK=infinity, or AmbientCapabilities=CAP_IPC_LOCK) "
            "or set memlock to unlimited in /etc/security/limits.d";
  return false;
}

}  // namespace

Result<RtReport> prepare_realtime(const RtRequest& request) {
  const int lowest = sched_get_priority_min(SCHED_FIFO);
  const int highest = sched_get_priority_max(SCHED_FIFO);
  HOOP_CHECK(request.max_priority >= lowest && request.max_priority <= highest,
             "max_priority " << request.max_priority << " is outside SCHED_FIFO's " << lowest
                             << ".." << highest);
  RtReport report;
  const int probe_error = try_fifo(request.max_priority);
  report.fifo_permitted = probe_error == 0;
  if (!report.fifo_permitted) {
    report.warnings.push_back(fifo_warning(request.max_priority, probe_error));
  }

  bool lock = false;
  if (request.lock_memory) {
    std::string warning;
    lock = memlock_permitted(warning);
    if (!lock) report.warnings.push_back(warning);
  }

  if (request.require_realtime && !report.warnings.empty()) {
    std::string message = "real-time rights required but missing:";
    for (const std::string& w : report.warnings) message += "\n  " + w;
    return Error{message};
  }

  if (lock) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      report.memory_locked = true;
    } else {
      const int error = errno;
      std::string warning = std::string("memory not locked: mlockall failed (") +
                            std::strerror(error) + ") with RLIMIT_MEMLOCK " +
                            limit_text(limit_of(RLIMIT_MEMLOCK).rlim_cur, true) +
                            "; page faults can delay tasks";
      if (request.require_realtime) {
        return Error{"real-time rights required but missing:\n  " + warning};
      }
      report.warnings.push_back(warning);
    }
  }
  return report;
}

}  // namespace hoop::daemon::rt
