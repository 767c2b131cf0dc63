#pragma once
// The flight runtime driven by hand in one thread and in virtual time, for the tests of the
// runtime and of what reads its rings (the flight log): a scripted link, frames through the
// real ingest loop, ticks of the control and radio tasks, and commands answered by exactly one
// tick (the runtime waits for an answer in its time source's sleep_until, which here runs it).

#include <algorithm>
#include <atomic>
#include <deque>
#include <functional>
#include <stdexcept>
#include <vector>

#include "daemon/flight_runtime.hpp"
#include "tests/core/slq/slq_fixtures.hpp"
#include "tests/daemon/shipped_runtime.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::daemon::testing {

using trial::Event;
using trial::State;

inline flight::PipelineSettings settings() {
  flight::PipelineSettings s = hoop::testing::shipped_settings();
  s.planner = slq::testing::sim_settings();
  return s;
}

inline flight::MocapFrame frame(double t, const Eigen::Vector3d& quad, bool hoop = true) {
  flight::MocapFrame f;
  f.capture_time = t;
  f.quad.valid = true;
  f.quad.position = quad;
  f.hoop.valid = hoop;
  f.hoop.position = {0, 0, 1.1};
  return f;
}

class FakeLink final : public io::VehicleLink {
 public:
  void send(double, const firmware::LegacySetpoint& s) override {
    if (sends_throw) throw std::runtime_error("the radio is gone");
    sent.push_back(s.thrust);
  }
  void send_stop(double) override {
    if (stops_to_throw > 0) {
      --stops_to_throw;
      throw std::runtime_error("the stop did not go out");
    }
    sent.push_back(kStop);
  }
  void service(double) override {}
  void notify_trigger(double) override { ++triggers; }
  void resume_airborne() override { ++resumed; }
  void send_pose(double t, const firmware::ExternalPose& p) override {
    poses.push_back({t, p.position.x()});
  }
  io::LinkStatus status(double) const override {
    io::LinkStatus st;
    st.alive = alive;
    st.battery_v = battery;
    st.firmware = firmware;
    return st;
  }
  static constexpr int kStop = -1;
  std::vector<int> sent;  // thrust of each setpoint, kStop for a stop
  int triggers = 0;       // notify_trigger() calls
  int resumed = 0;        // resume_airborne() calls
  bool alive = true;
  double battery = NAN;
  bool sends_throw = false;   // send() throws
  int stops_to_throw = 0;     // this many send_stop() calls throw
  io::FirmwareInfo firmware;  // kNotAsked: no check, unless a test sets it
  struct Pose {
    double t, x;
  };
  std::vector<Pose> poses;  // send_pose() calls: when, and the pose's x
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

// Virtual time whose sleeps run a hook: what the runtime's waiting thread would wait for (the
// control task's tick) happens during its wait, in this thread.
class TickingTime final : public rt::TimeSource {
 public:
  std::int64_t now_ns() const override { return now_; }
  void sleep_until(std::int64_t deadline_ns) const override {
    now_ = std::max(now_, deadline_ns);
    ++sleeps;
    if (on_sleep) on_sleep();
  }
  bool wait_for_wake(const std::atomic<std::uint32_t>& word, std::uint32_t seen,
                     std::int64_t deadline_ns) const override {
    if (word.load() != seen) return true;
    now_ = std::max(now_, deadline_ns);
    return false;
  }
  void advance(std::int64_t ns) { now_ += ns; }
  std::function<void()> on_sleep;
  mutable int sleeps = 0;

 private:
  mutable std::int64_t now_ = 1'000'000'000;
};

struct Rig {
  explicit Rig(FakeLink& l, RuntimeLimits limits = hoop::testing::shipped_limits(),
               TrialHooks* hooks = nullptr)
      : link(l),
        flight(hoop::testing::flight_software(settings())),
        runtime(flight, limits, link, hooks, time) {}
  // Frames through the ingest loop into the ring, then ticks of control and radio.
  void feed(std::deque<flight::MocapFrame> frames) {
    std::atomic<bool> stop{false};
    FakeSource source(std::move(frames), stop);
    runtime.ingest(source, stop);
  }
  void tick(double t) {
    for (int i = 0; i < 10; ++i) runtime.radio_task().run(t - 0.01 + 0.001 * i);
    runtime.control_task().run(t);
    runtime.planner_task().run(t);  // a replan asked for in this tick, answered for the next
    runtime.radio_task().run(t);
  }
  // `ticks` control ticks, each after a fresh frame of the quad at `at`.
  void steady(const Eigen::Vector3d& at, int ticks, double& t) {
    for (int i = 0; i < ticks; ++i) {
      feed({frame(t, at)});
      tick(t += 0.01);
    }
  }
  // On the floor below the start, armed, taken off and settled at the start: true once the
  // runtime says Hovering.
  bool hover(double& t) {
    const Eigen::Vector3d at = settings().start;
    steady({at.x(), at.y(), 0.0}, 20, t);
    if (!command(Event::kArm, t).ok || !command(Event::kTakeoff, t).ok) return false;
    steady(at, 60, t);
    return runtime.snapshot().state == State::kHovering;
  }
  // A command, as the control socket's thread sends it; the one tick that answers it runs
  // while the command waits.
  CommandAck command(Event e, double& t) {
    time.on_sleep = [&] { tick(t += 0.01); };
    const CommandAck ack = runtime.command(e, 2.0);
    time.on_sleep = nullptr;
    return ack;
  }
  TickingTime time;
  FakeLink& link;
  flight::FlightSoftware flight;
  FlightRuntime runtime;
};

}  // namespace hoop::daemon::testing
