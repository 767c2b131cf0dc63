#pragma once
// The rows of a doc's table whose first cell is code (`| \`name\` | ...`), as the tests that
// hold a table in docs/ equal to the description it is made from read it.

#include <fstream>
#include <optional>
#include <string>

namespace hoop::testing {

// Each such row with its newline; nullopt when the file cannot be read.
inline std::optional<std::string> doc_table_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string rows, line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) == 0) rows += line + "\n";
  }
  return rows;
}

}  // namespace hoop::testing
