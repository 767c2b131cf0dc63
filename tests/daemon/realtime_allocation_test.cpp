// A whole simulated trial in real time, on the real-time scheduler's threads: the control,
// planner, radio and ingest threads allocate nothing on the heap from their first run to the
// last (the counting allocator counts per thread). The simulated world's thread stands in for
// the room and is not counted.

#include <gtest/gtest.h>

#include <thread>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/site.hpp"
#include "daemon/flight_runtime.hpp"
#include "daemon/rt/realtime_scheduler.hpp"
#include "daemon/session.hpp"
#include "daemon/sim_world_task.hpp"
#include "tests/counting_allocator.hpp"
#include "tests/daemon/shipped_runtime.hpp"
#include "tests/wait_until.hpp"

namespace hoop::daemon {
namespace {

using trial::Event;
using trial::State;

// Counts the heap allocations of the wrapped task's runs, in its own thread.
class Counted final : public Task {
 public:
  explicit Counted(Task& inner) : inner_(inner) {}
  const char* name() const override { return inner_.name(); }
  double period() const override { return inner_.period(); }
  void run(double now) override {
    const std::size_t before = testing::thread_allocation_count();
    inner_.run(now);
    allocations += testing::thread_allocation_count() - before;
    ++runs;
  }
  std::atomic<std::size_t> allocations{0};
  std::atomic<std::size_t> runs{0};

 private:
  Task& inner_;
};

class Thrower final : public TrialHooks {
 public:
  explicit Thrower(SimWorldTask& w) : world_(w) {}
  void on_trigger(double now) override { world_.throw_at(now + 0.3); }

 private:
  SimWorldTask& world_;
};

bool wait_for(FlightRuntime& rt, State s) {
  return hoop::testing::wait_until([&] { return rt.snapshot().state == s; });
}

TEST(RealtimeAllocation, AWholeTrialAllocatesNothingInTheFlightThreads) {
  const auto config = config::load_embedded_sim_config();
  ASSERT_TRUE(config);
  const auto scenario = config::sim_world_scenario(*config);
  ASSERT_TRUE(scenario) << scenario.error().message;
  SimWorldTask world(*scenario, config->vehicle.model, config::rotor_params(config->vehicle), 3);
  SimMocapSource mocap(world);
  SimVehicleLink link(world);
  Thrower thrower(world);
  // A shared CI machine can stall the whole process for 100 ms (tests/integration/sim_ci.yaml):
  // the failsafe would end the trial that the test needs to see through.
  flight::PipelineSettings settings = config::pipeline_settings(*config);
  settings.mocap_stale = 0.5;
  flight::FlightSoftware flight = hoop::testing::flight_software(settings);
  FlightRuntime runtime(flight, hoop::testing::shipped_limits(), link, &thrower);

  Counted control(runtime.control_task()), planner(runtime.planner_task()),
      radio(runtime.radio_task()), room(world);
  const rt::DaemonClock clock;
  rt::RealtimeScheduler scheduler(clock, false);
  scheduler.add(control);
  scheduler.add(planner);
  scheduler.add(radio);
  scheduler.add(room);
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> ingest_allocations{0};
  ASSERT_TRUE(scheduler.start());
  std::thread ingest([&] {
    const std::size_t before = testing::thread_allocation_count();
    runtime.ingest(mocap, stop);
    ingest_allocations = testing::thread_allocation_count() - before;
  });

  // Arming is refused until the observers have frames enough and the link is up: an operator
  // asks again.
  EXPECT_TRUE(hoop::testing::wait_until([&] { return runtime.command(Event::kArm, 10.0).ok; }))
      << "never armed";
  EXPECT_TRUE(runtime.command(Event::kTakeoff, 10.0).ok);
  EXPECT_TRUE(wait_for(runtime, State::kHovering)) << "never hovered";
  EXPECT_TRUE(runtime.command(Event::kTrigger, 10.0).ok);
  EXPECT_TRUE(hoop::testing::wait_until([&] { return runtime.snapshot().last_trial.number != 0; }));
  const ControlSnapshot s = runtime.snapshot();
  stop = true;
  ingest.join();
  scheduler.stop();
  EXPECT_FALSE(world.ended()) << "the world threw: the trial above flew in a dark room";

  ASSERT_EQ(s.last_trial.number, 1u)
      << "the trial did not finish; state " << trial::to_string(s.state);
  EXPECT_GT(s.replans, 0);
  // The plan flown last, thinned for telemetry: from the quad's side toward the hoop.
  const PlanPath path = runtime.plan_path();
  EXPECT_GE(path.number, 1u);
  ASSERT_EQ(path.count, PlanPath::kPoints);
  EXPECT_GT(path.dt, 0.0);
  for (int k = 0; k < path.count; ++k) {
    EXPECT_GT(path.xyz[k][2], 0.0) << "point " << k << " below the floor";
    EXPECT_LT(path.xyz[k][2], 4.0) << "point " << k;
  }
  // The counts cover the whole trial: hundreds of runs of each (how many depends on how fast
  // this machine kept time, which is not what this test is about).
  EXPECT_GT(control.runs.load(), 100u);
  EXPECT_GT(planner.runs.load(), 100u);
  EXPECT_EQ(control.allocations.load(), 0u);
  EXPECT_EQ(planner.allocations.load(), 0u);
  EXPECT_EQ(radio.allocations.load(), 0u);
  EXPECT_EQ(ingest_allocations.load(), 0u);
  // The world's queues do allocate: the count sees the scheduler's threads.
  EXPECT_GT(room.allocations.load(), 0u);
  EXPECT_GT(s.frames, 100u);
}

}  // namespace
}  // namespace hoop::daemon
