#include "core/scoring/trial_follower.hpp"

#include "core/util/check.hpp"

namespace hoop::scoring {

namespace {

using trial::State;

const TrialFollowerSettings& checked(const TrialFollowerSettings& s) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  HOOP_CHECK(positive(s.hoop_radius), "hoop_radius = " << s.hoop_radius << " m");
  HOOP_CHECK(positive(s.tube_radius), "tube_radius = " << s.tube_radius << " m");
  HOOP_CHECK(positive(s.quad_radius), "quad_radius = " << s.quad_radius << " m");
  HOOP_CHECK(positive(s.gravity), "gravity = " << s.gravity << " m/s^2");
  HOOP_CHECK(std::isfinite(s.passage_height), "passage_height = " << s.passage_height << " m");
  return s;
}

// From the accepted trigger to the goal: waiting for the throw, then the trial's flight.
bool in_trial(State s) {
  return s == State::kWaitingForThrow || trial::is_trial_flight(s);
}

}  // namespace

TrialFollower::TrialFollower(const TrialFollowerSettings& settings)
    : settings_(checked(settings)),
      scorer_(settings.hoop_radius, settings.tube_radius, settings.quad_radius, settings.gravity),
      forecasts_(settings.passage_height) {}

void TrialFollower::begin(bool dry) {
  scorer_ = MocapTrialScorer(settings_.hoop_radius, settings_.tube_radius, settings_.quad_radius,
                             settings_.gravity);
  forecasts_ = ForecastScorer(settings_.passage_height);
  active_ = true;
  flew_ = false;
  dry_ = dry;
}

void TrialFollower::quad(double t, const Eigen::Vector3d& position) {
  if (active_) scorer_.quad(t, position);
}

void TrialFollower::hoop(double t, const Eigen::Vector3d& position, const Eigen::Vector3d& normal) {
  if (!active_) return;
  scorer_.hoop(t, position, normal);
  forecasts_.hoop(t, position);
}

void TrialFollower::forecast(double asked_at, double passage_time, const Eigen::Vector3d& centre) {
  if (active_) forecasts_.forecast(asked_at, passage_time, centre);
}

bool TrialFollower::follow(State s, double now, int replans, TrialRecord& t) {
  if (s == State::kTracking || s == State::kCommitted) flew_ = true;
  // A dry run waits for the hoop's passage (or the trial's end) to score the forecasts.
  const bool done = s == State::kGoalHover && (!dry_ || forecasts_.passed());
  if (!active_ || (in_trial(s) && !done)) return false;
  active_ = false;
  if (!flew_) return false;
  const TrialScore score = scorer_.score();
  ++t.number;
  t.outcome = static_cast<int>(score.score.outcome);
  t.error = score.score.error;
  t.crossed = score.score.crossed;
  t.contact = score.score.contact;
  t.scored = score.scored;
  t.hoop_age = score.hoop_age;
  t.replans = replans;
  t.ended_at = now;
  t.crossing_time = score.score.time;
  t.dry = dry_;
  t.passed = forecasts_.passed();
  t.passage_time = forecasts_.passage_time();
  t.forecasts = forecasts_.count();
  for (int i = 0; i < forecasts_.count(); ++i) {
    const Forecast& f = forecasts_.at(i);
    t.forecast[i] = {f.asked_at, f.time_error, f.position_error};
  }
  return true;
}

}  // namespace hoop::scoring
