#pragma once
// What the YAML loaders' fuzz targets demand of a refusal: at least one error, each with a
// message and a place inside the text (line 0 only for the whole document).

#include <algorithm>
#include <cstdlib>
#include <string_view>

#include "config/config_error.hpp"

namespace hoop::fuzz {

inline void check(bool ok) {
  if (!ok) std::abort();
}

inline void check_errors(const config::ConfigErrors& errors, std::string_view text) {
  check(!errors.empty());
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  for (const auto& e : errors) {
    check(!e.message.empty());
    check(e.line >= 0 && e.line <= lines + 1);
    check(e.column >= 0);
    check(!e.to_string().empty());
  }
}

}  // namespace hoop::fuzz
