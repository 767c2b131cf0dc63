// solve() must not touch the heap once the solver is built: it runs on the planner's real-time
// thread. Cold, warm, many iterations, with an error result: none may allocate.

#include <gtest/gtest.h>

#include <limits>

#include "core/slq/slq_solver.hpp"
#include "tests/core/slq/slq_fixtures.hpp"
#include "tests/counting_allocator.hpp"

namespace hoop::slq {
namespace {

using hoop::testing::shipped_vehicle;

TEST(SolverAllocation, CountingAllocatorSeesAllocations) {
  const hoop::testing::AllocationCounter counter;
  const std::vector<int> v(100, 7);
  EXPECT_EQ(v[99], 7);
  EXPECT_GE(counter.count(), 1u) << "the counter must see what it is meant to catch";
}

TEST(SolverAllocation, SolveAllocatesNothing) {
  const testing::FallingHoop hoop;
  SlqSettings settings = testing::sim_settings(5);
  SlqSolver solver(shipped_vehicle(), settings);
  SlqProblem problem = hoop.problem();

  const hoop::testing::AllocationCounter counter;
  auto cold = solver.solve(problem, Start::kCold);
  problem.t0 = 0.2;
  problem.x0 = solver.plan().states[20];
  auto warm = solver.solve(problem, Start::kWarm);
  problem.goal[model::kEuler + 2] = 0.5;  // a new yaw: the LQR seed is recomputed
  auto turned = solver.solve(problem, Start::kWarm);
  problem.x0[0] = std::numeric_limits<double>::quiet_NaN();
  auto refused = solver.solve(problem, Start::kWarm);
  const std::size_t allocations = counter.count();

  EXPECT_TRUE(cold && warm && turned);
  EXPECT_FALSE(refused);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace hoop::slq
