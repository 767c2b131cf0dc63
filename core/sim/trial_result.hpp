#pragma once
// What one simulated thrown-hoop trial drew and how it ended. A trial is reproducible from
// (scenario, seed, index): trial_rng() gives each trial its own stream.

#include <array>
#include <cstdint>
#include <limits>

#include "core/flight/flight_pipeline.hpp"
#include "core/scoring/crossing_scorer.hpp"
#include "core/scoring/forecast_scorer.hpp"
#include "core/sim/fault_injection.hpp"
#include "core/sim/hoop.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/vehicle_truth.hpp"

namespace hoop::sim {

// A trial's score is the crossing scorer's (core/scoring: the daemon's mocap scoring uses the
// same geometry); the world's results name it here too.
using scoring::CrossingScorer;
using scoring::MissReason;
using scoring::Outcome;
using scoring::Score;
using scoring::to_string;

struct TrialDraw {
  HoopThrow hoop;
  double mocap_latency = 0.0;
  double position_noise = 0.0;
  double attitude_noise_deg = 0.0;
  double radio_latency = 0.0;
  VehicleTruth vehicle;  // drawn last: the draws above are those of a scenario without it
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
  // The least true height of the quad's centre in Tracking, Committed and GoalHover (m; +inf if
  // it never flew them): how close the dash and its braking came to the floor, which a clean
  // crossing says nothing about.
  double lowest_height = std::numeric_limits<double>::infinity();
  // A dry run (the vehicle held its hover): each replan's forecast of the hoop's passage
  // through the passage height, scored against the world's true hoop.
  bool dry = false;
  scoring::ForecastScorer forecasts{0.0};
  // The scenario's injected fault, when it began (trial time), the last fault the flight
  // software raised, and how the flight ended; outcome kNone when the trial ended first.
  struct Failsafe {
    InjectedFault injected = InjectedFault::kNone;
    double at = 0.0;
    flight::Fault raised = flight::Fault::kNone;
    FailsafeOutcome outcome = FailsafeOutcome::kNone;
  } failsafe;
};

// The generator of trial `index` of a run seeded with `seed`: independent streams per trial.
Rng trial_rng(std::uint64_t seed, int index);

}  // namespace hoop::sim
