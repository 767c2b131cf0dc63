#pragma once
// What `hoopsim trials` reports: the run's statistics, the summary table and the JSON.

#include <string>
#include <vector>

#include "core/sim/trial_result.hpp"
#include "io/wire/json.hpp"

namespace hoop::tools {

struct RunInfo {
  std::string scenario;
  std::uint64_t seed = 1;
  int jobs = 1;
  double wall_seconds = 0.0;  // of the whole run
  double cpu_seconds = 0.0;   // summed over the trials (each on one core)
};

struct RunStatistics {
  int count = 0;
  std::array<int, 4> outcomes{};  // indexed by sim::Outcome
  double clean_rate = 0.0;
  int crossed = 0;
  double error_mean_cm = 0.0, error_std_cm = 0.0, error_p95_cm = 0.0;
  double replans_mean = 0.0;
  int crashed = 0;              // trials that hit the floor in flight
  int crashed_after_clean = 0;  // ... of them, after a clean crossing
  int below_half_metre = 0;     // trials whose dash or goal hover came below 0.5 m
  double lowest_p05_m = 0.0;    // the 5th percentile of the trials' lowest heights; NaN: none
  double solve_median_ms = 0.0, solve_p99_ms = 0.0;
  double simulated_seconds = 0.0;
  double realtime_factor = 0.0;  // simulated seconds per CPU second
  // With an injected fault (the scenario's `fault`): how many flights it reached, and how each
  // ended, indexed by sim::FailsafeOutcome (kNone: the trial ended before the fault began).
  sim::InjectedFault injected = sim::InjectedFault::kNone;
  std::array<int, 5> failsafes{};
  std::array<int, flight::kFaultCount> raised{};  // the last fault raised, by flight::Fault
};

// Dry runs: the forecasts of the hoop's passage by replan number (the first replan of each
// trial, the second, ...), over every trial whose hoop was seen passing.
struct ForecastRow {
  int replan = 0;         // 1-based
  int count = 0;          // trials with such a replan
  double before_s = 0.0;  // median time from the replan's request to the passage
  double time_median_ms = 0.0, time_p95_ms = 0.0;  // |forecast − actual| passage time
  double position_median_cm = 0.0, position_p95_cm = 0.0;
};
std::vector<ForecastRow> forecast_statistics(const std::vector<sim::TrialResult>& trials);
std::string forecast_table(const std::vector<ForecastRow>& rows, int trials);

// The p-quantile (0..1) of `values` by linear interpolation; 0 for none.
double quantile(std::vector<double> values, double p);

RunStatistics statistics(const std::vector<sim::TrialResult>& trials, const RunInfo& info);
std::string summary_table(const RunStatistics& stats, const RunInfo& info);

// The report as a JSON value: the run's statistics, then every trial.
io::Json report_json(const std::vector<sim::TrialResult>& trials, const RunStatistics& stats,
                     const RunInfo& info);

std::string to_json(const std::vector<sim::TrialResult>& trials, const RunStatistics& stats,
                    const RunInfo& info);

// A warning (empty when there is none) for the trials whose drawn firmware runs another power
// path than the config's `configured`: the virtual trials fly them, with a thrust map that is
// wrong for them, where hoopd on a real link refuses to arm (docs/operating.md, "Firmware
// release").
std::string power_path_warning(const std::vector<sim::TrialResult>& trials,
                               firmware::PowerPath configured);

}  // namespace hoop::tools
