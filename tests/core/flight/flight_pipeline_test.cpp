#include "core/flight/flight_pipeline.hpp"
#include "tests/shipped_settings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/flight/replanner.hpp"
#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::flight {
namespace {

using trial::Event;
using trial::State;

// The shipped settings (the schema's defaults) on the tests' site.
PipelineSettings settings() {
  return hoop::testing::shipped_settings();
}

MocapFrame frame(double t, const Eigen::Vector3d& quad, bool quad_valid = true) {
  MocapFrame f;
  f.capture_time = t;
  f.quad.valid = quad_valid;
  f.quad.position = quad;
  f.hoop.valid = true;
  f.hoop.position = {0, 0, 1.1};
  return f;
}

TEST(FlightPipeline, ArmingNeedsTheQuadTracked) {
  FlightPipeline pipeline{settings()};
  const auto refused = pipeline.command(Event::kArm);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().reason, "the quad is not tracked by mocap");
  pipeline.on_mocap(frame(0.0, {-1, 0, 0}));
  pipeline.on_mocap(frame(0.01, {-1, 0, 0}));
  EXPECT_TRUE(pipeline.command(Event::kArm));
  EXPECT_EQ(pipeline.state(), State::kArmed);
  EXPECT_FALSE(pipeline.command(Event::kTrigger)) << "trigger only from Hovering";
}

// Observers stay valid when mocap stops: arming asks that the quad's last pose is also fresh
// (failsafes.mocap_stale), as the stale-mocap failsafe would at the first tick of the flight.
TEST(FlightPipeline, ArmingNeedsTheQuadsPoseFresh) {
  FlightPipeline pipeline{settings()};
  pipeline.on_mocap(frame(0.0, {-1, 0, 0}));
  pipeline.on_mocap(frame(0.01, {-1, 0, 0}));
  (void)pipeline.tick(0.01 + settings().mocap_stale + 0.01);  // no frame since
  const auto refused = pipeline.command(Event::kArm);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().reason, "the quad is not tracked by mocap");
  pipeline.on_mocap(frame(0.3, {-1, 0, 0}));
  pipeline.on_mocap(frame(0.31, {-1, 0, 0}));
  EXPECT_TRUE(pipeline.command(Event::kArm)) << "fresh poses again";
}

// Issue 13: a restarted daemon armed a vehicle at 1.72 m. In the air it is taken over (at
// start-up, by the runtime), never armed.
TEST(FlightPipeline, ArmingIsRefusedInTheAirAndAFlyingVehicleIsTakenOverIntoALanding) {
  FlightPipeline pipeline{settings()};
  pipeline.on_mocap(frame(0.0, {-1, 0, 1.72}));
  pipeline.on_mocap(frame(0.01, {-1, 0, 1.72}));
  const auto refused = pipeline.command(Event::kArm);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().reason.find("the quad is in the air"), std::string_view::npos);
  EXPECT_FALSE(pipeline.command(Event::kTakeOver)) << "not an operator's command";
  EXPECT_FALSE(pipeline.take_over(0.5)) << "0.49 s without a frame: not known to be in the air";
  ASSERT_TRUE(pipeline.take_over(0.02));
  EXPECT_EQ(pipeline.state(), State::kLanding);
  const control::AttitudeCommand sp = pipeline.tick(0.02);
  EXPECT_GT(sp.thrust, 0.22) << "holding it up from the first setpoint";

  FlightPipeline grounded{settings()};
  grounded.on_mocap(frame(0.0, {-1, 0, 0.01}));
  EXPECT_FALSE(grounded.take_over(0.01)) << "on the ground there is nothing to take over";
  EXPECT_EQ(grounded.state(), State::kDisarmed);
}

TEST(FlightPipeline, OnTheGroundItSendsZeroThrustAndInFlightItCommandsThrust) {
  FlightPipeline pipeline{settings()};
  pipeline.on_mocap(frame(0.0, {-1, 0, 0}));
  pipeline.on_mocap(frame(0.01, {-1, 0, 0}));
  EXPECT_EQ(pipeline.tick(0.01).thrust, 0.0) << "disarmed";
  ASSERT_TRUE(pipeline.command(Event::kArm));
  EXPECT_EQ(pipeline.tick(0.02), control::AttitudeCommand{})
      << "armed: zero thrust, the firmware's thrust-lock release";
  ASSERT_TRUE(pipeline.command(Event::kTakeoff));
  pipeline.on_mocap(frame(0.02, {-1, 0, 0}));
  const control::AttitudeCommand sp = pipeline.tick(0.03);
  EXPECT_GT(sp.thrust, 0.22) << "at least hover thrust, climbing to the start point";
  EXPECT_EQ(pipeline.state(), State::kTakingOff);
}

// A landing asked for in the take-off's climb goes on from the climb's reference velocity and
// brakes it (ReferenceGenerator::land), rather than stepping from 0.6 m/s up to 0.4 m/s down:
// that step touched down at up to 0.6 m/s in the fault campaign's SIGTERM in take-off.
TEST(FlightPipeline, ALandingInTheClimbBrakesTheClimbsReference) {
  FlightPipeline pipeline{settings()};
  pipeline.on_mocap(frame(0.0, {-1, 0, 0}));
  pipeline.on_mocap(frame(0.01, {-1, 0, 0}));
  ASSERT_TRUE(pipeline.command(Event::kArm));
  ASSERT_TRUE(pipeline.command(Event::kTakeoff));
  double t = 0.02;
  for (; t < 1.0; t += 0.01) {
    pipeline.on_mocap(frame(t, {-1, 0, 0.6 * (t - 0.02)}));
    (void)pipeline.tick(t);
  }
  ASSERT_EQ(pipeline.state(), State::kTakingOff);
  const double climb = pipeline.last_tick().reference_velocity[2];
  ASSERT_NEAR(climb, ReferenceGenerator::kTakeoffSpeed, 1e-9);
  ASSERT_TRUE(pipeline.command(Event::kLand));
  pipeline.on_mocap(frame(t, {-1, 0, 0.6 * (t - 0.02)}));
  (void)pipeline.tick(t);
  ASSERT_EQ(pipeline.state(), State::kLanding);
  const TickRecord& first = pipeline.last_tick();
  EXPECT_NEAR(first.reference_velocity[2], climb, 0.05) << "no step in the asked speed";
  EXPECT_NEAR(first.reference_position[2], 0.6 * (t - 0.02), 0.02) << "from where the quad is";
  const double turned =
      t + (climb + ReferenceGenerator::kLandingSpeed) / ReferenceGenerator::kLandingBrakeVertical;
  for (t += 0.01; t < turned + 0.05; t += 0.01) {
    pipeline.on_mocap(frame(t, {-1, 0, 0.6}));
    (void)pipeline.tick(t);
  }
  EXPECT_NEAR(pipeline.last_tick().reference_velocity[2], -ReferenceGenerator::kLandingSpeed, 1e-9);

  // A quad that did not follow the climb (held in a hand at 0.2 m) has no climb to brake: its
  // landing starts still, not 9 cm up.
  const Eigen::Vector3d hand(-1, 0, 0.2);
  FlightPipeline held{settings()};
  held.on_mocap(frame(0.0, {-1, 0, 0}));
  held.on_mocap(frame(0.01, {-1, 0, 0}));
  ASSERT_TRUE(held.command(Event::kArm));
  ASSERT_TRUE(held.command(Event::kTakeoff));
  for (t = 0.02; t < 1.0; t += 0.01) {
    held.on_mocap(frame(t, t < 0.1 ? Eigen::Vector3d(-1, 0, 0) : hand));
    (void)held.tick(t);
  }
  ASSERT_EQ(held.state(), State::kTakingOff) << to_string(held.stats().last_fault);
  ASSERT_GT(held.last_tick().reference_position[2], 0.5) << "the climb went on without it";
  ASSERT_TRUE(held.command(Event::kLand));
  held.on_mocap(frame(t, hand));
  (void)held.tick(t);
  ASSERT_EQ(held.state(), State::kLanding);
  EXPECT_LE(held.last_tick().reference_velocity[2], 0.0);
  EXPECT_NEAR(held.last_tick().reference_position[2], hand.z(), 0.01);
}

TEST(FlightPipeline, LosingMocapInFlightTakesTheFailsafe) {
  for (const auto failsafe : {trial::FailsafeAction::kLand, trial::FailsafeAction::kStop}) {
    PipelineSettings s = settings();
    s.failsafe = failsafe;
    FlightPipeline pipeline{s};
    pipeline.on_mocap(frame(0.0, {-1, 0, 0}));
    pipeline.on_mocap(frame(0.01, {-1, 0, 0}));
    ASSERT_TRUE(pipeline.command(Event::kArm));
    ASSERT_TRUE(pipeline.command(Event::kTakeoff));
    (void)pipeline.tick(0.02);
    EXPECT_EQ(pipeline.state(), State::kTakingOff);
    (void)pipeline.tick(0.02 + s.mocap_stale + 0.01);  // no frame since 0.01
    EXPECT_EQ(pipeline.state(),
              failsafe == trial::FailsafeAction::kLand ? State::kBlindDescent : State::kEmergency);
    EXPECT_EQ(pipeline.stats().faults, 1);
  }
}

TEST(FlightPipeline, LeavingTheGeofenceIsAFault) {
  FlightPipeline pipeline{settings()};
  pipeline.on_mocap(frame(0.0, {-1, 0, 0}));
  pipeline.on_mocap(frame(0.01, {-1, 0, 0}));
  ASSERT_TRUE(pipeline.command(Event::kArm));
  ASSERT_TRUE(pipeline.command(Event::kTakeoff));
  for (int i = 0; i < 3; ++i) pipeline.on_mocap(frame(0.02 + 0.001 * i, {-3.5, 0, 2}));
  (void)pipeline.tick(0.03);
  EXPECT_EQ(pipeline.state(), State::kLanding);
}

TEST(FlightPipeline, MocapNoiseOnTheFencesFloorIsNoFault) {
  PipelineSettings s = settings();
  ASSERT_EQ(s.geofence_min[2], 0.0) << "the test stands the quad on the fence's floor";
  FlightPipeline pipeline{s};
  pipeline.on_mocap(frame(0.0, {-1, 0, -0.001}));
  pipeline.on_mocap(frame(0.01, {-1, 0, -0.001}));
  ASSERT_TRUE(pipeline.command(Event::kArm));
  ASSERT_TRUE(pipeline.command(Event::kTakeoff));
  (void)pipeline.tick(0.02);
  EXPECT_EQ(pipeline.state(), State::kTakingOff);
  pipeline.on_mocap(frame(0.03, {-1, 0, -0.05}));  // 5 cm below the floor is out
  (void)pipeline.tick(0.04);
  EXPECT_NE(pipeline.state(), State::kTakingOff);
}

}  // namespace
}  // namespace hoop::flight

namespace hoop::flight {
namespace {

// Drives a pipeline through take-off and a throw seen by perfect mocap; returns the time of
// the throw detection (or a negative number). Replan requests are answered by hand, the plan
// delivered before the next tick (the planner task's part, daemon/flight_tasks.hpp), unless
// `answer` is off.
struct Flight {
  PipelineSettings s = settings();
  std::unique_ptr<FlightPipeline> pipeline;
  std::unique_ptr<Replanner> replanner;
  std::optional<PlanOutcome> answered;
  bool answer = true;
  bool dry = false;  // trigger a dry run
  int requests = 0;
  std::vector<control::AttitudeCommand> sent;  // every setpoint from the trigger on
  double thrown_at = 1e9;
  double detected_at = -1.0;
  int tick = 2;           // the next tick to run, in 10 ms steps
  bool on_ground = true;  // armed on the floor, then (as mocap sees it) at the hover point
  MocapFrame at(double t) const {
    MocapFrame f = frame(t, on_ground ? Eigen::Vector3d(s.start.x(), s.start.y(), 0.0) : s.start);
    const double tau = std::max(0.0, t - thrown_at);
    f.hoop.position = {0, 0, 1.1 + 5.2 * tau - 0.5 * 9.81 * tau * tau};
    return f;
  }
  void fly(double until, bool throw_it = true) {
    if (!pipeline) {
      pipeline = std::make_unique<FlightPipeline>(s);
      replanner = std::make_unique<Replanner>(s);
      pipeline->on_mocap(at(0.0));
      pipeline->on_mocap(at(0.01));
      EXPECT_TRUE(pipeline->command(Event::kArm));
      EXPECT_TRUE(pipeline->command(Event::kTakeoff));
      on_ground = false;
    }
    for (; tick * 0.01 <= until + 1e-9; ++tick) {
      const double t = tick * 0.01;
      pipeline->on_mocap(at(t));
      if (answered) pipeline->deliver(*answered, replanner->plan());
      answered.reset();
      const control::AttitudeCommand sp = pipeline->tick(t);
      if (thrown_at < 1e8) sent.push_back(sp);
      if (const auto request = pipeline->take_plan_request()) {
        ++requests;
        EXPECT_NEAR(request->t, t, 1e-12);
        if (answer) answered = replanner->solve(*request);
      }
      if (throw_it && pipeline->state() == State::kHovering && thrown_at > 1e8) {
        (void)pipeline->command(Event::kTrigger, dry);
        thrown_at = t;
      }
      if (detected_at < 0 && pipeline->state() == State::kTracking) detected_at = t;
    }
  }
};

TEST(FlightPipeline, ReplansKeepTheirPeriodExactly) {
  Flight f;
  f.s.commit_after_replans = 1000;
  f.s.commit_window = 0.0;
  f.fly(1.2);
  ASSERT_GT(f.detected_at, 0.0);
  Flight g;  // the same flight cut 0.3 s after the detection
  g.s = f.s;
  g.fly(f.detected_at + 0.3);
  // Requests at +0, +0.05, ..., +0.30: seven, none slipping a tick; the seventh is answered
  // after the cut.
  EXPECT_EQ(g.requests, 7);
  EXPECT_EQ(g.pipeline->stats().replans, 6);
  EXPECT_TRUE(g.pipeline->has_plan());
}

// The tick's record (the flight log's row): nothing of the loop on the ground, the estimate,
// reference and command in flight, and from the first plan its number, crossing time and the
// hoop centre it predicted there, numbered on across plans.
TEST(FlightPipeline, EachTickRecordsWhatItDecided) {
  Flight f;
  f.s.commit_after_replans = 1000;
  f.s.commit_window = 0.0;
  f.pipeline = std::make_unique<FlightPipeline>(f.s);
  f.replanner = std::make_unique<Replanner>(f.s);
  f.pipeline->on_mocap(f.at(0.0));
  (void)f.pipeline->tick(0.01);
  const TickRecord& r = f.pipeline->last_tick();
  EXPECT_DOUBLE_EQ(r.t, 0.01);
  EXPECT_TRUE(std::isnan(r.quad_position[2])) << "disarmed: the loop flew on nothing";
  EXPECT_TRUE(std::isnan(r.reference_position[2]));
  EXPECT_EQ(r.command, control::AttitudeCommand{});
  EXPECT_EQ(r.plan, 0u);
  EXPECT_TRUE(std::isnan(r.t_wp));
  f.pipeline->on_mocap(f.at(0.01));
  ASSERT_TRUE(f.pipeline->command(Event::kArm));
  ASSERT_TRUE(f.pipeline->command(Event::kTakeoff));
  f.on_ground = false;
  f.fly(1.0);
  ASSERT_GT(f.detected_at, 0.0);
  const TickRecord& flying = f.pipeline->last_tick();
  EXPECT_DOUBLE_EQ(flying.t, 1.0);
  EXPECT_NEAR(flying.quad_position[2], f.s.start.z(), 0.05);
  EXPECT_FALSE(std::isnan(flying.reference_position[2]));
  EXPECT_GT(flying.command.thrust, 0.0);
  ASSERT_GT(f.pipeline->stats().replans, 1);
  EXPECT_EQ(flying.plan, static_cast<std::uint64_t>(f.pipeline->stats().replans))
      << "each solved plan flown is the next number";
  EXPECT_EQ(flying.replans, f.pipeline->stats().replans);
  EXPECT_DOUBLE_EQ(flying.t_wp, f.pipeline->stats().t_wp);
  ASSERT_TRUE(f.pipeline->waypoint());
  // The crossing's band (crossing_time.hpp): from 0.4 m under the lower of start and passage
  // up to the higher.
  EXPECT_GE(flying.predicted_centre[2], std::min(f.s.start.z(), f.s.passage_height) - 0.4 - 1e-9);
  EXPECT_LE(flying.predicted_centre[2], std::max(f.s.start.z(), f.s.passage_height) + 1e-9);
  EXPECT_TRUE(flying.link_alive);
  EXPECT_EQ(flying.last_fault, Fault::kNone);
}

TEST(FlightPipeline, AnUnansweredRequestHoldsBackTheNextAndCountsTheSlot) {
  Flight f;
  f.answer = false;
  f.s.commit_after_replans = 1000;
  f.s.commit_window = 0.0;
  f.fly(1.2);
  ASSERT_GT(f.detected_at, 0.0);
  EXPECT_EQ(f.requests, 1) << "one request in flight at a time";
  // Every later slot of the 50 ms grid up to 1.2 s found the planner busy.
  const int slots = static_cast<int>(std::floor((1.2 - f.detected_at) / 0.05 + 1e-6));
  ASSERT_GT(slots, 3);
  EXPECT_EQ(f.pipeline->stats().planner_busy, slots);
  EXPECT_EQ(f.pipeline->stats().replans, 0);
  EXPECT_FALSE(f.pipeline->has_plan());
}

TEST(FlightPipeline, AnswersAreDroppedOnceTheTrialLeftTracking) {
  Flight f;
  f.answer = false;
  f.fly(1.2);
  ASSERT_GT(f.detected_at, 0.0);
  ASSERT_EQ(f.pipeline->state(), State::kTracking);
  // The planner's answer to the first request comes after an operator's land command.
  FlightPipeline& p = *f.pipeline;
  PlanRequest request;
  request.t = f.detected_at;
  request.x0 = model::QuadModel::hover_state(f.s.start);
  request.hoop = {f.detected_at, {0, 0, 1.6}, {0, 0, 4.0}, {1, 0, 0}};
  request.cold = true;
  const PlanOutcome outcome = f.replanner->solve(request);
  ASSERT_EQ(outcome.status, PlanStatus::kSolved);
  ASSERT_TRUE(p.command(Event::kLand));
  p.deliver(outcome, f.replanner->plan());
  EXPECT_FALSE(p.has_plan());
  EXPECT_EQ(p.stats().replans, 0);
}

TEST(FlightPipeline, ARefusedFirstPlanIsAFaultAndAMissingCrossingIsNot) {
  for (const PlanStatus status : {PlanStatus::kNoCrossing, PlanStatus::kRefused}) {
    Flight f;
    f.answer = false;
    f.fly(1.2);
    ASSERT_EQ(f.pipeline->state(), State::kTracking);
    PlanOutcome outcome;
    outcome.status = status;
    outcome.requested_at = f.detected_at;
    f.pipeline->deliver(outcome, f.replanner->plan());
    EXPECT_EQ(f.pipeline->stats().failed_replans, 1);
    EXPECT_EQ(f.pipeline->state(),
              status == PlanStatus::kRefused ? State::kLanding : State::kTracking);
  }
}

TEST(FlightPipeline, NoThrowInTimeReturnsToHovering) {
  Flight f;
  f.s.throw_timeout = 0.5;
  f.fly(1.0, false);
  ASSERT_EQ(f.pipeline->state(), State::kHovering);
  ASSERT_TRUE(f.pipeline->command(Event::kTrigger));
  f.fly(1.3, false);
  EXPECT_EQ(f.pipeline->state(), State::kWaitingForThrow);
  f.fly(1.7, false);
  EXPECT_EQ(f.pipeline->state(), State::kHovering);
}

// A dry run: the throw is tracked, predicted and replanned as in a real trial, while the
// vehicle holds its hover: no setpoint of the trial leans towards the hoop.
TEST(FlightPipeline, ADryRunReplansAsATrialDoesButHoldsTheHover) {
  Flight real, dry;
  dry.dry = true;
  real.fly(2.5);
  dry.fly(2.5);
  ASSERT_GT(dry.detected_at, 0.0);
  EXPECT_EQ(dry.requests, real.requests) << "the same replans";
  EXPECT_GT(dry.pipeline->stats().replans, 3);
  double dry_tilt = 0.0, real_tilt = 0.0;  // degrees of commanded pitch
  for (const auto& sp : dry.sent) dry_tilt = std::max(dry_tilt, std::abs(sp.pitch) * 180 / M_PI);
  for (const auto& sp : real.sent) real_tilt = std::max(real_tilt, std::abs(sp.pitch) * 180 / M_PI);
  EXPECT_LT(dry_tilt, 1.0) << "held at the start point";
  EXPECT_GT(real_tilt, 10.0) << "while the real trial dashed";
  EXPECT_FALSE(dry.pipeline->command(Event::kArm, true)) << "only a trigger can be dry";
}

}  // namespace
}  // namespace hoop::flight
