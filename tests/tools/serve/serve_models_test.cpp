// hoopsim serve's small models: the throw triggers (once per run, the hover timer).

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "tools/hoopsim/serve/throw_control.hpp"

namespace hoop::tools {
namespace {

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

// The delay is the config's (sim.throw_delay) or the command line's, never the thrower's own.
TEST(ThrowControl, ADelayLeftUnsetIsRefusedWithItsValue) {
  for (const double delay : {std::nan(""), -0.1}) {
    try {
      ThrowControl c({0, 0, 1}, delay, -1.0);
      ADD_FAILURE() << "accepted a throw delay of " << delay;
    } catch (const std::invalid_argument& e) {
      const std::string value = std::isnan(delay) ? "nan" : "-0.1";
      EXPECT_NE(std::string(e.what()).find("throw delay " + value), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hoop::tools
