#pragma once
// `hoopsim trials --sweep KEY=FROM:TO:STEPS`: one scenario flown at STEPS evenly spaced values
// of one of its numbers, the same trials (seed and indices) at every value, so that the
// differences between rows are the factor's and not the draws'. Applying a value to the
// scenario is the loader's (config::load_scenario_file_with: the value replaces a distribution
// by that constant and is checked against the format's range).

#include <string>
#include <string_view>
#include <vector>

#include "core/util/result.hpp"
#include "tools/hoopsim/trial_report.hpp"

namespace hoop::tools {

struct SweepSpec {
  std::string key;  // a scenario key path, "vehicle.thrust_scale"
  double from = 0.0, to = 0.0;
  int steps = 2;  // 2..kMaxSteps, both ends included

  static constexpr int kMaxSteps = 100;
  // The i-th value, i in [0, steps): from, ..., to.
  double value(int i) const;
};

// "KEY=FROM:TO:STEPS"; an error quotes the offending text.
Result<SweepSpec> parse_sweep(std::string_view text);

struct SweepRow {
  double value = 0.0;
  RunStatistics stats;
};

// value, clean rate, mean crossing error, crossed and trials: one line per step.
std::string sweep_table(const SweepSpec& spec, const std::vector<SweepRow>& rows,
                        const std::string& scenario);

}  // namespace hoop::tools
