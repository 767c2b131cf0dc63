#pragma once
// What the real-time scheduler reports about each task (`hoopctl status`). Trivially
// copyable, so a task's thread publishes it on a LatestValue and any thread reads it.

#include <cstdint>

#include "daemon/rt/histogram.hpp"

namespace hoop::daemon::rt {

struct DurationSummary {
  double min_us = 0.0;
  double mean_us = 0.0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

struct TaskStatsSummary {
  char name[16] = {};  // the task's name, cut to 15 characters as the thread's name is
  double period_s = 0.0;
  std::uint64_t runs = 0;
  std::uint64_t overruns = 0;    // grid points skipped because a run ended after them
  std::uint64_t woken = 0;       // runs started by the task's wake word, not by the timer
  std::uint64_t exceptions = 0;  // exceptions that left the body (the scheduler caught them)
  DurationSummary run;           // compute time of the body
  DurationSummary wake;          // actual minus intended wake-up time (timer wake-ups only)
  DurationSummary interval;      // between the starts of successive runs
};

// Percentiles from the histogram's bins (see Histogram::percentile); all zero when empty.
DurationSummary summarize(const Histogram& histogram);

}  // namespace hoop::daemon::rt
