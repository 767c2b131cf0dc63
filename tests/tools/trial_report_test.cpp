#include "tools/hoopsim/trial_report.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/wire/json.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::tools {
namespace {

sim::TrialResult trial(int index, sim::Outcome outcome, double error, bool crossed = true) {
  sim::TrialResult t;
  t.index = index;
  t.score.outcome = outcome;
  t.score.error = error;
  t.score.crossed = crossed;
  t.replans = 2;
  t.solve_ms[0] = 0.3;
  t.solve_ms[1] = 0.5;
  t.simulated_seconds = 4.0;
  t.draw.vehicle.body = hoop::testing::shipped_vehicle();  // the nominal vehicle, undrawn
  return t;
}

// The report as a reader gets it: the text hoopsim writes, parsed.
io::Json report(const std::vector<sim::TrialResult>& trials, const RunStatistics& s,
                const RunInfo& info) {
  const auto parsed = io::parse_json(to_json(trials, s, info));
  EXPECT_TRUE(parsed) << parsed.error().to_string();
  return parsed ? *parsed : io::Json();
}

// A scenario whose vehicle section draws an older firmware than the config's power path: the
// trials are flown, and the run says which were flown on the wrong map.
TEST(TrialReport, TrialsOnAnotherPowerPathAreWarnedAbout) {
  std::vector<sim::TrialResult> trials{trial(0, sim::Outcome::kClean, 0.1),
                                       trial(1, sim::Outcome::kClean, 0.1),
                                       trial(2, sim::Outcome::kClean, 0.1)};
  EXPECT_EQ(power_path_warning(trials, firmware::PowerPath::kLinear120), "")
      << "the default draw is 2026.08, linear_0.120";
  trials[1].draw.vehicle.release = {2025, 2};
  trials[2].draw.vehicle.release = {2025, 2};
  const std::string w = power_path_warning(trials, firmware::PowerPath::kLinear120);
  EXPECT_NE(w.find("2 of 3 trials"), std::string::npos) << w;
  EXPECT_NE(w.find("trial 1: 2025.02, battery_scaled"), std::string::npos) << w;
  EXPECT_NE(w.find("(linear_0.120;"), std::string::npos) << w;
}

TEST(TrialReport, QuantilesInterpolate) {
  EXPECT_DOUBLE_EQ(quantile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({0, 10}, 0.95), 9.5);
}

TEST(TrialReport, StatisticsCountOutcomesAndErrorsOfCrossingsOnly) {
  const std::vector<sim::TrialResult> trials{
      trial(0, sim::Outcome::kClean, 0.10), trial(1, sim::Outcome::kClean, 0.20),
      trial(2, sim::Outcome::kClippedThrough, 0.40), trial(3, sim::Outcome::kMiss, 0.0, false)};
  RunInfo info;
  info.cpu_seconds = 0.016;
  const RunStatistics s = statistics(trials, info);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.outcomes[0], 2);
  EXPECT_EQ(s.outcomes[1], 1);
  EXPECT_EQ(s.outcomes[3], 1);
  EXPECT_DOUBLE_EQ(s.clean_rate, 0.5);
  EXPECT_EQ(s.crossed, 3);
  EXPECT_NEAR(s.error_mean_cm, (10 + 20 + 40) / 3.0, 1e-9);
  EXPECT_NEAR(s.solve_median_ms, 0.4, 1e-12);
  EXPECT_NEAR(s.realtime_factor, 16.0 / 0.016, 1e-6);
}

// A clean crossing says nothing of the floor: the trials that hit it, or came close to it in
// the dash or its braking, are counted apart (a trial never tracking has no lowest height).
TEST(TrialReport, StatisticsCountCrashesAndLowDashesApartFromTheOutcome) {
  std::vector<sim::TrialResult> trials{
      trial(0, sim::Outcome::kClean, 0.10), trial(1, sim::Outcome::kClean, 0.20),
      trial(2, sim::Outcome::kMiss, 0.0, false), trial(3, sim::Outcome::kMiss, 0.0, false)};
  trials[0].lowest_height = 1.4;
  trials[1].lowest_height = 0.0;
  trials[1].crashed = true;  // through the hoop, then into the floor
  trials[2].lowest_height = 0.3;
  trials[2].crashed = true;
  RunInfo info;
  const RunStatistics s = statistics(trials, info);
  EXPECT_EQ(s.outcomes[0], 2) << "a crash after the crossing leaves the crossing clean";
  EXPECT_EQ(s.crashed, 2);
  EXPECT_EQ(s.crashed_after_clean, 1);
  EXPECT_EQ(s.below_half_metre, 2);
  EXPECT_NEAR(s.lowest_p05_m, quantile({1.4, 0.0, 0.3}, 0.05), 1e-12);
  const std::string table = summary_table(s, info);
  EXPECT_NE(table.find("floor: 2 crashed (1 after a clean crossing); 2 came below 0.5 m"),
            std::string::npos)
      << table;
  const io::Json json = report(trials, s, info);
  EXPECT_EQ(json["floor"], (io::Json{{"crashed", 2},
                                     {"crashed_after_clean", 1},
                                     {"below_0_5_m", 2},
                                     {"lowest_p5_m", s.lowest_p05_m}}))
      << json;
  EXPECT_EQ(json["trials"][0]["lowest_m"], 1.4) << json;
  EXPECT_TRUE(json["trials"][3]["lowest_m"].is_null()) << "never tracked: " << json;

  // No trial flew a dash: no lowest height, which is not the floor's 0.
  const std::vector<sim::TrialResult> none{trial(0, sim::Outcome::kMiss, 0.0, false)};
  const RunStatistics n = statistics(none, info);
  EXPECT_TRUE(std::isnan(n.lowest_p05_m)) << n.lowest_p05_m;
  EXPECT_NE(summary_table(n, info).find("lowest height p5 none"), std::string::npos);
  EXPECT_TRUE(report(none, n, info)["floor"]["lowest_p5_m"].is_null());
}

TEST(TrialReport, JsonHasTheDocumentedKeys) {
  const std::vector<sim::TrialResult> trials{trial(0, sim::Outcome::kClean, 0.1),
                                             trial(1, sim::Outcome::kMiss, 0.0, false)};
  RunInfo info;
  info.scenario = "p\"aper";
  const io::Json json = report(trials, statistics(trials, info), info);
  EXPECT_EQ(json["scenario"], "p\"aper");
  EXPECT_EQ(json["count"], 2);
  EXPECT_EQ(json["seed"], 1);
  EXPECT_EQ(json["outcomes"].dump(),
            R"({"clean":1,"clipped_through":0,"clipped_miss":0,"miss":1})");
  EXPECT_EQ(json["clean_rate"], 0.5);
  for (const char* key : {"mean", "std", "p95"}) EXPECT_TRUE(json["error_cm"].contains(key)) << key;
  EXPECT_TRUE(json["realtime_factor"].is_number());
  ASSERT_EQ(json["trials"].size(), 2u);
  EXPECT_TRUE(json["trials"][1]["error_cm"].is_null()) << "a miss has no error";
  const io::Json& vehicle = json["trials"][0]["vehicle"];
  EXPECT_EQ(vehicle.begin().key(), "mass_kg");
  EXPECT_EQ(vehicle["mass_kg"], 0.032);
  EXPECT_EQ(vehicle["firmware"], "2026.08");
  EXPECT_EQ(vehicle["battery_charge"], 1.0);
}

// One member a line and one trial a line, so that grep and a pager can read a big report.
TEST(TrialReport, JsonHasOneTrialALine) {
  const std::vector<sim::TrialResult> trials{trial(0, sim::Outcome::kClean, 0.1),
                                             trial(1, sim::Outcome::kMiss, 0.0, false)};
  RunInfo info;
  const std::string text = to_json(trials, statistics(trials, info), info);
  EXPECT_EQ(text.rfind("{\n  \"scenario\": ", 0), 0u) << text;
  EXPECT_NE(text.find("\n    {\"index\":0,"), std::string::npos) << text;
  EXPECT_NE(text.find("},\n    {\"index\":1,"), std::string::npos) << text;
  EXPECT_EQ(text.substr(text.size() - 7), "\n  ]\n}\n");
  const auto parsed = io::parse_json(text);
  ASSERT_TRUE(parsed) << parsed.error().to_string();
  EXPECT_EQ(*parsed, report_json(trials, statistics(trials, info), info));
  RunInfo empty_info;
  EXPECT_TRUE(io::parse_json(to_json({}, statistics({}, empty_info), empty_info)));
}

// With an injected fault the run counts how each flight ended and the last fault raised; a
// trial that ended before the fault began is not counted as reached.
TEST(TrialReport, InjectedFaultsAreCountedByHowTheFlightEnded) {
  std::vector<sim::TrialResult> trials{trial(0, sim::Outcome::kClean, 0.1),
                                       trial(1, sim::Outcome::kMiss, 0.0, false),
                                       trial(2, sim::Outcome::kClean, 0.1)};
  for (auto& t : trials) t.failsafe.injected = sim::InjectedFault::kLinkLoss;
  trials[0].failsafe = {sim::InjectedFault::kLinkLoss, 2.3, flight::Fault::kLinkLost,
                        sim::FailsafeOutcome::kLanded};
  trials[0].release_time = 2.0;
  trials[1].failsafe = {sim::InjectedFault::kLinkLoss, 2.3, flight::Fault::kGeofence,
                        sim::FailsafeOutcome::kFell};
  RunInfo info;
  const RunStatistics s = statistics(trials, info);
  EXPECT_EQ(s.injected, sim::InjectedFault::kLinkLoss);
  EXPECT_EQ(s.failsafes[static_cast<std::size_t>(sim::FailsafeOutcome::kNone)], 1);
  EXPECT_EQ(s.failsafes[static_cast<std::size_t>(sim::FailsafeOutcome::kLanded)], 1);
  EXPECT_EQ(s.failsafes[static_cast<std::size_t>(sim::FailsafeOutcome::kFell)], 1);
  const std::string table = summary_table(s, info);
  EXPECT_NE(table.find("injected link_loss: reached 2 of 3 flights; after it: landed 1, "
                       "stopped 0, fell 1, kept_flying 0\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("last fault raised: geofence 1, link_lost 1\n"), std::string::npos) << table;
  const io::Json json = report(trials, s, info);
  EXPECT_EQ(json["failsafes"]["injected"], "link_loss");
  EXPECT_EQ(json["failsafes"]["outcomes"]["fell"], 1);
  const io::Json& first = json["trials"][0]["failsafe"];
  EXPECT_EQ(first["outcome"], "landed");
  EXPECT_EQ(first["raised"], "link_lost");
  EXPECT_NEAR(first["at_s"].get<double>(), 0.3, 1e-12) << "after the release";
  EXPECT_TRUE(json["trials"][2]["failsafe"]["at_s"].is_null()) << "the fault never began";
  // Without a fault nothing of it is written.
  const std::vector<sim::TrialResult> plain{trial(0, sim::Outcome::kClean, 0.1)};
  EXPECT_FALSE(report(plain, statistics(plain, info), info).contains("failsafes"));
  EXPECT_EQ(summary_table(statistics(plain, info), info).find("injected"), std::string::npos);
}

// Issue 13: a scenario's name is free text; invalid UTF-8 in it made the report invalid JSON.
TEST(TrialReport, AScenarioNameThatIsNotUtf8StillGivesValidJson) {
  const std::vector<sim::TrialResult> trials{trial(0, sim::Outcome::kClean, 0.1)};
  RunInfo info;
  info.scenario = "caf\xC3\xA9 \xFF\x80 \x01";
  const std::string json = to_json(trials, statistics(trials, info), info);
  EXPECT_NE(json.find("\"scenario\": \"caf\xC3\xA9 \xEF\xBF\xBD\xEF\xBF\xBD \\u0001\""),
            std::string::npos)
      << json;
  EXPECT_TRUE(io::parse_json(json)) << "the whole report parses";
}

}  // namespace
}  // namespace hoop::tools
