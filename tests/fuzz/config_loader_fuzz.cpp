// libFuzzer target for the YAML loaders an operator's files go through: the input is read as
// a hoopd config (load_config_text) and as a scenario (load_scenario_text). Invariants, each
// a finding when broken: a load either gives a value or at least one error, and every error
// has a message and a place that lies inside the text (line 0 only for the whole document);
// a config that loads loads again to the same config (the loader is a pure function of the
// text). Hand-written because no package fuzzes our schema; libFuzzer drives it, and
// yaml-cpp's parser is exercised through it.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "config/loader.hpp"
#include "config/scenario_loader.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void check_errors(const hoop::config::ConfigErrors& errors, std::string_view text) {
  check(!errors.empty());
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  for (const auto& e : errors) {
    check(!e.message.empty());
    check(e.line >= 0 && e.line <= lines + 1);
    check(e.column >= 0);
    check(!e.to_string().empty());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto config = hoop::config::load_config_text(text, "fuzz.yaml");
  if (config) {
    const auto again = hoop::config::load_config_text(text, "fuzz.yaml");
    check(static_cast<bool>(again) && *again == *config);
  } else {
    check_errors(config.error(), text);
  }
  const auto scenario = hoop::config::load_scenario_text(text, "fuzz.yaml");
  if (!scenario) check_errors(scenario.error(), text);
  return 0;
}
