// A table of broken configs, each with the exact errors it must produce: the place
// (file:line:column), the key path, and what was expected versus found.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/loader.hpp"

namespace hoop::config {
namespace {

// A minimal valid config; cases append to it (line 8 onwards) or replace it. `trial` comes last
// so that an appended indented line lands inside it.
const std::string kBase =
    "transports:\n"                                        // 1
    "  mocap: sim://\n"                                    // 2
    "  link: sim://\n"                                     // 3
    "trial:\n"                                             // 4
    "  start: [-1, 0, 2]\n"                                // 5
    "  goal: [1, 0, 2]\n"                                  // 6
    "  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n";  // 7

struct BrokenConfig {
  const char* name;
  std::string yaml;
  std::vector<std::string> errors;
  friend void PrintTo(const BrokenConfig& c, std::ostream* os) { *os << c.name; }
};

std::vector<std::string> errors_of(const std::string& yaml) {
  const LoadResult result = load_config_text(yaml, "t.yaml");
  std::vector<std::string> out;
  if (result) return out;
  for (const auto& e : result.error()) out.push_back(e.to_string());
  return out;
}

class BrokenConfigTest : public ::testing::TestWithParam<BrokenConfig> {};

TEST_P(BrokenConfigTest, ProducesExactlyTheseErrors) {
  EXPECT_EQ(errors_of(GetParam().yaml), GetParam().errors);
}

const BrokenConfig kCases[] = {
    {"UnknownKeySuggestsNearest",
     kBase + "vehicle:\n  mas: 0.03\n",
     {"t.yaml:9:3: vehicle.mas: unknown key; did you mean 'mass'?"}},
    {"UnknownSectionSuggestsNearest",
     kBase + "planer:\n  horizon: 3\n",
     {"t.yaml:8:1: planer: unknown key; did you mean 'planner'?"}},
    {"UnknownKeyWithNothingNear",
     kBase + "vehicle:\n  colour: red\n",
     {"t.yaml:9:3: vehicle.colour: unknown key"}},
    {"WordForNumber",
     kBase + "vehicle:\n  mass: heavy\n",
     {"t.yaml:9:9: vehicle.mass: expected a number, found 'heavy'"}},
    {"QuotedNumber",
     kBase + "vehicle:\n  mass: \"0.03\"\n",
     {"t.yaml:9:9: vehicle.mass: expected a number, found the quoted string \"0.03\""}},
    {"NegativeMass",
     kBase + "vehicle:\n  mass: -0.03\n",
     {"t.yaml:9:9: vehicle.mass: expected a number in (0, 10] kg, found -0.03"}},
    {"NotANumber",
     kBase + "vehicle:\n  mass: nan\n",
     {"t.yaml:9:9: vehicle.mass: expected a finite number, found 'nan'"}},
    {"NullValue",
     kBase + "vehicle:\n  mass:\n  radius: 0.07\n",
     {"t.yaml:9:3: vehicle.mass: expected a number, found nothing (null)"}},
    {"ShortVector",
     kBase + "vehicle:\n  inertia: [1e-5, 1e-5]\n",
     {"t.yaml:9:12: vehicle.inertia: expected a list of 3 numbers [x, y, z], found a list of 2 "
      "items"}},
    {"BadVectorElement",
     kBase + "vehicle:\n  drag: [0.01, x, 0.01]\n",
     {"t.yaml:9:16: vehicle.drag[1]: expected a number, found 'x'"}},
    {"FractionalInteger",
     kBase + "planner:\n  iterations: 1.5\n",
     {"t.yaml:9:15: planner.iterations: expected an integer, found '1.5'"}},
    {"VelocityMatchAboveOne",
     kBase + "planner:\n  hoop_velocity_match: 1.5\n",
     {"t.yaml:9:24: planner.hoop_velocity_match: expected a number in [0, 1], found 1.5"}},
    {"NegativeComputeDelay",
     kBase + "planner:\n  compute_delay: -0.001\n",
     {"t.yaml:9:18: planner.compute_delay: expected a number in [0, 1] s, found -0.001"}},
    {"IntegerOutOfRange",
     kBase + "planner:\n  iterations: 0\n",
     {"t.yaml:9:15: planner.iterations: expected an integer in [1, 100], found 0"}},
    {"YesIsNotABoolean",
     kBase + "scheduler:\n  lock_memory: yes\n",
     {"t.yaml:9:16: scheduler.lock_memory: expected true or false, found 'yes'"}},
    {"MisspelledChoice",
     kBase + "failsafes:\n  action: lnd\n",
     {"t.yaml:9:11: failsafes.action: expected one of land, stop, found 'lnd'; did you mean "
      "'land'?"}},
    {"UnknownCrossingRule",
     kBase + "planner:\n  crossing: early\n",
     {"t.yaml:9:13: planner.crossing: expected one of reachable, passage, found 'early'"}},
    {"SectionIsAScalar",
     kBase + "planner: fast\n",
     {"t.yaml:8:10: planner: expected a mapping of keys, found 'fast'"}},
    {"BadName",
     kBase + "vehicle:\n  name: \"cf 1\"\n",
     {"t.yaml:9:9: vehicle.name: expected a name of 1..64 letters, digits, '_' or '-', found the "
      "quoted string \"cf 1\""}},
    {"DuplicateKey",
     kBase + "vehicle:\n  mass: 0.03\n  mass: 0.04\n",
     {"t.yaml:10:3: vehicle.mass: duplicate key; the first is at line 9"}},
    {"MissingRequiredKey",
     "transports:\n  mocap: sim://\n  link: sim://\ntrial:\n  start: [-1, 0, 2]\n"
     "  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:4:1: trial: missing required key 'goal'"}},
    {"MissingRequiredSection",
     "trial:\n  start: [-1, 0, 2]\n  goal: [1, 0, 2]\n"
     "  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:1:1: missing required key 'transports'"}},
    {"BadRadioUri",
     "transports:\n  mocap: sim://\n  link: radio://0/200/2M\ntrial:\n  start: [-1, 0, 2]\n"
     "  goal: [1, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:3:9: transports.link: expected a radio channel 0..125, found '200' in "
      "'radio://0/200/2M'"}},
    {"BadMocapScheme",
     "transports:\n  mocap: vicon://10.0.0.1\n  link: sim://\ntrial:\n  start: [-1, 0, 2]\n"
     "  goal: [1, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:2:10: transports.mocap: expected a mocap URI scheme sim://, natnet:// or dds://, "
      "found 'vicon://' in 'vicon://10.0.0.1'"}},
    {"StartThresholdAbovePassageHeight",
     kBase + "  start_threshold: 2.5\n",
     {"t.yaml:8:3: trial.start_threshold: start_threshold 2.5 m must be below passage_height 2 m: "
      "the hoop rises past the threshold before it comes down through the passage"}},
    {"GoalOutsideGeofence",
     "transports:\n  mocap: sim://\n  link: sim://\ntrial:\n  start: [-1, 0, 2]\n"
     "  goal: [5, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:6:3: trial.goal: goal [5, 0, 2] is outside the geofence [-3, -3, 0] .. [3, 3, "
      "3.5]"}},
    {"InvertedGeofence",
     "transports:\n  mocap: sim://\n  link: sim://\ntrial:\n  start: [-1, 0, 2]\n"
     "  goal: [1, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, -4, 3.5]}\n",
     {"t.yaml:7:32: trial.geofence.max: geofence max.y = -4 must be above min.y = -3"}},
    {"HorizonNotWholeSteps",
     kBase + "planner:\n  step: 0.007\n",
     {"t.yaml:9:3: planner.step: horizon 3 s is not a whole number of steps of 0.007 s"}},
    {"TubeAndQuadFillTheHoop",
     kBase + "  hoop_radius: 0.07\n",
     {"t.yaml:8:3: trial.hoop_radius: hoop_tube_radius 0.01 m and vehicle.radius 0.065 m leave "
      "no clean passage inside hoop_radius 0.07 m"}},
    {"StartupHoldPastTheLevelOut",
     kBase + "failsafes:\n  startup_hold: 0.45\n",
     {"t.yaml:9:17: failsafes.startup_hold: expected a number in [0.05, 0.35] s, found 0.45"}},
    {"SolverFactorOutOfRange",
     kBase + "planner:\n  solver:\n    line_search_factor: 1.5\n",
     {"t.yaml:10:25: planner.solver.line_search_factor: expected a number in [0.01, 0.99], "
      "found 1.5"}},
    {"RegularizationMaxBelowMin",
     kBase + "planner:\n  solver:\n    regularization_min: 0.01\n    regularization_max: 0.001\n",
     {"t.yaml:11:5: planner.solver.regularization_max: regularization_max 0.001 is below "
      "regularization_min 0.01"}},
    {"PassSpeedMaxBelowLeast",
     kBase + "planner:\n  pass_speed: 2\n  pass_speed_max: 1.8\n",
     {"t.yaml:10:3: planner.pass_speed_max: pass_speed_max 1.8 m/s is below pass_speed 2 m/s"}},
    {"PassSpeedAboveTheDefaultMost",  // valid before pass_speed_max (4 m/s) was a key
     kBase + "planner:\n  pass_speed: 5\n",
     {"t.yaml:9:3: planner.pass_speed: pass_speed_max 4 m/s is below pass_speed 5 m/s"}},
    {"TooManyKnots",
     kBase + "planner:\n  horizon: 12\n  step: 0.01\n",
     {"t.yaml:9:3: planner.horizon: horizon / step gives 1200 knots; expected 10..1000"}},
    {"ThrustBelowHover",
     kBase + "vehicle:\n  thrust_max: 0.3\n",
     {"t.yaml:9:3: vehicle.thrust_max: thrust_max 0.3 N cannot hold the hover thrust m g = "
      "0.31392 N"}},
    {"ThrustFloorAtHover",
     kBase + "vehicle:\n  thrust_min: 0.32\n",
     {"t.yaml:9:3: vehicle.thrust_min: thrust_min 0.32 N must be below the hover thrust m g = "
      "0.31392 N"}},
    {"ThrustAboveRotors",
     kBase + "vehicle:\n  thrust_max: 0.45\n",
     {"t.yaml:9:3: vehicle.thrust_max: thrust_max 0.45 N is more than the rotors give at the "
      "legacy setpoint's cap of 60000 (0.4395 N on power path linear_0.120)"}},
    {"ThrustAboveRotorsOnTheDutyPath",
     kBase + "vehicle:\n  thrust_max: 0.6\n  power_path: raw_duty\n",
     {"t.yaml:9:3: vehicle.thrust_max: thrust_max 0.6 N is more than the rotors give at the "
      "legacy setpoint's cap of 60000 (0.5568 N on power path raw_duty)"}},
    {"InertiaNotARigidBody",
     kBase + "vehicle:\n  inertia: [1e-5, 1e-5, 3e-5]\n",
     {"t.yaml:9:3: vehicle.inertia: inertia [1e-05, 1e-05, 3e-05] violates the triangle "
      "inequality of principal moments"}},
    {"BatteryLimitsCrossed",
     kBase + "failsafes:\n  battery:\n    land: 3.9\n",
     {"t.yaml:10:5: failsafes.battery.land: battery land limit 3.9 V must be below the arming "
      "limit 3.8 V"}},
    {"SameBodyTwice",
     "transports:\n  mocap: sim://\n  link: sim://\n  quad_body: hoop\ntrial:\n"
     "  start: [-1, 0, 2]\n  goal: [1, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:4:3: transports.quad_body: quad_body and hoop_body are both 'hoop': they must name "
      "two different rigid bodies"}},
    {"TriggerParamWithoutGroup",
     "transports:\n  mocap: sim://\n  link: sim://\n  trigger_param: throw\ntrial:\n"
     "  start: [-1, 0, 2]\n  goal: [1, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:4:3: transports.trigger_param: trigger_param must be \"group.name\" (one dot, "
      "at most 26 characters), found 'throw'"}},
    {"TriggerParamTooLong",
     "transports:\n  mocap: sim://\n  link: sim://\n  trigger_param: hoopsim.throw_the_hoop_nowx\n"
     "trial:\n  start: [-1, 0, 2]\n  goal: [1, 0, 2]\n"
     "  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:4:3: transports.trigger_param: trigger_param must be \"group.name\" (one dot, "
      "at most 26 characters), found 'hoopsim.throw_the_hoop_nowx'"}},
    {"PoseRateBelowFifty",
     "transports:\n  mocap: sim://\n  link: sim://\n  pose_rate_hz: 20\ntrial:\n"
     "  start: [-1, 0, 2]\n  goal: [1, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:4:3: transports.pose_rate_hz: pose_rate_hz 20 Hz is below 50 Hz: the external "
      "pose is streamed at 50 Hz or more, or 0 for every mocap frame"}},
    {"PoseRateOutOfRange",
     "transports:\n  mocap: sim://\n  link: sim://\n  pose_rate_hz: 5000\ntrial:\n"
     "  start: [-1, 0, 2]\n  goal: [1, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:4:17: transports.pose_rate_hz: expected a number in [0, 1000] Hz, found 5000"}},
    {"PoseRateNotANumber",
     "transports:\n  mocap: sim://\n  link: sim://\n  pose_rate_hz: fast\ntrial:\n"
     "  start: [-1, 0, 2]\n  goal: [1, 0, 2]\n  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}\n",
     {"t.yaml:4:17: transports.pose_rate_hz: expected a number, found 'fast'"}},
    {"TelemetryDomainOutOfRange",
     kBase + "telemetry:\n  domain: 233\n",
     {"t.yaml:9:11: telemetry.domain: expected an integer in [0, 232], found 233"}},
    {"SocketPathTooLong",
     kBase + "control:\n  socket: \"/run/" + std::string(110, 'x') + "\"\n",
     {"t.yaml:9:3: control.socket: socket path must be 1..107 bytes (a Unix socket's limit), "
      "found 115 bytes"}},
    {"TooManyClients",
     kBase + "control:\n  max_clients: 100\n",
     {"t.yaml:9:16: control.max_clients: expected an integer in [1, 64], found 100"}},
    {"EmptyDocument",
     "",
     {"t.yaml:1:1: expected a mapping of the config's sections, found an "
      "empty document"}},
    {"TopLevelList",
     "- a\n- b\n",
     {"t.yaml:1:1: expected a mapping of the config's sections, found a list of 2 items"}},
    {"SeveralErrorsAtOnce",
     kBase + "vehicle:\n  mass: 0\n  radiuss: 0.07\nplanner:\n  step: fast\n",
     {"t.yaml:9:9: vehicle.mass: expected a number in (0, 10] kg, found 0",
      "t.yaml:10:3: vehicle.radiuss: unknown key; did you mean 'radius'?",
      "t.yaml:12:9: planner.step: expected a number, found 'fast'"}},
    {"InconsistencyBesideAReadError",
     kBase + "  start_threshold: 2.5\nvehicle:\n  mass: -1\n",
     {"t.yaml:8:3: trial.start_threshold: start_threshold 2.5 m must be below passage_height 2 m: "
      "the hoop rises past the threshold before it comes down through the passage",
      "t.yaml:10:9: vehicle.mass: expected a number in (0, 10] kg, found -1"}},
    {"MissingTrialSectionIsOneError",
     "transports:\n  mocap: sim://\n  link: sim://\n",
     {"t.yaml:1:1: missing required key 'trial'"}},
    {"BadGeofenceIsOneError",
     "transports:\n  mocap: sim://\n  link: sim://\ntrial:\n  start: [-1, 0, 2]\n"
     "  goal: [1, 0, 2]\n  geofence: {min: [-3, -3], max: [3, 3, 3.5]}\n",
     {"t.yaml:7:19: trial.geofence.min: expected a list of 3 numbers [x, y, z], found a list "
      "of 2 items"}},
    {"NoConsistencyComplaintAboutARejectedValue",
     kBase + "  passage_height: high\n",
     {"t.yaml:8:19: trial.passage_height: expected a number, found 'high'"}},
};

INSTANTIATE_TEST_SUITE_P(Table, BrokenConfigTest, ::testing::ValuesIn(kCases),
                         [](const auto& case_info) { return std::string(case_info.param.name); });

TEST(BrokenConfig, SyntaxErrorIsPlacedAndExplained) {
  const auto errors = errors_of(kBase + "vehicle: [1, 2\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("t.yaml:", 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find("YAML syntax error"), std::string::npos) << errors[0];
}

// A stray ',' before the first node: Debian's yaml-cpp (0.7.0) loops for ever in LoadAll on
// it, allocating (config/yaml_document.hpp); the loader answers with an error instead.
TEST(BrokenConfig, AStrayCommaBeforeTheFirstNodeIsAnErrorNotAHang) {
  EXPECT_EQ(errors_of(", # a comma\n" + kBase),
            std::vector<std::string>{"t.yaml:1:1: YAML syntax error: no node can start here"});
  EXPECT_EQ(errors_of("# a comment first\n ,\n"),
            std::vector<std::string>{"t.yaml:2:2: YAML syntax error: no node can start here"});
  EXPECT_EQ(errors_of("a: 1\n---\n,\n"),  // after a good first document
            std::vector<std::string>{"t.yaml:3:1: YAML syntax error: no node can start here"});
}

TEST(BrokenConfig, TwoDocumentsAreOneErrorAtTheSecond) {
  EXPECT_EQ(errors_of(kBase + "---\na: 1\n"),
            std::vector<std::string>{
                "t.yaml:" + std::to_string(std::count(kBase.begin(), kBase.end(), '\n') + 1) +
                ":1: expected one YAML document, found a second one here"});
}

TEST(BrokenConfig, MissingFileSaysSo) {
  const LoadResult result = load_config_file("/nonexistent/hoopd.yaml");
  ASSERT_FALSE(result);
  ASSERT_EQ(result.error().size(), 1u);
  EXPECT_EQ(result.error()[0].to_string(),
            "/nonexistent/hoopd.yaml: cannot read the file: No such file or directory");
}

TEST(BrokenConfig, BaseOfTheTableIsValid) {
  EXPECT_EQ(errors_of(kBase), std::vector<std::string>{});
}

}  // namespace
}  // namespace hoop::config
