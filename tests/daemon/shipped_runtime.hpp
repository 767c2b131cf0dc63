#pragma once
// The daemon's runtime limits and a virtual trial's options as the config's schema gives them
// (config/runtime_settings.hpp; the shipped logging gives a flight-log row every tick): the
// daemon layer's settings carry no defaults of their own either.

#include "config/runtime_settings.hpp"
#include "daemon/flight_runtime.hpp"
#include "daemon/virtual_trial.hpp"

namespace hoop::testing {

inline daemon::RuntimeLimits shipped_limits() {
  return config::runtime_limits(config::Config{});
}

// The flight software on `settings`, scored with the schema's hoop and vehicle radii (the
// settings' own gravity and passage height). The replanner is untimed, as in virtual time.
inline flight::FlightSoftware flight_software(const flight::PipelineSettings& settings) {
  scoring::TrialFollowerSettings scoring = config::trial_scoring(config::Config{});
  scoring.gravity = settings.vehicle.gravity;
  scoring.passage_height = settings.passage_height;
  return flight::FlightSoftware(settings, scoring);
}

inline daemon::TrialOptions shipped_trial_options() {
  return daemon::TrialOptions(config::trial_settings(config::Config{}));
}

}  // namespace hoop::testing
