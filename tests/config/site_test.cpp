// The one rule between a scenario and the config (config/site.hpp), and the daemon layer's
// settings mapped from the config (config/runtime_settings.hpp).
#include "config/site.hpp"

#include <gtest/gtest.h>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/runtime_settings.hpp"
#include "config/scenario_loader.hpp"

namespace hoop::config {
namespace {

// A config whose site differs from scenarios/paper.yaml's in every key the rule names.
Config moved_site() {
  auto c = load_embedded_sim_config();
  EXPECT_TRUE(c);
  Config config = *c;
  config.trial.start = {-1.5, 0.3, 1.8};
  config.trial.goal = {1.2, 0.3, 1.9};
  config.vehicle.radius = 0.07;
  config.trial.hoop_radius = 0.3;
  config.trial.hoop_tube_radius = 0.02;
  config.trial.start_threshold = 1.2;
  config.trial.passage_height = 1.7;
  return config;
}

sim::Scenario paper() {
  const auto s = load_scenario_text(embedded_sim_world(), "paper.yaml");
  EXPECT_TRUE(s);
  return *s;
}

TEST(Site, ADaemonsWorldIsPlacedAtTheConfigsSite) {
  const Config c = moved_site();
  const sim::Scenario original = paper();
  const auto world = sim_world_scenario(c);
  ASSERT_TRUE(world) << world.error().message;
  EXPECT_EQ(world->quad.start, c.trial.start);
  EXPECT_EQ(world->quad.goal, c.trial.goal);
  EXPECT_EQ(world->quad.radius, 0.07);
  EXPECT_EQ(world->hoop.radius, 0.3);
  EXPECT_EQ(world->hoop.tube_radius, 0.02);
  EXPECT_EQ(world->task.start_threshold, 1.2);
  EXPECT_EQ(world->task.passage_height, 1.7);
  // The throws, the sensors and the true vehicle stay the scenario's.
  EXPECT_EQ(world->mocap.rate_hz, original.mocap.rate_hz);
  EXPECT_EQ(world->hoop.release.apex_height.mean, original.hoop.release.apex_height.mean);
  EXPECT_EQ(world->name, original.name);
}

TEST(Site, ATrialsFlightSoftwareIsToldTheScenariosSite) {
  const Config c = moved_site();
  const flight::PipelineSettings from_config = pipeline_settings(c);
  const sim::Scenario s = paper();
  const flight::PipelineSettings flown = flown_at_scenario_site(from_config, s);
  EXPECT_EQ(flown.start, s.quad.start);
  EXPECT_EQ(flown.goal, s.quad.goal);
  EXPECT_EQ(flown.start_threshold, s.task.start_threshold);
  EXPECT_EQ(flown.passage_height, s.task.passage_height);
  EXPECT_NE(flown.passage_height, c.trial.passage_height);
  // The rest is the config's.
  EXPECT_EQ(flown.vehicle.mass, from_config.vehicle.mass);
  EXPECT_EQ(flown.tracking.max_tilt_deg, from_config.tracking.max_tilt_deg);
  EXPECT_EQ(flown.mocap_stale, from_config.mocap_stale);
}

TEST(Site, AnInvalidWorldSaysWhichScenarioAndWhy) {
  Config c = moved_site();
  c.sim.scenario = "/nonexistent/world.yaml";
  const auto world = sim_world_scenario(c);
  ASSERT_FALSE(world);
  EXPECT_NE(world.error().message.find("the simulated world's scenario is not valid"),
            std::string::npos);
  EXPECT_NE(world.error().message.find("/nonexistent/world.yaml"), std::string::npos)
      << world.error().message;
}

TEST(RuntimeSettings, TheDaemonsSettingsComeFromTheirKeys) {
  Config c = moved_site();
  c.transports.pose_rate_hz = 60;
  c.transports.stream_pose = false;
  c.scheduler.tick_on_mocap = false;
  c.logging.directory = "/var/log/hoopd";
  c.logging.telemetry_rate_hz = 50;
  c.planner.compute_delay = 0.004;
  c.failsafes.link_loss = 0.7;
  c.sim.throw_delay = 0.8;
  c.vehicle.model.gravity = 9.79;
  const scoring::TrialFollowerSettings scoring = trial_scoring(c);
  EXPECT_EQ(scoring.hoop_radius, 0.3);
  EXPECT_EQ(scoring.tube_radius, 0.02);
  EXPECT_EQ(scoring.quad_radius, 0.07);
  EXPECT_EQ(scoring.gravity, 9.79);
  EXPECT_EQ(scoring.passage_height, 1.7);
  const RuntimeLimits limits = runtime_limits(c);
  EXPECT_FALSE(limits.tick_on_mocap);
  EXPECT_EQ(limits.telemetry_every, 2) << "100 Hz control, a row at 50 Hz";
  EXPECT_EQ(limits.pose_stream.rate_hz, 60.0);
  EXPECT_FALSE(limits.pose_stream.enabled);
  c.transports.stream_pose = true;
  c.scheduler.tick_on_mocap = true;
  EXPECT_TRUE(runtime_limits(c).tick_on_mocap);
  EXPECT_TRUE(runtime_limits(c).pose_stream.enabled);
  c.logging.directory.clear();
  EXPECT_EQ(runtime_limits(c).telemetry_every, 0) << "no directory, no rows";

  const TrialSettings trial = trial_settings(c, true);
  EXPECT_EQ(trial.compute_delay.seconds, 0.004);
  EXPECT_TRUE(trial.compute_delay.measured);
  EXPECT_EQ(trial.link_loss, 0.7);
  EXPECT_EQ(trial.throw_delay, 0.8);
  EXPECT_EQ(trial.pose_stream.rate_hz, 60.0);
}

// The transports are opened with the config's values: the link's loss time and connect
// parameters, and the bodies mocap follows (daemon/session.cpp opens them with these).
TEST(RuntimeSettings, TheTransportsAreOpenedWithTheConfigsValues) {
  Config c;
  c.failsafes.link_loss = 0.4;
  c.transports.trigger_param = "hoopsim.throw";
  c.transports.stream_pose = false;
  c.transports.quad_body = "cf7";
  c.transports.hoop_body = "12";
  const uri::LinkOptions link = link_options(c);
  EXPECT_EQ(link.link_loss, 0.4);
  EXPECT_EQ(link.trigger_param, "hoopsim.throw");
  EXPECT_FALSE(link.select_kalman);
  c.transports.stream_pose = true;
  EXPECT_TRUE(link_options(c).select_kalman) << "a streamed pose needs the Kalman filter";
  const uri::MocapBodies bodies = mocap_bodies(c);
  EXPECT_EQ(bodies.quad, "cf7");
  EXPECT_EQ(bodies.hoop, "12");
  EXPECT_EQ(link_options(Config{}).link_loss, Config{}.failsafes.link_loss);
}

// The control socket is opened where the config says, unless hoopd --socket names another.
TEST(RuntimeSettings, TheControlSocketIsTheConfigsUnlessOverridden) {
  Config c;
  c.control.socket = "/run/lab/hoopd.sock";
  c.control.group = "lab";
  c.control.max_clients = 3;
  const ControlSocketSettings s = control_socket_settings(c);
  EXPECT_EQ(s.path, "/run/lab/hoopd.sock");
  EXPECT_EQ(s.group, "lab");
  EXPECT_EQ(s.max_clients, 3);
  EXPECT_EQ(control_socket_settings(c, "/tmp/t.sock").path, "/tmp/t.sock");
  EXPECT_EQ(ControlSocketSettings{}.max_clients, 0) << "no default of its own";
}

}  // namespace
}  // namespace hoop::config
