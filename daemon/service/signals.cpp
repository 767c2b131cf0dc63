#include "daemon/service/signals.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <system_error>

namespace hoop::daemon {

namespace {

sigset_t watched_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGHUP);
  return set;
}

[[noreturn]] void throw_errno(int error, const char* what) {
  throw std::system_error(error, std::generic_category(), what);
}

}  // namespace

SignalWatcher::SignalWatcher() {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  if (sigaction(SIGPIPE, &ignore, nullptr) != 0) throw_errno(errno, "sigaction(SIGPIPE)");

  const sigset_t set = watched_signals();
  if (const int r = pthread_sigmask(SIG_BLOCK, &set, nullptr); r != 0) {
    throw_errno(r, "pthread_sigmask");
  }
  // CLOEXEC: a helper the daemon might exec must not inherit the daemon's signal queue.
  fd_ = signalfd(-1, &set, SFD_CLOEXEC | SFD_NONBLOCK);
  if (fd_ < 0) throw_errno(errno, "signalfd");
}

SignalWatcher::~SignalWatcher() {
  if (fd_ >= 0) close(fd_);
}

std::optional<int> SignalWatcher::wait(double timeout_s) {
  using Clock = std::chrono::steady_clock;
  const bool forever = std::isinf(timeout_s) && timeout_s > 0.0;
  const double limit_s = std::isfinite(timeout_s) && timeout_s > 0.0 ? timeout_s : 0.0;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(forever ? 0.0 : limit_s));
  for (;;) {
    signalfd_siginfo info{};
    const ssize_t n = read(fd_, &info, sizeof info);
    if (n == static_cast<ssize_t>(sizeof info)) return static_cast<int>(info.ssi_signo);
    if (n < 0 && errno != EAGAIN && errno != EINTR) throw_errno(errno, "read(signalfd)");

    timespec ts{};
    const timespec* limit = nullptr;
    if (!forever) {
      const auto left = deadline - Clock::now();
      if (left <= Clock::duration::zero()) return std::nullopt;
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
      ts.tv_sec = static_cast<time_t>(ns / 1000000000);
      ts.tv_nsec = static_cast<long>(ns % 1000000000);
      limit = &ts;
    }
    pollfd p{fd_, POLLIN, 0};
    // EINTR (some other signal's handler ran) only means: look again, with the time left.
    if (ppoll(&p, 1, limit, nullptr) < 0 && errno != EINTR) throw_errno(errno, "ppoll");
  }
}

}  // namespace hoop::daemon
