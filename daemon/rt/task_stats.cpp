#include "daemon/rt/task_stats.hpp"

namespace hoop::daemon::rt {
namespace {
double us(std::int64_t ns) {
  return static_cast<double>(ns) * 1e-3;
}
}  // namespace

DurationSummary summarize(const Histogram& histogram) {
  DurationSummary s;
  s.min_us = us(histogram.min());
  s.mean_us = histogram.mean() * 1e-3;
  s.p50_us = us(histogram.percentile(0.5));
  s.p99_us = us(histogram.percentile(0.99));
  s.max_us = us(histogram.max());
  return s;
}

}  // namespace hoop::daemon::rt
