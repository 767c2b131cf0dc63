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

// Mocap lost in flight: the ticks that carry the vehicle's state on through the gap, the blind
// descent's plan and its profile to the motors' stop.
TEST(PipelineAllocation, AMocapGapAndTheBlindDescentAllocateNothing) {
  const PipelineSettings s = hoop::testing::shipped_settings();
  FlightPipeline pipeline(s);
  bool on_ground = true;
  auto frame = [&](double t) {
    MocapFrame f;
    f.capture_time = t;
    f.quad.valid = f.hoop.valid = true;
    f.quad.position = on_ground ? Eigen::Vector3d(s.start.x(), s.start.y(), 0.0) : s.start;
    f.hoop.position = {0, 0, 1.1};
    return f;
  };
  pipeline.on_mocap(frame(0.0));
  pipeline.on_mocap(frame(0.01));
  ASSERT_TRUE(pipeline.command(trial::Event::kArm));
  ASSERT_TRUE(pipeline.command(trial::Event::kTakeoff));
  on_ground = false;
  int i = 2;
  for (; i < 200; ++i) {  // mocap says the quad went straight to its hover point
    pipeline.on_mocap(frame(i * 0.01));
    (void)pipeline.tick(i * 0.01);
  }
  const hoop::testing::AllocationCounter counter;
  bool blind = false;
  for (const int end = i + 800; i < end; ++i) {  // no frame from here on: 8 s
    (void)pipeline.tick(i * 0.01);
    blind = blind || pipeline.state() == trial::State::kBlindDescent;
  }
  const std::size_t allocations = counter.count();
  EXPECT_TRUE(blind) << "the test must reach the blind descent";
  EXPECT_EQ(pipeline.state(), trial::State::kEmergency) << "and run it to the motors' stop";
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace hoop::flight
