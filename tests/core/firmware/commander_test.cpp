// The commander and supervisor against the firmware's figures (supervisor.c: 25 Hz,
// COMMANDER_WDT_TIMEOUT_STABILIZE 500 ms, COMMANDER_WDT_TIMEOUT_SHUTDOWN 2000 ms,
// IS_FLYING_HYSTERESIS_THRESHOLD 2000 ms, the tumble check's 0.5 g / 1 s and -0.2 g / 0.1 s).

#include "core/firmware/commander.hpp"

#include <gtest/gtest.h>

namespace hoop::firmware {
namespace {

using firmware::LegacySetpoint;

TEST(Commander, TheWatchdogActsOnTheSupervisorsTicks) {
  Commander c;
  c.legacy({}, 0.0);
  c.legacy({8, 0, 0, 40000}, 0.1);
  // 500 ms after the setpoint is 0.6 s; the supervisor sees it at its next 40 ms tick.
  c.advance(0.61);
  EXPECT_EQ(c.watchdog(0.61), CommanderWatchdog::kActive) << "0.6 s is no tick: 0.56 is";
  c.advance(0.64);
  EXPECT_EQ(c.watchdog(0.64), CommanderWatchdog::kLevelled);
  EXPECT_EQ(c.in_effect(0.64), (LegacySetpoint{0, 0, 0, 40000}));
  c.advance(2.11);
  EXPECT_FALSE(c.locked()) << "2.1 s is a tick, but the age there is exactly 2 s";
  c.advance(2.12);
  EXPECT_TRUE(c.locked());
  EXPECT_EQ(c.in_effect(2.12).thrust, 0);
}

// Simplified on purpose: a fresh setpoint is in effect at once, where the firmware keeps its
// level-out until the supervisor's next tick (at most 40 ms later).
TEST(Commander, AFreshSetpointEndsTheLevelOut) {
  Commander c;
  c.legacy({}, 0.0);
  c.legacy({8, 0, 0, 40000}, 0.1);
  c.advance(0.8);
  ASSERT_EQ(c.watchdog(0.8), CommanderWatchdog::kLevelled);
  c.legacy({8, 0, 0, 40000}, 0.81);
  EXPECT_EQ(c.in_effect(0.81).roll_deg, 8.0f);
}

TEST(Commander, ThrustZeroThenSilenceOnTheGroundIsNotLocked) {
  Commander c;
  c.legacy({}, 0.0);
  c.legacy({0, 0, 0, 30000}, 0.1);
  c.legacy({0, 0, 0, 30000}, 1.0);
  c.legacy({}, 1.01);  // landed: thrust 0, then nothing
  c.advance(10.0);
  EXPECT_FALSE(c.locked());
  EXPECT_FALSE(c.flying(10.0));
  c.legacy({0, 0, 0, 30000}, 10.0);
  EXPECT_EQ(c.in_effect(10.0).thrust, 30000);
}

// Before 2023.06 the commander nulled a 2 s old setpoint in any state, and nothing locked.
TEST(Commander, BeforeTheSupervisorTheTimeoutOnlyNullsTheSetpoint) {
  Commander c(false, false);
  c.legacy({}, 0.0);
  c.legacy({0, 0, 0, 40000}, 0.1);
  c.advance(2.2);
  EXPECT_FALSE(c.locked());
  EXPECT_EQ(c.in_effect(2.2).thrust, 0);
  c.legacy({0, 0, 0, 40000}, 2.3);
  EXPECT_EQ(c.in_effect(2.3).thrust, 40000) << "flies again";
}

TEST(Commander, FlyingLastsTwoSecondsAfterTheMotorsStop) {
  Commander c;
  c.legacy({}, 0.0);
  c.legacy({0, 0, 0, 30000}, 0.1);
  c.legacy({}, 0.5);
  c.advance(2.4);
  EXPECT_TRUE(c.flying(2.4));
  c.advance(2.6);
  EXPECT_FALSE(c.flying(2.6));
}

TEST(Commander, LockCutAndClamp) {
  Commander c;
  c.legacy({5, 0, 0, 30000}, 0.0);
  EXPECT_TRUE(c.thrust_locked());
  EXPECT_EQ(c.in_effect(0.0).thrust, 0);
  c.legacy({}, 0.01);
  c.legacy({0, 0, 0, 999}, 0.02);
  EXPECT_EQ(c.in_effect(0.02).thrust, 0);
  c.legacy({0, 0, 0, 65000}, 0.03);
  EXPECT_EQ(c.in_effect(0.03).thrust, 60000);
}

TEST(Commander, TiltedForOverASecondInFlightIsACrash) {
  Commander c;
  c.legacy({}, 0.0);
  c.legacy({0, 0, 0, 40000}, 0.04);
  c.sense(0.7, 0.0, 0.45);  // tipped about 60°
  for (double t = 0.08; t < 1.0; t += 0.04) c.legacy({0, 0, 0, 40000}, t);
  EXPECT_FALSE(c.crashed());
  for (double t = 1.0; t < 1.3; t += 0.04) c.legacy({0, 0, 0, 40000}, t);
  EXPECT_TRUE(c.crashed());
  EXPECT_EQ(c.in_effect(1.3).thrust, 0);
  EXPECT_FALSE(c.request_recovery()) << "still tipped";
  c.sense(0.0, 0.0, 1.0);
  EXPECT_TRUE(c.request_recovery());
  EXPECT_FALSE(c.crashed());
}

TEST(Commander, UpsideDownForATenthOfASecondIsACrash) {
  Commander c;
  c.legacy({}, 0.0);
  c.legacy({0, 0, 0, 40000}, 0.04);
  c.sense(0.0, 0.0, -0.5);
  c.legacy({0, 0, 0, 40000}, 0.12);
  EXPECT_FALSE(c.crashed());
  c.legacy({0, 0, 0, 40000}, 0.2);
  EXPECT_TRUE(c.crashed());
}

TEST(Commander, FreeFallIsAValidFlightMode) {
  Commander c;
  c.legacy({}, 0.0);
  c.legacy({0, 0, 0, 40000}, 0.04);
  c.sense(0.02, 0.0, 0.03);
  for (double t = 0.08; t < 2.0; t += 0.04) c.legacy({0, 0, 0, 40000}, t);
  EXPECT_FALSE(c.crashed());
}

TEST(Commander, TheEmergencyStopsWatchdogFiresAfterASecond) {
  Commander c;
  c.legacy({}, 0.0);
  c.kick_emergency_stop_watchdog(0.1);
  c.advance(1.08);
  EXPECT_FALSE(c.emergency_stopped());
  c.advance(1.12);
  EXPECT_TRUE(c.emergency_stopped());
  EXPECT_FALSE(c.request_arming(true));
}

}  // namespace
}  // namespace hoop::firmware
