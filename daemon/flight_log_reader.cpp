#include "daemon/flight_log_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "daemon/flight_log_columns.hpp"

namespace hoop::daemon {

namespace {

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

bool parses_as_number(const std::string& s, double& v) {
  if (s.empty()) {
    v = NAN;
    return true;
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

Result<FlightLog> FlightLog::parse(std::string_view text, const std::string& name) {
  FlightLog log;
  std::size_t line_no = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      log.names_ = split(line);
      const auto columns = flight_log_columns();
      for (std::size_t i = 0; i < std::max(columns.size(), log.names_.size()); ++i) {
        const std::string want = i < columns.size() ? columns[i].name : "(none)";
        const std::string got = i < log.names_.size() ? log.names_[i] : "(none)";
        if (want != got) {
          return Error{
              fmt::format("{}: line 1: column {} is '{}' where this hoopd writes '{}': "
                          "not a flight log of this version (docs/flight_log.md)",
                          name, i + 1, got, want)};
        }
      }
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> fields = split(line);
    if (fields.size() != log.names_.size()) {
      return Error{fmt::format("{}: line {}: {} fields where the header has {}", name, line_no,
                               fields.size(), log.names_.size())};
    }
    const auto columns = flight_log_columns();  // the header matched them, name for name
    std::vector<double> numbers(fields.size(), NAN);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (!columns[i].text && !parses_as_number(fields[i], numbers[i])) {
        return Error{fmt::format("{}: line {}: column '{}' holds '{}', not a number", name, line_no,
                                 log.names_[i], fields[i])};
      }
    }
    log.rows_.push_back(std::move(fields));
    log.numbers_.push_back(std::move(numbers));
  }
  if (log.names_.empty()) return Error{fmt::format("{}: empty: no header line", name)};
  return log;
}

Result<FlightLog> FlightLog::read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot be read", file.string())};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{fmt::format("{}: read failed", file.string())};
  return parse(text.str(), file.string());
}

std::size_t FlightLog::column(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return i;
  }
  throw std::invalid_argument(fmt::format("the flight log has no column '{}'", name));
}

const std::string& FlightLog::text(std::size_t row, std::size_t column) const {
  return rows_.at(row).at(column);
}

double FlightLog::number(std::size_t row, std::size_t column) const {
  return numbers_.at(row).at(column);
}

}  // namespace hoop::daemon
