#pragma once
// Waking a task's thread before its next grid point (daemon/task.hpp, Task::wake_word): the
// producer bumps a word and wakes the futex on it; the task's thread waits on the word with
// its deadline. One system call each side, no lock, no allocation; a bump between the
// waiter's read and its wait is not lost (the kernel compares the word before sleeping).

#include <atomic>
#include <cstdint>

namespace hoop::daemon::rt {

// Any thread.
void wake(std::atomic<std::uint32_t>& word);

// Waits until `word` no longer holds `seen` (true) or until the absolute CLOCK_MONOTONIC time
// `deadline_ns` (false).
bool wait_for_wake(const std::atomic<std::uint32_t>& word, std::uint32_t seen,
                   std::int64_t deadline_ns);

}  // namespace hoop::daemon::rt
