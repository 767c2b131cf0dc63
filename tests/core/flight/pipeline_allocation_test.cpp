// The control tick and the replans it asks for must not touch the heap: the 100 Hz path and
// the planner's solve are real-time paths.

#include <gtest/gtest.h>

#include "core/flight/flight_pipeline.hpp"
#include "core/flight/replanner.hpp"
#include "tests/core/slq/slq_fixtures.hpp"
#include "tests/counting_allocator.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::flight {
namespace {

TEST(PipelineAllocation, TicksAndReplansAllocateNothing) {
  PipelineSettings s = hoop::testing::shipped_settings();
  s.planner = slq::testing::sim_settings();
  FlightPipeline pipeline(s);
  Replanner replanner(s);
  std::optional<PlanOutcome> answered;
  const double g = 9.81, vz = 5.2;  // a throw from 1.1 m, seen by perfect mocap
  bool on_ground = true;  // armed on the floor, then (as mocap sees it) at the hover point
  auto frame = [&](double t, double thrown_at) {
    MocapFrame f;
    f.capture_time = t;
    f.quad.valid = f.hoop.valid = true;
    f.quad.position = on_ground ? Eigen::Vector3d(s.start.x(), s.start.y(), 0.0) : s.start;
    const double tau = std::max(0.0, t - thrown_at);
    f.hoop.position = {0, 0, 1.1 + vz * tau - 0.5 * g * tau * tau};
    return f;
  };
  pipeline.on_mocap(frame(0.0, 1e9));
  pipeline.on_mocap(frame(0.01, 1e9));
  ASSERT_TRUE(pipeline.command(trial::Event::kArm));
  ASSERT_TRUE(pipeline.command(trial::Event::kTakeoff));
  on_ground = false;

  const hoop::testing::AllocationCounter counter;
  double thrown_at = 1e9;
  for (int i = 2; i < 300; ++i) {
    const double t = i * 0.01;
    pipeline.on_mocap(frame(t, thrown_at));
    if (answered) pipeline.deliver(*answered, replanner.plan());
    answered.reset();
    (void)pipeline.tick(t);
    if (const auto request = pipeline.take_plan_request()) answered = replanner.solve(*request);
    if (pipeline.state() == trial::State::kHovering) {
      (void)pipeline.command(trial::Event::kTrigger);
      thrown_at = t;
    }
  }
  const std::size_t allocations = counter.count();
  EXPECT_GT(pipeline.stats().replans, 5) << "the test must exercise the planner";
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace hoop::flight
