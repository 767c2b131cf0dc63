// The real-time daemon's flight runtime, its tasks driven by hand in one thread and in virtual
// time (tests/daemon/runtime_rig.hpp; the threads and boards themselves are tested in
// tests/daemon/rt): frames in, commands and their answers, preflight, the kill path, the
// stale-mocap and link-loss failsafes, start-up, and the trial's record.

#include "daemon/flight_runtime.hpp"

#include <gtest/gtest.h>

#include "tests/daemon/runtime_rig.hpp"

namespace hoop::daemon {
namespace {

using namespace testing;

TEST(FlightRuntime, FramesReachThePipelineAndTheSnapshot) {
  FakeLink link;
  Rig rig(link);
  flight::MocapFrame turned = frame(0.01, {-1, 0.5, 0});
  turned.quad.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  rig.feed({frame(0.0, {-1, 0, 0}), turned});
  rig.time.advance(1'500'000);  // 1.5 ms between ingest and the radio's send
  rig.tick(0.02);
  const ControlSnapshot s = rig.runtime.snapshot();
  EXPECT_DOUBLE_EQ(s.quad.attitude[2], std::sin(0.25)) << "x, y, z, w of the newest pose";
  EXPECT_DOUBLE_EQ(s.quad.attitude[3], std::cos(0.25));
  EXPECT_EQ(rig.runtime.plan_path().number, 0u) << "no plan before a trial";
  EXPECT_EQ(s.frames, 2u);
  EXPECT_TRUE(s.quad.tracked);
  EXPECT_NEAR(s.quad.age, 0.01, 1e-9);
  EXPECT_DOUBLE_EQ(s.quad.position[1], 0.5);
  EXPECT_TRUE(s.hoop.tracked);
  EXPECT_EQ(s.state, State::kDisarmed);
  EXPECT_EQ(rig.runtime.heartbeat(), 1u);
  EXPECT_DOUBLE_EQ(rig.runtime.last_tick(), 0.02);
  EXPECT_DOUBLE_EQ(rig.runtime.frame_to_link().max_us, 1500.0)
      << "from the frame's ingest to the first setpoint computed from it reaching the link";
}

// The status reports what the pipeline believed: a one-frame marker swap (0.5 m off) that the
// outlier gate refuses moves neither the quad's position nor its age, nor does a frame that
// repeats the last one's capture time (the observers drop it). Before, the runtime kept its own
// copy of every valid frame, and the status said the quad was at the swap.
TEST(FlightRuntime, TheStatusReportsTheBelievedPoseNotAMarkerSwap) {
  FakeLink link;
  Rig rig(link);
  std::deque<flight::MocapFrame> frames;
  for (int i = 0; i <= 10; ++i) frames.push_back(frame(i * 0.01, {-1, 0, 0}));
  frames.push_back(frame(0.11, {-1, 0.5, 0}));  // the swap
  frames.push_back(frame(0.10, {-1, 0.7, 0}));  // the last believed one's time again
  rig.feed(frames);
  rig.tick(0.12);
  const ControlSnapshot s = rig.runtime.snapshot();
  EXPECT_EQ(s.frames, 13u) << "every frame reached the pipeline";
  EXPECT_DOUBLE_EQ(s.quad.position[1], 0.0) << "the swap is not reported";
  EXPECT_NEAR(s.quad.age, 0.02, 1e-9) << "s: since the last believed pose, at 0.10 s";
  EXPECT_TRUE(s.quad.tracked);
  rig.tick(0.10 + settings().mocap_stale + 0.01);
  EXPECT_FALSE(rig.runtime.snapshot().quad.tracked)
      << "past failsafes.mocap_stale since the believed pose, as the failsafe counts";
}

TEST(FlightRuntime, CommandsAreAnsweredByTheControlTask) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  rig.feed({frame(0.0, {-1, 0, 0}), frame(0.005, {-1, 0, 0})});
  rig.tick(t += 0.01);
  const CommandAck trigger = rig.command(Event::kTrigger, t);
  EXPECT_FALSE(trigger.ok);
  EXPECT_EQ(trigger.state, State::kDisarmed);
  EXPECT_EQ(trigger.reason, "it is accepted only in Hovering");
  const CommandAck arm = rig.command(Event::kArm, t);
  EXPECT_TRUE(arm.ok) << arm.reason;
  EXPECT_EQ(arm.state, State::kArmed);
  EXPECT_EQ(rig.runtime.snapshot().state, State::kArmed);
}

TEST(FlightRuntime, ACommandNobodyAnswersTimesOut) {
  FakeLink link;
  Rig rig(link);
  const std::int64_t asked = rig.time.now_ns();
  const CommandAck ack = rig.runtime.command(Event::kArm, 0.01);
  EXPECT_FALSE(ack.ok);
  EXPECT_EQ(ack.reason, "the control loop did not answer in time");
  EXPECT_EQ(rig.time.now_ns() - asked, 10'000'000) << "it gave up at its timeout, not after";
  EXPECT_EQ(rig.time.sleeps, 50) << "it looked every 200 µs";
}

TEST(FlightRuntime, ALateAnswerToAnEarlierCommandIsNotTakenForTheNext) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  rig.feed({frame(0.0, {-1, 0, 0}), frame(0.005, {-1, 0, 0})});
  rig.tick(t += 0.01);
  ASSERT_FALSE(rig.runtime.command(Event::kTrigger, 0.001).ok) << "nobody ticked: timed out";
  // The tick that answers the arm also answers the trigger that timed out, first.
  const CommandAck arm = rig.command(Event::kArm, t);
  EXPECT_TRUE(arm.ok) << arm.reason;
  EXPECT_EQ(arm.state, State::kArmed);
}

TEST(FlightRuntime, ArmingChecksTheHoopTheLinkAndTheBattery) {
  for (int c = 0; c < 3; ++c) {
    FakeLink link;
    link.alive = c != 1;
    link.battery = c == 2 ? 3.5 : NAN;
    Rig rig(link);
    double t = 0.0;
    rig.feed({frame(0.0, {-1, 0, 0}, c != 0), frame(0.005, {-1, 0, 0}, c != 0)});
    rig.tick(t += 0.01);
    const CommandAck arm = rig.command(Event::kArm, t);
    EXPECT_FALSE(arm.ok) << "case " << c;
    const char* why[] = {"the hoop is not tracked by mocap", "the link to the vehicle is down",
                         "the battery is below failsafes.battery.arm_min"};
    EXPECT_EQ(arm.reason, why[c]);
  }
}

// 0.1 s of the quad on the floor at the start.
void feed_on_the_floor(Rig& rig) {
  std::deque<flight::MocapFrame> frames;
  for (int i = 0; i < 100; ++i) frames.push_back(frame(0.001 * i, {-1, 0, 0.0}));
  rig.feed(frames);
}

// A take-off one tick after the arm: Armed lasts less than a row's period (two ticks), and is
// in the flight log all the same, whichever tick of the period it fell on.
TEST(FlightRuntime, EveryStateAFlightPassesThroughIsInItsLog) {
  for (int before = 1; before <= 2; ++before) {
    FakeLink link;
    Rig rig(link);
    double t = 0.0;
    feed_on_the_floor(rig);
    for (int i = 0; i < before; ++i) rig.tick(t += 0.01);
    ASSERT_TRUE(rig.command(Event::kArm, t).ok);
    ASSERT_TRUE(rig.command(Event::kTakeoff, t).ok);
    std::vector<State> states;
    TelemetryRow row;
    while (rig.runtime.take_telemetry(row)) {
      const bool flying = row.state != State::kDisarmed;
      if (flying && (states.empty() || states.back() != row.state)) states.push_back(row.state);
    }
    const std::vector<State> expected{State::kArmed, State::kTakingOff};
    EXPECT_EQ(states, expected) << before << " ticks before the arm";
  }
}

TEST(FlightRuntime, KillSendsTheStopFirstAndOnlyStopsUntilDisarmed) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  feed_on_the_floor(rig);
  rig.tick(t += 0.1);
  ASSERT_TRUE(rig.command(Event::kArm, t).ok);
  ASSERT_TRUE(rig.command(Event::kTakeoff, t).ok);
  // Take-off setpoints are on their way; a setpoint computed before the kill is queued.
  rig.feed({frame(t, {-1, 0, 0.0})});
  rig.runtime.control_task().run(t += 0.01);
  link.sent.clear();
  rig.runtime.kill();
  rig.runtime.radio_task().run(t + 0.0005);
  ASSERT_FALSE(link.sent.empty());
  EXPECT_EQ(link.sent.front(), FakeLink::kStop) << "the stop goes before the queued setpoint";
  EXPECT_GE(rig.runtime.kill_to_stop_ms(), 0.0);
  EXPECT_LT(rig.runtime.kill_to_stop_ms(), 1000.0);
  for (int i = 0; i < 10; ++i) {
    rig.feed({frame(t, {-1, 0, 0.0})});
    rig.tick(t += 0.01);
  }
  EXPECT_EQ(rig.runtime.snapshot().state, State::kEmergency);
  for (int thrust : link.sent) EXPECT_EQ(thrust, FakeLink::kStop);
  EXPECT_GE(link.sent.size(), 5u) << "the stop is repeated while stopped";

  ASSERT_TRUE(rig.command(Event::kDisarm, t).ok);
  rig.tick(t += 0.01);
  link.sent.clear();
  rig.tick(t += 0.01);
  ASSERT_FALSE(link.sent.empty());
  EXPECT_NE(link.sent.back(), FakeLink::kStop) << "disarmed: setpoints flow again";
}

TEST(FlightRuntime, AnAcceptedTriggerIsPassedToTheLinkOnce) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  const Eigen::Vector3d hover = settings().start;
  const Eigen::Vector3d floor(hover.x(), hover.y(), 0.0);
  auto steady = [&](int ticks) { rig.steady(hover, ticks, t); };
  rig.steady(floor, 20, t);
  ASSERT_TRUE(rig.command(Event::kArm, t).ok);
  ASSERT_FALSE(rig.command(Event::kTrigger, t).ok) << "refused while Armed";
  ASSERT_TRUE(rig.command(Event::kTakeoff, t).ok);
  steady(60);
  ASSERT_EQ(rig.runtime.snapshot().state, State::kHovering);
  EXPECT_EQ(link.triggers, 0) << "a refused trigger is not passed on";
  ASSERT_TRUE(rig.command(Event::kTrigger, t).ok);
  steady(3);
  EXPECT_EQ(link.triggers, 1);
}

// Stale mocap in flight: the blind descent begins at the first tick after the last frame's
// capture time is more than settings().mocap_stale old, not a tick earlier, whatever the
// machine's load.
TEST(FlightRuntime, StaleMocapInFlightFaultsAtTheFirstTickPastTheLimit) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  const Eigen::Vector3d hover = settings().start;
  const Eigen::Vector3d floor(hover.x(), hover.y(), 0.0);
  auto steady = [&](int ticks) { rig.steady(hover, ticks, t); };
  rig.steady(floor, 20, t);
  ASSERT_TRUE(rig.command(Event::kArm, t).ok);
  ASSERT_TRUE(rig.command(Event::kTakeoff, t).ok);
  steady(60);
  ASSERT_EQ(rig.runtime.snapshot().state, State::kHovering);
  rig.feed({frame(t, hover)});
  const double last_capture = t;
  const double stale = settings().mocap_stale;
  double last_fresh_tick = last_capture;
  for (int i = 0; i < 100 && rig.runtime.snapshot().state == State::kHovering; ++i) {
    last_fresh_tick = rig.runtime.snapshot().t;
    rig.tick(t += 0.01);
  }
  EXPECT_EQ(rig.runtime.snapshot().state, State::kBlindDescent);
  EXPECT_EQ(rig.runtime.snapshot().faults, 1);
  // The tick before the fault was within the limit, the fault's tick past it.
  EXPECT_LE(last_fresh_tick - last_capture, stale + 1e-9);
  EXPECT_GT(rig.runtime.snapshot().t - last_capture, stale);
  EXPECT_GE(last_fresh_tick - last_capture, stale - 0.01 - 1e-9) << "not a tick early";
  Transition change;
  Transition last;
  while (rig.runtime.take_transition(change)) last = change;
  EXPECT_EQ(last.to, State::kBlindDescent);
  EXPECT_EQ(last.fault, "the quad's mocap is stale");
}

// Link loss: the radio task publishes the link's status every 10 of its runs; the control task
// acts on the status it finds. With the link reporting dead from a given time, the fault
// comes within the 10 ms that the radio needs to publish it.
TEST(FlightRuntime, LinkLossIsActedOnWithinOnePublicationOfTheLinksStatus) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  rig.feed({frame(0.0, {-1, 0, 0}), frame(0.005, {-1, 0, 0})});
  rig.tick(t += 0.01);
  ASSERT_TRUE(rig.command(Event::kArm, t).ok);
  ASSERT_TRUE(rig.command(Event::kTakeoff, t).ok);
  // Half a metre up at once: believed from its third frame (the outlier gate).
  rig.feed(
      {frame(t, {-1, 0, 0.5}), frame(t + 0.002, {-1, 0, 0.5}), frame(t + 0.004, {-1, 0, 0.5})});
  rig.tick(t += 0.01);
  ASSERT_EQ(rig.runtime.snapshot().state, State::kTakingOff);
  link.alive = false;
  rig.feed({frame(t, {-1, 0, 0.5})});
  rig.tick(t += 0.01);  // this tick's 11 radio runs publish the dead link once
  EXPECT_FALSE(rig.runtime.link_status().alive);
  rig.feed({frame(t, {-1, 0, 0.5})});
  rig.tick(t += 0.01);
  EXPECT_EQ(rig.runtime.snapshot().state, State::kLanding);
  EXPECT_EQ(rig.runtime.snapshot().faults, 1);
  Transition change;
  Transition last;
  while (rig.runtime.take_transition(change)) last = change;
  EXPECT_EQ(last.fault, "the link to the vehicle is lost");
}

// At start-up nothing goes to the vehicle until hoopd knows whether it stands on the ground
// (then the usual zero-thrust setpoints) or flies (then it is taken over and landed, and never
// sent the thrust-0 setpoint that would drop it: issue 13, a restarted hoopd).
TEST(FlightRuntime, AtStartUpAVehicleOnTheGroundGetsZeroThrustAtOnce) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  rig.steady({-1, 0, 0.0}, 1, t);
  ASSERT_FALSE(link.sent.empty());
  EXPECT_EQ(link.sent.front(), 0);
  EXPECT_EQ(link.resumed, 0);
  EXPECT_EQ(rig.runtime.snapshot().state, State::kDisarmed);
}

TEST(FlightRuntime, AtStartUpAVehicleFoundFlyingIsTakenOverAndNeverSentZeroThrust) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  rig.steady({-1, 0, 1.5}, 30, t);
  EXPECT_EQ(rig.runtime.snapshot().state, State::kLanding);
  EXPECT_EQ(link.resumed, 1) << "the link skips its thrust-0 setpoint";
  ASSERT_FALSE(link.sent.empty());
  for (int thrust : link.sent) EXPECT_GT(thrust, 20000) << "held up from the first setpoint";
  Transition change;
  ASSERT_TRUE(rig.runtime.take_transition(change));
  EXPECT_EQ(change.from, State::kDisarmed);
  EXPECT_EQ(change.to, State::kLanding);
}

TEST(FlightRuntime, AtStartUpWithNothingKnownSetpointsWaitForTheHold) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  const double hold = settings().startup_hold;
  while (t + 0.01 < hold - 1e-9) {
    rig.tick(t += 0.01);  // no mocap at all
    EXPECT_TRUE(link.sent.empty()) << "at " << t << " s";
  }
  for (int i = 0; i < 3; ++i) rig.tick(t += 0.01);
  ASSERT_FALSE(link.sent.empty()) << "after the hold: as on the ground";
  EXPECT_EQ(link.sent.front(), 0);
}

TEST(FlightRuntime, AtStartUpAFlyingVehicleWaitsForItsLinkWithinTheHold) {
  FakeLink link;
  link.alive = false;
  Rig rig(link);
  double t = 0.0;
  rig.steady({-1, 0, 1.5}, 10, t);
  EXPECT_TRUE(link.sent.empty());
  EXPECT_EQ(rig.runtime.snapshot().state, State::kDisarmed);
  link.alive = true;  // the link's connect sequence answered
  rig.steady({-1, 0, 1.5}, 2, t);
  EXPECT_EQ(rig.runtime.snapshot().state, State::kLanding);
  EXPECT_EQ(link.resumed, 1);
}

// The dry runs' throw: the hoop's centre height tau s after it leaves the hand at 1.1 m, rising
// at 5 m/s.
double thrown_hoop_height(double tau) {
  return 1.1 + 5.0 * tau - 0.5 * 9.81 * tau * tau;
}

// Hovering at the start, then a dry-run trigger accepted at t (advanced by the ticks the
// command waited for its answer).
::testing::AssertionResult dry_run_from_hover(Rig& rig, double& t) {
  if (!rig.hover(t)) return ::testing::AssertionFailure() << "no hover";
  rig.time.on_sleep = [&] { rig.tick(t += 0.01); };
  const CommandAck dry = rig.runtime.command(Event::kTrigger, 2.0, true);
  rig.time.on_sleep = nullptr;
  if (!dry.ok) return ::testing::AssertionFailure() << dry.reason.view();
  return ::testing::AssertionSuccess();
}

// A dry run through the runtime: the vehicle holds its hover while a throw is tracked and
// replanned, and the trial it records scores every replan's forecast of the hoop's passage.
TEST(FlightRuntime, ADryRunRecordsEachReplansForecastAgainstTheHoopsPassage) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  const Eigen::Vector3d hover = settings().start;
  ASSERT_TRUE(dry_run_from_hover(rig, t));
  const double thrown = t;
  for (int i = 0; i < 300 && rig.runtime.snapshot().last_trial.number == 0; ++i) {
    const double tau = t - thrown;
    flight::MocapFrame f = frame(t, hover);
    f.hoop.position = {0.0, 0.0, thrown_hoop_height(tau)};
    rig.feed({f});
    rig.tick(t += 0.01);
  }
  const TrialRecord trial = rig.runtime.snapshot().last_trial;
  ASSERT_EQ(trial.number, 1u);
  EXPECT_TRUE(trial.dry);
  EXPECT_TRUE(trial.passed);
  ASSERT_GT(trial.forecasts, 3);
  for (int i = 0; i < trial.forecasts; ++i) {
    EXPECT_LT(std::abs(trial.forecast[i].time_error), 0.05) << "forecast " << i;
    EXPECT_LT(trial.forecast[i].position_error, 0.05) << "forecast " << i;
    EXPECT_LT(trial.forecast[i].asked_at, trial.passage_time);
  }
  // The last forecast, from the freshest observation, is the best.
  EXPECT_LT(std::abs(trial.forecast[trial.forecasts - 1].time_error), 0.01);
}

// The trial is scored on the poses the pipeline believed: a marker swap that throws the hoop
// half a metre down for one frame, just above the passage height, is no passage.
TEST(FlightRuntime, TheTrialIsScoredOnBelievedPosesNotAMarkerSwap) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  const Eigen::Vector3d hover = settings().start;
  ASSERT_TRUE(dry_run_from_hover(rig, t));
  const double thrown = t;
  bool swapped = false;
  for (int i = 0; i < 300 && rig.runtime.snapshot().last_trial.number == 0; ++i) {
    const double tau = t - thrown;
    flight::MocapFrame f = frame(t, hover);
    f.hoop.position = {0.0, 0.0, thrown_hoop_height(tau)};
    if (!swapped && tau > 0.6 && thrown_hoop_height(tau) < settings().passage_height + 0.2) {
      f.hoop.position.z() -= 0.5;
      swapped = true;
    }
    rig.feed({f});
    rig.tick(t += 0.01);
  }
  ASSERT_TRUE(swapped);
  const TrialRecord trial = rig.runtime.snapshot().last_trial;
  ASSERT_EQ(trial.number, 1u);
  ASSERT_TRUE(trial.passed);
  // z = 2.0 on the way down: 1.1 + 5 τ − g τ² / 2 = 2.0.
  const double g = 9.81, dz = settings().passage_height - 1.1;
  const double passage = thrown + (5.0 + std::sqrt(25.0 - 2.0 * g * dz)) / g;
  EXPECT_NEAR(trial.passage_time, passage, 0.011) << "the swap's frame passed the height first";
}

// An exception on the control thread in flight (here from the trial's hook, inside the
// command's tick) does not end the daemon: the tick is the failsafe's (Landing), the note
// says which thread and what, and the ticks after it fly the landing.
class JammedThrower final : public TrialHooks {
 public:
  void on_trigger(double) override { throw std::runtime_error("the thrower is jammed"); }
};

TEST(FlightRuntime, AnExceptionOnTheControlThreadInFlightIsALandingNotTheEnd) {
  FakeLink link;
  JammedThrower thrower;
  Rig rig(link, hoop::testing::shipped_limits(), &thrower);
  double t = 0.0;
  const Eigen::Vector3d hover = settings().start;
  ASSERT_TRUE(rig.hover(t));
  EXPECT_EQ(rig.runtime.exceptions()[0].count, 0u);
  // The command is answered with the exception, and the ticks go on (with frames: without,
  // they would be the stale-mocap failsafe's).
  rig.time.on_sleep = [&] {
    rig.feed({frame(t, hover)});
    rig.tick(t += 0.01);
  };
  const CommandAck trigger = rig.runtime.command(Event::kTrigger, 0.05);
  rig.time.on_sleep = nullptr;
  EXPECT_FALSE(trigger.ok);
  EXPECT_EQ(trigger.reason.view(), "an exception in the control loop (the log has it)");
  rig.steady(hover, 1, t);  // the tick that threw published nothing; this one does
  EXPECT_EQ(rig.runtime.snapshot().state, State::kLanding);
  const ExceptionNote note = rig.runtime.exceptions()[0];
  EXPECT_EQ(note.count, 1u);
  EXPECT_STREQ(note.task, "control");
  EXPECT_STREQ(note.what, "the thrower is jammed");
  EXPECT_FALSE(note.stopped);
  Transition change;
  std::string faults;
  while (rig.runtime.take_transition(change)) faults += std::string(change.fault) + ";";
  EXPECT_NE(faults.find(flight::describe(flight::Fault::kControlException)), std::string::npos)
      << faults;
  const std::size_t before = link.sent.size();
  rig.steady(hover, 5, t);
  EXPECT_EQ(link.sent.size(), before + 5) << "the landing's setpoints go out";
  EXPECT_EQ(std::count(link.sent.begin() + static_cast<std::ptrdiff_t>(before), link.sent.end(),
                       FakeLink::kStop),
            0)
      << "one exception is a landing, not a stop";
}

// A link whose sends throw is a lost link: the radio thread reports the exception and
// publishes the link as dead, and the control task's link-loss failsafe lands.
TEST(FlightRuntime, ALinkThatThrowsIsALostLink) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  ASSERT_TRUE(rig.hover(t));
  link.sends_throw = true;
  rig.steady(settings().start, 3, t);
  EXPECT_FALSE(rig.runtime.link_status().alive);
  const ExceptionNote note = rig.runtime.exceptions()[2];
  EXPECT_STREQ(note.task, "radio");
  EXPECT_GE(note.count, 1u);
  EXPECT_STREQ(note.what, "the radio is gone");
  EXPECT_EQ(rig.runtime.snapshot().state, State::kLanding);
}

// A stop whose send throws is sent again by the next radio run 10 ms on, and nothing else
// goes out meanwhile.
TEST(FlightRuntime, AKillWhoseStopThrowsIsSentAgain) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  ASSERT_TRUE(rig.hover(t));
  link.stops_to_throw = 1;
  const std::size_t before = link.sent.size();
  rig.runtime.kill();
  rig.runtime.radio_task().run(t + 0.001);
  EXPECT_EQ(link.sent.size(), before) << "the first stop threw";
  rig.runtime.radio_task().run(t + 0.012);
  ASSERT_EQ(link.sent.size(), before + 1);
  EXPECT_EQ(link.sent.back(), FakeLink::kStop);
  EXPECT_EQ(rig.runtime.exceptions()[2].count, 1u);
}

}  // namespace
}  // namespace hoop::daemon
