#pragma once
// Trial scenario files (scenarios/README.md) into sim::Scenario. Every key of the
// documented form is required; unknown keys, wrong types and values out of range are
// errors with file:line:column and the key path, all reported at once.

#include <string>
#include <string_view>

#include "config/config_error.hpp"
#include "core/sim/scenario.hpp"
#include "core/util/result.hpp"

namespace hoop::config {

using ScenarioResult = Result<sim::Scenario, ConfigErrors>;

ScenarioResult load_scenario_text(std::string_view yaml, const std::string& name);
ScenarioResult load_scenario_file(const std::string& path);

// The scenario with the value at `key` replaced by the number `value`, then loaded and checked
// as a file would be (so the ranges and cross-checks are the format's own). `key` is a path as
// the loader's messages write it: "task.passage_height", "hoop.release.position[2]",
// "vehicle.thrust_scale" (an absent optional section or key is added). A distribution becomes
// the constant `value`. Errors name the key and the value; any other error is reported against
// the modified document, named "NAME with KEY=VALUE".
ScenarioResult load_scenario_text_with(std::string_view yaml, const std::string& name,
                                       std::string_view key, double value);
ScenarioResult load_scenario_file_with(const std::string& path, std::string_view key, double value);

// scenarios/paper.yaml, compiled in: the world sim:// transports fly against by default.
std::string_view embedded_sim_world();

}  // namespace hoop::config
