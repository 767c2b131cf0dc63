#pragma once
// A real trial followed from its accepted trigger to its record, from mocap alone: the score of
// its crossing (MocapTrialScorer) and, for a dry run, of each replan's forecast of the hoop's
// passage (ForecastScorer). What `hoopctl trial` and the trial log report. A trial runs until
// the crossing is behind the quad (GoalHover; a dry run waits for the hoop's passage too) or
// the pipeline leaves the trial's states; it is recorded then, when the quad flew for the hoop
// (a throw that never came is not a trial). Fixed-size and allocation-free: it runs on the
// control thread after each tick.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "core/scoring/forecast_scorer.hpp"
#include "core/scoring/mocap_trial_scorer.hpp"
#include "core/trial/state_machine.hpp"

namespace hoop::scoring {

// The last trial's result: the crossing seen by mocap.
struct TrialRecord {
  std::uint64_t number = 0;                        // 0 = no trial yet
  int outcome = static_cast<int>(Outcome::kMiss);  // scoring::Outcome
  double error = 0.0;                              // m from the hoop's centre, in its plane
  bool crossed = false;
  bool contact = false;
  bool scored = true;     // false: the hoop was not tracked when the quad met its plane
  double hoop_age = 0.0;  // s: the age of the hoop pose the crossing was measured against
  int replans = 0;
  double ended_at = 0.0;       // s (the caller's clock)
  double crossing_time = 0.0;  // s (the caller's clock) the quad met the hoop's plane, if it did
  // A dry run: the vehicle held its hover; each replan's forecast of the hoop's passage is
  // scored against the passage the hoop made (passed: it was seen coming down through it).
  bool dry = false;
  bool passed = false;
  double passage_time = 0.0;  // s (the caller's clock)
  struct Forecast {
    double asked_at = 0.0, time_error = 0.0, position_error = 0.0;  // s, s, m
  };
  static constexpr int kMaxForecasts = ForecastScorer::kMaxForecasts;
  int forecasts = 0;
  Forecast forecast[kMaxForecasts] = {};
};

struct TrialFollowerSettings {
  double hoop_radius = NAN;     // m: trial.hoop_radius
  double tube_radius = NAN;     // m: trial.hoop_tube_radius
  double quad_radius = NAN;     // m: vehicle.radius
  double gravity = NAN;         // m/s²: vehicle.gravity
  double passage_height = NAN;  // m: trial.passage_height
};

class TrialFollower {
 public:
  // Throws std::invalid_argument naming a setting left unset or not above 0.
  explicit TrialFollower(const TrialFollowerSettings& settings);

  // An accepted trigger: a fresh score. `dry`: a dry run (nothing is flown).
  void begin(bool dry);
  bool active() const { return active_; }
  // A frame's bodies at capture time t (each only when the frame has it); ignored outside a
  // trial. `normal`: the hoop's plane normal (its body x axis).
  void quad(double t, const Eigen::Vector3d& position);
  void hoop(double t, const Eigen::Vector3d& position, const Eigen::Vector3d& normal);
  // A delivered plan's forecast: the hoop's passage at `passage_time`, centred at `centre`.
  void forecast(double asked_at, double passage_time, const Eigen::Vector3d& centre);
  // After each tick, the pipeline's state at `now`. When that ends a trial the quad flew, the
  // next record goes into `record` (its number one more, `replans` the pipeline's count) and
  // the result is true; `record` is untouched otherwise.
  bool follow(trial::State state, double now, int replans, TrialRecord& record);

 private:
  TrialFollowerSettings settings_;
  MocapTrialScorer scorer_;
  ForecastScorer forecasts_;
  bool active_ = false, flew_ = false, dry_ = false;
};

}  // namespace hoop::scoring
