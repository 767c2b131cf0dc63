#include "config/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hoop::config {
namespace {

using sim::Distribution;

// The public paper scenario, in the repository (scenarios/).
const std::string kPaper = std::string(HOOP_SOURCE_DIR) + "/scenarios/paper.yaml";

std::string with(const std::string& from, const std::string& to, std::string text) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

const std::string kValid =
    "name: t\n"                                                                // 1
    "quad: {start: [-1, 0, 2], goal: [1, 0, 2], radius: 0.065}\n"              // 2
    "hoop:\n"                                                                  // 3
    "  radius: 0.44\n"                                                         // 4
    "  tube_radius: 0.01\n"                                                    // 5
    "  release:\n"                                                             // 6
    "    position: [0, {mean: 0, std: 0.1}, {min: 1.0, max: 1.2}]\n"           // 7
    "    apex_height: {mean: 2.5, std: 0.1, min: 2.2, max: 2.8}\n"             // 8
    "    velocity_in_plane: 0\n"                                               // 9
    "    velocity_normal: 0\n"                                                 // 10
    "    yaw_deg: 0\n"                                                         // 11
    "    spin_deg_s: [0, 0, 0]\n"                                              // 12
    "task: {start_threshold: 1.5, passage_height: 2.0}\n"                      // 13
    "mocap:\n"                                                                 // 14
    "  rate_hz: 120\n"                                                         // 15
    "  latency_s: 0.005\n"                                                     // 16
    "  position_noise: 0.0005\n"                                               // 17
    "  attitude_noise_deg: 0.2\n"                                              // 18
    "  dropout_probability: 0.01\n"                                            // 19
    "  degraded_above: 2.2\n"                                                  // 20
    "  degraded_dropout_probability: 0.3\n"                                    // 21
    "radio: {latency_s: {min: 0.003, max: 0.008}, loss_probability: 0.02}\n";  // 22

std::vector<std::string> errors_of(const std::string& yaml) {
  const ScenarioResult r = load_scenario_text(yaml, "s.yaml");
  std::vector<std::string> out;
  if (!r) {
    for (const auto& e : r.error()) out.push_back(e.to_string());
  }
  return out;
}

TEST(ScenarioLoader, ThePublicPaperScenarioLoads) {
  const ScenarioResult r = load_scenario_file(kPaper);
  ASSERT_TRUE(r) << r.error().front().to_string();
  EXPECT_EQ(r->name, "paper");
  EXPECT_EQ(r->quad.start, Eigen::Vector3d(-1, 0, 2));
  EXPECT_EQ(r->hoop.release.apex_height, Distribution::truncated_normal(2.5, 0.12, 2.2, 2.8));
  EXPECT_EQ(r->hoop.release.position[2], Distribution::normal(1.1, 0.1));
  EXPECT_EQ(r->mocap.latency_s, Distribution::uniform(0.004, 0.008));
  EXPECT_EQ(r->mocap.position_noise, Distribution::fixed(0.0005));
  EXPECT_DOUBLE_EQ(r->mocap.degraded_dropout_probability, 0.3);
  EXPECT_DOUBLE_EQ(r->radio.loss_probability, 0.02);
}

TEST(ScenarioLoader, AllThreeDistributionFormsAndTheFixedNumber) {
  const ScenarioResult r = load_scenario_text(kValid, "s.yaml");
  ASSERT_TRUE(r) << r.error().front().to_string();
  EXPECT_EQ(r->hoop.release.position[0], Distribution::fixed(0));
  EXPECT_EQ(r->hoop.release.position[1], Distribution::normal(0, 0.1));
  EXPECT_EQ(r->hoop.release.position[2], Distribution::uniform(1.0, 1.2));
}

struct BrokenScenario {
  const char* name;
  std::string yaml;
  std::vector<std::string> errors;
  friend void PrintTo(const BrokenScenario& c, std::ostream* os) { *os << c.name; }
};

class BrokenScenarioTest : public ::testing::TestWithParam<BrokenScenario> {};

TEST_P(BrokenScenarioTest, ProducesExactlyTheseErrors) {
  EXPECT_EQ(errors_of(GetParam().yaml), GetParam().errors);
}

const BrokenScenario kBroken[] = {
    {"UnknownKey",
     with("  rate_hz: 120\n", "  rate_hz: 120\n  jitter: 0.001\n", kValid),
     {"s.yaml:16:3: mocap.jitter: unknown key"}},
    {"MissingKey",
     with("  tube_radius: 0.01\n", "", kValid),
     {"s.yaml:3:1: hoop: missing required key 'tube_radius'"}},
    {"DistributionWithOnlyAMean",
     with("yaw_deg: 0", "yaw_deg: {mean: 3}", kValid),
     {"s.yaml:11:5: hoop.release.yaw_deg: expected a number, {mean, std}, {min, max} or "
      "{mean, std, min, max}, found a mapping with a different set of keys"}},
    {"MisspelledDistributionKey",
     with("yaw_deg: 0", "yaw_deg: {mean: 0, sdt: 4}", kValid),
     {"s.yaml:11:24: hoop.release.yaw_deg.sdt: unknown key; did you mean 'std'?"}},
    {"NegativeStd",
     with("{mean: 0, std: 0.1}", "{mean: 0, std: -0.1}", kValid),
     {"s.yaml:7:34: hoop.release.position[1].std: expected a number in [0, 2000] m, found -0.1"}},
    {"EmptyUniform",
     with("{min: 1.0, max: 1.2}", "{min: 1.2, max: 1.0}", kValid),
     {"s.yaml:7:40: hoop.release.position[2]: min 1.2 must be below max 1"}},
    {"ProbabilityAboveOne",
     with("dropout_probability: 0.01", "dropout_probability: 1.5", kValid),
     {"s.yaml:19:24: mocap.dropout_probability: expected a number in [0, 1], found 1.5"}},
    {"NegativeLatency",
     with("latency_s: 0.005", "latency_s: -0.005", kValid),
     {"s.yaml:16:14: mocap.latency_s: expected a number in [0, 1] s, found -0.005"}},
    {"WordForDistribution",
     with("velocity_normal: 0", "velocity_normal: fast", kValid),
     {"s.yaml:10:22: hoop.release.velocity_normal: expected a number, found 'fast'"}},
    {"TwoSpinRates",
     with("spin_deg_s: [0, 0, 0]", "spin_deg_s: [0, 0]", kValid),
     {"s.yaml:12:17: hoop.release.spin_deg_s: expected a list of 3 distributions [x, y, z], "
      "found a list of 2 items"}},
    {"ThresholdAbovePassage",
     with("start_threshold: 1.5", "start_threshold: 2.5", kValid),
     {"s.yaml:13:8: task.start_threshold: start_threshold 2.5 m must be below passage_height 2 "
      "m"}},
    {"FirmwareNotARelease",
     kValid + "vehicle: {firmware: tip-of-master}\n",
     {"s.yaml:23:11: vehicle.firmware: expected a firmware release YYYY.MM (such as 2026.08), "
      "found 'tip-of-master'"}},
    {"FirmwareMonthThirteen",
     kValid + "vehicle: {firmware: \"2026.13\"}\n",
     {"s.yaml:23:11: vehicle.firmware: expected a firmware release YYYY.MM (such as 2026.08), "
      "found '2026.13'"}},
    {"MassFactorZero",
     kValid + "vehicle: {mass_factor: 0}\n",
     {"s.yaml:23:24: vehicle.mass_factor: expected a number in (0, 10], found 0"}},
    {"BatteryChargeAboveFull",
     kValid + "vehicle: {battery_charge: {min: 0.5, max: 1.2}}\n",
     {"s.yaml:23:43: vehicle.battery_charge.max: expected a number in [0, 1], found 1.2"}},
    {"NegativeMotorLag",
     kValid + "vehicle: {motor_lag_s: -0.06}\n",
     {"s.yaml:23:24: vehicle.motor_lag_s: expected a number in [0, 1] s, found -0.06"}},
    {"MarkerOffsetOfTwo",
     kValid + "vehicle: {marker_offset: [0, 0.01]}\n",
     {"s.yaml:23:26: vehicle.marker_offset: expected a list of 3 distributions [x, y, z], found "
      "a list of 2 items"}},
    {"UnknownVehicleKey",
     kValid + "vehicle: {thrust_scael: 0.9}\n",
     {"s.yaml:23:11: vehicle.thrust_scael: unknown key; did you mean 'thrust_scale'?"}},
    {"UnknownFaultKind",
     kValid + "fault: {kind: engine_fire}\n",
     {"s.yaml:23:15: fault.kind: expected one of none, link_loss, low_battery, mocap_stale, "
      "found 'engine_fire'"}},
    {"FaultTooEarly",
     kValid + "fault: {kind: link_loss, at_s: -1}\n",
     {"s.yaml:23:32: fault.at_s: expected a number in [-0.5, 10] s, found -1"}},
    {"FaultOfNoDuration",
     kValid + "fault: {kind: mocap_stale, duration_s: 0}\n",
     {"s.yaml:23:40: fault.duration_s: expected a number in (0, 1000] s, found 0"}},
};

INSTANTIATE_TEST_SUITE_P(Table, BrokenScenarioTest, ::testing::ValuesIn(kBroken),
                         [](const auto& case_info) { return std::string(case_info.param.name); });

TEST(ScenarioLoader, WithoutAVehicleSectionTheVehicleIsTheNominal) {
  const ScenarioResult r = load_scenario_text(kValid, "s.yaml");
  ASSERT_TRUE(r) << r.error().front().to_string();
  EXPECT_EQ(r->vehicle.mass_factor, Distribution::fixed(1));
  EXPECT_EQ(r->vehicle.thrust_scale, Distribution::fixed(1));
  EXPECT_FALSE(r->vehicle.motor_lag_s.has_value());
  EXPECT_EQ(r->vehicle.inertia_factor, Distribution::fixed(1));
  EXPECT_EQ(r->vehicle.marker_offset[2], Distribution::fixed(0));
  EXPECT_EQ(r->vehicle.firmware, "2026.08");
  EXPECT_EQ(r->vehicle.battery_charge, Distribution::fixed(1));
}

TEST(ScenarioLoader, TheVehicleSectionReadsEveryKey) {
  const ScenarioResult r =
      load_scenario_text(kValid +
                             "vehicle:\n"
                             "  mass_factor: {mean: 1.0, std: 0.05, min: 0.9, max: 1.1}\n"
                             "  thrust_scale: {min: 0.85, max: 1.15}\n"
                             "  motor_lag_s: {min: 0.04, max: 0.09}\n"
                             "  inertia_factor: 1.1\n"
                             "  marker_offset: [0.005, 0, {mean: 0.01, std: 0.002}]\n"
                             "  firmware: \"2025.02\"\n"
                             "  battery_charge: {min: 0.6, max: 1.0}\n",
                         "s.yaml");
  ASSERT_TRUE(r) << r.error().front().to_string();
  EXPECT_EQ(r->vehicle.mass_factor, Distribution::truncated_normal(1.0, 0.05, 0.9, 1.1));
  EXPECT_EQ(r->vehicle.thrust_scale, Distribution::uniform(0.85, 1.15));
  EXPECT_EQ(r->vehicle.motor_lag_s, Distribution::uniform(0.04, 0.09));
  EXPECT_EQ(r->vehicle.inertia_factor, Distribution::fixed(1.1));
  EXPECT_EQ(r->vehicle.marker_offset[0], Distribution::fixed(0.005));
  EXPECT_EQ(r->vehicle.marker_offset[2], Distribution::normal(0.01, 0.002));
  EXPECT_EQ(r->vehicle.firmware, "2025.02");
  EXPECT_EQ(r->vehicle.battery_charge, Distribution::uniform(0.6, 1.0));
}

TEST(ScenarioLoader, WithoutAFaultSectionNothingIsInjected) {
  const ScenarioResult r = load_scenario_text(kValid, "s.yaml");
  ASSERT_TRUE(r) << r.error().front().to_string();
  EXPECT_EQ(r->fault, sim::FaultSpec{});
  EXPECT_EQ(r->fault.kind, sim::InjectedFault::kNone);
}

TEST(ScenarioLoader, TheFaultSectionReadsEveryKey) {
  const ScenarioResult r = load_scenario_text(
      kValid + "fault: {kind: low_battery, at_s: -0.2, duration_s: 3, battery_v: 3.1}\n", "s.yaml");
  ASSERT_TRUE(r) << r.error().front().to_string();
  EXPECT_EQ(r->fault.kind, sim::InjectedFault::kLowBattery);
  EXPECT_EQ(r->fault.at_s, -0.2);
  EXPECT_EQ(r->fault.duration_s, 3.0);
  EXPECT_EQ(r->fault.battery_v, 3.1);
  const ScenarioResult defaults = load_scenario_text(kValid + "fault: {kind: link_loss}\n", "s");
  ASSERT_TRUE(defaults);
  EXPECT_EQ(defaults->fault.at_s, 0.0) << "at the release";
  EXPECT_EQ(defaults->fault.duration_s, 1000.0) << "for the rest of the trial";
}

// The sweep's way of setting one value: a distribution becomes that constant, an absent
// optional section is added, and the format's own checks judge the result.
TEST(ScenarioLoader, WithAValueReplacesADistributionByTheConstant) {
  const ScenarioResult r = load_scenario_text_with(kValid, "s.yaml", "mocap.position_noise", 0.002);
  ASSERT_TRUE(r) << r.error().front().to_string();
  EXPECT_EQ(r->mocap.position_noise, Distribution::fixed(0.002));
  EXPECT_EQ(r->mocap.latency_s, Distribution::fixed(0.005)) << "the rest as written";

  const ScenarioResult item =
      load_scenario_text_with(kValid, "s.yaml", "hoop.release.position[2]", 1.3);
  ASSERT_TRUE(item) << item.error().front().to_string();
  EXPECT_EQ(item->hoop.release.position[2], Distribution::fixed(1.3));
  EXPECT_EQ(item->hoop.release.position[1], Distribution::normal(0, 0.1));

  const ScenarioResult added =
      load_scenario_text_with(kValid, "s.yaml", "vehicle.thrust_scale", 0.85);
  ASSERT_TRUE(added) << added.error().front().to_string();
  EXPECT_EQ(added->vehicle.thrust_scale, Distribution::fixed(0.85));

  const ScenarioResult number =
      load_scenario_text_with(kValid, "s.yaml", "task.passage_height", 2.3);
  ASSERT_TRUE(number) << number.error().front().to_string();
  EXPECT_DOUBLE_EQ(number->task.passage_height, 2.3);
  EXPECT_EQ(number->hoop.release.apex_height, Distribution::truncated_normal(2.5, 0.1, 2.2, 2.8));
}

TEST(ScenarioLoader, WithAValueIsJudgedByTheFormat) {
  auto first_error = [](const ScenarioResult& r) {
    return r ? std::string("loaded") : r.error().front().to_string();
  };
  EXPECT_EQ(first_error(load_scenario_text_with(kValid, "s.yaml", "radio.loss_probability", 1.5)),
            "s.yaml with radio.loss_probability=1.5:22:64: radio.loss_probability: expected a "
            "number in [0, 1], found 1.5");
  EXPECT_EQ(first_error(load_scenario_text_with(kValid, "s.yaml", "task.passage_height", 1.4)),
            "s.yaml with task.passage_height=1.4:13:8: task.start_threshold: start_threshold 1.5 "
            "m must be below passage_height 1.4 m");
  EXPECT_EQ(first_error(load_scenario_text_with(kValid, "s.yaml", "mocap.jitter", 0.001)),
            "s.yaml with mocap.jitter=0.001:22:3: mocap.jitter: unknown key");
  EXPECT_EQ(first_error(load_scenario_text_with(kValid, "s.yaml", "hoop.release.position[3]", 1)),
            "s.yaml: hoop.release.position[3]: 'position' has no item [3]");
  EXPECT_EQ(first_error(load_scenario_text_with(kValid, "s.yaml", "mocap..rate_hz", 100)),
            "s.yaml: mocap..rate_hz: 'mocap..rate_hz' is not a key path (keys joined by '.', a "
            "list item as key[N])");
  EXPECT_EQ(first_error(load_scenario_text_with(kValid, "s.yaml", "mocap.rate_hz.mean", 100)),
            "s.yaml: mocap.rate_hz.mean: cannot set 'mean' inside a value that is not a section");
}

TEST(ScenarioLoader, MissingFileSaysSo) {
  const ScenarioResult r = load_scenario_file("/nonexistent/scenario.yaml");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().front().to_string(),
            "/nonexistent/scenario.yaml: cannot read the file: No such file or directory");
}

// Every public scenario in the repository loads, and is named after its file.
TEST(ScenarioLoader, EveryPublicScenarioLoads) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::string(HOOP_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    ++files;
    const ScenarioResult r = load_scenario_file(entry.path().string());
    ASSERT_TRUE(r) << r.error().front().to_string();
    EXPECT_EQ(r->name, entry.path().stem().string());
  }
  EXPECT_GE(files, 3 + 10) << "paper, wide_throws, turned_90 and the suite (scenarios/suite/)";
}

// hoopd's built-in simulated world is scenarios/paper.yaml itself, compiled in.
TEST(ScenarioLoader, TheBuiltInWorldIsThePaperScenario) {
  std::ifstream in(kPaper);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty());
  EXPECT_EQ(embedded_sim_world(), text.str());
}

}  // namespace
}  // namespace hoop::config
