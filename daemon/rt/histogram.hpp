#pragma once
// A histogram of durations in nanoseconds for the real-time statistics: fixed storage, no
// allocation, O(1) to record. Bins are log-spaced, 48 per decade from 100 ns to 10 s (each
// 4.9 % wide, relative to its lower edge), with one bin below and one above; min, max, count
// and mean are exact. A percentile is the upper edge of the bin where it falls, clamped to
// [min, max], so it is never below the true value and at most one bin width (and the 1 ns of
// rounding to whole nanoseconds) above it.

#include <array>
#include <cstddef>
#include <cstdint>

namespace hoop::daemon::rt {

class Histogram {
 public:
  static constexpr std::int64_t kLowestNs = 100;
  static constexpr std::int64_t kHighestNs = 10'000'000'000;
  static constexpr int kBinsPerDecade = 48;
  static constexpr int kDecades = 8;
  static constexpr std::size_t kRegularBins = kBinsPerDecade * kDecades;

  void record(std::int64_t ns);
  void clear() { *this = Histogram{}; }

  std::uint64_t count() const { return count_; }
  // Exact; 0 when nothing was recorded.
  std::int64_t min() const { return count_ == 0 ? 0 : min_; }
  std::int64_t max() const { return count_ == 0 ? 0 : max_; }
  double mean() const;
  // Nearest rank: the smallest recorded duration d (to bin resolution) with at least
  // ceil(q · count) of the durations at or below it. q in [0, 1]; 0 when empty.
  std::int64_t percentile(double q) const;

  // The bin layout, for tests and readers of the raw counts: bin 0 holds durations below
  // kLowestNs, bin i in 1..kRegularBins holds [lower_edge(i), lower_edge(i + 1)), the last
  // bin everything from kHighestNs up.
  static constexpr std::size_t kBins = kRegularBins + 2;
  static std::int64_t lower_edge(std::size_t bin);
  static std::size_t bin_of(std::int64_t ns);
  std::uint64_t bin_count(std::size_t bin) const { return bins_[bin]; }

 private:
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t min_ = 0;
  std::int64_t max_ = 0;
  // Durations of days overflow this only after ~10^5 samples; the daemon's are microseconds.
  std::int64_t sum_ = 0;
};

}  // namespace hoop::daemon::rt
