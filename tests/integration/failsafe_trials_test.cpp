// Virtual-time trials with a fault injected (scenarios/failsafes/): the daemon's own failsafes
// (core/flight) fly them, and each scenario's expected end, as its header states, is what the
// trials give. Three trials each, so that a failsafe that works only by chance shows.

#include <gtest/gtest.h>

#include <string>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/scenario_loader.hpp"
#include "daemon/virtual_trial.hpp"
#include "tests/daemon/shipped_runtime.hpp"

namespace hoop {
namespace {

struct Case {
  const char* file;
  sim::FailsafeOutcome outcome;
  flight::Fault raised;
};

class FailsafeTrials : public ::testing::TestWithParam<Case> {};

TEST_P(FailsafeTrials, EndAsTheScenarioSays) {
  const auto config = config::load_config_file(std::string(HOOP_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(config);
  const std::string path =
      std::string(HOOP_SOURCE_DIR) + "/scenarios/failsafes/" + GetParam().file + ".yaml";
  const auto scenario = config::load_scenario_file(path);
  ASSERT_TRUE(scenario) << scenario.error().front().to_string();
  ASSERT_NE(scenario->fault.kind, sim::InjectedFault::kNone);
  daemon::TrialOptions options = hoop::testing::shipped_trial_options();
  options.link_loss = config->failsafes.link_loss;
  for (int i = 0; i < 3; ++i) {
    const sim::TrialResult t =
        daemon::run_trial(*scenario, config::pipeline_settings(*config),
                          config::rotor_params(config->vehicle), 1, i, options);
    EXPECT_EQ(t.failsafe.injected, scenario->fault.kind);
    EXPECT_EQ(sim::to_string(t.failsafe.outcome), sim::to_string(GetParam().outcome))
        << GetParam().file << " trial " << i;
    EXPECT_EQ(flight::to_string(t.failsafe.raised), flight::to_string(GetParam().raised))
        << GetParam().file << " trial " << i;
    EXPECT_NEAR(t.failsafe.at - t.release_time, scenario->fault.at_s, 1e-9);
    EXPECT_FALSE(trial::is_flying(t.final_state)) << "the failsafe ended the flight";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, FailsafeTrials,
    ::testing::Values(
        // Nothing hoopd sends arrives: the vehicle's own watchdog stops it in the air.
        Case{"link_loss", sim::FailsafeOutcome::kFell, flight::Fault::kGeofence},
        Case{"link_blip", sim::FailsafeOutcome::kLanded, flight::Fault::kLinkLost},
        Case{"low_battery", sim::FailsafeOutcome::kLanded, flight::Fault::kBatteryLow},
        Case{"mocap_stale", sim::FailsafeOutcome::kStopped, flight::Fault::kBlindDescentEnded},
        Case{"mocap_blip", sim::FailsafeOutcome::kLanded, flight::Fault::kMocapStale}),
    [](const auto& case_info) { return std::string(case_info.param.file); });

}  // namespace
}  // namespace hoop
