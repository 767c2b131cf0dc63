// The status description (io/status/status_keys.hpp) against what it describes: every key
// a status, stats or trial answer carries is in it, every key it says is always there is, the
// docs' table is the table, and the DDS State message's fields carry the answer's values.
// (That the writer and hoopctl name only described keys, the compiler holds; that the message
// has the described fields, the build does: tests/io/dds/state_idl_test.cpp.)

#include "io/status/status_keys.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "daemon/dds_telemetry.hpp"
#include "daemon/status_json.hpp"
#include "tests/doc_table.hpp"

namespace hoop::daemon {
namespace {

using status::kKeys;

bool is_key(const std::string& path) {
  for (const auto& k : kKeys) {
    if (k.path == path) return true;
  }
  return false;
}

// Every leaf's path (objects by '.', arrays of objects by "[]"; a scalar, a null or an array
// of scalars is a leaf), and every object's, into `out`.
void walk(const io::Json& j, const std::string& path, std::set<std::string>& leaves,
          std::set<std::string>& present) {
  if (!path.empty()) present.insert(path);
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      walk(value, path.empty() ? key : path + "." + key, leaves, present);
    }
  } else if (j.is_array() && !j.empty() && j.front().is_object()) {
    for (const auto& e : j) walk(e, path + "[]", leaves, present);
  } else {
    leaves.insert(path);
  }
}

std::string parent(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? "" : std::string(path.substr(0, dot));
}

// A status with everything in it: a link that found its firmware, a task, a flown trial whose
// hoop was not tracked at the crossing, the world's truth, and the flight log.
io::Json full_status() {
  DaemonFacts facts{"config/sim.yaml", "sim://", "sim://", true, false, {"no SCHED_FIFO"}};
  ControlSnapshot snap;
  snap.state = trial::State::kHovering;
  snap.quad.tracked = true;
  snap.quad.age = 0.004;
  snap.last_trial.number = 2;
  snap.last_trial.scored = false;
  snap.last_trial.crossed = true;
  io::LinkStatus link;
  link.firmware = io::firmware_answered("2026.08");
  rt::TaskStatsSummary task;
  std::snprintf(task.name, sizeof task.name, "control");
  SimTruth truth;
  truth.thrown = true;
  io::Json j = status_json(facts, 12.0, snap, link, {}, 3.5, {task}, truth);
  j[std::string(status::status_key("log"))] = log_json(FlightLogStatus{});
  return j;
}

io::Json dry_trial() {
  TrialRecord t;
  t.number = 3;
  t.dry = true;
  t.passed = true;
  t.forecasts = 1;
  return trial_json(t, std::nullopt);
}

TEST(StatusKeys, EveryKeyAnAnswerCarriesIsDescribed) {
  std::set<std::string> leaves, present;
  walk(full_status(), "", leaves, present);
  io::Json dry = io::Json::object();
  dry["last_trial"] = dry_trial();
  walk(dry, "", leaves, present);
  EXPECT_GT(leaves.size(), 80u);
  for (const auto& leaf : leaves) EXPECT_TRUE(is_key(leaf)) << leaf << " is not described";
}

TEST(StatusKeys, EveryKeyDescribedAsAlwaysThereIsThere) {
  std::set<std::string> leaves, present;
  walk(full_status(), "", leaves, present);
  std::set<std::string> dry_leaves, dry_present;
  io::Json dry = io::Json::object();
  dry["last_trial"] = dry_trial();
  walk(dry, "", dry_leaves, dry_present);
  int checked = 0;
  for (const auto& k : kKeys) {
    const std::string path(k.path);
    const std::string up = parent(path);
    if (!k.always || (!up.empty() && !present.count(up))) continue;
    EXPECT_TRUE(present.count(path)) << path << " is missing from a full status";
    if (up.rfind("last_trial", 0) == 0 && dry_present.count(up)) {
      EXPECT_TRUE(dry_present.count(path)) << path << " is missing from a dry run's trial";
    }
    ++checked;
  }
  EXPECT_GT(checked, 60);
  // And what is described as not always there is absent somewhere: a flown trial has no
  // forecasts, a dry one no crossing error.
  EXPECT_FALSE(present.count("last_trial.forecasts"));
  EXPECT_FALSE(dry_present.count("last_trial.error_cm"));
}

// docs/status.md lists the table, row for row. On a mismatch the expected rows are printed.
TEST(StatusKeys, TheDocsListEveryKeyInOrder) {
  std::string expected;
  for (const auto& k : kKeys) {
    expected += "| `" + std::string(k.path) + "` | " + std::string(k.unit) + " | " +
                std::string(k.meaning) + (k.always ? "" : " (not always present)") +
                (k.dds.empty() ? "" : "; DDS State `" + std::string(k.dds) + "`") + " |\n";
  }
  const auto table =
      hoop::testing::doc_table_rows(std::string(HOOP_SOURCE_DIR) + "/docs/status.md");
  ASSERT_TRUE(table) << "docs/status.md";
  EXPECT_EQ(*table, expected) << "docs/status.md's key table should read:\n" << expected;
}

// Every DDS field converts from the answer's unit to its own (status::dds_scale): the age is
// the one in another unit, ms to s; a pair with no conversion is NaN, so a field given one
// fails here rather than sending a wrong number.
TEST(StatusKeys, EveryDdsFieldConvertsFromTheAnswersUnit) {
  for (const auto& k : kKeys) {
    if (!k.dds.empty()) {
      EXPECT_TRUE(std::isfinite(status::dds_scale(k))) << k.path;
    }
  }
  EXPECT_EQ(status::dds_scale(status::key("quad.age_ms")), 1e-3);
  EXPECT_EQ(status::dds_scale(status::key("link.battery_v")), 1.0);
  EXPECT_TRUE(std::isnan(status::dds_scale({"x", "ms", "made up", true, "x", "double", "V"})));
}

// The DDS State is made from the status answer (daemon/dds_telemetry.hpp state_sample), field by
// described key: it says what `hoopctl status` says, in its own units.
TEST(StatusKeys, TheDdsStateSaysWhatTheStatusSays) {
  ControlSnapshot snap;
  snap.t = 12.5;
  snap.state = trial::State::kHovering;
  snap.quad.tracked = true;
  snap.quad.age = 0.0125;
  io::LinkStatus link;
  link.alive = true;
  link.quality = 0.75;
  link.battery_v = 3.91;
  const io::StateSample st = state_sample(snap, link);
  EXPECT_DOUBLE_EQ(st.time_s, 12.5);
  EXPECT_EQ(st.state, "Hovering");
  EXPECT_TRUE(st.armed);
  EXPECT_TRUE(st.flying);
  EXPECT_TRUE(st.mocap_fresh);
  EXPECT_NEAR(st.mocap_age_s, 0.0125, 1e-12) << "the answer's ms as s";
  EXPECT_TRUE(st.link_alive);
  EXPECT_DOUBLE_EQ(st.link_quality, 0.75);
  EXPECT_DOUBLE_EQ(st.battery_v, 3.91);

  // Nothing known yet: what the answer prints as null is NaN.
  ControlSnapshot empty;
  empty.quad.age = -1.0;
  io::LinkStatus none;  // quality 0, battery NaN
  const io::StateSample unknown = state_sample(empty, none);
  EXPECT_EQ(unknown.state, "Disarmed");
  EXPECT_FALSE(unknown.armed);
  EXPECT_FALSE(unknown.flying);
  EXPECT_FALSE(unknown.mocap_fresh);
  EXPECT_TRUE(std::isnan(unknown.mocap_age_s));
  EXPECT_FALSE(unknown.link_alive);
  EXPECT_TRUE(std::isnan(unknown.battery_v));
}

}  // namespace
}  // namespace hoop::daemon
