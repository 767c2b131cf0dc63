#pragma once
// Shared set-ups for the SLQ tests and benchmarks: the shipped planner settings (through the
// config, whose schema declares them; the vehicle is hoop::testing::shipped_vehicle()) and the
// paper's two waypoint scenarios.

#include <cmath>

#include "config/planner_settings.hpp"
#include "core/slq/slq_solver.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::slq::testing {

inline StateWeights diagonal(double position, double attitude, double velocity, double rates) {
  StateWeights w;
  w << position, position, position, attitude, attitude, attitude, velocity, velocity, velocity,
      rates, rates, rates;
  return w;
}

// The shipped planner (the schema's defaults: config/sim.yaml's) with `iterations` SLQ
// iterations.
inline SlqSettings sim_settings(int iterations = 1) {
  SlqSettings s = config::slq_settings(config::PlannerConfig{});
  s.max_iterations = iterations;
  return s;
}

// Paper Fig. 2: from hover at (-1, 0, 2) to hover at (1, 0, 2), through a static waypoint 1 m
// off that straight line, at t_wp = 1 s. Position only: a static hoop asks for no velocity.
struct Fig2 {
  StaticWaypoint waypoint{model::QuadModel::hover_state({0, 1, 2}), 1.0};
  SlqProblem problem() const {
    SlqProblem p;
    p.x0 = model::QuadModel::hover_state({-1, 0, 2});
    p.goal = model::QuadModel::hover_state({1, 0, 2});
    p.waypoint = &waypoint;
    return p;
  }
  static SlqSettings settings(int iterations = 1) {
    SlqSettings s = sim_settings(iterations);
    s.weights.w_p = diagonal(2000, 0, 0, 0);
    return s;
  }
};

// A hoop thrown straight up from 1.5 m so that it falls through 2 m at 3 m/s; the quad waits
// 0.8 m before it and must pass through along +x at 1.5 m/s.
struct FallingHoop {
  static constexpr double kG = 9.81;
  static constexpr double kFallSpeed = 3.0;
  static double launch_speed() {
    const double apex = 2.0 + kFallSpeed * kFallSpeed / (2 * kG);
    return std::sqrt(2 * kG * (apex - 1.5));
  }
  static double crossing_time() { return (launch_speed() + kFallSpeed) / kG; }
  static ProjectileWaypoint::Params params() {
    ProjectileWaypoint::Params p;
    p.position = {0, 0, 1.5};
    p.velocity = {0, 0, launch_speed()};
    p.t_anchor = 0.0;
    p.gravity = kG;
    p.normal = {1, 0, 0};
    p.pass_speed = 1.5;
    p.t_wp = crossing_time();
    return p;
  }
  ProjectileWaypoint waypoint{params()};
  SlqProblem problem() const {
    SlqProblem p;
    p.x0 = model::QuadModel::hover_state({-0.8, 0, 2});
    p.goal = model::QuadModel::hover_state({1, 0, 2});
    p.waypoint = &waypoint;
    return p;
  }
};

}  // namespace hoop::slq::testing
