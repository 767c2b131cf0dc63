#include "config/planner_settings.hpp"

#include <gtest/gtest.h>

#include "config/loader.hpp"
#include "core/flight/flight_pipeline.hpp"
#include "core/flight/replanner.hpp"
#include "core/slq/slq_solver.hpp"
#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::config {
namespace {

TEST(PlannerSettings, SimYamlMapsOntoTheSolversDiagonals) {
  const LoadResult c = load_config_file(std::string(HOOP_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(c);
  const slq::SlqSettings s = slq_settings(c->planner);
  EXPECT_EQ(s.knots, 300);
  EXPECT_EQ(s.dt, 0.01);
  EXPECT_EQ(s.max_iterations, 1);
  EXPECT_EQ(s.integrator, slq::Integrator::kConstantAcceleration);
  // sim.yaml's planner.weights, group by group onto the solver's diagonals.
  using slq::testing::diagonal;
  EXPECT_EQ(s.weights.q, diagonal(0.5, 0.1, 0.2, 0.01));
  EXPECT_EQ(s.weights.r, slq::InputWeights(10, 2e4, 2e4, 2e4));
  EXPECT_EQ(s.weights.h, diagonal(200, 10, 50, 1));
  EXPECT_EQ(s.weights.w_p, diagonal(2000, 0, 5, 0));
  EXPECT_EQ(s.weights.rho, 1000.0);
  // The solver tests fly the schema's defaults, which are sim.yaml's.
  EXPECT_EQ(slq::testing::sim_settings().weights.q, s.weights.q);
  EXPECT_EQ(slq::testing::sim_settings().weights.w_p, s.weights.w_p);
}

// The solver's own knobs are config keys too (planner.solver), and reach the solver.
TEST(PlannerSettings, TheSolversKnobsReachTheSolver) {
  PlannerConfig p;
  p.solver.line_search_steps = 4;
  p.solver.regularization_growth = 3.0;
  const slq::SlqSettings s = slq_settings(p);
  EXPECT_EQ(s.solver.line_search_steps, 4);
  EXPECT_EQ(s.solver.regularization_growth, 3.0);
  EXPECT_EQ(s.solver.seed_position_error_limit, PlannerConfig{}.solver.seed_position_error_limit);
}

TEST(PlannerSettings, TheCrossingRuleReachesThePipeline) {
  const LoadResult shipped = load_config_file(std::string(HOOP_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(shipped);
  EXPECT_EQ(pipeline_settings(*shipped).crossing, flight::CrossingRule::kReachable);
  const LoadResult paper =
      load_config_file(std::string(HOOP_SOURCE_DIR) + "/config/paper_baseline.yaml");
  ASSERT_TRUE(paper);
  EXPECT_EQ(pipeline_settings(*paper).crossing, flight::CrossingRule::kPassage);
}

// planner.pass_speed (with its share and most) and trial.throw_timeout reach the pipeline;
// the shipped values are the schema's defaults.
TEST(PlannerSettings, PassSpeedAndThrowTimeoutReachThePipeline) {
  const LoadResult shipped = load_config_file(std::string(HOOP_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(shipped);
  const flight::PipelineSettings defaults = pipeline_settings(Config{});
  EXPECT_EQ(pipeline_settings(*shipped).pass_speed, defaults.pass_speed);
  EXPECT_EQ(pipeline_settings(*shipped).throw_timeout, defaults.throw_timeout);
  std::string text(embedded_sim_config());
  text.replace(text.find("pass_speed: 1.5 "), 15, "pass_speed: 1.75");
  EXPECT_EQ(pipeline_settings(*shipped).pass_speed_share, defaults.pass_speed_share);
  EXPECT_EQ(pipeline_settings(*shipped).pass_speed_max, defaults.pass_speed_max);
  text.replace(text.find("throw_timeout: 30 "), 17, "throw_timeout: 12");
  text.replace(text.find("pass_speed_share: 0.7 "), 21, "pass_speed_share: 0.4");
  text.replace(text.find("pass_speed_max: 4 "), 17, "pass_speed_max: 3");
  text.replace(text.find("reach_delay: 0.08 "), 17, "reach_delay: 0.12");
  const LoadResult set = load_config_text(text, "set.yaml");
  ASSERT_TRUE(set) << set.error().front().to_string();
  EXPECT_EQ(pipeline_settings(*set).pass_speed, 1.75);
  EXPECT_EQ(pipeline_settings(*set).throw_timeout, 12.0);
  EXPECT_EQ(pipeline_settings(*set).pass_speed_share, 0.4);
  EXPECT_EQ(pipeline_settings(*set).pass_speed_max, 3.0);
  EXPECT_EQ(pipeline_settings(*set).reach_delay, 0.12);
  EXPECT_EQ(flight::reach_envelope(pipeline_settings(*set)).delay, 0.12)
      << "what the crossing counts on";
  EXPECT_EQ(pipeline_settings(*shipped).reach_delay, defaults.reach_delay);
  text.replace(text.find("pass_speed: 1.75"), 16, "pass_speed: -1  ");
  const LoadResult bad = load_config_text(text, "bad.yaml");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().front().path, "planner.pass_speed") << bad.error().front().to_string();
}

// Core's settings repeat none of the schema's defaults: a value left unset is refused when
// the pipeline is built, with the field's name; what the config fills passes.
TEST(PlannerSettings, UnsetPipelineSettingsAreRefusedByName) {
  const auto refusal = [](const flight::PipelineSettings& s) -> std::string {
    try {
      flight::check_settings(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refusal(flight::PipelineSettings{}).find("planner knots = 0"), std::string::npos)
      << refusal(flight::PipelineSettings{});
  Config site;
  site.trial.start = {-1, 0, 2};
  site.trial.goal = {1, 0, 2};
  site.trial.geofence = {{-3, -3, 0}, {3, 3, 3.5}};
  flight::PipelineSettings s = pipeline_settings(site);
  EXPECT_EQ(refusal(s), "");
  s.replan_period = NAN;
  EXPECT_NE(refusal(s).find("replan_period = nan"), std::string::npos) << refusal(s);
  s = pipeline_settings(site);
  s.pass_speed_share = NAN;
  EXPECT_NE(refusal(s).find("pass_speed_share = nan"), std::string::npos) << refusal(s);
  s = pipeline_settings(site);
  s.pass_speed_max = NAN;
  EXPECT_NE(refusal(s).find("pass_speed_max = nan"), std::string::npos) << refusal(s);
  s.pass_speed_max = 1.0;  // below the least, 1.5
  EXPECT_NE(refusal(s).find("pass_speed_max = 1 (pass_speed 1.5)"), std::string::npos)
      << refusal(s);
  s = pipeline_settings(site);
  s.reach_delay = NAN;
  EXPECT_NE(refusal(s).find("reach_delay = nan"), std::string::npos) << refusal(s);
  s = pipeline_settings(site);
  s.pass_speed = -0.5;
  EXPECT_NE(refusal(s).find("pass_speed = -0.5"), std::string::npos) << refusal(s);
  s = pipeline_settings(site);
  s.pass_speed_share = -0.5;
  EXPECT_NE(refusal(s).find("pass_speed_share = -0.5"), std::string::npos) << refusal(s);
  s = pipeline_settings(site);
  s.tracking.feedforward_lookahead = NAN;
  EXPECT_NE(refusal(s).find("tracking.feedforward_lookahead = nan"), std::string::npos)
      << refusal(s);
  s = pipeline_settings(site);
  s.vehicle = model::QuadParams{};
  EXPECT_NE(refusal(s).find("vehicle: mass must be a positive finite number, is nan"),
            std::string::npos)
      << refusal(s);
  s = pipeline_settings(site);
  s.vehicle.thrust_min = NAN;
  EXPECT_NE(refusal(s).find("thrust_min must be a non-negative finite number, is nan"),
            std::string::npos)
      << refusal(s);
  s = pipeline_settings(site);
  s.takeoff_timeout = NAN;
  EXPECT_NE(refusal(s).find("takeoff_timeout = nan"), std::string::npos) << refusal(s);
  s = pipeline_settings(site);
  EXPECT_DOUBLE_EQ(s.landing_timeout, site.failsafes.landing_timeout) << "reached from config";
  EXPECT_EQ(s.learn_thrust_scale, true) << "the schema's default";
  Config fixed = site;
  fixed.estimation.learn_thrust_scale = false;
  EXPECT_EQ(pipeline_settings(fixed).learn_thrust_scale, false) << "reached from config";
  s.learn_thrust_scale.reset();
  EXPECT_NE(refusal(s).find("learn_thrust_scale is unset"), std::string::npos) << refusal(s);
  s = pipeline_settings(site);
  s.landing_timeout = 0.0;
  EXPECT_NE(refusal(s).find("landing_timeout = 0"), std::string::npos) << refusal(s);
  s = pipeline_settings(site);
  s.thrust_map = flight::PipelineSettings{}.thrust_map;
  EXPECT_NE(refusal(s).find("thrust_map"), std::string::npos) << refusal(s);
  EXPECT_THROW(flight::FlightPipeline(flight::PipelineSettings{}), std::invalid_argument);
  EXPECT_NO_THROW(flight::FlightPipeline(pipeline_settings(site)));
  // The schema's geofence default is empty: the site must give one (a required key).
  EXPECT_NE(refusal(pipeline_settings(Config{})).find("geofence"), std::string::npos);
}

TEST(PlannerSettings, GroupsLandOnTheirStates) {
  StateWeights w;
  w.position = {1, 2, 3};
  w.attitude = {4, 5, 6};
  w.velocity = {7, 8, 9};
  w.rates = {10, 11, 12};
  slq::StateWeights expected;
  expected << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12;
  EXPECT_EQ(state_weights(w), expected);
  EXPECT_EQ(input_weights(InputWeights{0.5, {1, 2, 3}}), slq::InputWeights(0.5, 1, 2, 3));
}

TEST(PlannerSettings, TheShippedConfigBuildsASolverThatSolves) {
  const LoadResult c = load_config_file(std::string(HOOP_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(c);
  slq::SlqSolver solver(c->vehicle.model, slq_settings(c->planner));
  const slq::testing::FallingHoop hoop;
  const auto report = solver.solve(hoop.problem(), slq::Start::kCold);
  ASSERT_TRUE(report) << report.error().describe();
  EXPECT_LT(report->final_cost, report->cost[0]);
}

}  // namespace
}  // namespace hoop::config
