#include "core/sim/fault_injection.hpp"

namespace hoop::sim {

std::string_view to_string(InjectedFault kind) {
  switch (kind) {
    case InjectedFault::kNone:
      return "none";
    case InjectedFault::kLinkLoss:
      return "link_loss";
    case InjectedFault::kLowBattery:
      return "low_battery";
    case InjectedFault::kMocapStale:
      return "mocap_stale";
  }
  return "?";
}

std::string_view to_string(FailsafeOutcome outcome) {
  switch (outcome) {
    case FailsafeOutcome::kNone:
      return "none";
    case FailsafeOutcome::kLanded:
      return "landed";
    case FailsafeOutcome::kStopped:
      return "stopped";
    case FailsafeOutcome::kFell:
      return "fell";
    case FailsafeOutcome::kKeptFlying:
      return "kept_flying";
  }
  return "?";
}

FailsafeOutcome classify(trial::State final_state, bool crashed, double touchdown_speed,
                         flight::Fault last_fault) {
  // The pipeline knows it fell when the floor came ahead of its landing's reference; the
  // simulator knows how hard it came down.
  if (crashed || touchdown_speed > kFallSpeed || last_fault == flight::Fault::kFell) {
    return FailsafeOutcome::kFell;
  }
  if (final_state == trial::State::kEmergency) return FailsafeOutcome::kStopped;
  if (final_state == trial::State::kDisarmed) return FailsafeOutcome::kLanded;
  // Still in the air at the trial's end, a failsafe's descent included: it did not end the
  // flight within the trial's window, which on hardware is a battery's worth of flying.
  return FailsafeOutcome::kKeptFlying;
}

}  // namespace hoop::sim
