#include "daemon/config_commands.hpp"

#include <ostream>

#include "config/loader.hpp"
#include "config/scenario_loader.hpp"
#include "config/summary.hpp"
#include "config/yaml_writer.hpp"

namespace hoop::daemon {

namespace {
int report_errors(const config::ConfigErrors& errors, std::ostream& err) {
  for (const auto& e : errors) err << e.to_string() << "\n";
  err << errors.size() << (errors.size() == 1 ? " problem" : " problems") << " found\n";
  return kExitBadConfig;
}
}  // namespace

int check_config(const std::string& path, std::ostream& out, std::ostream& err) {
  const config::LoadResult loaded = config::load_config_file(path);
  if (!loaded) return report_errors(loaded.error(), err);
  // The scenario file a config names is part of it: one that does not load is a problem now,
  // not when the simulated world starts.
  if (!loaded->sim.scenario.empty()) {
    const auto scenario = config::load_scenario_file(loaded->sim.scenario);
    if (!scenario) {
      config::ConfigErrors errors{config::ConfigError{path, 0, 0, "sim.scenario",
                                                      loaded->sim.scenario + " does not load:"}};
      errors.insert(errors.end(), scenario.error().begin(), scenario.error().end());
      return report_errors(errors, err);
    }
  }
  out << config::summarize(*loaded, path);
  return kExitOk;
}

int dump_config(const std::string& path, std::ostream& out, std::ostream& err) {
  const config::LoadResult loaded =
      path.empty() ? config::load_embedded_sim_config() : config::load_config_file(path);
  if (!loaded) return report_errors(loaded.error(), err);
  out << config::write_config(*loaded);
  return kExitOk;
}

}  // namespace hoop::daemon
