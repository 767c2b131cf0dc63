#pragma once
// The trial's states and the one table that says which event moves which state where
// (docs/design.md "The trial state machine"):
//
//   Disarmed → Armed → TakingOff → Hovering → WaitingForThrow → Tracking → Committed →
//   GoalHover → Hovering (the next trial), and Landing → Disarmed from any state in flight,
//   with Emergency reachable from everywhere.
//
// `kill` always works. `trigger` only from Hovering. A fault in flight takes the configured
// failsafe: land in place (Landing) or stop the motors (Emergency); a fault on the ground
// disarms. Losing the quad's mocap in flight is its own event: with the land failsafe the
// vehicle descends without position (BlindDescent: level attitude, a fixed thrust profile
// from the hover thrust, then the motors stop), back to Landing if mocap returns. A hoopd
// that starts and finds its vehicle already in the air takes it over and lands it (Disarmed
// → Landing). Leaving Emergency takes an explicit disarm.

#include <string_view>

#include "core/util/result.hpp"

namespace hoop::trial {

enum class State {
  kDisarmed,
  kArmed,
  kTakingOff,
  kHovering,
  kWaitingForThrow,
  kTracking,
  kCommitted,
  kGoalHover,
  kLanding,
  kEmergency,
  kBlindDescent,  // no position: level, a fixed thrust profile down, then the motors stop
};
inline constexpr int kStateCount = 11;

enum class Event {
  // Operator commands.
  kArm,  // preflight checks passed (the caller runs them; a failed check never gets here)
  kDisarm,
  kTakeoff,
  kTrigger,
  kLand,
  kKill,
  // What the pipeline observes.
  kReachedHover,   // at the start point, settled
  kThrowDetected,  // the rising hoop passed the start threshold
  kThrowTimeout,   // no throw in time: back to hovering
  kCommit,         // replans done or inside the commit window
  kPassed,         // the crossing is behind us
  kTrialComplete,  // settled at the goal
  kLanded,         // on the ground, motors idle
  kFault,          // lost link, geofence, bad plan, low battery, take-off that fails
  kMocapLost,      // the quad's position is older than the limit: it cannot be flown on
  kMocapRegained,  // fresh mocap of the quad again, during the blind descent
  kDescentEnded,   // the blind descent's profile ran out: the motors stop
  kTakeOver,       // at start-up the vehicle was found in the air with its link up
};
inline constexpr int kEventCount = 18;

enum class FailsafeAction { kLand, kStop };

std::string_view to_string(State state);
std::string_view to_string(Event event);

// True in the states where the vehicle may be in the air.
bool is_flying(State state);
// True in the states that are already a failsafe's way down (Landing, BlindDescent).
bool is_descending(State state);
// True in the trial's own flight, from the throw to the goal (Tracking, Committed, GoalHover).
bool is_trial_flight(State state);

struct Refusal {
  State state;
  Event event;
  // e.g. "trigger is refused in TakingOff: it is accepted only in Hovering"
  std::string_view reason;
};

// The state `event` leads to from `state`, or why it is refused. Pure and allocation-free.
Result<State, Refusal> transition(State state, Event event, FailsafeAction failsafe);

}  // namespace hoop::trial
