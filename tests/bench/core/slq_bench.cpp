// The planner's cost: one SLQ iteration against the knot count, and a full replan as the
// planner thread runs it. Names and arguments are stable so runs compare across versions.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/slq/slq_solver.hpp"
#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::slq {
namespace {

using hoop::testing::shipped_vehicle;

// One iteration as solve() runs it from cold: the seed rollout, linearization and cost
// expansion, the backward pass and the line search.
void BM_SlqIteration(benchmark::State& state) {
  SlqSettings settings = testing::sim_settings(1);
  settings.knots = static_cast<int>(state.range(0));
  SlqSolver solver(shipped_vehicle(), settings);
  const testing::FallingHoop hoop;
  const SlqProblem problem = hoop.problem();
  for (auto _ : state) {
    auto report = solver.solve(problem, Start::kCold);
    benchmark::DoNotOptimize(report);
    if (!report) state.SkipWithError("solve failed");
  }
  state.counters["knot"] = benchmark::Counter(
      static_cast<double>(settings.knots),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SlqIteration)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The descending crossing of the passage height by a projectile seen at (p, v) at time t0.
double crossing_time(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double t0, double height,
                     double g) {
  // p_z + v_z τ − g τ²/2 = height, the later root.
  const double disc = v[2] * v[2] + 2 * g * (p[2] - height);
  return t0 + (v[2] + std::sqrt(std::max(disc, 0.0))) / g;
}

// A replan as the planner thread does it every 200 ms: re-anchor the hoop prediction at the
// latest observation, warm-start from the previous plan shifted by the elapsed time, one
// iteration. Four replans per throw, then a new throw (untimed cold start).
void BM_Replan(benchmark::State& state) {
  SlqSettings settings = testing::sim_settings(1);
  settings.knots = static_cast<int>(state.range(0));
  SlqSolver solver(shipped_vehicle(), settings);
  const testing::FallingHoop throw_;
  const ProjectileWaypoint::Params launch = testing::FallingHoop::params();
  SlqProblem problem = throw_.problem();
  int replan = 0;
  for (auto _ : state) {
    if (replan % 4 == 0) {
      state.PauseTiming();
      problem = throw_.problem();
      if (!solver.solve(problem, Start::kCold)) state.SkipWithError("cold solve failed");
      state.ResumeTiming();
    }
    const double t0 = 0.2 * (replan % 4 + 1);
    // The hoop as observed at t0, and the quad where the last plan put it.
    ProjectileWaypoint::Params seen = launch;
    seen.t_anchor = t0;
    seen.position = launch.position + launch.velocity * t0;
    seen.position[2] -= 0.5 * launch.gravity * t0 * t0;
    seen.velocity[2] -= launch.gravity * t0;
    seen.t_wp = crossing_time(seen.position, seen.velocity, t0, 2.0, launch.gravity);
    const ProjectileWaypoint prediction(seen);
    problem.t0 = t0;
    problem.x0 = solver.plan().states[20];
    problem.waypoint = &prediction;
    auto report = solver.solve(problem, Start::kWarm);
    benchmark::DoNotOptimize(report);
    if (!report) state.SkipWithError("replan failed");
    ++replan;
  }
}
BENCHMARK(BM_Replan)->Arg(300)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hoop::slq
