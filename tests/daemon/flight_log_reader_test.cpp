// A flight log read back (daemon/flight_log_reader.hpp): what the writer wrote comes back field
// for field, and a file that is not this version's log is refused naming the line and column.

#include "daemon/flight_log_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "daemon/flight_log_columns.hpp"

namespace hoop::daemon {
namespace {

using ::testing::HasSubstr;

TelemetryRow tracking_row(double t) {
  TelemetryRow row;
  row.t = t;
  row.state = trial::State::kTracking;
  row.quad_valid = true;
  row.quad[2] = 2.0;
  row.setpoint.thrust = 41000;
  row.decisions.plan = 7;
  row.decisions.t_wp = 13.25;
  row.decisions.last_fault = flight::Fault::kGeofence;
  return row;
}

TEST(FlightLogReader, ReadsBackWhatTheWriterWrote) {
  const std::string text =
      flight_log_header() + flight_log_row(tracking_row(12.5)) + flight_log_row(TelemetryRow{});
  const auto log = FlightLog::parse(text, "f.csv");
  ASSERT_TRUE(log) << log.error().message;
  ASSERT_EQ(log->rows(), 2u);
  EXPECT_DOUBLE_EQ(log->number(0, log->column("t")), 12.5);
  EXPECT_EQ(log->text(0, log->column("state")), "Tracking");
  EXPECT_DOUBLE_EQ(log->number(0, log->column("quad_z")), 2.0);
  EXPECT_DOUBLE_EQ(log->number(0, log->column("thrust")), 41000);
  EXPECT_DOUBLE_EQ(log->number(0, log->column("plan")), 7);
  EXPECT_DOUBLE_EQ(log->number(0, log->column("t_wp")), 13.25);
  EXPECT_EQ(log->text(0, log->column("fault")), "geofence");
  EXPECT_TRUE(std::isnan(log->number(0, log->column("battery_v")))) << "unknown: empty";
  EXPECT_TRUE(std::isnan(log->number(1, log->column("est_x"))));
  EXPECT_THROW((void)log->column("no_such_column"), std::invalid_argument);
}

// Lines ended by CR LF (a log copied through another system), a blank line and no final newline
// read as the writer's own.
TEST(FlightLogReader, LineEndingsAndBlankLinesDoNotMatter) {
  auto crlf = [](std::string line) { return line.insert(line.size() - 1, "\r"); };
  std::string row = flight_log_row(tracking_row(2.0));
  row.pop_back();  // the last line has no newline
  const std::string text =
      crlf(flight_log_header()) + crlf(flight_log_row(tracking_row(1.0))) + "\n" + row;
  const auto log = FlightLog::parse(text, "crlf.csv");
  ASSERT_TRUE(log) << log.error().message;
  ASSERT_EQ(log->rows(), 2u);
  EXPECT_DOUBLE_EQ(log->number(1, log->column("t")), 2.0);
  EXPECT_EQ(log->text(0, log->column("fault")), "geofence") << "no CR left in the last field";
}

TEST(FlightLogReader, ALogOfAnotherVersionIsRefusedNamingTheColumn) {
  std::string header = flight_log_header();
  header.replace(header.find("state"), 5, "phase");
  const auto renamed = FlightLog::parse(header + flight_log_row(TelemetryRow{}), "old.csv");
  ASSERT_FALSE(renamed);
  EXPECT_THAT(renamed.error().message, HasSubstr("old.csv: line 1: column 3 is 'phase'"));
  EXPECT_THAT(renamed.error().message, HasSubstr("'state'"));

  std::string shorter = flight_log_header();
  shorter.erase(shorter.rfind(','));
  shorter += '\n';
  const auto missing = FlightLog::parse(shorter, "short.csv");
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().message, HasSubstr("is '(none)' where this hoopd writes 'outliers'"));
}

TEST(FlightLogReader, ABadRowIsRefusedWithItsLine) {
  const std::string good = flight_log_row(tracking_row(1.0));
  std::string cut = good;
  cut.erase(cut.rfind(','));  // one field short
  const auto short_row = FlightLog::parse(flight_log_header() + good + cut, "f.csv");
  ASSERT_FALSE(short_row);
  EXPECT_THAT(short_row.error().message, HasSubstr("f.csv: line 3:"));
  EXPECT_THAT(short_row.error().message, HasSubstr("fields where the header has"));

  std::string word = good;
  word.replace(word.find("41000"), 5, "lots!");
  const auto not_a_number = FlightLog::parse(flight_log_header() + word, "f.csv");
  ASSERT_FALSE(not_a_number);
  EXPECT_THAT(not_a_number.error().message,
              HasSubstr("line 2: column 'thrust' holds 'lots!', not a number"));

  EXPECT_FALSE(FlightLog::parse("", "empty.csv"));
  EXPECT_THAT(FlightLog::parse("", "empty.csv").error().message, HasSubstr("no header"));
}

TEST(FlightLogReader, AFileThatCannotBeReadIsAnErrorNamingIt) {
  const auto missing = FlightLog::read("/nonexistent/dir/cf1.csv");
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().message, HasSubstr("/nonexistent/dir/cf1.csv: cannot be read"));

  const auto path = std::filesystem::temp_directory_path() /
                    ("hoop_flight_log_reader_test_" + std::to_string(getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << flight_log_header() << flight_log_row(tracking_row(3.0));
  }
  const auto log = FlightLog::read(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(log->rows(), 1u);
}

}  // namespace
}  // namespace hoop::daemon
