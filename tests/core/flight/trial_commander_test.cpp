// The trial commander (core/flight/trial_commander.hpp) on typed facts alone: arming through the
// checks, each failsafe it raises, the order of the transitions it reports, and its fault record.

#include "core/flight/trial_commander.hpp"
#include "tests/core/flight/arming_fixtures.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hoop::flight {
namespace {

using trial::Event;
using trial::FailsafeAction;
using trial::State;

struct Entries final : StateEntry {
  std::vector<std::pair<State, State>> seen;
  const TrialCommander* commander = nullptr;  // to read its fault count as it tells
  std::vector<int> faults_told;
  void enter(State from, State to) override {
    seen.emplace_back(from, to);
    if (commander) faults_told.push_back(commander->faults());
  }
};

using testing::ready;  // facts that pass every check

TrialCommanderSettings settings(FailsafeAction failsafe = FailsafeAction::kLand) {
  TrialCommanderSettings s;
  s.failsafe = failsafe;
  s.arming = {3.8, firmware::PowerPath::kLinear120};
  s.battery_land = 3.4;
  s.geofence_min = {-3, -3, 0};
  s.geofence_max = {3, 3, 3.5};
  return s;
}

// In the air, fresh mocap inside the fence.
const FlightFacts kInside{true, {0.0, 0.0, 1.5}};

struct Flying {
  explicit Flying(FailsafeAction failsafe = FailsafeAction::kLand)
      : commander(settings(failsafe), entries) {
    EXPECT_TRUE(commander.command(Event::kArm, ready()));
    EXPECT_TRUE(commander.command(Event::kTakeoff, ready()));
    EXPECT_TRUE(commander.event(Event::kReachedHover));
    EXPECT_EQ(commander.state(), State::kHovering);
    entries.seen.clear();
  }
  Entries entries;
  TrialCommander commander;
};

TEST(TrialCommander, AnArmThatFailsACheckIsRefusedWithItsReason) {
  Entries entries;
  TrialCommander c(settings(), entries);
  ArmingFacts f = ready();
  f.hoop_tracked = false;
  const auto refused = c.command(Event::kArm, f);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().reason, describe(ArmCheck::kHoopTracked));
  EXPECT_EQ(c.last_arm_refusal(), ArmCheck::kHoopTracked);
  EXPECT_EQ(c.state(), State::kDisarmed);
  EXPECT_TRUE(entries.seen.empty());

  ASSERT_TRUE(c.command(Event::kArm, ready()));
  EXPECT_FALSE(c.last_arm_refusal());
  EXPECT_EQ(entries.seen,
            (std::vector<std::pair<State, State>>{{State::kDisarmed, State::kArmed}}));
}

// The settings carry no values of their own: each number the config fills is refused unset.
TEST(TrialCommander, ANumberLeftUnsetIsRefusedByName) {
  Entries entries;
  auto refused = [&](const TrialCommanderSettings& s, const char* name) {
    EXPECT_THAT([&] { TrialCommander c(s, entries); },
                ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(name)));
  };
  refused(TrialCommanderSettings{}, "battery_arm_min");
  TrialCommanderSettings s = settings();
  s.battery_land = NAN;
  refused(s, "battery_land");
  s = settings();
  s.geofence_max[2] = NAN;
  refused(s, "geofence");
  s = settings();
  s.geofence_max = s.geofence_min;
  refused(s, "geofence");
}

TEST(TrialCommander, TakeOverIsNotAnOperatorCommand) {
  Entries entries;
  TrialCommander c(settings(), entries);
  EXPECT_FALSE(c.command(Event::kTakeOver, ready()));
  EXPECT_TRUE(c.event(Event::kTakeOver)) << "the start-up's own event";
  EXPECT_EQ(c.state(), State::kLanding);
}

TEST(TrialCommander, ALostLinkInFlightLands) {
  Flying f;
  f.entries.commander = &f.commander;
  VehicleHealth lost;
  lost.link_alive = false;
  f.commander.on_vehicle(lost);
  f.commander.check_failsafes(kInside);
  EXPECT_EQ(f.commander.state(), State::kLanding);
  EXPECT_EQ(f.commander.last_fault(), Fault::kLinkLost);
  EXPECT_EQ(f.commander.faults(), 1);
  EXPECT_EQ(f.entries.faults_told, std::vector<int>{1}) << "counted before the entry is told";
  f.commander.check_failsafes(kInside);
  EXPECT_EQ(f.commander.faults(), 1) << "the landing goes on without the link";
}

TEST(TrialCommander, ABatteryBelowTheLandingVoltageLandsAndAnUnknownOneDoesNot) {
  Flying f;
  VehicleHealth h;
  h.battery_v = NAN;
  f.commander.on_vehicle(h);
  f.commander.check_failsafes(kInside);
  EXPECT_EQ(f.commander.state(), State::kHovering);
  h.battery_v = 3.39;
  f.commander.on_vehicle(h);
  f.commander.check_failsafes(kInside);
  EXPECT_EQ(f.commander.state(), State::kLanding);
  EXPECT_EQ(f.commander.last_fault(), Fault::kBatteryLow);
}

TEST(TrialCommander, StaleMocapIsTheBlindDescentAndFreshMocapHandsBackTheLanding) {
  Flying f;
  f.commander.check_failsafes({false, {0, 0, 1.5}});
  EXPECT_EQ(f.commander.state(), State::kBlindDescent);
  EXPECT_EQ(f.commander.last_fault(), Fault::kMocapStale);
  f.commander.check_failsafes(kInside);
  EXPECT_EQ(f.commander.state(), State::kLanding);
  EXPECT_EQ(f.entries.seen,
            (std::vector<std::pair<State, State>>{{State::kHovering, State::kBlindDescent},
                                                  {State::kBlindDescent, State::kLanding}}));
}

TEST(TrialCommander, StaleMocapWithTheStopFailsafeStops) {
  Flying f(FailsafeAction::kStop);
  f.commander.check_failsafes({false, {0, 0, 1.5}});
  EXPECT_EQ(f.commander.state(), State::kEmergency);
}

TEST(TrialCommander, TheGeofenceTakesTheFailsafeAndStopsADescentThatLeavesIt) {
  Flying f;
  f.commander.check_failsafes({true, {0, 0, 3.5 + TrialCommander::kFenceSlack * 0.5}});
  EXPECT_EQ(f.commander.state(), State::kHovering) << "inside the slack";
  f.commander.check_failsafes({true, {3.1, 0, 1.5}});
  EXPECT_EQ(f.commander.state(), State::kLanding);
  EXPECT_EQ(f.commander.last_fault(), Fault::kGeofence);
  f.commander.check_failsafes({true, {3.2, 0, 1.5}});
  EXPECT_EQ(f.commander.state(), State::kEmergency) << "a landing outside the fence is no landing";
  EXPECT_EQ(f.commander.faults(), 2);
}

TEST(TrialCommander, OneCheckCanMakeTwoChangesAndReportsBothInOrder) {
  Flying f;
  VehicleHealth lost;
  lost.link_alive = false;
  f.commander.on_vehicle(lost);
  f.commander.check_failsafes({true, {-3.5, 0, 1.5}});
  EXPECT_EQ(f.entries.seen,
            (std::vector<std::pair<State, State>>{{State::kHovering, State::kLanding},
                                                  {State::kLanding, State::kEmergency}}));
  EXPECT_EQ(f.commander.last_fault(), Fault::kGeofence);
}

TEST(TrialCommander, NothingIsRaisedOnTheGround) {
  Entries entries;
  TrialCommander c(settings(), entries);
  VehicleHealth lost;
  lost.link_alive = false;
  c.on_vehicle(lost);
  c.check_failsafes({false, {9, 9, 9}});
  EXPECT_EQ(c.state(), State::kDisarmed);
  EXPECT_EQ(c.faults(), 0);
}

TEST(TrialCommander, AFaultFoundAfterTheFactIsRecordedWithoutATransition) {
  Flying f;
  f.commander.record(Fault::kFell);
  EXPECT_EQ(f.commander.state(), State::kHovering);
  EXPECT_EQ(f.commander.faults(), 1);
  EXPECT_EQ(f.commander.last_fault(), Fault::kFell);
  EXPECT_TRUE(f.entries.seen.empty());
}

TEST(TrialCommander, ARefusedTransitionChangesNothing) {
  Flying f;
  EXPECT_FALSE(f.commander.event(Event::kCommit));
  EXPECT_EQ(f.commander.state(), State::kHovering);
  EXPECT_TRUE(f.entries.seen.empty());
}

}  // namespace
}  // namespace hoop::flight
