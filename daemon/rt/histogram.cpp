#include "daemon/rt/histogram.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::daemon::rt {
namespace {

// The edges, computed once, decide a duration's bin by comparison, so the bin always agrees
// with the edges percentile() reports. They stay unrounded: rounded to whole nanoseconds,
// the bins near 100 ns would be up to 6 % wide.
struct Edges {
  std::array<double, Histogram::kRegularBins + 1> ns{};
  Edges() {
    for (std::size_t i = 0; i < ns.size(); ++i) {
      const double exponent = static_cast<double>(i) / Histogram::kBinsPerDecade;
      ns[i] = static_cast<double>(Histogram::kLowestNs) * std::pow(10.0, exponent);
    }
  }
};

const Edges& edges() {
  static const Edges table;
  return table;
}

}  // namespace

std::int64_t Histogram::lower_edge(std::size_t bin) {
  HOOP_CHECK(bin >= 1 && bin <= kRegularBins + 1, "bin " << bin);
  // Durations are whole nanoseconds, so rounding up keeps every one in the bin below the
  // returned edge.
  return static_cast<std::int64_t>(std::ceil(edges().ns[bin - 1]));
}

std::size_t Histogram::bin_of(std::int64_t ns) {
  if (ns < kLowestNs) return 0;
  if (ns >= kHighestNs) return kBins - 1;
  const auto& edge = edges().ns;
  const auto x = static_cast<double>(ns);  // exact: below 2^53
  // The logarithm lands on the right bin or next to it; the edges settle it.
  auto i =
      static_cast<std::size_t>(kBinsPerDecade * std::log10(x / static_cast<double>(kLowestNs)));
  if (i >= kRegularBins) i = kRegularBins - 1;
  while (i > 0 && x < edge[i]) --i;
  while (i + 1 < kRegularBins && x >= edge[i + 1]) ++i;
  return i + 1;
}

void Histogram::record(std::int64_t ns) {
  ++bins_[bin_of(ns)];
  if (count_ == 0 || ns < min_) min_ = ns;
  if (count_ == 0 || ns > max_) max_ = ns;
  ++count_;
  sum_ += ns;
}

double Histogram::mean() const {
  return count_ == 0 ? 0.0 : static_cast<double>(sum_) / static_cast<double>(count_);
}

std::int64_t Histogram::percentile(double q) const {
  HOOP_CHECK(q >= 0.0 && q <= 1.0, "q = " << q);
  if (count_ == 0) return 0;
  auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
  if (rank == 0) rank = 1;
  std::uint64_t seen = 0;
  std::size_t bin = 0;
  for (; bin < kBins; ++bin) {
    seen += bins_[bin];
    if (seen >= rank) break;
  }
  // The underflow bin's upper edge is kLowestNs; the overflow bin has none, max stands in.
  const std::int64_t upper = bin + 1 < kBins ? lower_edge(bin + 1) : max_;
  if (upper < min_) return min_;
  if (upper > max_) return max_;
  return upper;
}

}  // namespace hoop::daemon::rt
