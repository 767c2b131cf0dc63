// The reference generator (core/flight/reference_generator.hpp): the take-off's climb, the
// landing's descent, the plan with its look-aheads, and the holds.

#include "core/flight/reference_generator.hpp"

#include <gtest/gtest.h>

namespace hoop::flight {
namespace {

using trial::State;

constexpr double kHover = 0.314;  // N
const Eigen::Vector3d kStart(-1.0, 0.0, 2.0);
const Eigen::Vector3d kGoal(1.0, 0.0, 2.0);

// A plan that moves along x at 1 m/s from t0 = 10 s, pitched 0.1 rad, for 1 s.
slq::Plan moving() {
  slq::Plan p(100);
  p.t0 = 10.0;
  p.dt = 0.01;
  for (int k = 0; k <= 100; ++k) {
    model::State& x = p.states[static_cast<std::size_t>(k)];
    x.setZero();
    x[model::kPos] = -1.0 + 0.01 * k;
    x[model::kPos + 2] = 2.0;
    x[model::kVel] = 1.0;
    x[model::kEuler + 1] = 0.1 + 0.001 * k;
  }
  for (auto& u : p.inputs) {
    u.setZero();
    u[0] = 0.35;
  }
  p.valid = true;
  return p;
}

TEST(ReferenceGenerator, ATakeOffClimbsAtItsSpeedFromItsFirstTickThenHolds) {
  ReferenceGenerator g(kStart, kHover, 0.0, 0.03);
  const Eigen::Vector3d floor(-1.0, 0.0, 0.0);
  g.take_off(floor, kStart);
  const slq::Plan none(10);
  EXPECT_EQ(g.at(State::kTakingOff, 5.0, none, kGoal, false).position, floor) << "not stamped";
  g.stamp(State::kTakingOff, 5.0);
  g.stamp(State::kTakingOff, 5.5);  // the first stamp holds
  EXPECT_DOUBLE_EQ(g.takeoff_started(), 5.0);
  const control::Reference r = g.at(State::kTakingOff, 6.0, none, kGoal, false);
  EXPECT_NEAR(r.position.z(), ReferenceGenerator::kTakeoffSpeed * 1.0, 1e-12);
  EXPECT_NEAR(r.velocity.z(), ReferenceGenerator::kTakeoffSpeed, 1e-12);
  EXPECT_DOUBLE_EQ(r.thrust, kHover);
  EXPECT_NEAR(g.takeoff_duration(), 2.0 / ReferenceGenerator::kTakeoffSpeed, 1e-12);
  const control::Reference top = g.at(State::kTakingOff, 9.0, none, kGoal, false);
  EXPECT_EQ(top.position, kStart);
  EXPECT_EQ(top.velocity, Eigen::Vector3d::Zero());
}

TEST(ReferenceGenerator, ALandingComesStraightDownAndStopsAtTheFloor) {
  ReferenceGenerator g(kStart, kHover, 0.0, 0.03);
  const Eigen::Vector3d at(0.5, 0.2, 1.2);
  g.land(at, Eigen::Vector3d::Zero());
  g.stamp(State::kHovering, 1.0);  // not the landing's state: not its start
  g.stamp(State::kLanding, 2.0);
  const slq::Plan none(10);
  const control::Reference r = g.at(State::kLanding, 3.0, none, kGoal, false);
  // From still, 0.2 s to reach 0.4 m/s down at 2 m/s², 4 cm short of a step's descent.
  const double v = ReferenceGenerator::kLandingSpeed, a = ReferenceGenerator::kLandingBrakeVertical;
  EXPECT_NEAR(r.position.z(), 1.2 - v * 1.0 + v * v / (2.0 * a), 1e-12);
  EXPECT_DOUBLE_EQ(r.position.x(), 0.5);
  EXPECT_DOUBLE_EQ(r.position.y(), 0.2);
  EXPECT_DOUBLE_EQ(r.velocity.z(), -ReferenceGenerator::kLandingSpeed);
  const control::Reference down = g.at(State::kLanding, 7.0, none, kGoal, false);
  EXPECT_EQ(down.position.z(), 0.0);
  EXPECT_EQ(down.velocity.z(), 0.0);
  EXPECT_LT(g.landing_height(7.0), 0.0) << "the profile itself goes on below the floor";
}

// A landing begun in motion starts from the quad's own velocity and brakes it, rather than
// stepping the reference to still: 2 m/s across (GoalHover after a crossing) stops in 0.5 m and
// 0.5 s at 4 m/s², and 0.6 m/s up (a take-off's climb) turns to 0.4 m/s down in 0.5 s at 2 m/s².
// The motion braked is bounded: a reference at 6 m/s across and 3 m/s up (none flies so fast)
// stops as one of 3 m/s across and 1 m/s up would.
TEST(ReferenceGenerator, ALandingBrakesAtMostTheBoundedMotion) {
  ReferenceGenerator g(kStart, kHover, 0.0, 0.03);
  const Eigen::Vector3d at(0.0, 0.0, 2.0);
  g.land(at, Eigen::Vector3d(6.0, 0.0, 3.0));
  g.stamp(State::kLanding, 0.0);
  const double across = ReferenceGenerator::kLandingBrakesAtMostAcross;
  const double up = ReferenceGenerator::kLandingBrakesAtMostVertical;
  const double a = ReferenceGenerator::kLandingBrakeVertical;
  EXPECT_NEAR(g.hold_point().x(), across * across / (2 * ReferenceGenerator::kLandingBrakeAcross),
              1e-12);
  const slq::Plan none(10);
  const control::Reference first = g.at(State::kLanding, 0.0, none, kGoal, false);
  EXPECT_NEAR(first.velocity.x(), across, 1e-12);
  EXPECT_NEAR(first.velocity.z(), up, 1e-12);
  EXPECT_NEAR(g.landing_height(up / a), 2.0 + up * up / (2 * a), 1e-12) << "the top of its coast";
}

TEST(ReferenceGenerator, ALandingInMotionBrakesFromTheQuadsVelocity) {
  ReferenceGenerator g(kStart, kHover, 0.0, 0.03);
  const Eigen::Vector3d at(0.5, 0.2, 1.0);
  g.land(at, Eigen::Vector3d(2.0, 0.0, 0.6));
  g.stamp(State::kLanding, 2.0);
  const slq::Plan none(10);
  const double across = ReferenceGenerator::kLandingBrakeAcross;
  const double a = ReferenceGenerator::kLandingBrakeVertical;
  const control::Reference first = g.at(State::kLanding, 2.0, none, kGoal, false);
  EXPECT_EQ(first.position, at) << "it starts where the quad is";
  EXPECT_NEAR(first.velocity.x(), 2.0, 1e-12) << "moving as the quad moves";
  EXPECT_NEAR(first.velocity.z(), 0.6, 1e-12);
  const control::Reference mid = g.at(State::kLanding, 2.25, none, kGoal, false);
  EXPECT_NEAR(mid.velocity.x(), 2.0 - across * 0.25, 1e-12);
  EXPECT_NEAR(mid.velocity.z(), 0.6 - a * 0.25, 1e-12);
  EXPECT_NEAR(mid.position.z(), 1.0 + 0.6 * 0.25 - 0.5 * a * 0.25 * 0.25, 1e-12);
  const control::Reference down = g.at(State::kLanding, 2.5, none, kGoal, false);
  EXPECT_NEAR(down.velocity.z(), -ReferenceGenerator::kLandingSpeed, 1e-12) << "0.5 s to turn";
  const double top = 1.0 + 0.6 * 0.6 / (2.0 * a);
  EXPECT_NEAR(g.landing_height(2.3), top, 1e-12) << "the climb's coast: 9 cm more";
  const control::Reference stopped = g.at(State::kLanding, 3.5, none, kGoal, false);
  EXPECT_NEAR(stopped.position.x(), 0.5 + 2.0 * 2.0 / (2.0 * across), 1e-12) << "0.5 m to stop";
  EXPECT_DOUBLE_EQ(stopped.position.y(), 0.2);
  EXPECT_EQ(stopped.velocity.x(), 0.0);
  EXPECT_NEAR(g.hold_point().x(), stopped.position.x(), 1e-12) << "it holds the stop's column";
  EXPECT_NEAR(g.at(State::kLanding, 4.5, none, kGoal, false).position.z(),
              top - 0.4 * 0.4 / (2.0 * a) - ReferenceGenerator::kLandingSpeed * 2.0, 1e-12);
  // A velocity the estimate does not know is no motion.
  g.land(at, Eigen::Vector3d(NAN, 0.0, 0.0));
  g.stamp(State::kLanding, 10.0);
  EXPECT_EQ(g.at(State::kLanding, 11.0, none, kGoal, false).position.x(), 0.5);
}

TEST(ReferenceGenerator, ATrialFliesThePlanWithItsLookAheadsAndHoldsTheGoalAfterIt) {
  ReferenceGenerator g(kStart, kHover, 0.02, 0.05);
  const slq::Plan p = moving();
  const control::Reference r = g.at(State::kTracking, 10.3, p, kGoal, false);
  EXPECT_NEAR(r.position.x(), -1.0 + 0.32, 1e-9) << "position 20 ms ahead";
  EXPECT_NEAR(r.pitch, 0.1 + 0.001 * 35, 1e-9) << "attitude 50 ms ahead";
  EXPECT_DOUBLE_EQ(r.thrust, 0.35);
  EXPECT_EQ(g.at(State::kGoalHover, 11.5, p, kGoal, false).position, kGoal) << "past its end";
  EXPECT_EQ(g.at(State::kTracking, 10.3, p, kGoal, true).position, kStart) << "a dry run holds";
  EXPECT_EQ(g.at(State::kTracking, 10.3, slq::Plan(10), kGoal, false).position, kStart)
      << "no plan yet: the hover";
  EXPECT_EQ(g.at(State::kHovering, 10.3, p, kGoal, false).position, kStart);
}

// Until the crossing a saturated thrust keeps the height (the least tilt 10°); from the goal
// hover on, and in every landing, it keeps the braking (30°: control::Reference::least_tilt).
TEST(ReferenceGenerator, PastTheCrossingTheReferenceKeepsTheBrakingTilt) {
  ReferenceGenerator g(kStart, kHover, 0.02, 0.05);
  const slq::Plan p = moving();
  for (const State s : {State::kTracking, State::kCommitted, State::kHovering, State::kTakingOff}) {
    EXPECT_DOUBLE_EQ(g.at(s, 10.3, p, kGoal, false).least_tilt,
                     control::Reference::kHeightFirstTilt)
        << trial::to_string(s);
  }
  EXPECT_DOUBLE_EQ(g.at(State::kGoalHover, 10.3, p, kGoal, false).least_tilt,
                   control::Reference::kBrakingTilt)
      << "the plan's rest";
  EXPECT_DOUBLE_EQ(g.at(State::kGoalHover, 11.5, p, kGoal, false).least_tilt,
                   control::Reference::kBrakingTilt)
      << "the goal's hover";
  g.land({0.5, 0.0, 1.8}, {3.0, 0.0, -1.0});
  g.stamp(State::kLanding, 10.0);
  EXPECT_DOUBLE_EQ(g.at(State::kLanding, 10.2, p, kGoal, false).least_tilt,
                   control::Reference::kBrakingTilt);
}

}  // namespace
}  // namespace hoop::flight
