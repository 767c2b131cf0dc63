#include "core/control/position_controller.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/firmware/thrust_map.hpp"
#include "core/math/euler_zyx.hpp"
#include "core/model/quad_model.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::control {
namespace {

using Eigen::Vector3d;
using hoop::testing::shipped_gains;

constexpr double kThrustLimit = 0.557;

Measurement at(const Vector3d& p, double yaw = 0.0) {
  Measurement m;
  m.position = p;
  m.euler = {0, 0, yaw};
  return m;
}

TEST(PositionController, OnTheReferenceItReturnsTheFeedForward) {
  PositionController c(shipped_gains(), kThrustLimit);
  Reference r = hover_reference({1, 2, 3}, 0.4, 0.31);
  r.roll = 0.05;
  r.pitch = -0.1;
  Measurement m = at({1, 2, 3}, 0.4);
  m.euler = {r.roll, r.pitch, 0.4};  // on the reference: its attitude too
  const AttitudeCommand cmd = c.update(m, r, 0.01);
  EXPECT_DOUBLE_EQ(cmd.thrust, 0.31);
  EXPECT_DOUBLE_EQ(cmd.roll, 0.05);
  EXPECT_DOUBLE_EQ(cmd.pitch, -0.1);
  EXPECT_DOUBLE_EQ(cmd.yaw_rate, 0.0);
}

// Whatever the yaw, the commanded attitude must tilt the thrust towards the position error:
// checked through the planning model's own thrust axis, not through the controller's signs.
TEST(PositionController, TiltsTheThrustTowardsTheErrorAtAnyYaw) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), offset(-0.5, 0.5);
  for (int trial = 0; trial < 200; ++trial) {
    PositionController c(shipped_gains(), kThrustLimit);
    const double psi = yaw(rng);
    const Vector3d error(offset(rng), offset(rng), 0.0);
    const AttitudeCommand cmd =
        c.update(at({0, 0, 2}, psi), hover_reference(error + Vector3d(0, 0, 2), psi, 0.31), 0.01);
    const Vector3d axis = math::thrust_axis(Vector3d(cmd.roll, cmd.pitch, psi)).axis;
    EXPECT_GT(axis.head<2>().dot(error.head<2>()), 0.0) << "yaw " << psi;
    // And nothing but towards it: the horizontal thrust is parallel to the error.
    const double cross = axis[0] * error[1] - axis[1] * error[0];
    EXPECT_NEAR(cross, 0.0, 0.02 * axis.head<2>().norm() * error.norm()) << "yaw " << psi;
  }
}

// A vehicle still tilting into the plan's attitude gets the thrust that keeps the plan's
// vertical force, not the plan's thrust (which would climb while the attitude lags).
TEST(PositionController, ThrustKeepsThePlannedVerticalForceAtTheActualTilt) {
  PositionController c(shipped_gains(), kThrustLimit);
  Reference r = hover_reference({0, 0, 2}, 0, 0.4);
  r.pitch = 0.6;
  const AttitudeCommand cmd = c.update(at({0, 0, 2}), r, 0.01);  // still level
  EXPECT_NEAR(cmd.thrust, 0.4 * std::cos(0.6), 1e-12);
}

TEST(PositionController, AltitudeErrorRaisesThrustAndTheIntegralIsClamped) {
  TrackingGains g = shipped_gains();
  PositionController c(g, kThrustLimit);
  const Reference r = hover_reference({0, 0, 2}, 0, 0.31);
  const AttitudeCommand low = c.update(at({0, 0, 1.9}), r, 0.01);
  EXPECT_NEAR(low.thrust, 0.31 + g.altitude.kp * 0.1 + g.altitude.ki * 0.1 * 0.01, 1e-12);
  for (int i = 0; i < 100000; ++i) c.update(at({0, 0, 1.9}), r, 0.01);
  EXPECT_DOUBLE_EQ(c.integral(), g.altitude.i_limit);
  c.reset();
  EXPECT_EQ(c.integral(), 0.0);
  const AttitudeCommand far_below = c.update(at({0, 0, -5}), r, 0.01);
  EXPECT_DOUBLE_EQ(far_below.thrust, kThrustLimit) << "saturates at what the rotors give";
  const AttitudeCommand far_above = c.update(at({0, 0, 9}), r, 0.01);
  EXPECT_DOUBLE_EQ(far_above.thrust, 0.0);
}

// The integral set from outside (the thrust scale taking it over) stays within its clamp, and
// a value that is not a number leaves it alone: the 100 Hz path never throws.
TEST(PositionController, ASetIntegralIsClampedAndANonFiniteOneIgnored) {
  TrackingGains g = shipped_gains();
  PositionController c(g, kThrustLimit);
  c.set_integral(-0.01);
  EXPECT_DOUBLE_EQ(c.integral(), -0.01);
  const AttitudeCommand on_ref = c.update(at({0, 0, 2}), hover_reference({0, 0, 2}, 0, 0.31), 0.01);
  EXPECT_NEAR(on_ref.thrust, 0.31 - 0.01, 1e-12) << "the integral is in the thrust";
  c.set_integral(1.0);
  EXPECT_DOUBLE_EQ(c.integral(), g.altitude.i_limit);
  c.set_integral(-1.0);
  EXPECT_DOUBLE_EQ(c.integral(), -g.altitude.i_limit);
  c.set_integral(NAN);
  EXPECT_DOUBLE_EQ(c.integral(), -g.altitude.i_limit);
}

// A quad far above its reference is not sent the firmware's motor cut: the floor holds its
// attitude loop alive (a descent's plan asked for it, and the vehicle tumbled to 66°).
TEST(PositionController, AQuadAboveItsReferenceKeepsTheThrustFloor) {
  PositionController c(shipped_gains(), kThrustLimit, 0.15);
  const Reference r = hover_reference({0, 0, 2}, 0, 0.31);
  EXPECT_DOUBLE_EQ(c.update(at({0, 0, 9}), r, 0.01).thrust, 0.15);
  c.set_thrust_limit(0.1);  // a scale so high that the cap is under the floor
  EXPECT_DOUBLE_EQ(c.update(at({0, 0, 9}), r, 0.01).thrust, 0.1) << "never above the limit";
  c.set_thrust_floor(0.0);  // a take-off or a landing: the whole range
  EXPECT_DOUBLE_EQ(c.update(at({0, 0, 9}), r, 0.01).thrust, 0.0);
  EXPECT_THROW(PositionController(shipped_gains(), kThrustLimit, kThrustLimit),
               std::invalid_argument);
  EXPECT_THROW(PositionController(shipped_gains(), kThrustLimit, -0.1), std::invalid_argument);
}

// A dive the floor has no room left to brake: the whole limit, upright (the 10° the loop always
// keeps for the lateral error), whatever the plan asks for. Without the guard the same tick
// passes the plan's dive on.
TEST(PositionController, AFallTheFloorGuardCannotStopGetsTheWholeLimitUpright) {
  const double hover = 0.032 * 9.81;
  Reference r = hover_reference({0.2, 0, 1.0}, 0.0, 0.42);
  r.pitch = 50.0 * M_PI / 180.0;  // the plan's dive: 0.27 N of vertical force
  r.velocity = {3.0, 0, -3.0};
  Measurement m = at({0.2, 0, 1.0});
  m.velocity = r.velocity;
  m.euler = {0, r.pitch, 0};

  PositionController diving(shipped_gains(), kThrustLimit, 0.15);
  const AttitudeCommand passed = diving.update(m, r, 0.01);
  EXPECT_GT(passed.pitch, 45.0 * M_PI / 180.0);
  EXPECT_LT(passed.thrust * std::cos(passed.pitch), hover);

  PositionController guarded(shipped_gains(), kThrustLimit, 0.15);
  guarded.set_floor_guard(0.3, hover, 9.81);
  const AttitudeCommand braked = guarded.update(m, r, 0.01);
  EXPECT_DOUBLE_EQ(braked.thrust, kThrustLimit);
  EXPECT_NEAR(std::abs(braked.pitch), 10.0 * M_PI / 180.0, 1e-9);

  // High enough to stop in time the dive goes on.
  m.position[2] = r.position[2] = 3.0;
  const AttitudeCommand high = guarded.update(m, r, 0.01);
  EXPECT_GT(high.pitch, 45.0 * M_PI / 180.0);
  // And with the guard lifted (NaN) the low dive does too.
  guarded.set_floor_guard(NAN, hover, 9.81);
  m.position[2] = r.position[2] = 1.0;
  EXPECT_GT(guarded.update(m, r, 0.01).pitch, 45.0 * M_PI / 180.0);
}

// A saturated thrust leaves the horizontal loop the reference's least tilt: 10° in the dash
// (the height first), 30° past the crossing (the fence first). A fall the floor guard brakes
// keeps only 10°, whatever the reference asks.
TEST(PositionController, ASaturatedThrustLeavesTheReferencesLeastTilt) {
  const double hover = 0.032 * 9.81;
  Reference r = hover_reference({-1.0, 0, 2.0}, 0.0, 0.31);  // 1 m behind, 0.6 m above
  Measurement m = at({0.0, 0, 1.4});
  m.velocity = {4.0, 0, -1.5};  // still running on, and falling
  auto tilt = [](const AttitudeCommand& c) {
    return std::acos(std::cos(c.roll) * std::cos(c.pitch));
  };

  PositionController dash(shipped_gains(), kThrustLimit, 0.15);
  const AttitudeCommand height_first = dash.update(m, r, 0.01);
  EXPECT_DOUBLE_EQ(height_first.thrust, kThrustLimit) << "the vertical alone saturates it";
  EXPECT_NEAR(tilt(height_first), Reference::kHeightFirstTilt, 1e-9);

  r.least_tilt = Reference::kBrakingTilt;
  PositionController braking(shipped_gains(), kThrustLimit, 0.15);
  const AttitudeCommand fence_first = braking.update(m, r, 0.01);
  EXPECT_NEAR(tilt(fence_first), Reference::kBrakingTilt, 1e-9);
  EXPECT_LT(fence_first.pitch, 0.0) << "braking, back towards the reference";

  // A least tilt that is not a number is the dash's, not a fault on the 100 Hz path.
  r.least_tilt = NAN;
  PositionController unset(shipped_gains(), kThrustLimit, 0.15);
  EXPECT_NEAR(tilt(unset.update(m, r, 0.01)), Reference::kHeightFirstTilt, 1e-9);

  // Low and falling fast: the guard's upright brake keeps its 10°.
  r.least_tilt = Reference::kBrakingTilt;
  m.position[2] = 0.5;
  m.velocity[2] = -3.0;
  PositionController guarded(shipped_gains(), kThrustLimit, 0.15);
  guarded.set_floor_guard(0.3, hover, 9.81);
  EXPECT_NEAR(tilt(guarded.update(m, r, 0.01)), Reference::kHeightFirstTilt, 1e-9);
}

// The gains are the config's (tracking.*): left unset, the loop is not built, and the refusal
// carries the values.
TEST(PositionController, UnsetGainsAreRefusedWithTheirValues) {
  const auto refusal = [](const TrackingGains& g) -> std::string {
    try {
      PositionController c(g, kThrustLimit);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal(shipped_gains()), "");
  EXPECT_NE(refusal(TrackingGains{}).find("altitude gains kp nan"), std::string::npos)
      << refusal(TrackingGains{});
  TrackingGains g = shipped_gains();
  g.lateral.kd = NAN;
  EXPECT_NE(refusal(g).find("kd nan"), std::string::npos) << refusal(g);
  g = shipped_gains();
  g.max_tilt_deg = NAN;
  EXPECT_NE(refusal(g).find("max_tilt_deg = nan"), std::string::npos) << refusal(g);
}

TEST(PositionController, TiltIsLimitedAndYawTakesTheShortWayRound) {
  TrackingGains g = shipped_gains();
  g.max_tilt_deg = 20;
  PositionController c(g, kThrustLimit);
  const AttitudeCommand cmd =
      c.update(at({0, 0, 2}, -M_PI + 0.1), hover_reference({50, -50, 2}, M_PI - 0.1, 0.31), 0.01);
  EXPECT_NEAR(std::abs(cmd.pitch), 20 * M_PI / 180, 1e-12);
  EXPECT_NEAR(std::abs(cmd.roll), 20 * M_PI / 180, 1e-12);
  EXPECT_NEAR(cmd.yaw_rate, -0.2 * g.yaw_kp, 1e-12) << "from −π+0.1 to π−0.1 is −0.2 rad";
}

TEST(PositionController, ClosesTheLoopOnThePlanningModel) {
  // Not the plant (that is the simulated world's job): a sanity check that the gains and
  // signs hold a hover and remove an offset when attitude follows the command at once.
  const model::QuadParams params = hoop::testing::shipped_vehicle();
  const model::QuadModel quad(params);
  PositionController c(shipped_gains(), kThrustLimit);
  model::State x = model::QuadModel::hover_state({0.4, -0.3, 1.7});
  const Reference r = hover_reference({0, 0, 2}, 0, params.hover_thrust());
  for (int i = 0; i < 800; ++i) {
    Measurement m;
    m.position = x.segment<3>(model::kPos);
    m.velocity = x.segment<3>(model::kVel);
    m.euler = x.segment<3>(model::kEuler);
    const AttitudeCommand cmd = c.update(m, r, 0.01);
    x[model::kEuler] = cmd.roll;  // an ideal attitude loop
    x[model::kEuler + 1] = cmd.pitch;
    x.segment<3>(model::kEulerRate).setZero();
    model::Input u = model::Input::Zero();
    u[0] = cmd.thrust;
    x = quad.step(x, u, 0.01);
  }
  EXPECT_LT((x.segment<3>(model::kPos) - Vector3d(0, 0, 2)).norm(), 0.02);
}

TEST(ReferenceAt, InterpolatesThePlanAndHoldsItsEnds) {
  slq::Plan plan(2);
  plan.t0 = 1.0;
  plan.dt = 0.1;
  for (int k = 0; k <= 2; ++k) {
    plan.states[static_cast<std::size_t>(k)] = model::QuadModel::hover_state({k * 1.0, 0, 2});
  }
  plan.inputs[0] = model::Input(0.3, 0, 0, 0);
  plan.inputs[1] = model::Input(0.4, 0, 0, 0);
  EXPECT_NEAR(reference_at(plan, 1.05).position[0], 0.5, 1e-12);
  EXPECT_NEAR(reference_at(plan, 1.05).thrust, 0.35, 1e-12);
  EXPECT_NEAR(reference_at(plan, 0.0).position[0], 0.0, 1e-12);
  EXPECT_NEAR(reference_at(plan, 9.0).position[0], 2.0, 1e-12);
  EXPECT_NEAR(reference_at(plan, 9.0).thrust, 0.4, 1e-12);
}

TEST(ThrustMap, MotorCommandInvertsTheMapWithinItsRange) {
  const Vector3d k(2.130295e-11, 1.032633e-6, 5.484560e-4);
  for (const double f : {0.01, 0.0785, 0.12}) {
    const double p = firmware::motor_command(k, f);
    EXPECT_NEAR(firmware::motor_thrust(k, p), f, 1e-12);
  }
  EXPECT_EQ(firmware::motor_command(k, 1e-4), 0.0) << "below the offset";
  EXPECT_EQ(firmware::motor_command(k, 0.5), double{firmware::kLegacyThrustMax});
  // docs/protocols/crazyflie.md: hover near 36 300 at 27 g and 41 800 at 33 g; 32 g lies between.
  EXPECT_NEAR(firmware::motor_command(k, 0.032 * 9.81 / 4), 36300 + (41800 - 36300) * 5.0 / 6, 150);
}

}  // namespace
}  // namespace hoop::control
