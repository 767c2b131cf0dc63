#pragma once
// A fault injected into a virtual-time trial (a scenario's `fault` section,
// scenarios/README.md), and what became of the flight after it. The trial runs the daemon's
// own arming checks and failsafes (core/flight): the injection only changes what they are
// told, as the fault would on hardware:
//   - link_loss: no setpoint or pose reaches the vehicle (its own watchdogs act), and the link
//     reports itself down once it has heard nothing for failsafes.link_loss;
//   - low_battery: the link reports `battery_v`;
//   - mocap_stale: no mocap frame reaches the flight software (nor the pose stream).
// Each lasts `duration_s` from `at_s` after the hoop's release, then the link or mocap is back.

#include <limits>
#include <string_view>

#include "core/flight/fault.hpp"
#include "core/trial/state_machine.hpp"

namespace hoop::sim {

enum class InjectedFault { kNone, kLinkLoss, kLowBattery, kMocapStale };

struct FaultSpec {
  InjectedFault kind = InjectedFault::kNone;
  double at_s = 0.0;         // s after the hoop's release (negative: in the hover before it)
  double duration_s = 1000;  // s it lasts (link_loss, mocap_stale): the default is the rest
  double battery_v = 3.3;    // V the link reports from at_s on (low_battery)
  bool operator==(const FaultSpec&) const = default;
};

// How a flight with an injected fault ended.
enum class FailsafeOutcome {
  kNone,        // nothing injected, or the trial ended before the fault began
  kLanded,      // the failsafe's landing (or the trial's own) reached the floor under control
  kStopped,     // the failsafe stopped the motors (the stop action, or a blind descent's end)
  kFell,        // it hit the floor (faster than kFallSpeed, or in flight): a crash, or its
                // own watchdog stopped it
  kKeptFlying,  // the flight went on at the trial's end: no failsafe took it down
};

std::string_view to_string(InjectedFault kind);       // "none", "link_loss", ...
std::string_view to_string(FailsafeOutcome outcome);  // "landed", "stopped", "fell", "kept_flying"

// The injection's timeline in one trial, once the release time is known.
class FaultInjection {
 public:
  FaultInjection(const FaultSpec& spec, double link_loss_after)
      : spec_(spec), link_loss_after_(link_loss_after) {}
  bool active() const { return spec_.kind != InjectedFault::kNone; }
  // The hoop leaves the hand at `release` (trial time): the fault's times follow from it.
  void schedule(double release) { begins_ = release + spec_.at_s; }
  bool scheduled() const { return begins_ < kNever; }
  double begins() const { return begins_; }
  bool begun(double t) const { return active() && t >= begins_; }

  bool link_cut(double t) const { return during(InjectedFault::kLinkLoss, t, 0.0); }
  // The link's own verdict: down only once it has been silent for link_loss_after.
  bool link_reported_down(double t) const {
    return during(InjectedFault::kLinkLoss, t, link_loss_after_);
  }
  bool mocap_blocked(double t) const { return during(InjectedFault::kMocapStale, t, 0.0); }
  bool battery_low(double t) const {
    return spec_.kind == InjectedFault::kLowBattery && t >= begins_;
  }
  double battery_v() const { return spec_.battery_v; }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  bool during(InjectedFault kind, double t, double delay) const {
    return spec_.kind == kind && t >= begins_ + delay && t < begins_ + spec_.duration_s;
  }
  FaultSpec spec_;
  double link_loss_after_;
  double begins_ = kNever;
};

// A touchdown faster than this is a fall, whoever stopped the motors: a blind descent's stop
// from its last 0.2 m comes down at about 2 m/s, a vehicle whose own watchdog stopped it in
// the air at a metre or more at 4.5 m/s and over.
inline constexpr double kFallSpeed = 2.5;  // m/s

// How a flight that the fault reached ended: from the pipeline's final state, whether the
// vehicle crashed (touched the floor in flight other than by landing), the fastest touchdown
// after the fault began (m/s, the simulator's truth) and the last fault raised.
FailsafeOutcome classify(trial::State final_state, bool crashed, double touchdown_speed,
                         flight::Fault last_fault);

}  // namespace hoop::sim
