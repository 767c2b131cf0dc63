// libFuzzer target for the config loader an operator's hoopd.yaml goes through
// (load_config_text). Invariants, each a finding when broken: a load either gives a value or
// at least one error, and every error has a message and a place that lies inside the text
// (line 0 only for the whole document); a config that loads loads again to the same config
// (the loader is a pure function of the text). Hand-written because no package fuzzes our
// schema; libFuzzer drives it, and yaml-cpp's parser is exercised through it. The scenario
// loader has its own target (scenario_loader_fuzz.cpp), so that each corpus grows toward its
// own format.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "config/loader.hpp"
#include "tests/fuzz/config_errors_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto config = hoop::config::load_config_text(text, "fuzz.yaml");
  if (config) {
    const auto again = hoop::config::load_config_text(text, "fuzz.yaml");
    hoop::fuzz::check(static_cast<bool>(again) && *again == *config);
  } else {
    hoop::fuzz::check_errors(config.error(), text);
  }
  return 0;
}
