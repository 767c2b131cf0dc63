#pragma once
// One simulated thrown-hoop trial in virtual time: the simulated world (core/sim) and the
// flight software's tasks (the control and planner tasks of the real daemon) on the virtual
// scheduler, with an operator that arms, takes off and triggers the throw. Reproducible from
// (scenario, seed, index) unless the compute delay is the measured one.

#include <cstdint>

#include "config/runtime_settings.hpp"
#include "core/flight/pipeline_settings.hpp"
#include "core/sim/crazyflie_plant.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/trial_recording.hpp"
#include "core/sim/trial_result.hpp"
#include "core/slq/slq_solver.hpp"
#include "daemon/flight_tasks.hpp"

namespace hoop::daemon {

// What the config says (config::trial_settings(): the compute delay, the pose stream, the
// link-loss time; run_trial refuses them unset), and what the caller wires in.
struct TrialOptions : config::TrialSettings {
  TrialOptions() = default;
  explicit TrialOptions(const config::TrialSettings& settings) : config::TrialSettings(settings) {}
  slq::SlqSolver::Clock clock = nullptr;     // times the planner (the statistics; a measured delay)
  sim::TrialRecording* recording = nullptr;  // filled when given (it allocates)
  // Dry runs: the vehicle holds its hover while the throw is tracked, predicted and
  // replanned; TrialResult::forecasts scores each replan's forecast against the true hoop.
  bool dry = false;
};

sim::TrialResult run_trial(const sim::Scenario& scenario, const flight::PipelineSettings& settings,
                           const sim::RotorParams& rotors, std::uint64_t seed, int index,
                           const TrialOptions& options);

}  // namespace hoop::daemon
