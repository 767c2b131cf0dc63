#pragma once
// The flight log's columns, declared once: each column's name, unit, meaning and how a row's
// value is written. The CSV header and every row are made from this table, and
// docs/flight_log.md's column table is checked against it
// (tests/daemon/flight_log_columns_test.cpp), so the file, its reader and its documentation cannot
// drift apart. A column that the status also reports is described by the status's key, so
// the two cannot say different things of one fact. A value that is not known (NaN: no sample yet,
// not flying) is an empty field.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "daemon/flight_runtime.hpp"

namespace hoop::daemon {

// Built once, and used by the log's writer thread only (not a real-time path).
struct FlightLogColumn {
  std::string name;
  std::string unit;     // "" for a count, a flag or a name
  std::string meaning;  // one line, for the docs
  // The status key that reports the same fact (io/status/status_keys.hpp), whose unit and
  // meaning the column takes; "" when the status has none.
  std::string status;
  bool text = false;  // a name (the state, the fault), not a number
  std::function<void(std::string& out, const TelemetryRow& row)> write;
};

std::span<const FlightLogColumn> flight_log_columns();
// The header line and a row's line, each ending in '\n'.
std::string flight_log_header();
std::string flight_log_row(const TelemetryRow& row);

}  // namespace hoop::daemon
