// hoopsim serve's small models: the battery's discharge, when setpoints reach the world's
// plant, and the throw triggers (once per run, the hover timer).

#include <gtest/gtest.h>

#include <cmath>

#include "tools/hoopsim/serve/battery_model.hpp"
#include "tools/hoopsim/serve/setpoint_relay.hpp"
#include "tools/hoopsim/serve/throw_control.hpp"

namespace hoop::tools {
namespace {

TEST(BatteryModel, FallsOnlyWhileTheMotorsRunDownToTheFloor) {
  BatteryModel b;
  EXPECT_DOUBLE_EQ(b.volts(), 4.15);
  b.advance(120.0, false);
  EXPECT_DOUBLE_EQ(b.volts(), 4.15);
  b.advance(30.0, true);  // half a minute: 0.05 V
  EXPECT_NEAR(b.volts(), 4.10, 1e-12);
  b.advance(3600.0, true);
  EXPECT_DOUBLE_EQ(b.volts(), 3.0);
}

TEST(SetpointRelay, EveryArrivalChangesAndARefresh) {
  SetpointRelay r;
  const control::LegacySetpoint zero{};
  control::LegacySetpoint hover{};
  hover.thrust = 40000;
  EXPECT_TRUE(r.due(0.000, zero, NAN));    // the first: the plant starts fed
  EXPECT_FALSE(r.due(0.001, zero, NAN));   // nothing new
  EXPECT_TRUE(r.due(0.010, zero, 0.010));  // a setpoint arrived, even one equal to the last
  EXPECT_FALSE(r.due(0.011, zero, 0.010));
  EXPECT_TRUE(r.due(0.020, hover, 0.020));
  // No new packet, but the emulator's watchdog levelled or cut: the change goes out.
  EXPECT_TRUE(r.due(0.600, zero, 0.020));
  EXPECT_FALSE(r.due(0.700, zero, 0.020));
  // Silence: a refresh every kRefreshS keeps the plant's own watchdog from firing.
  EXPECT_TRUE(r.due(0.600 + SetpointRelay::kRefreshS, zero, 0.020));
  EXPECT_LT(SetpointRelay::kRefreshS, 0.5);
}

TEST(ThrowControl, OncePerRunWithTheDelay) {
  ThrowControl c({-1, 0, 2}, 0.5, -1.0);
  EXPECT_FALSE(c.thrown());
  const ThrowDecision first = c.request(ThrowTrigger::kParam, 10.0);
  EXPECT_TRUE(first.accepted);
  EXPECT_DOUBLE_EQ(first.release_time, 10.5);
  const ThrowDecision again = c.request(ThrowTrigger::kSignal, 12.0);
  EXPECT_FALSE(again.accepted);
  EXPECT_DOUBLE_EQ(again.release_time, 10.5);  // says when the one throw was
  EXPECT_STREQ(to_string(ThrowTrigger::kSignal), "signal");
}

TEST(ThrowControl, TimerCountsFromAHoldOfOneSecondNearTheStart) {
  const Eigen::Vector3d start(-1, 0, 2);
  ThrowControl c(start, 0.5, 2.0);
  EXPECT_FALSE(c.observe(0.0, {-1, 0, 0}));  // on the floor
  EXPECT_FALSE(c.observe(1.0, start + Eigen::Vector3d(0, 0, 0.05)));
  EXPECT_FALSE(c.observe(1.25, start + Eigen::Vector3d(0, 0.2, 0)));  // drifted off: starts over
  EXPECT_FALSE(c.observe(1.5, start));
  EXPECT_FALSE(c.observe(2.25, start));
  EXPECT_FALSE(c.hovering_since());
  EXPECT_FALSE(c.observe(2.5, start));
  ASSERT_TRUE(c.hovering_since());
  EXPECT_DOUBLE_EQ(*c.hovering_since(), 2.5);
  EXPECT_FALSE(c.observe(4.25, start + Eigen::Vector3d(1, 0, 0)));  // hovering was established
  const auto fired = c.observe(4.5, start);
  ASSERT_TRUE(fired);
  EXPECT_TRUE(fired->accepted);
  EXPECT_DOUBLE_EQ(fired->release_time, 4.5);  // no throw delay: the timer says when
  EXPECT_FALSE(c.observe(5.0, start));         // once
}

TEST(ThrowControl, NoTimerWithoutThrowAfterAndNoneAfterAnotherTrigger) {
  const Eigen::Vector3d start(0, 0, 1);
  ThrowControl none(start, 0.5, -1.0);
  for (double t = 0; t < 10; t += 0.1) EXPECT_FALSE(none.observe(t, start));
  ThrowControl after_param(start, 0.5, 0.0);
  EXPECT_TRUE(after_param.request(ThrowTrigger::kParam, 0.1).accepted);
  for (double t = 0.2; t < 3; t += 0.1) EXPECT_FALSE(after_param.observe(t, start));
}

}  // namespace
}  // namespace hoop::tools
