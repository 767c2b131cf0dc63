#pragma once
// Runs a writer and readers against each other until they have demonstrably raced (the
// caller's `raced()` says when: e.g. each reader saw a thousand different values) and at
// least kHammerMin has passed, or kHammerMax has. Both matter: on two shared cores (and
// slower still under TSan) three threads run together only part of the time.

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace hoop::daemon::rt::testing {

inline constexpr std::chrono::milliseconds kHammerMin{300};
inline constexpr std::chrono::milliseconds kHammerMax{1800};

// `writer(stop)` and each `reader(stop, index)` loop until stop is set; then all are joined.
template <class Writer, class Reader, class Raced>
void hammer(Writer writer, Reader reader, int readers, Raced raced) {
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  for (int i = 0; i < readers; ++i) threads.emplace_back([&, i] { reader(stop, i); });
  threads.emplace_back([&] { writer(stop); });
  const auto start = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(kHammerMin);
  while (!raced() && std::chrono::steady_clock::now() - start < kHammerMax) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  stop.store(true);
  for (std::thread& t : threads) t.join();
}

}  // namespace hoop::daemon::rt::testing
