#include "config/loader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "config/yaml_writer.hpp"
#include "core/uri/endpoint.hpp"

namespace hoop::config {
namespace {

const std::string kSource = HOOP_SOURCE_DIR;

Config load_or_fail(const std::string& path) {
  const LoadResult result = load_config_file(path);
  if (!result) {
    std::string all;
    for (const auto& e : result.error()) all += e.to_string() + "\n";
    ADD_FAILURE() << all;
    return {};
  }
  return *result;
}

TEST(ShippedConfigs, SimYamlLoadsAsTheSimulatedWorld) {
  const Config c = load_or_fail(kSource + "/config/sim.yaml");
  EXPECT_EQ(c.transports.mocap, "sim://");
  EXPECT_EQ(c.transports.link, "sim://");
  EXPECT_EQ(c.trial.start, Vec3(-1, 0, 2));
  EXPECT_EQ(c.planner.knots(), 300);
}

TEST(ShippedConfigs, HoopdYamlLoadsForHardware) {
  const Config c = load_or_fail(kSource + "/config/hoopd.yaml");
  EXPECT_EQ(c.transports.link, "radio://0/80/2M/E7E7E7E7E7");
  const auto mocap = uri::parse_mocap_uri(c.transports.mocap);
  ASSERT_TRUE(mocap);
  const auto& natnet = std::get<uri::NatnetEndpoint>(*mocap);
  EXPECT_TRUE(natnet.multicast);
  EXPECT_EQ(natnet.host, "239.255.42.99");
  EXPECT_TRUE(c.scheduler.require_realtime);
}

TEST(ShippedConfigs, PaperBaselineLoadsWithThePapersSchedule) {
  const Config c = load_or_fail(kSource + "/config/paper_baseline.yaml");
  EXPECT_EQ(c.planner.replan_period, 0.2);
  EXPECT_EQ(c.planner.commit.after_replans, 4);
  EXPECT_EQ(c.tracking.max_tilt_deg, 30);
  EXPECT_EQ(c.vehicle, VehicleConfig{}) << "only the schedule differs";
}

TEST(ShippedConfigs, EmbeddedDefaultIsTheSimYamlFile) {
  std::ifstream in(kSource + "/config/sim.yaml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(embedded_sim_config(), text.str());
  const LoadResult embedded = load_embedded_sim_config();
  ASSERT_TRUE(embedded);
  EXPECT_EQ(*embedded, load_or_fail(kSource + "/config/sim.yaml"));
}

// sim.yaml documents every default: apart from the required keys it must equal Config{}.
TEST(ShippedConfigs, SimYamlStatesExactlyTheBuiltInDefaults) {
  Config from_file = load_or_fail(kSource + "/config/sim.yaml");
  Config defaults;
  defaults.transports.mocap = from_file.transports.mocap;
  defaults.transports.link = from_file.transports.link;
  defaults.trial.start = from_file.trial.start;
  defaults.trial.goal = from_file.trial.goal;
  defaults.trial.geofence = from_file.trial.geofence;
  EXPECT_EQ(from_file, defaults) << "config/sim.yaml and config/schema.hpp disagree:\n"
                                 << write_config(from_file) << "\nversus\n"
                                 << write_config(defaults);
}

TEST(RoundTrip, WritingAndReadingBackGivesTheSameValues) {
  for (const char* name : {"/config/sim.yaml", "/config/hoopd.yaml"}) {
    const Config original = load_or_fail(kSource + name);
    const std::string text = write_config(original);
    const LoadResult again = load_config_text(text, "written");
    ASSERT_TRUE(again) << again.error().front().to_string() << "\n" << text;
    EXPECT_EQ(*again, original) << name;
    EXPECT_EQ(write_config(*again), text);
  }
}

TEST(RoundTrip, AwkwardValuesSurvive) {
  Config c = load_or_fail(kSource + "/config/sim.yaml");
  c.vehicle.model.mass = 0.1 * 0.3;  // 0.030000000000000002: no short decimal
  c.vehicle.model.inertia = {1.0 / 3.0 * 5e-5, 1.7e-5, 2.9000000000000001e-5};
  c.vehicle.name = "cf_7-b";
  c.logging.directory = "/tmp/with \"quotes\" and \\ backslash";
  c.failsafes.action = FailsafeAction::kStop;
  c.logging.level = LogLevel::kTrace;
  c.scheduler.control.cpu = 1;
  c.planner.weights.w_p.velocity = {0, 12.5, -0.0};
  const LoadResult again = load_config_text(write_config(c), "written");
  ASSERT_TRUE(again) << again.error().front().to_string();
  EXPECT_EQ(*again, c);
}

TEST(Loading, AMinimalConfigTakesDefaultsForEverythingElse) {
  const LoadResult r = load_config_text(
      "transports: {mocap: 'sim://', link: 'udp://127.0.0.1:19850'}\n"
      "trial: {start: [0, 0, 1], goal: [1, 0, 1], geofence: {min: [-2, -2, 0], max: [2, 2, 3]}}\n"
      "planner: {horizon: 2, step: 0.02}\n",
      "minimal");
  ASSERT_TRUE(r) << r.error().front().to_string();
  EXPECT_EQ(r->planner.knots(), 100);
  EXPECT_EQ(r->vehicle, VehicleConfig{});
  EXPECT_EQ(r->tracking, Config{}.tracking);
}

TEST(Loading, PoseRateIsEveryFrameByDefaultOrAtLeastFiftyHertz) {
  for (const double rate : {0.0, 50.0, 120.0, 1000.0}) {
    const LoadResult r = load_config_text(
        "transports: {mocap: 'sim://', link: 'sim://', pose_rate_hz: " + std::to_string(rate) +
            "}\n"
            "trial: {start: [0, 0, 1], goal: [1, 0, 1], geofence: {min: [-2, -2, 0], max: [2, 2, "
            "3]}}\n",
        "rate");
    ASSERT_TRUE(r) << rate << ": " << r.error().front().to_string();
    EXPECT_EQ(r->transports.pose_rate_hz, rate);
  }
  EXPECT_EQ(TransportConfig{}.pose_rate_hz, 0.0);
  const LoadResult slow = load_config_text(
      "transports: {mocap: 'sim://', link: 'sim://', pose_rate_hz: 49.9}\n"
      "trial: {start: [0, 0, 1], goal: [1, 0, 1], geofence: {min: [-2, -2, 0], max: [2, 2, 3]}}\n",
      "slow");
  ASSERT_FALSE(slow);
  EXPECT_NE(slow.error().front().to_string().find("transports.pose_rate_hz"), std::string::npos);
}

}  // namespace
}  // namespace hoop::config
