#include "config/site.hpp"

#include <string>

#include "config/scenario_loader.hpp"

namespace hoop::config {

sim::Scenario placed_at_config_site(sim::Scenario s, const Config& c) {
  s.quad.start = c.trial.start;
  s.quad.goal = c.trial.goal;
  s.quad.radius = c.vehicle.radius;
  s.hoop.radius = c.trial.hoop_radius;
  s.hoop.tube_radius = c.trial.hoop_tube_radius;
  s.task.start_threshold = c.trial.start_threshold;
  s.task.passage_height = c.trial.passage_height;
  return s;
}

Result<sim::Scenario> sim_world_scenario(const Config& c) {
  const auto loaded = c.sim.scenario.empty() ? load_scenario_text(embedded_sim_world(),
                                                                  "<built-in scenarios/paper.yaml>")
                                             : load_scenario_file(c.sim.scenario);
  if (!loaded) {
    std::string text = "the simulated world's scenario is not valid:";
    for (const auto& e : loaded.error()) text += "\n  " + e.to_string();
    return Error{text};
  }
  return placed_at_config_site(*loaded, c);
}

flight::PipelineSettings flown_at_scenario_site(flight::PipelineSettings s,
                                                const sim::Scenario& sc) {
  s.start = sc.quad.start;
  s.goal = sc.quad.goal;
  s.start_threshold = sc.task.start_threshold;
  s.passage_height = sc.task.passage_height;
  return s;
}

}  // namespace hoop::config
