#include "daemon/rt/wake.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <climits>

#include "daemon/rt/clock.hpp"

namespace hoop::daemon::rt {

namespace {

static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t) &&
                  std::atomic<std::uint32_t>::is_always_lock_free,
              "the futex is the atomic's own word");

std::uint32_t* address(const std::atomic<std::uint32_t>& word) {
  // The kernel only reads the word; futex(2) takes a non-const pointer.
  return const_cast<std::uint32_t*>(reinterpret_cast<const std::uint32_t*>(&word));
}

}  // namespace

void wake(std::atomic<std::uint32_t>& word) {
  word.fetch_add(1, std::memory_order_release);
  syscall(SYS_futex, address(word), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr, nullptr, 0);
}

bool wait_for_wake(const std::atomic<std::uint32_t>& word, std::uint32_t seen,
                   std::int64_t deadline_ns) {
  timespec until{};
  until.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  until.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  for (;;) {
    if (word.load(std::memory_order_acquire) != seen) return true;
    if (monotonic_ns() >= deadline_ns) return false;
    // FUTEX_WAIT_BITSET takes an absolute CLOCK_MONOTONIC deadline (without
    // FUTEX_CLOCK_REALTIME), as clock_nanosleep(TIMER_ABSTIME) does.
    const long r = syscall(SYS_futex, address(word), FUTEX_WAIT_BITSET_PRIVATE, seen, &until,
                           nullptr, FUTEX_BITSET_MATCH_ANY);
    if (r != 0 && errno == ETIMEDOUT) return word.load(std::memory_order_acquire) != seen;
    // Woken, EAGAIN (the word had changed) or EINTR: look again.
  }
}

}  // namespace hoop::daemon::rt
