#include "core/trial/state_machine.hpp"

#include <gtest/gtest.h>

#include <map>
#include <utility>

namespace hoop::trial {
namespace {

using S = State;
using E = Event;

std::vector<State> all_states() {
  std::vector<State> out;
  for (int i = 0; i < kStateCount; ++i) out.push_back(static_cast<State>(i));
  return out;
}
std::vector<Event> all_events() {
  std::vector<Event> out;
  for (int i = 0; i < kEventCount; ++i) out.push_back(static_cast<Event>(i));
  return out;
}

// The oracle, written out from docs/design.md independently of the table: every allowed
// (state, event) pair besides kill, fault and mocap_lost, and where it leads.
const std::map<std::pair<State, Event>, State> kAllowed{
    {{S::kDisarmed, E::kArm}, S::kArmed},
    {{S::kArmed, E::kDisarm}, S::kDisarmed},
    {{S::kArmed, E::kTakeoff}, S::kTakingOff},
    {{S::kTakingOff, E::kReachedHover}, S::kHovering},
    {{S::kHovering, E::kTrigger}, S::kWaitingForThrow},
    {{S::kWaitingForThrow, E::kThrowDetected}, S::kTracking},
    {{S::kWaitingForThrow, E::kThrowTimeout}, S::kHovering},
    {{S::kTracking, E::kCommit}, S::kCommitted},
    {{S::kTracking, E::kPassed}, S::kGoalHover},
    {{S::kCommitted, E::kPassed}, S::kGoalHover},
    {{S::kGoalHover, E::kTrialComplete}, S::kHovering},
    {{S::kLanding, E::kLanded}, S::kDisarmed},
    {{S::kEmergency, E::kDisarm}, S::kDisarmed},
    {{S::kTakingOff, E::kLand}, S::kLanding},
    {{S::kHovering, E::kLand}, S::kLanding},
    {{S::kWaitingForThrow, E::kLand}, S::kLanding},
    {{S::kTracking, E::kLand}, S::kLanding},
    {{S::kCommitted, E::kLand}, S::kLanding},
    {{S::kGoalHover, E::kLand}, S::kLanding},
    {{S::kBlindDescent, E::kMocapRegained}, S::kLanding},
    {{S::kBlindDescent, E::kDescentEnded}, S::kEmergency},
    {{S::kDisarmed, E::kTakeOver}, S::kLanding},
};

bool applies_everywhere(Event e) {
  return e == E::kKill || e == E::kFault || e == E::kMocapLost;
}

TEST(TrialStateMachine, EveryPairIsAllowedOrRefusedExactlyAsDesigned) {
  int allowed = 0, refused = 0;
  for (const State s : all_states()) {
    for (const Event e : all_events()) {
      if (applies_everywhere(e)) continue;
      const auto next = transition(s, e, FailsafeAction::kLand);
      const auto it = kAllowed.find({s, e});
      if (it != kAllowed.end()) {
        ASSERT_TRUE(next) << to_string(s) << " + " << to_string(e) << ": " << next.error().reason;
        EXPECT_EQ(*next, it->second) << to_string(s) << " + " << to_string(e);
        ++allowed;
      } else {
        ASSERT_FALSE(next) << to_string(s) << " + " << to_string(e) << " must be refused";
        EXPECT_EQ(next.error().state, s);
        EXPECT_EQ(next.error().event, e);
        EXPECT_FALSE(next.error().reason.empty());
        ++refused;
      }
    }
  }
  EXPECT_EQ(allowed, 22);
  EXPECT_EQ(refused, kStateCount * (kEventCount - 3) - 22);
}

TEST(TrialStateMachine, KillAlwaysWorks) {
  for (const State s : all_states()) {
    for (const auto failsafe : {FailsafeAction::kLand, FailsafeAction::kStop}) {
      const auto next = transition(s, E::kKill, failsafe);
      ASSERT_TRUE(next);
      EXPECT_EQ(*next, S::kEmergency) << to_string(s);
    }
  }
}

TEST(TrialStateMachine, FaultsTakeTheConfiguredFailsafeInFlightAndDisarmOnTheGround) {
  for (const State s : all_states()) {
    const auto land = transition(s, E::kFault, FailsafeAction::kLand);
    const auto stop = transition(s, E::kFault, FailsafeAction::kStop);
    if (s == S::kEmergency) {
      EXPECT_FALSE(land);
      EXPECT_FALSE(stop);
    } else if (is_flying(s)) {
      // A descent already under way goes on; anything else lands.
      EXPECT_EQ(land.value(), s == S::kBlindDescent ? S::kBlindDescent : S::kLanding)
          << to_string(s);
      EXPECT_EQ(stop.value(), S::kEmergency) << to_string(s);
    } else {
      EXPECT_EQ(land.value(), S::kDisarmed) << to_string(s);
      EXPECT_EQ(stop.value(), S::kDisarmed) << to_string(s);
    }
  }
}

// Without position nothing is flown on it, the guided landing included: in flight the vehicle
// descends blind (or stops, with the stop failsafe); on the ground there is nothing to do.
TEST(TrialStateMachine, LosingMocapInFlightIsABlindDescentOrAStopEvenWhileLanding) {
  for (const State s : all_states()) {
    const auto land = transition(s, E::kMocapLost, FailsafeAction::kLand);
    const auto stop = transition(s, E::kMocapLost, FailsafeAction::kStop);
    if (is_flying(s) && s != S::kBlindDescent) {
      EXPECT_EQ(land.value(), S::kBlindDescent) << to_string(s);
      EXPECT_EQ(stop.value(), S::kEmergency) << to_string(s);
    } else {
      EXPECT_FALSE(land) << to_string(s);
      EXPECT_FALSE(stop) << to_string(s);
    }
  }
  EXPECT_TRUE(is_flying(S::kBlindDescent));
  EXPECT_TRUE(is_descending(S::kBlindDescent));
  EXPECT_TRUE(is_descending(S::kLanding));
  EXPECT_FALSE(is_descending(S::kHovering));
  for (int i = 0; i < kStateCount; ++i) {
    const auto s = static_cast<S>(i);
    const bool dash = s == S::kTracking || s == S::kCommitted || s == S::kGoalHover;
    EXPECT_EQ(is_trial_flight(s), dash) << to_string(s);
    if (dash) {
      EXPECT_TRUE(is_flying(s) && !is_descending(s)) << to_string(s);
    }
  }
  EXPECT_EQ(to_string(S::kBlindDescent), "BlindDescent");
}

TEST(TrialStateMachine, TriggerOnlyFromHoveringAndTheRefusalSaysSo) {
  for (const State s : all_states()) {
    EXPECT_EQ(static_cast<bool>(transition(s, E::kTrigger, FailsafeAction::kLand)),
              s == S::kHovering)
        << to_string(s);
  }
  const auto refused = transition(S::kTakingOff, E::kTrigger, FailsafeAction::kLand);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().reason, "it is accepted only in Hovering");
}

TEST(TrialStateMachine, AWholeTrialWalksTheDesignedSequence) {
  const std::vector<std::pair<Event, State>> trial{{E::kArm, S::kArmed},
                                                   {E::kTakeoff, S::kTakingOff},
                                                   {E::kReachedHover, S::kHovering},
                                                   {E::kTrigger, S::kWaitingForThrow},
                                                   {E::kThrowDetected, S::kTracking},
                                                   {E::kCommit, S::kCommitted},
                                                   {E::kPassed, S::kGoalHover},
                                                   {E::kLand, S::kLanding},
                                                   {E::kLanded, S::kDisarmed}};
  State s = S::kDisarmed;
  for (const auto& [event, expected] : trial) {
    const auto next = transition(s, event, FailsafeAction::kLand);
    ASSERT_TRUE(next) << to_string(s) << " + " << to_string(event);
    EXPECT_EQ(*next, expected);
    s = *next;
  }
}

TEST(TrialStateMachine, NamesAreDistinctAndReadable) {
  EXPECT_EQ(to_string(S::kWaitingForThrow), "WaitingForThrow");
  EXPECT_EQ(to_string(E::kThrowDetected), "throw_detected");
  EXPECT_EQ(to_string(E::kFault), "fault");
  EXPECT_TRUE(is_flying(S::kLanding));
  EXPECT_FALSE(is_flying(S::kArmed));
}

}  // namespace
}  // namespace hoop::trial
