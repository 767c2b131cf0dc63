// The sim:// world's task (daemon/sim_world_task.hpp): it stands in for the room, so an
// exception in its step ends the world (no frame comes again: the daemon's stale-mocap
// failsafe follows, as when cameras go dark), and goes on to the scheduler, which reports it
// (run_guarded, as RealtimeScheduler runs every body).

#include "daemon/sim_world_task.hpp"

#include <gtest/gtest.h>

#include <string>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/site.hpp"
#include "daemon/session.hpp"

namespace hoop::daemon {
namespace {

struct Heard final : ExceptionSink {
  void on_exception(const char* task, double now, const char* what,
                    bool stopped) noexcept override {
    ++count;
    last_task = task;
    last_what = what;
    last_t = now;
    stopped_any = stopped_any || stopped;
  }
  int count = 0;
  std::string last_task, last_what;
  double last_t = 0.0;
  bool stopped_any = false;
};

TEST(SimWorldTask, AnExceptionInTheWorldEndsItAndIsReported) {
  const auto config = config::load_embedded_sim_config();
  ASSERT_TRUE(config);
  const auto scenario = config::sim_world_scenario(*config);
  ASSERT_TRUE(scenario) << scenario.error().message;
  SimWorldTask world(*scenario, config->vehicle.model, config::rotor_params(config->vehicle), 1);
  Heard heard;
  auto run = [&](double t) { return run_guarded([&] { world.run(t); }, world.name(), t, &heard); };
  FrameRecord frame;
  for (int ms = 1; ms <= 100; ++ms) EXPECT_TRUE(run(ms * 1e-3));
  EXPECT_FALSE(world.ended());
  int frames = 0;
  while (world.take_frame(frame)) ++frames;
  EXPECT_GT(frames, 5) << "the cameras run at 120 Hz";

  EXPECT_FALSE(run(0.05)) << "a clock that went back: the world's own check throws in its step";
  EXPECT_TRUE(world.ended());
  ASSERT_EQ(heard.count, 1);
  EXPECT_EQ(heard.last_task, "world");
  EXPECT_NE(heard.last_what.find("stepped to t = 0.05"), std::string::npos) << heard.last_what;
  EXPECT_DOUBLE_EQ(heard.last_t, 0.05);
  EXPECT_FALSE(heard.stopped_any);

  for (int ms = 101; ms <= 300; ++ms) EXPECT_TRUE(run(ms * 1e-3));
  EXPECT_FALSE(world.take_frame(frame)) << "the room is dark: no frame comes again";
  EXPECT_EQ(heard.count, 1) << "an ended world is not stepped again";
}

}  // namespace
}  // namespace hoop::daemon
