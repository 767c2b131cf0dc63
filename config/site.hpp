#pragma once
// The one rule between a scenario and the config. Both name the site: the start, the goal,
// the start threshold, the passage height and the hoop's and the quad's radii. Where a daemon
// flies a room (hoopd under sim://, hoopsim serve), the site is the config's: the world is
// placed where the config says the room is, since the config is what the operator edits for
// that room. In hoopsim trials the scenarios are the rooms under test, so the site is the
// scenario's and the flight software is told it. Everything else is always the config's (the
// vehicle's nominal model, the planner, the loop, the failsafes), and the true vehicle, the
// throws and the sensors always the scenario's. scenarios/README.md says the same for users.

#include "config/schema.hpp"
#include "core/flight/pipeline_settings.hpp"
#include "core/sim/scenario.hpp"
#include "core/util/result.hpp"

namespace hoop::config {

// A daemon's room: `scenario` with the config's site put in.
sim::Scenario placed_at_config_site(sim::Scenario scenario, const Config& config);

// The world of sim:// transports: the config's sim.scenario (or the built-in
// scenarios/paper.yaml), placed at the config's site. Fails with every loader message.
Result<sim::Scenario> sim_world_scenario(const Config& config);

// A trial's flight software: `settings` told the scenario's site (start, goal, start threshold
// and passage height; the radii are the scoring's, which reads the scenario).
flight::PipelineSettings flown_at_scenario_site(flight::PipelineSettings settings,
                                                const sim::Scenario& scenario);

}  // namespace hoop::config
