#include "daemon/rt/histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace hoop::daemon::rt {
namespace {

const double kBinRatio = std::pow(10.0, 1.0 / Histogram::kBinsPerDecade);

TEST(Histogram, BinsAreAtMostFivePercentWideFrom100nsTo10s) {
  EXPECT_LE(kBinRatio, 1.05);
  EXPECT_EQ(Histogram::lower_edge(1), 100);
  EXPECT_EQ(Histogram::lower_edge(Histogram::kRegularBins + 1), 10'000'000'000);
  EXPECT_EQ(Histogram::bin_of(99), 0u);
  EXPECT_EQ(Histogram::bin_of(100), 1u);
  EXPECT_EQ(Histogram::bin_of(9'999'999'999), Histogram::kRegularBins);
  EXPECT_EQ(Histogram::bin_of(10'000'000'000), Histogram::kBins - 1);
  // Each edge is the first whole nanosecond of its bin.
  for (std::size_t bin = 2; bin <= Histogram::kRegularBins; ++bin) {
    const std::int64_t edge = Histogram::lower_edge(bin);
    ASSERT_EQ(Histogram::bin_of(edge), bin) << edge;
    ASSERT_EQ(Histogram::bin_of(edge - 1), bin - 1) << edge;
    const double width = static_cast<double>(Histogram::lower_edge(bin + 1) - edge);
    ASSERT_LE(width, static_cast<double>(edge) * (kBinRatio - 1.0) + 1.0) << edge;
  }
}

TEST(Histogram, EmptyReportsZeros) {
  Histogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.min(), 0);
  EXPECT_EQ(h.max(), 0);
  EXPECT_EQ(h.mean(), 0.0);
  EXPECT_EQ(h.percentile(0.99), 0);
}

TEST(Histogram, RejectsAQuantileOutsideZeroToOne) {
  Histogram h;
  h.record(1000);
  EXPECT_THROW((void)h.percentile(99.0), std::invalid_argument);
  EXPECT_THROW((void)h.percentile(-0.1), std::invalid_argument);
}

// Log-uniform durations over more than the binned range, against the exact nearest rank of
// the sorted samples: never below it, at most one bin (plus the 1 ns of rounding) above.
TEST(Histogram, PercentilesMatchTheSortedSamplesWithinOneBin) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log_ns(std::log(20.0), std::log(3e10));
  std::vector<std::int64_t> samples(200'000);
  Histogram h;
  long double sum = 0;
  for (std::int64_t& s : samples) {
    s = std::llround(std::exp(log_ns(rng)));
    h.record(s);
    sum += s;
  }
  std::sort(samples.begin(), samples.end());
  EXPECT_EQ(h.count(), samples.size());
  EXPECT_EQ(h.min(), samples.front());
  EXPECT_EQ(h.max(), samples.back());
  EXPECT_NEAR(h.mean(), static_cast<double>(sum / samples.size()), 1e-6 * h.mean());

  for (double q : {0.0, 0.001, 0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999, 0.9999, 1.0}) {
    const auto n = static_cast<double>(samples.size());
    const auto rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * n)));
    const std::int64_t exact = samples[rank - 1];
    const std::int64_t got = h.percentile(q);
    EXPECT_GE(got, exact) << "q = " << q;
    if (exact < Histogram::kLowestNs) {
      EXPECT_LE(got, Histogram::kLowestNs) << "q = " << q;  // the underflow bin's edge
    } else if (exact >= Histogram::kHighestNs) {
      EXPECT_EQ(got, h.max()) << "q = " << q;  // the overflow bin has no upper edge
    } else {
      EXPECT_LE(static_cast<double>(got), static_cast<double>(exact) * kBinRatio + 1.0)
          << "q = " << q;
    }
  }
}

TEST(Histogram, PercentilesAreClampedToTheExactExtremes) {
  Histogram h;
  for (int i = 0; i < 10; ++i) h.record(5'000);
  EXPECT_EQ(h.percentile(0.5), 5'000);  // not the bin's upper edge, which is above max
  EXPECT_EQ(h.percentile(0.0), 5'000);
  h.clear();
  h.record(40);  // underflow: the bin edge (100) is above max
  EXPECT_EQ(h.percentile(1.0), 40);
  h.record(50'000'000'000);  // overflow
  EXPECT_EQ(h.percentile(1.0), 50'000'000'000);
}

}  // namespace
}  // namespace hoop::daemon::rt
