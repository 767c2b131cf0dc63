// The flight software whole (core/flight/flight_software.hpp): what passes between the pipeline,
// the replanner and the trial's own score. A refused trigger begins no trial; an accepted one
// is scored on the poses the pipeline believed and recorded once, when it ends, with the
// pipeline's replans; a dry run's record holds each delivered plan's forecast.

#include "core/flight/flight_software.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "tests/shipped_settings.hpp"

namespace hoop::flight {
namespace {

using trial::Event;
using trial::State;

scoring::TrialFollowerSettings scoring_settings(const PipelineSettings& s) {
  return {0.4, 0.01, 0.065, s.vehicle.gravity, s.passage_height};
}

// Mocap of a quad that mocap sees at its start (on the floor until it takes off) and a hoop
// thrown straight up at `thrown_at`; each tick's request answered before the next tick.
struct Bench {
  PipelineSettings s = hoop::testing::shipped_settings();
  FlightSoftware flight{s, scoring_settings(s)};
  std::optional<PlanOutcome> answer;
  scoring::TrialRecord record;
  int records = 0, plans = 0;
  bool in_air = false;
  double thrown_at = 1e9;
  double glitch_at = -1.0;  // one frame's quad 1.5 m ahead, across the hoop's plane
  MocapFrame at(double t) const {
    MocapFrame f;
    f.capture_time = t;
    f.quad.valid = f.hoop.valid = true;
    f.quad.position = in_air ? s.start : Eigen::Vector3d(s.start.x(), s.start.y(), 0.0);
    if (std::abs(t - glitch_at) < 0.005) f.quad.position.x() += 1.5;
    const double tau = std::max(0.0, t - thrown_at);
    f.hoop.position = {0, 0, 1.1 + 5.2 * tau - 0.5 * 9.81 * tau * tau};
    return f;
  }
  void run(double from, double to) {
    for (double t = from; t <= to + 1e-9; t += 0.01) {
      (void)flight.on_mocap(at(t));
      if (answer) {
        flight.pipeline().deliver(*answer, flight.replanner().plan());
        flight.on_plan(flight.replanner().plan());
        ++plans;
      }
      answer.reset();
      (void)flight.pipeline().tick(t);
      if (const auto request = flight.pipeline().take_plan_request()) {
        answer = flight.replanner().solve(*request);
      }
      if (flight.after_tick(t, record)) ++records;
    }
  }
  // Armed, taken off and hovering at the start by t = 2 s.
  void hover() {
    run(0.0, 0.02);
    ASSERT_TRUE(flight.command(Event::kArm));
    ASSERT_TRUE(flight.command(Event::kTakeoff));
    in_air = true;
    run(0.03, 2.0);
    ASSERT_EQ(flight.pipeline().state(), State::kHovering);
  }
};

TEST(FlightSoftware, ARefusedTriggerBeginsNoTrial) {
  Bench b;
  b.run(0.0, 0.02);
  EXPECT_FALSE(b.flight.command(Event::kTrigger)) << "not hovering";
  EXPECT_FALSE(b.flight.scoring_trial());
  b.thrown_at = 0.1;
  b.run(0.03, 3.0);
  EXPECT_EQ(b.records, 0);
  EXPECT_EQ(b.record.number, 0u);
}

// The score is fed the poses the pipeline believed: a marker swap that put the quad across the
// hoop's plane for one frame is no crossing (fed the raw frame, the score would have one).
TEST(FlightSoftware, AOneFrameGlitchAcrossThePlaneIsNoCrossing) {
  Bench b;
  b.hover();
  ASSERT_TRUE(b.flight.command(Event::kTrigger));
  EXPECT_TRUE(b.flight.scoring_trial());
  b.thrown_at = 2.2;
  b.glitch_at = 2.6;
  b.run(2.01, 6.0);
  ASSERT_EQ(b.records, 1);
  EXPECT_FALSE(b.flight.scoring_trial()) << "recorded, so ended";
  EXPECT_FALSE(b.record.crossed);
}

TEST(FlightSoftware, AnAcceptedTriggerIsScoredAndRecordedOnceWithItsReplans) {
  Bench b;
  b.hover();
  ASSERT_TRUE(b.flight.command(Event::kTrigger));
  b.thrown_at = 2.2;
  b.run(2.01, 6.0);
  EXPECT_EQ(b.records, 1);
  EXPECT_EQ(b.record.number, 1u);
  EXPECT_GT(b.record.replans, 0);
  EXPECT_EQ(b.record.replans, b.flight.pipeline().stats().replans);
  // Mocap never saw the quad move: it did not reach the hoop's plane.
  EXPECT_FALSE(b.record.crossed);
  EXPECT_EQ(b.record.outcome, static_cast<int>(scoring::Outcome::kMiss));
  EXPECT_FALSE(b.record.dry);
}

TEST(FlightSoftware, ADryRunRecordsTheForecastOfEachDeliveredPlan) {
  Bench b;
  b.hover();
  ASSERT_TRUE(b.flight.command(Event::kTrigger, true));
  b.thrown_at = 2.2;
  b.run(2.01, 6.0);
  ASSERT_EQ(b.records, 1);
  EXPECT_TRUE(b.record.dry);
  EXPECT_TRUE(b.record.passed) << "the hoop came down through the passage";
  EXPECT_GT(b.record.forecasts, 0);
  EXPECT_LE(b.record.forecasts, b.plans);
}

}  // namespace
}  // namespace hoop::flight
