#pragma once
// What loading any of our YAML files shares: reading the file, parsing exactly one document,
// reading it through a schema with YamlReader, a consistency check, errors in editor order.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/config_error.hpp"
#include "config/yaml_document.hpp"
#include "config/yaml_reader.hpp"

namespace hoop::config {

// The file's bytes, or an error naming it and the system's reason.
std::optional<std::string> read_text_file(const std::string& path, ConfigErrors& errors);

// Reads `path` and hands its text to `load_text(text, path)`; a file that cannot be read is
// one error naming it.
template <class R, class LoadText>
R load_file(const std::string& path, LoadText&& load_text) {
  ConfigErrors errors;
  const auto text = read_text_file(path, errors);
  if (!text) return errors;
  return load_text(*text, path);
}

// Explicit YAML tags (`!!str 0.03`, `!secret x`) are refused wherever they stand: a value
// means what it says, and a tag would let `!!str` turn a number into text past the checks.
inline void refuse_tags(const YAML::Node& node, const std::string& name, ConfigErrors& errors) {
  const std::string& tag = node.Tag();
  if (!tag.empty() && tag != "?" && tag != "!") {
    const YAML::Mark mark = node.Mark();
    errors.push_back(ConfigError{name, mark.is_null() ? 1 : mark.line + 1,
                                 mark.is_null() ? 1 : mark.column + 1, "",
                                 "YAML tags are not accepted (found " + tag + ")"});
  }
  if (node.IsMap()) {
    for (const auto& kv : node) {
      refuse_tags(kv.first, name, errors);
      refuse_tags(kv.second, name, errors);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) refuse_tags(item, name, errors);
  }
}

// `check(out, places, rejected, errors)` runs after reading whenever the document was a
// mapping; `rejected` lists the keys whose values are stand-ins (YamlReader::rejected()).
template <class T, class Check>
ConfigErrors read_document(std::string_view yaml, const std::string& name, std::string_view what,
                           T& out, Check&& check) {
  ConfigErrors errors;
  const auto document = parse_one_document(yaml, name);
  if (!document) {
    errors.push_back(document.error());
    return errors;
  }
  refuse_tags(*document, name, errors);
  YamlReader reader(name, errors);
  reader.read(*document, out, what);
  if (document->IsMap()) {
    check(out, reader.places(), reader.rejected(), errors);
  }
  std::stable_sort(errors.begin(), errors.end(), [](const ConfigError& a, const ConfigError& b) {
    return std::pair(a.line, a.column) < std::pair(b.line, b.column);
  });
  return errors;
}

}  // namespace hoop::config
