#include "core/trial/state_machine.hpp"

#include <array>

namespace hoop::trial {

namespace {

struct Row {
  State from;
  Event event;
  State to;
};

using S = State;
using E = Event;

// Every allowed transition but kill, fault and mocap_lost, which apply everywhere (see
// transition()).
constexpr std::array kTable{
    Row{S::kDisarmed, E::kArm, S::kArmed},
    Row{S::kArmed, E::kDisarm, S::kDisarmed},
    Row{S::kArmed, E::kTakeoff, S::kTakingOff},
    Row{S::kTakingOff, E::kReachedHover, S::kHovering},
    Row{S::kTakingOff, E::kLand, S::kLanding},
    Row{S::kHovering, E::kTrigger, S::kWaitingForThrow},
    Row{S::kHovering, E::kLand, S::kLanding},
    Row{S::kWaitingForThrow, E::kThrowDetected, S::kTracking},
    Row{S::kWaitingForThrow, E::kThrowTimeout, S::kHovering},
    Row{S::kWaitingForThrow, E::kLand, S::kLanding},
    Row{S::kTracking, E::kCommit, S::kCommitted},
    Row{S::kTracking, E::kPassed, S::kGoalHover},
    Row{S::kTracking, E::kLand, S::kLanding},
    Row{S::kCommitted, E::kPassed, S::kGoalHover},
    Row{S::kCommitted, E::kLand, S::kLanding},
    Row{S::kGoalHover, E::kTrialComplete, S::kHovering},
    Row{S::kGoalHover, E::kLand, S::kLanding},
    Row{S::kLanding, E::kLanded, S::kDisarmed},
    Row{S::kEmergency, E::kDisarm, S::kDisarmed},
    Row{S::kBlindDescent, E::kMocapRegained, S::kLanding},
    Row{S::kBlindDescent, E::kDescentEnded, S::kEmergency},
    Row{S::kDisarmed, E::kTakeOver, S::kLanding},
};

constexpr std::array<std::string_view, kStateCount> kStateNames{
    "Disarmed",  "Armed",     "TakingOff", "Hovering",  "WaitingForThrow", "Tracking",
    "Committed", "GoalHover", "Landing",   "Emergency", "BlindDescent"};

constexpr std::array<std::string_view, kEventCount> kEventNames{
    "arm",           "disarm",   "takeoff",       "trigger",
    "land",          "kill",     "reached_hover", "throw_detected",
    "throw_timeout", "commit",   "passed",        "trial_complete",
    "landed",        "fault",    "mocap_lost",    "mocap_regained",
    "descent_ended", "take_over"};

// Why an event is refused where it is, one sentence per event.
constexpr std::array<std::string_view, kEventCount> kWhereAccepted{
    "it is accepted only in Disarmed",
    "it is accepted only on the ground (Armed) or in Emergency",
    "it is accepted only in Armed",
    "it is accepted only in Hovering",
    "it is accepted only in flight, before Landing",
    "",  // kill is never refused
    "it is accepted only in TakingOff",
    "it is accepted only in WaitingForThrow",
    "it is accepted only in WaitingForThrow",
    "it is accepted only in Tracking",
    "it is accepted only in Tracking or Committed",
    "it is accepted only in GoalHover",
    "it is accepted only in Landing",
    "a fault is already being handled in Emergency",
    "the quad's mocap is already lost, or the vehicle is not in the air",
    "it is accepted only in BlindDescent",
    "it is accepted only in BlindDescent",
    "it is accepted only at start-up, in Disarmed",
};

constexpr std::size_t index(State s) {
  return static_cast<std::size_t>(s);
}
constexpr std::size_t index(Event e) {
  return static_cast<std::size_t>(e);
}

}  // namespace

std::string_view to_string(State state) {
  return kStateNames[index(state)];
}
std::string_view to_string(Event event) {
  return kEventNames[index(event)];
}

bool is_flying(State state) {
  switch (state) {
    case S::kTakingOff:
    case S::kHovering:
    case S::kWaitingForThrow:
    case S::kTracking:
    case S::kCommitted:
    case S::kGoalHover:
    case S::kLanding:
    case S::kBlindDescent:
      return true;
    default:
      return false;
  }
}

bool is_descending(State state) {
  return state == S::kLanding || state == S::kBlindDescent;
}

bool is_trial_flight(State state) {
  return state == S::kTracking || state == S::kCommitted || state == S::kGoalHover;
}

Result<State, Refusal> transition(State state, Event event, FailsafeAction failsafe) {
  if (event == E::kKill) return S::kEmergency;
  if (event == E::kFault) {
    if (state == S::kEmergency) return Refusal{state, event, kWhereAccepted[index(event)]};
    if (!is_flying(state)) return S::kDisarmed;
    if (failsafe == FailsafeAction::kStop) return S::kEmergency;
    // Landing and the blind descent already are the gentle failsafe: they go on.
    return is_descending(state) ? state : S::kLanding;
  }
  if (event == E::kMocapLost) {
    // No position: nothing may be flown on it, the guided landing included.
    if (!is_flying(state) || state == S::kBlindDescent) {
      return Refusal{state, event, kWhereAccepted[index(event)]};
    }
    return failsafe == FailsafeAction::kStop ? S::kEmergency : S::kBlindDescent;
  }
  for (const Row& row : kTable) {
    if (row.from == state && row.event == event) return row.to;
  }
  return Refusal{state, event, kWhereAccepted[index(event)]};
}

}  // namespace hoop::trial
