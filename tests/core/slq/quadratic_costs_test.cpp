#include "core/slq/quadratic_costs.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::slq {
namespace {

// Each term's gradient and Hessian must be those of its value.
void expect_expansion_matches_value(const CostTerm& term, const Knot& knot, const State& x,
                                    const Input& u) {
  KnotExpansion e;
  e.set_zero();
  term.expand(knot, x, u, e);
  const double h = 1e-5;
  for (int i = 0; i < model::kStateDim; ++i) {
    State up = x, down = x;
    up[i] += h;
    down[i] -= h;
    const double g = (term.value(knot, up, u) - term.value(knot, down, u)) / (2 * h);
    EXPECT_NEAR(e.lx[i], g, 1e-6 * (1 + std::abs(g))) << "state " << i;
    KnotExpansion eu, ed;
    eu.set_zero();
    ed.set_zero();
    term.expand(knot, up, u, eu);
    term.expand(knot, down, u, ed);
    const State column = (eu.lx - ed.lx) / (2 * h);
    EXPECT_LT((e.lxx.col(i) - column).norm(), 1e-6 * (1 + column.norm())) << "state " << i;
  }
  for (int i = 0; i < model::kInputDim; ++i) {
    Input up = u, down = u;
    up[i] += h;
    down[i] -= h;
    const double g = (term.value(knot, x, up) - term.value(knot, x, down)) / (2 * h);
    EXPECT_NEAR(e.lu[i], g, 1e-6 * (1 + std::abs(g))) << "input " << i;
  }
}

TEST(QuadraticCosts, ExpansionsAreTheDerivativesOfTheValues) {
  const SlqWeights w = testing::sim_settings().weights;
  GoalCost goal(w.q, w.h);
  goal.set_goal(model::QuadModel::hover_state({1, 0, 2}));
  InputCost input(w.r);
  input.set_reference(model::Input(0.31, 0, 0, 0));
  const testing::FallingHoop hoop;
  WaypointCost waypoint(w.w_p, w.rho, 300);
  waypoint.set_trajectory(&hoop.waypoint);
  waypoint.prepare(0.0, 0.01, 300);

  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 0.5);
  for (int trial = 0; trial < 20; ++trial) {
    State x;
    for (int i = 0; i < model::kStateDim; ++i) x[i] = n(rng);
    const Input u(0.3 + 0.05 * n(rng), 1e-3 * n(rng), 1e-3 * n(rng), 1e-3 * n(rng));
    const int k = 60 + trial;  // around t_wp = 0.75 s
    for (const bool terminal : {false, true}) {
      const Knot knot{terminal ? 300 : k, (terminal ? 300 : k) * 0.01, terminal};
      expect_expansion_matches_value(goal, knot, x, u);
      expect_expansion_matches_value(input, knot, x, u);
    }
    expect_expansion_matches_value(waypoint, Knot{k, k * 0.01, false}, x, u);
  }
}

TEST(QuadraticCosts, WaypointTermIsGatedToItsTimeWindow) {
  const SlqWeights w = testing::sim_settings().weights;
  const testing::FallingHoop hoop;
  WaypointCost waypoint(w.w_p, w.rho, 300);
  waypoint.set_trajectory(&hoop.waypoint);
  waypoint.prepare(0.0, 0.01, 300);
  const double t_wp = testing::FallingHoop::crossing_time();
  int open = 0;
  for (int k = 0; k <= 300; ++k) {
    const double gap = k * 0.01 - t_wp;
    const double expected = std::exp(-0.5 * w.rho * gap * gap);
    if (expected < WaypointCost::kNegligible) {
      EXPECT_EQ(waypoint.time_weight(k), 0.0) << k;
    } else {
      EXPECT_DOUBLE_EQ(waypoint.time_weight(k), expected) << k;
      ++open;
    }
  }
  // ρ = 1000: the window is |t − t_wp| < sqrt(2 ln(1e9) / ρ) ≈ 0.2 s, about 40 knots.
  EXPECT_GE(open, 38);
  EXPECT_LE(open, 42);
  waypoint.set_trajectory(nullptr);
  waypoint.prepare(0.0, 0.01, 300);
  EXPECT_EQ(waypoint.time_weight(75), 0.0);
}

TEST(ProjectileWaypoint, FollowsTheParabolaWithTheNormalVelocity) {
  const testing::FallingHoop hoop;
  const double t = testing::FallingHoop::crossing_time();
  const State x = hoop.waypoint.at(t);
  EXPECT_NEAR(x[model::kPos + 2], 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(x[model::kVel + 0], 1.5);
  ProjectileWaypoint::Params bad = testing::FallingHoop::params();
  bad.normal = {1, 1, 0};
  EXPECT_THROW(ProjectileWaypoint{bad}, std::invalid_argument);
}

TEST(ProjectileWaypoint, MatchesTheChosenShareOfTheHoopsInPlaneVelocity) {
  ProjectileWaypoint::Params p = testing::FallingHoop::params();
  p.velocity = {0.4, 0.3, 1.0};  // along the normal, across it, and up
  p.velocity_match = 0.25;
  const ProjectileWaypoint waypoint(p);
  const double tau = 0.3;
  const State x = waypoint.at(p.t_anchor + tau);
  // The normal part is the pass speed alone: the hoop's own motion along it is not copied.
  EXPECT_NEAR(x[model::kVel + 0], p.pass_speed * p.normal[0], 1e-12);
  EXPECT_NEAR(x[model::kVel + 1], 0.25 * 0.3, 1e-12);
  EXPECT_NEAR(x[model::kVel + 2], 0.25 * (1.0 - p.gravity * tau), 1e-12);
  p.velocity_match = 1.5;
  EXPECT_THROW(ProjectileWaypoint{p}, std::invalid_argument);
  p.velocity_match = -0.1;
  EXPECT_THROW(ProjectileWaypoint{p}, std::invalid_argument);
}

}  // namespace
}  // namespace hoop::slq
