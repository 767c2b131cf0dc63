#include "core/flight/trial_commander.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::flight {

using trial::Event;
using trial::State;

TrialCommander::TrialCommander(const TrialCommanderSettings& settings, StateEntry& entry)
    : settings_(settings), entry_(entry) {
  HOOP_CHECK(std::isfinite(settings.arming.battery_arm_min),
             "arming.battery_arm_min = " << settings.arming.battery_arm_min << " V");
  HOOP_CHECK(std::isfinite(settings.battery_land),
             "battery_land = " << settings.battery_land << " V");
  HOOP_CHECK(settings.geofence_min.allFinite() && settings.geofence_max.allFinite() &&
                 (settings.geofence_min.array() < settings.geofence_max.array()).all(),
             "geofence min " << settings.geofence_min.transpose() << ", max "
                             << settings.geofence_max.transpose() << " m");
}

Result<State, trial::Refusal> TrialCommander::command(Event e, const ArmingFacts& facts) {
  if (e == Event::kTakeOver) return trial::Refusal{state_, e, "take-over is not a command"};
  // Preflight (docs/failsafes.md "Arming"), checked only where an arm would be taken.
  if (e == Event::kArm) {
    last_arm_refusal_.reset();
    if (trial::transition(state_, e, settings_.failsafe)) {
      last_arm_refusal_ = first_failed(facts, settings_.arming);
      if (last_arm_refusal_) {
        return trial::Refusal{
            state_, e, word_refusal(*last_arm_refusal_, facts, settings_.arming, refusal_words_)};
      }
    }
  }
  return event(e);
}

Result<State, trial::Refusal> TrialCommander::event(Event e) {
  return event(e, settings_.failsafe);
}

Result<State, trial::Refusal> TrialCommander::raise(Fault why) {
  return raise(why, settings_.failsafe);
}

Result<State, trial::Refusal> TrialCommander::raise(Fault why, trial::FailsafeAction failsafe) {
  const Event e = why == Fault::kMocapStale          ? Event::kMocapLost
                  : why == Fault::kBlindDescentEnded ? Event::kDescentEnded
                                                     : Event::kFault;
  last_fault_ = why;
  return event(e, failsafe);
}

void TrialCommander::record(Fault why) {
  last_fault_ = why;
  ++faults_;
}

Result<State, trial::Refusal> TrialCommander::event(Event e, trial::FailsafeAction failsafe) {
  const auto next = trial::transition(state_, e, failsafe);
  if (!next || *next == state_) return next;
  const State from = state_;
  state_ = *next;
  if (e == Event::kFault || e == Event::kMocapLost || e == Event::kDescentEnded) ++faults_;
  entry_.enter(from, state_);
  return next;
}

void TrialCommander::check_failsafes(const FlightFacts& f) {
  if (!trial::is_flying(state_)) return;
  if (!trial::is_descending(state_)) {
    if (!vehicle_.link_alive) {
      (void)raise(Fault::kLinkLost);
    } else if (!std::isnan(vehicle_.battery_v) && vehicle_.battery_v < settings_.battery_land) {
      (void)raise(Fault::kBatteryLow);
    }
  }
  if (state_ == State::kBlindDescent) {
    if (f.quad_fresh) (void)event(Event::kMocapRegained);
    return;
  }
  if (!f.quad_fresh) {
    (void)raise(Fault::kMocapStale);
    return;
  }
  const Eigen::Array3d lo = settings_.geofence_min.array() - kFenceSlack;
  const Eigen::Array3d hi = settings_.geofence_max.array() + kFenceSlack;
  const Eigen::Array3d p = f.quad_position.array();
  if ((p < lo).any() || (p > hi).any()) {
    (void)(trial::is_descending(state_) ? stop(Fault::kGeofence) : raise(Fault::kGeofence));
  }
}

}  // namespace hoop::flight
