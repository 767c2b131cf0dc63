#pragma once
// One simulated thrown-hoop trial in virtual time: the simulated world (core/sim) and the
// flight software's tasks (the control and planner tasks of the real daemon) on the virtual
// scheduler, with an operator that arms, takes off and triggers the throw. Reproducible from
// (scenario, seed, index) unless the compute delay is the measured one.

#include <cstdint>

#include "core/flight/pipeline_settings.hpp"
#include "core/sim/crazyflie_plant.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/trial_recording.hpp"
#include "core/sim/trial_result.hpp"
#include "core/slq/slq_solver.hpp"
#include "daemon/flight_tasks.hpp"
#include "daemon/pose_stream.hpp"

namespace hoop::daemon {

// trial_options() (daemon/from_config.hpp) fills the config's values (the compute delay, the
// pose stream, the link-loss time), which carry no default here: run_trial refuses them unset.
struct TrialOptions {
  slq::SlqSolver::Clock clock = nullptr;  // times the planner (the statistics; a measured delay)
  ComputeDelay compute_delay;
  sim::TrialRecording* recording = nullptr;  // filled when given (it allocates)
  // Dry runs: the vehicle holds its hover while the throw is tracked, predicted and
  // replanned; TrialResult::forecasts scores each replan's forecast against the true hoop.
  bool dry = false;
  // The quad's mocap poses streamed to the vehicle's estimator, by the daemon's rule
  // (daemon/pose_stream.hpp; transports.pose_rate_hz).
  PoseStreamSettings pose_stream{};
  // s of silence after which the daemon's link reports itself down (failsafes.link_loss): when
  // a scenario's injected link loss reaches the link-lost failsafe.
  double link_loss = NAN;
};

sim::TrialResult run_trial(const sim::Scenario& scenario, const flight::PipelineSettings& settings,
                           const sim::RotorParams& rotors, std::uint64_t seed, int index,
                           const TrialOptions& options);

}  // namespace hoop::daemon
