// The ground's encoding of core's attitude command into the legacy setpoint (to_legacy), and
// the firmware model's reading of it back (from_legacy).
#include <gtest/gtest.h>

#include <cmath>

#include "core/firmware/legacy_setpoint.hpp"
#include "core/firmware/thrust_map.hpp"
#include "io/wire/crtp_commander.hpp"

namespace hoop::io::wire {
namespace {

using control::AttitudeCommand;
using firmware::LegacySetpoint;

const Eigen::Vector3d kDuty(2.130295e-11, 1.032633e-6, 5.484560e-4);
const firmware::ThrustMap kMap(firmware::PowerPath::kRawDuty, kDuty);
const firmware::ThrustMap kLinear(firmware::PowerPath::kLinear120, kDuty);

TEST(LegacySetpoint, SignsFollowTheFirmware) {
  AttitudeCommand forward;  // +θ in the model: thrust tilts to +x
  forward.pitch = 0.1;
  forward.thrust = 0.314;
  EXPECT_LT(to_legacy(forward, kMap).pitch_deg, 0.0) << "nose down is negative legacy pitch";

  AttitudeCommand left;  // −φ in the model: thrust tilts to +y
  left.roll = -0.1;
  EXPECT_NEAR(to_legacy(left, kMap).roll_deg, -0.1 * 180 / M_PI, 1e-4);

  AttitudeCommand ccw;  // +ψ̇: counter-clockwise from above
  ccw.yaw_rate = 1.0;
  EXPECT_NEAR(to_legacy(ccw, kMap).yaw_rate_deg_s, -180 / M_PI, 1e-3)
      << "the firmware negates the wire yaw rate";
}

TEST(LegacySetpoint, ThrustGoesThroughTheInverseMapAndTheFirmwareLimits) {
  AttitudeCommand hover;
  hover.thrust = 0.032 * 9.81;
  const LegacySetpoint s = to_legacy(hover, kMap);
  EXPECT_NEAR(4 * kMap.thrust(s.thrust), hover.thrust, 1e-4);
  EXPECT_EQ(to_legacy(AttitudeCommand{}, kMap), LegacySetpoint{})
      << "no command is the all-zero setpoint: motors off, the thrust lock released";
  AttitudeCommand huge;
  huge.thrust = 5.0;
  EXPECT_EQ(to_legacy(huge, kMap).thrust, firmware::kLegacyThrustMax);
  // On a linear power path 0.314 N is 0.0785 N a motor of the 0.120 N full scale.
  EXPECT_EQ(to_legacy(hover, kLinear).thrust, std::lround(hover.thrust / 4 / 0.120 * 65535));
  EXPECT_EQ(to_legacy(huge, kLinear).thrust, firmware::kLegacyThrustMax);
}

TEST(LegacySetpoint, TheFirmwareCutsBelow1000AndClampsAbove60000) {
  LegacySetpoint low;
  low.thrust = 999;
  EXPECT_EQ(firmware::from_legacy(low).motor_command, 0.0);
  low.thrust = 1000;
  EXPECT_EQ(firmware::from_legacy(low).motor_command, 1000.0);
  low.thrust = 65000;
  EXPECT_EQ(firmware::from_legacy(low).motor_command, 60000.0);
}

TEST(LegacySetpoint, TheFirmwareReadsBackWhatTheGroundSent) {
  AttitudeCommand c;
  c.roll = 0.2;
  c.pitch = -0.15;
  c.yaw_rate = 0.7;
  c.thrust = 0.4;
  const firmware::LegacyTarget t = firmware::from_legacy(to_legacy(c, kMap));
  EXPECT_NEAR(t.roll, c.roll, 1e-6);
  EXPECT_NEAR(t.pitch, c.pitch, 1e-6);
  EXPECT_NEAR(t.yaw_rate, c.yaw_rate, 1e-6);
  EXPECT_NEAR(4 * kMap.thrust(t.motor_command), c.thrust, 1e-4);
}

}  // namespace
}  // namespace hoop::io::wire
