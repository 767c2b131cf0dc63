// The flight log's columns (daemon/flight_log_columns.hpp): one table makes the header, every
// row and (checked here) docs/flight_log.md's column list; a row writes what the pipeline
// decided, in the units the table names, and leaves what is unknown empty.

#include "daemon/flight_log_columns.hpp"
#include "io/status/status_keys.hpp"
#include "tests/doc_table.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace hoop::daemon {
namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == '\n') break;
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string field(const std::string& row, const std::string& name) {
  const auto names = fields(flight_log_header());
  const auto values = fields(row);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return values.at(i);
  }
  ADD_FAILURE() << "no column " << name;
  return {};
}

TEST(FlightLogColumns, NamesAreUniqueAndEveryRowHasOneFieldEach) {
  std::set<std::string> seen;
  for (const auto& c : flight_log_columns()) {
    EXPECT_TRUE(seen.insert(c.name).second) << c.name << " twice";
    EXPECT_FALSE(c.meaning.empty()) << c.name;
    EXPECT_EQ(c.name.find(','), std::string::npos) << c.name;
  }
  const auto header = fields(flight_log_header());
  EXPECT_EQ(header.size(), flight_log_columns().size());
  EXPECT_EQ(header.front(), "t");
  EXPECT_EQ(fields(flight_log_row(TelemetryRow{})).size(), header.size())
      << "an empty row too: unknown values are empty fields";
}

TEST(FlightLogColumns, ARowWritesTheDecisionsInTheTableUnits) {
  TelemetryRow row;
  row.t = 12.5;
  row.state = trial::State::kTracking;
  row.setpoint.thrust = 41000;
  row.decisions.plan = 7;
  row.decisions.replans = 3;
  row.decisions.t_wp = 13.25;
  row.decisions.predicted_centre = {0.01, -0.02, 2.0};
  row.decisions.command.thrust = 0.3912;
  row.decisions.command.pitch = 0.1;
  row.decisions.last_fault = flight::Fault::kGeofence;
  const std::string line = flight_log_row(row);
  EXPECT_EQ(field(line, "t"), "12.5000");
  EXPECT_EQ(field(line, "state"), "Tracking");
  EXPECT_EQ(field(line, "thrust"), "41000");
  EXPECT_EQ(field(line, "plan"), "7");
  EXPECT_EQ(field(line, "replans"), "3");
  EXPECT_EQ(field(line, "t_wp"), "13.2500");
  EXPECT_EQ(field(line, "predicted_z"), "2.0000");
  EXPECT_EQ(field(line, "cmd_thrust_n"), "0.3912");
  EXPECT_EQ(field(line, "cmd_pitch_deg"), "5.730") << "radians in, degrees out";
  EXPECT_EQ(field(line, "fault"), flight::to_string(flight::Fault::kGeofence));
  EXPECT_EQ(field(line, "est_x"), "") << "not flying: no estimate was flown on";
  EXPECT_EQ(field(line, "battery_v"), "") << "unknown";
}

// The facts the status also reports (the state, each body's believed pose, the replans, the
// link and the battery) are described by the status's keys: the same unit, the same meaning.
TEST(FlightLogColumns, AFactTheStatusReportsIsDescribedByItsKey) {
  std::set<std::string> keys;
  for (const auto& c : flight_log_columns()) {
    if (c.status.empty()) continue;
    keys.insert(c.status);
    const status::Key* key = nullptr;
    for (const auto& k : status::kKeys) {
      if (k.path == c.status) key = &k;
    }
    ASSERT_NE(key, nullptr) << c.name << " names " << c.status;
    EXPECT_EQ(c.unit, key->unit) << c.name;
    // An [x, y, z] key is three columns, each its meaning with the axis.
    std::string want(key->meaning);
    if (want.ends_with(" [x, y, z]")) want.resize(want.size() - 10);
    EXPECT_TRUE(c.meaning == want || c.meaning.starts_with(want + " ("))
        << c.name << ": " << c.meaning;
  }
  EXPECT_EQ(keys,
            (std::set<std::string>{"state", "quad.tracked", "quad.position", "hoop.tracked",
                                   "hoop.position", "replans", "link.alive", "link.battery_v"}));
}

// docs/flight_log.md's table is the description's, row for row: the file and its reader's
// guide cannot drift apart. On a mismatch the expected table is printed, to paste.
TEST(FlightLogColumns, TheDocsListEveryColumnInOrder) {
  std::string expected;
  for (const auto& c : flight_log_columns()) {
    expected += "| `" + c.name + "` | " + c.unit + " | " + c.meaning + " |\n";
  }
  const auto table =
      hoop::testing::doc_table_rows(std::string(HOOP_SOURCE_DIR) + "/docs/flight_log.md");
  ASSERT_TRUE(table) << "docs/flight_log.md";
  EXPECT_EQ(*table, expected) << "docs/flight_log.md's column table should read:\n" << expected;
}

}  // namespace
}  // namespace hoop::daemon
