// The real-time daemon's flight runtime, its tasks driven by hand in one thread (the threads
// and boards themselves are tested in tests/daemon/rt): frames in, commands and their answers,
// preflight, the kill path, and the trial's record.

#include "daemon/flight_runtime.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <future>
#include <vector>

#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::daemon {
namespace {

using trial::Event;
using trial::State;

flight::PipelineSettings settings() {
  flight::PipelineSettings s;
  s.planner = slq::testing::sim_settings();
  return s;
}

flight::MocapFrame frame(double t, const Eigen::Vector3d& quad, bool hoop = true) {
  flight::MocapFrame f;
  f.capture_time = t;
  f.quad.valid = true;
  f.quad.position = quad;
  f.hoop.valid = hoop;
  f.hoop.position = {0, 0, 1.1};
  return f;
}

class FakeLink final : public io::RadioLink {
 public:
  void send(double, const control::LegacySetpoint& s) override { sent.push_back(s.thrust); }
  void send_stop(double) override { sent.push_back(kStop); }
  void service(double) override {}
  void notify_trigger(double) override { ++triggers; }
  io::LinkStatus status(double) const override {
    io::LinkStatus st;
    st.alive = alive;
    st.battery_v = battery;
    return st;
  }
  static constexpr int kStop = -1;
  std::vector<int> sent;  // thrust of each setpoint, kStop for a stop
  int triggers = 0;       // notify_trigger() calls
  bool alive = true;
  double battery = NAN;
};

class FakeSource final : public io::MocapSource {
 public:
  FakeSource(std::deque<flight::MocapFrame> frames, std::atomic<bool>& stop)
      : frames_(std::move(frames)), stop_(stop) {}
  std::optional<flight::MocapFrame> receive(double) override {
    if (frames_.empty()) {
      stop_ = true;
      return std::nullopt;
    }
    flight::MocapFrame f = frames_.front();
    frames_.pop_front();
    return f;
  }
  io::MocapSourceStats stats() const override { return {}; }

 private:
  std::deque<flight::MocapFrame> frames_;
  std::atomic<bool>& stop_;
};

struct Rig {
  explicit Rig(FakeLink& l) : link(l), runtime(settings(), RuntimeLimits{}, link, nullptr) {}
  // Frames through the ingest loop into the ring, then ticks of control and radio.
  void feed(std::deque<flight::MocapFrame> frames) {
    std::atomic<bool> stop{false};
    FakeSource source(std::move(frames), stop);
    runtime.ingest(source, stop);
  }
  void tick(double t) {
    for (int i = 0; i < 10; ++i) runtime.radio_task().run(t - 0.01 + 0.001 * i);
    runtime.control_task().run(t);
    runtime.radio_task().run(t);
  }
  // A command from another thread, answered by the ticks of this one.
  CommandAck command(Event e, double& t) {
    auto answer = std::async(std::launch::async, [&] { return runtime.command(e, 2.0); });
    while (answer.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
      tick(t += 0.01);
    }
    return answer.get();
  }
  FakeLink& link;
  FlightRuntime runtime;
};

TEST(FlightRuntime, FramesReachThePipelineAndTheSnapshot) {
  FakeLink link;
  Rig rig(link);
  flight::MocapFrame turned = frame(0.01, {-1, 0.5, 0});
  turned.quad.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  rig.feed({frame(0.0, {-1, 0, 0}), turned});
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
  EXPECT_GT(rig.runtime.frame_to_link().max_us, 0.0) << "the first setpoint from a new frame";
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
  const CommandAck ack = rig.runtime.command(Event::kArm, 0.01);
  EXPECT_FALSE(ack.ok);
  EXPECT_EQ(ack.reason, "the control loop did not answer in time");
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

TEST(FlightRuntime, KillSendsTheStopFirstAndOnlyStopsUntilDisarmed) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  std::deque<flight::MocapFrame> frames;
  for (int i = 0; i < 100; ++i) frames.push_back(frame(0.001 * i, {-1, 0, 0.0}));
  rig.feed(frames);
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
  auto steady = [&](int ticks) {
    for (int i = 0; i < ticks; ++i) {
      rig.feed({frame(t, hover)});
      rig.tick(t += 0.01);
    }
  };
  steady(20);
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

TEST(FlightRuntime, LosingTheLinkInFlightIsAFault) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  rig.feed({frame(0.0, {-1, 0, 0}), frame(0.005, {-1, 0, 0})});
  rig.tick(t += 0.01);
  ASSERT_TRUE(rig.command(Event::kArm, t).ok);
  ASSERT_TRUE(rig.command(Event::kTakeoff, t).ok);
  link.alive = false;
  for (int i = 0; i < 3; ++i) {
    rig.feed({frame(t, {-1, 0, 1.0})});  // in the air: the landing takes a while
    rig.tick(t += 0.01);
  }
  EXPECT_EQ(rig.runtime.snapshot().state, State::kLanding);
  EXPECT_EQ(rig.runtime.snapshot().faults, 1);
}

}  // namespace
}  // namespace hoop::daemon
