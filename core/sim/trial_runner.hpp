#pragma once
// One simulated thrown-hoop trial, reproducible from (scenario, seed, index): the simulated
// Crazyflie and hoop, mocap with the scenario's rate, latency, noise and dropouts, a radio with
// its latency and loss, and the flight pipeline flying it, stepped in virtual time (1 ms
// physics, the pipeline's 100 Hz ticks, mocap frames as they arrive). Nothing here sleeps or
// reads a clock, except the optional one that times the planner for the statistics.

#include <array>
#include <cstdint>

#include "core/flight/flight_pipeline.hpp"
#include "core/sim/crazyflie_plant.hpp"
#include "core/sim/crossing_scorer.hpp"
#include "core/sim/hoop.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/trial_recording.hpp"

namespace hoop::sim {

struct TrialDraw {
  HoopThrow hoop;
  double mocap_latency = 0.0;
  double position_noise = 0.0;
  double attitude_noise_deg = 0.0;
  double radio_latency = 0.0;
};

struct TrialResult {
  int index = 0;
  TrialDraw draw;
  Score score;
  int replans = 0;
  double t_wp = 0.0;  // the last prediction of the crossing time (s, trial time)
  std::array<double, flight::PipelineStats::kMaxSolves> solve_ms{};
  double release_time = 0.0;  // when the hoop left the hand (s)
  double simulated_seconds = 0.0;
  trial::State final_state = trial::State::kDisarmed;
  bool crashed = false;  // hit the floor while flying
};

// The generator of trial `index` of a run seeded with `seed`: independent streams per trial.
Rng trial_rng(std::uint64_t seed, int index);

TrialResult run_trial(const Scenario& scenario, const flight::PipelineSettings& settings,
                      const RotorParams& rotors, std::uint64_t seed, int index,
                      slq::SlqSolver::Clock clock = nullptr, TrialRecording* recording = nullptr);

}  // namespace hoop::sim
