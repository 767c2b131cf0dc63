// libFuzzer target for the scenario loader (load_scenario_text, scenarios/README.md's format),
// which reads the files a lab writes for hoopsim and for the sim:// world, and its override
// path (load_scenario_text_with, behind `hoopsim trials --sweep` and `--set`). Invariants,
// each a finding when broken: a load either gives a scenario or at least one error with a
// message and a place inside the text; a scenario that loads loads again when its passage
// height is overridden by its own value (the override edits the document and reloads it, so
// it must not refuse what the plain load took). Hand-written because no package fuzzes our
// format; libFuzzer drives it.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "config/scenario_loader.hpp"
#include "tests/fuzz/config_errors_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto scenario = hoop::config::load_scenario_text(text, "fuzz.yaml");
  if (!scenario) {
    hoop::fuzz::check_errors(scenario.error(), text);
    return 0;
  }
  const auto same = hoop::config::load_scenario_text_with(text, "fuzz.yaml", "task.passage_height",
                                                          scenario->task.passage_height);
  hoop::fuzz::check(static_cast<bool>(same));
  hoop::fuzz::check(same->task.passage_height == scenario->task.passage_height);
  return 0;
}
