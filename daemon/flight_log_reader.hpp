#pragma once
// A flight log read back (docs/flight_log.md): the file hoopd wrote, checked against the
// columns this build writes (daemon/flight_log_columns.hpp), so that a reader and the writer
// agree on every column by construction. A log whose header differs (another version's) is
// refused with the first column that differs, a row with the wrong number of fields or a
// number that does not parse with its line. Not a real-time path.
//
// The format is the writer's own: fields are numbers, 0/1 flags and names, none with a comma
// or a quote, so a split on ',' is its whole grammar and no CSV library is needed.

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/result.hpp"

namespace hoop::daemon {

class FlightLog {
 public:
  // Parses a whole log's text (the header line, then one line per row). `name` is what errors
  // call it (the file's path).
  static Result<FlightLog> parse(std::string_view text, const std::string& name);
  static Result<FlightLog> read(const std::filesystem::path& file);

  std::size_t rows() const { return rows_.size(); }
  // The column's index by name; throws std::invalid_argument naming a column the log lacks
  // (every column of this build's table is there once parse() succeeded).
  std::size_t column(std::string_view name) const;
  // A field as written ("" when unknown).
  const std::string& text(std::size_t row, std::size_t column) const;
  // A numeric field, parsed once by parse(): NaN when empty (and for a text column).
  double number(std::size_t row, std::size_t column) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::vector<double>> numbers_;  // rows_ as numbers
};

}  // namespace hoop::daemon
