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
  g.land(at);
  g.stamp(State::kHovering, 1.0);  // not the landing's state: not its start
  g.stamp(State::kLanding, 2.0);
  const slq::Plan none(10);
  const control::Reference r = g.at(State::kLanding, 3.0, none, kGoal, false);
  EXPECT_NEAR(r.position.z(), 1.2 - ReferenceGenerator::kLandingSpeed, 1e-12);
  EXPECT_DOUBLE_EQ(r.position.x(), 0.5);
  EXPECT_DOUBLE_EQ(r.position.y(), 0.2);
  EXPECT_DOUBLE_EQ(r.velocity.z(), -ReferenceGenerator::kLandingSpeed);
  const control::Reference down = g.at(State::kLanding, 7.0, none, kGoal, false);
  EXPECT_EQ(down.position.z(), 0.0);
  EXPECT_EQ(down.velocity.z(), 0.0);
  EXPECT_LT(g.landing_height(7.0), 0.0) << "the profile itself goes on below the floor";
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

}  // namespace
}  // namespace hoop::flight
