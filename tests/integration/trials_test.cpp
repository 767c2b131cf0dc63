// Whole simulated trials: the shipped config flying the public paper scenario.

#include <gtest/gtest.h>

#include <cstdio>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/scenario_loader.hpp"
#include "daemon/virtual_trial.hpp"
#include "tests/daemon/shipped_runtime.hpp"

namespace hoop {
namespace {

struct RunStats {
  int clean = 0, through = 0, trials = 0;
  double error_sum = 0;
  int crossed = 0;
  double clean_rate() const { return static_cast<double>(clean) / trials; }
  double mean_error() const { return error_sum / std::max(crossed, 1); }
};

class Trials : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto c = config::load_config_file(std::string(HOOP_SOURCE_DIR) + "/config/sim.yaml");
    ASSERT_TRUE(c);
    config = *c;
    const auto s =
        config::load_scenario_file(std::string(HOOP_SOURCE_DIR) + "/scenarios/paper.yaml");
    ASSERT_TRUE(s) << s.error().front().to_string();
    scenario = *s;
  }
  RunStats fly(const flight::PipelineSettings& settings, int count, std::uint64_t seed = 1) const {
    return fly_scenario(scenario, settings, count, seed);
  }
  RunStats fly_scenario(const sim::Scenario& sc, const flight::PipelineSettings& settings,
                        int count, std::uint64_t seed = 1) const {
    RunStats r;
    for (int i = 0; i < count; ++i) {
      const sim::TrialResult t =
          daemon::run_trial(sc, settings, config::rotor_params(config.vehicle), seed, i,
                            hoop::testing::shipped_trial_options());
      ++r.trials;
      if (t.score.outcome == sim::Outcome::kClean) ++r.clean;
      if (t.score.crossed) {
        ++r.crossed;
        r.error_sum += t.score.error;
      }
    }
    return r;
  }
  // The paper's trial 0 of seed 1 on the shipped config, with `options`.
  sim::TrialResult first_trial(
      const daemon::TrialOptions& options = hoop::testing::shipped_trial_options()) const {
    return daemon::run_trial(scenario, config::pipeline_settings(config),
                             config::rotor_params(config.vehicle), 1, 0, options);
  }
  config::Config config;
  sim::Scenario scenario;
};

TEST_F(Trials, AreReproducibleFromSeedAndIndex) {
  const auto settings = config::pipeline_settings(config);
  const auto rotors = config::rotor_params(config.vehicle);
  const sim::TrialResult a =
      daemon::run_trial(scenario, settings, rotors, 7, 3, hoop::testing::shipped_trial_options());
  const sim::TrialResult b =
      daemon::run_trial(scenario, settings, rotors, 7, 3, hoop::testing::shipped_trial_options());
  const sim::TrialResult c =
      daemon::run_trial(scenario, settings, rotors, 7, 4, hoop::testing::shipped_trial_options());
  EXPECT_EQ(a.score.error, b.score.error);
  EXPECT_EQ(a.score.time, b.score.time);
  EXPECT_EQ(a.replans, b.replans);
  EXPECT_EQ(a.draw.hoop.position, b.draw.hoop.position);
  EXPECT_NE(a.draw.hoop.position, c.draw.hoop.position);
}

TEST_F(Trials, AnIdealThrowInAPerfectWorldIsACleanCentredPass) {
  sim::Scenario ideal = scenario;
  auto& r = ideal.hoop.release;
  r.position = {sim::Distribution::fixed(0), sim::Distribution::fixed(0),
                sim::Distribution::fixed(1.1)};
  r.apex_height = sim::Distribution::fixed(2.5);
  r.velocity_in_plane = r.velocity_normal = r.yaw_deg = sim::Distribution::fixed(0);
  r.spin_deg_s.fill(sim::Distribution::fixed(0));
  ideal.mocap.latency_s = ideal.mocap.position_noise = ideal.mocap.attitude_noise_deg =
      sim::Distribution::fixed(0);
  ideal.mocap.dropout_probability = ideal.mocap.degraded_dropout_probability = 0;
  ideal.radio.latency_s = sim::Distribution::fixed(0);
  ideal.radio.loss_probability = 0;
  const sim::TrialResult t = daemon::run_trial(
      ideal, config::pipeline_settings(config), config::rotor_params(config.vehicle), 1, 0,
      daemon::TrialOptions(config::trial_settings(config)));
  EXPECT_EQ(t.score.outcome, sim::Outcome::kClean) << sim::to_string(t.score.reason);
  EXPECT_LT(t.score.error, 0.15) << t.score.error;
  EXPECT_GT(t.replans, 4);
  EXPECT_FALSE(t.crashed);
}

// The lowest height is the dash's and the goal hover's, not the landing's or the take-off's: a
// dry run holds its hover at the start, and a flown trial dips below it but not to the floor.
TEST_F(Trials, TheLowestHeightIsThatOfTheDashAndTheGoalHover) {
  const auto settings = config::pipeline_settings(config);
  const auto rotors = config::rotor_params(config.vehicle);
  daemon::TrialOptions dry = hoop::testing::shipped_trial_options();
  dry.dry = true;
  const sim::TrialResult held = daemon::run_trial(scenario, settings, rotors, 1, 0, dry);
  EXPECT_NEAR(held.lowest_height, scenario.quad.start[2], 0.05);
  const sim::TrialResult flown =
      daemon::run_trial(scenario, settings, rotors, 1, 0, hoop::testing::shipped_trial_options());
  EXPECT_LT(flown.lowest_height, scenario.quad.start[2] - 0.05);
  EXPECT_GT(flown.lowest_height, 1.0);
}

// On the faithful vehicle (current firmware, pose streamed) 1000 trials measured the figures in
// docs/performance.md "The faithful vehicle" (99.9 % clean, 3.1 cm); this guards them with
// room for a 50-trial sample: 95 % clean and a 7 cm mean. The paper's schedule flown by the
// same pipeline (config/paper_baseline.yaml) must do worse.
TEST_F(Trials, FiftyPaperTrialsBeatThePapersOwnSchedule) {
  const RunStats ours = fly(config::pipeline_settings(config), 50);
  EXPECT_GE(ours.clean_rate(), 0.95);
  EXPECT_LE(ours.mean_error(), 0.07);

  const auto paper_config =
      config::load_config_file(std::string(HOOP_SOURCE_DIR) + "/config/paper_baseline.yaml");
  ASSERT_TRUE(paper_config);
  const RunStats baseline = fly(config::pipeline_settings(*paper_config), 50);
  EXPECT_GT(ours.clean_rate(), baseline.clean_rate());
  EXPECT_LT(ours.mean_error(), baseline.mean_error());
  std::printf("50 trials: %.0f %% clean, %.1f cm; the paper's schedule: %.0f %%, %.1f cm\n",
              100 * ours.clean_rate(), 100 * ours.mean_error(), 100 * baseline.clean_rate(),
              100 * baseline.mean_error());
}

// The virtual scheduler models the planner's compute delay: a delay longer than the replan
// period leaves the planner busy for every other slot, so fewer plans are flown.
TEST_F(Trials, ALongComputeDelayMeansFewerPlans) {
  const sim::TrialResult quick = first_trial();
  daemon::TrialOptions slow = hoop::testing::shipped_trial_options();
  slow.compute_delay.seconds = 1.5 * config::pipeline_settings(config).replan_period;
  const sim::TrialResult late = first_trial(slow);
  ASSERT_GT(quick.replans, 6);
  EXPECT_LT(late.replans, quick.replans - 3);
  EXPECT_EQ(late.draw.hoop.position, quick.draw.hoop.position) << "the same trial";
}

// The hoop is thrown sim.throw_delay after the trigger, as under sim:// and hoopsim serve; a
// delay left unset is refused by name.
TEST_F(Trials, TheThrowComesTheConfigsDelayAfterTheTrigger) {
  const sim::TrialResult soon = first_trial();
  daemon::TrialOptions later = hoop::testing::shipped_trial_options();
  later.throw_delay += 0.4;
  const sim::TrialResult late = first_trial(later);
  EXPECT_NEAR(late.release_time - soon.release_time, 0.4, 1e-9);
  later.throw_delay = NAN;
  try {
    (void)first_trial(later);
    FAIL() << "a trial without a throw delay was flown";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("throw_delay = nan"), std::string::npos) << e.what();
  }
}

// Tuned for the task, not for the file: the same throws with the quad flying along y through a
// hoop facing y (start and goal, and the hoop's yaw, turned by 90 degrees) must do as well.
TEST_F(Trials, TheSameTaskTurnedNinetyDegreesDoesAsWell) {
  sim::Scenario turned = scenario;
  turned.quad.start = {0, -1, 2};
  turned.quad.goal = {0, 1, 2};
  auto& r = turned.hoop.release;
  r.yaw_deg = sim::Distribution::normal(90.0, scenario.hoop.release.yaw_deg.std);
  std::swap(r.position[0], r.position[1]);  // the spread across the hoop stays across it
  const RunStats turned_stats = fly_scenario(turned, config::pipeline_settings(config), 50);
  EXPECT_GE(turned_stats.clean_rate(), 0.95);
  EXPECT_LE(turned_stats.mean_error(), 0.07);
}

// descent.yaml dives 0.8 m to a hoop that falls on below the passage: the plan, which knows no
// floor, reaches the crossing falling at up to 3 m/s, more than the rotors can stop in what is
// left. The floor guard (core/control/floor_guard.hpp) brakes in time: with 52° of tilt and
// no guard, 7 of these 40 trials hit the floor, all after a clean crossing, and 3 more came
// within 10 cm of it.
TEST_F(Trials, ADiveToALowCrossingIsBrakedAboveTheFloor) {
  const auto s =
      config::load_scenario_file(std::string(HOOP_SOURCE_DIR) + "/scenarios/suite/descent.yaml");
  ASSERT_TRUE(s) << s.error().front().to_string();
  const auto settings = config::pipeline_settings(config);
  const auto rotors = config::rotor_params(config.vehicle);
  int clean = 0;
  for (int i = 0; i < 40; ++i) {
    const sim::TrialResult t =
        daemon::run_trial(*s, settings, rotors, 1, i, hoop::testing::shipped_trial_options());
    EXPECT_FALSE(t.crashed) << "trial " << i;
    EXPECT_GT(t.lowest_height, 0.1) << "trial " << i;
    if (t.score.outcome == sim::Outcome::kClean) ++clean;
  }
  EXPECT_GE(clean, 32);  // 80 %: braking must not cost the crossing (1000 trials: 98.5 %)
}

}  // namespace
}  // namespace hoop
