// The start-up rule (core/flight/startup.hpp) on its facts, and the pipeline applying it: a
// restarted hoopd sends nothing until it knows the vehicle (docs/failsafes.md "A restarted hoopd").

#include "core/flight/startup.hpp"

#include <gtest/gtest.h>

#include "core/flight/flight_pipeline.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::flight {
namespace {

constexpr double kHold = 0.3;

TEST(Startup, FreshMocapDecidesAtOnceAndTheHoldEndsTheWait) {
  // waited, quad fresh, on the ground, link alive
  EXPECT_EQ(startup_verdict({0.0, true, true, false}, kHold), Startup::kOnGround)
      << "standing: no link needed for zero-thrust setpoints";
  EXPECT_EQ(startup_verdict({0.0, true, false, true}, kHold), Startup::kInTheAir);
  EXPECT_EQ(startup_verdict({0.1, true, false, false}, kHold), Startup::kWaiting)
      << "flying, but a take-over needs the link";
  EXPECT_EQ(startup_verdict({0.1, false, false, true}, kHold), Startup::kWaiting);
  EXPECT_EQ(startup_verdict({0.1, false, true, true}, kHold), Startup::kWaiting)
      << "a stale position proves nothing";
  EXPECT_EQ(startup_verdict({kHold, false, false, true}, kHold), Startup::kUnknown);
  EXPECT_EQ(startup_verdict({kHold, true, false, false}, kHold), Startup::kUnknown)
      << "a flying vehicle whose link never came: as on the ground, it falls either way";
}

MocapFrame frame(double t, const Eigen::Vector3d& quad) {
  MocapFrame f;
  f.capture_time = t;
  f.quad.valid = true;
  f.quad.position = quad;
  return f;
}

TEST(Startup, ThePipelineTakesOverAVehicleFoundFlyingAndKeepsItsVerdict) {
  FlightPipeline pipeline{hoop::testing::shipped_settings()};
  VehicleHealth down;
  down.link_alive = false;
  pipeline.on_vehicle(down);
  pipeline.on_mocap(frame(0.0, {-1, 0, 1.5}));
  pipeline.on_mocap(frame(0.01, {-1, 0, 1.5}));
  EXPECT_EQ(pipeline.start_up(0.01), Startup::kWaiting) << "the link is not up yet";
  pipeline.on_vehicle(VehicleHealth{});
  pipeline.on_mocap(frame(0.02, {-1, 0, 1.5}));
  EXPECT_EQ(pipeline.start_up(0.02), Startup::kInTheAir);
  EXPECT_EQ(pipeline.state(), trial::State::kLanding) << "taken over";
  pipeline.on_mocap(frame(0.03, {-1, 0, 0.01}));
  EXPECT_EQ(pipeline.start_up(0.03), Startup::kInTheAir) << "decided once";
}

TEST(Startup, WithNothingKnownThePipelineWaitsForTheHoldOnly) {
  const PipelineSettings s = hoop::testing::shipped_settings();
  FlightPipeline pipeline{s};
  EXPECT_EQ(pipeline.start_up(5.0), Startup::kWaiting) << "the hold starts at the first call";
  EXPECT_EQ(pipeline.start_up(5.0 + s.startup_hold - 0.01), Startup::kWaiting);
  EXPECT_EQ(pipeline.start_up(5.0 + s.startup_hold + 1e-9), Startup::kUnknown);
  EXPECT_EQ(pipeline.state(), trial::State::kDisarmed);

  FlightPipeline standing{s};
  standing.on_mocap(frame(0.0, {-1, 0, 0.01}));
  EXPECT_EQ(standing.start_up(0.0), Startup::kOnGround);
  EXPECT_EQ(standing.state(), trial::State::kDisarmed);
}

}  // namespace
}  // namespace hoop::flight
