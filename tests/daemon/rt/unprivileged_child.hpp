#pragma once
// Runs a piece of a test in a forked child that holds no real-time rights: root (if the test
// runs as root) is dropped to nobody, which clears every capability, and the two limits are
// lowered (never raised: that needs CAP_SYS_RESOURCE, so each is capped at its hard limit;
// see hard_limit()). What the child writes to `out` comes back to the
// parent with its exit code, so the parent's assertions see the child's findings.

#include <grp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <string>

namespace hoop::daemon::rt::testing {

struct ChildResult {
  int exit_code = -1;  // minus the signal number when the child was killed
  std::string output;
};

inline rlim_t hard_limit(int resource) {
  rlimit limit{};
  getrlimit(resource, &limit);
  return limit.rlim_max;
}

template <class Body>  // int body(std::string& out)
ChildResult run_unprivileged(rlim_t rtprio, rlim_t memlock, Body body) {
  int fds[2];
  if (pipe(fds) != 0) return {-1, std::string("pipe: ") + std::strerror(errno)};
  const pid_t pid = fork();
  if (pid < 0) return {-1, std::string("fork: ") + std::strerror(errno)};
  if (pid == 0) {
    close(fds[0]);
    std::string out;
    int code = 0;
    rtprio = std::min(rtprio, hard_limit(RLIMIT_RTPRIO));
    memlock = std::min(memlock, hard_limit(RLIMIT_MEMLOCK));
    const rlimit rt{rtprio, rtprio};
    const rlimit lock{memlock, memlock};
    constexpr uid_t kNobody = 65534;
    if (setrlimit(RLIMIT_RTPRIO, &rt) != 0 || setrlimit(RLIMIT_MEMLOCK, &lock) != 0) {
      out = std::string("setrlimit: ") + std::strerror(errno);
      code = 100;
    } else if (geteuid() == 0 &&
               (setgroups(0, nullptr) != 0 || setresgid(kNobody, kNobody, kNobody) != 0 ||
                setresuid(kNobody, kNobody, kNobody) != 0)) {
      out = std::string("dropping root: ") + std::strerror(errno);
      code = 101;
    } else {
      try {
        code = body(out);
      } catch (const std::exception& e) {
        out += std::string("exception: ") + e.what();
        code = 102;
      }
    }
    for (std::size_t done = 0; done < out.size();) {
      const ssize_t n = write(fds[1], out.data() + done, out.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(code);
  }
  close(fds[1]);
  ChildResult result;
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) {
    result.output.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  return result;
}

}  // namespace hoop::daemon::rt::testing
