#include "config/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "config/text_util.hpp"
#include "core/uri/endpoint.hpp"

namespace hoop::config {

namespace {

Place place(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {};
  return {mark.line + 1, mark.column + 1};
}

// A plain (unquoted) scalar: only those can be numbers or booleans.
bool is_plain(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() != "!";
}

}  // namespace

std::string describe_range(Range range, std::string_view unit) {
  std::string text;
  const bool has_min = std::isfinite(range.min);
  const bool has_max = std::isfinite(range.max);
  if (has_min && has_max) {
    text = std::string(range.min_open ? "(" : "[") + format_number(range.min) + ", " +
           format_number(range.max) + (range.max_open ? ")" : "]");
    text = "in " + text;
  } else if (has_min) {
    text = (range.min_open ? "> " : ">= ") + format_number(range.min);
  } else if (has_max) {
    text = (range.max_open ? "< " : "<= ") + format_number(range.max);
  }
  if (!unit.empty() && !text.empty()) text += " " + std::string(unit);
  return text;
}

bool YamlReader::begin_document(const YAML::Node& root, std::string_view what) {
  if (!root.IsDefined() || root.IsNull()) {
    error_at(Place{1, 1}, "",
             "expected a mapping of " + std::string(what) + ", found an empty document");
    return false;
  }
  if (!root.IsMap()) {
    error_at(root, "", "expected a mapping of " + std::string(what) + ", found " + describe(root));
    return false;
  }
  push(root, "", Place{1, 1});
  return true;
}

void YamlReader::push(const YAML::Node& map, std::string path, Place where) {
  Frame frame{std::move(path), where, {}, {}};
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    const std::string sub = frame.path.empty() ? "" : frame.path + ".";
    if (!key.IsScalar()) {
      error_at(key, frame.path, "expected a plain key, found " + describe(key));
      continue;
    }
    const std::string name = key.Scalar();
    bool duplicate = false;
    for (const Entry& e : frame.entries) {
      if (e.key == name) {
        error_at(key, sub + name,
                 "duplicate key; the first is at line " + std::to_string(place(e.key_node).line));
        duplicate = true;
        break;
      }
    }
    if (!duplicate) frame.entries.push_back(Entry{name, key, it->second, false});
  }
  frames_.push_back(std::move(frame));
}

void YamlReader::pop() {
  Frame& frame = frames_.back();
  // Every key the schema asked for at this level is a candidate for "did you mean".
  const std::vector<std::string>& known = frame.asked;
  for (const Entry& e : frame.entries) {
    if (e.used) continue;
    std::string message = "unknown key";
    const std::string suggestion = nearest(e.key, known);
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    error_at(e.key_node, frame.path.empty() ? e.key : frame.path + "." + e.key, message);
  }
  frames_.pop_back();
}

std::string YamlReader::path_of(std::string_view key) const {
  const std::string& base = frames_.back().path;
  return base.empty() ? std::string(key) : base + "." + std::string(key);
}

Place YamlReader::place_of(std::string_view key) const {
  for (const Entry& e : frames_.back().entries) {
    if (e.key == key) return place(e.key_node);
  }
  return frames_.back().place;
}

const YAML::Node* YamlReader::find(const char* key, Need need) {
  Frame& frame = frames_.back();
  frame.asked.emplace_back(key);
  for (Entry& e : frame.entries) {
    if (e.key == key) {
      e.used = true;
      last_key_place_ = place(e.key_node);
      places_[path_of(key)] = last_key_place_;
      return &e.value;
    }
  }
  if (need == Need::kRequired) {
    error_at(frame.place, frame.path, std::string("missing required key '") + key + "'");
    rejected_.push_back(path_of(key));
  }
  return nullptr;
}

std::string YamlReader::describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + " item" + (node.size() == 1 ? "" : "s");
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "the quoted string \"" + node.Scalar() + "\""
                               : "'" + node.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

void YamlReader::error_at(const YAML::Node& node, const std::string& path, std::string message) {
  // yaml-cpp places an empty value at the token after it (often the next line): point at the
  // key that has no value instead.
  error_at(node.IsNull() ? last_key_place_ : place(node), path, std::move(message));
}

void YamlReader::error_at(Place where, const std::string& path, std::string message) {
  errors_.push_back(ConfigError{file_, where.line, where.column, path, std::move(message)});
  if (!path.empty()) rejected_.push_back(path);
}

bool YamlReader::parse_number(const YAML::Node& node, const std::string& path, double& out) {
  if (!is_plain(node)) {
    error_at(node, path, "expected a number, found " + describe(node));
    return false;
  }
  std::string_view s = node.Scalar();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    error_at(node, path, "expected a number, found " + describe(node));
    return false;
  }
  if (!std::isfinite(value)) {
    error_at(node, path, "expected a finite number, found " + describe(node));
    return false;
  }
  out = value;
  return true;
}

void YamlReader::number(const char* key, double& out, Range range, std::string_view unit,
                        Need need) {
  const YAML::Node* node = find(key, need);
  if (node == nullptr) return;
  double value = 0;
  if (!parse_number(*node, path_of(key), value)) return;
  if (!range.contains(value)) {
    error_at(*node, path_of(key),
             "expected a number " + describe_range(range, unit) + ", found " + node->Scalar());
    return;
  }
  out = value;
}

void YamlReader::integer(const char* key, int& out, Range range, Need need) {
  const YAML::Node* node = find(key, need);
  if (node == nullptr) return;
  int value = 0;
  std::string_view s = is_plain(*node) ? std::string_view(node->Scalar()) : std::string_view();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    error_at(*node, path_of(key), "expected an integer, found " + describe(*node));
    return;
  }
  if (!range.contains(value)) {
    error_at(*node, path_of(key),
             "expected an integer " + describe_range(range, "") + ", found " + node->Scalar());
    return;
  }
  out = value;
}

void YamlReader::vec3(const char* key, Vec3& out, Range range, std::string_view unit, Need need) {
  const YAML::Node* node = find(key, need);
  if (node == nullptr) return;
  const std::string path = path_of(key);
  if (!node->IsSequence() || node->size() != 3) {
    error_at(*node, path, "expected a list of 3 numbers [x, y, z], found " + describe(*node));
    return;
  }
  Vec3 value;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node item = (*node)[i];
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    double x = 0;
    if (!parse_number(item, item_path, x)) {
      ok = false;
    } else if (!range.contains(x)) {
      error_at(item, item_path,
               "expected a number " + describe_range(range, unit) + ", found " + item.Scalar());
      ok = false;
    }
    value[static_cast<Eigen::Index>(i)] = x;
  }
  if (ok) out = value;
}

void YamlReader::flag(const char* key, bool& out) {
  const YAML::Node* node = find(key, Need::kOptional);
  if (node == nullptr) return;
  if (is_plain(*node) && (node->Scalar() == "true" || node->Scalar() == "false")) {
    out = node->Scalar() == "true";
    return;
  }
  error_at(*node, path_of(key), "expected true or false, found " + describe(*node));
}

void YamlReader::name(const char* key, std::string& out) {
  const YAML::Node* node = find(key, Need::kOptional);
  if (node == nullptr) return;
  // [A-Za-z0-9_][A-Za-z0-9_-]{0,63}: safe in DDS topic names, file names and log lines.
  auto is_name = [](const std::string& s) {
    auto ok = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    return !s.empty() && s.size() <= 64 && ok(s.front()) &&
           std::all_of(s.begin(), s.end(), [&](char c) { return ok(c) || c == '-'; });
  };
  if (!node->IsScalar() || !is_name(node->Scalar())) {
    error_at(*node, path_of(key),
             "expected a name of 1..64 letters, digits, '_' or '-', found " + describe(*node));
    return;
  }
  out = node->Scalar();
}

void YamlReader::text(const char* key, std::string& out, Need need) {
  const YAML::Node* node = find(key, need);
  if (node == nullptr) return;
  if (!node->IsScalar()) {
    error_at(*node, path_of(key), "expected a string, found " + describe(*node));
    return;
  }
  out = node->Scalar();
}

void YamlReader::uri(const char* key, std::string& out, UriKind kind, Need need) {
  const YAML::Node* node = find(key, need);
  if (node == nullptr) return;
  if (!node->IsScalar()) {
    error_at(*node, path_of(key), "expected a URI string, found " + describe(*node));
    return;
  }
  const std::string& text = node->Scalar();
  const std::string problem = kind == UriKind::kMocap
                                  ? [&] {
                                      auto r = uri::parse_mocap_uri(text);
                                      return r ? std::string() : r.error().message;
                                    }()
                                  : [&] {
                                      auto r = uri::parse_link_uri(text);
                                      return r ? std::string() : r.error().message;
                                    }();
  if (!problem.empty()) {
    error_at(*node, path_of(key), problem);
    return;
  }
  out = text;
}

void YamlReader::distribution(const char* key, sim::Distribution& out, Range range,
                              std::string_view unit, Need need) {
  const YAML::Node* node = find(key, need);
  if (node == nullptr) return;
  parse_distribution(*node, path_of(key), place_of(key), range, unit, out);
}

void YamlReader::distribution(const char* key, std::optional<sim::Distribution>& out, Range range,
                              std::string_view unit) {
  const YAML::Node* node = find(key, Need::kOptional);
  if (node == nullptr) return;
  const std::size_t errors_before = errors_.size();
  sim::Distribution d;
  parse_distribution(*node, path_of(key), place_of(key), range, unit, d);
  if (errors_.size() == errors_before) out = d;
}

void YamlReader::distribution3(const char* key, sim::Distribution3& out, Range range,
                               std::string_view unit, Need need) {
  const YAML::Node* node = find(key, need);
  if (node == nullptr) return;
  const std::string path = path_of(key);
  if (!node->IsSequence() || node->size() != 3) {
    error_at(*node, path, "expected a list of 3 distributions [x, y, z], found " + describe(*node));
    return;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node item = (*node)[i];
    parse_distribution(item, path + "[" + std::to_string(i) + "]", place(item), range, unit,
                       out[i]);
  }
}

// A number (fixed) or a mapping of mean/std/min/max in one of the three documented forms.
void YamlReader::parse_distribution(const YAML::Node& node, const std::string& path, Place where,
                                    Range range, std::string_view unit, sim::Distribution& out) {
  if (node.IsScalar()) {
    double value = 0;
    if (!parse_number(node, path, value)) return;
    if (!range.contains(value)) {
      error_at(node, path,
               "expected a number " + describe_range(range, unit) + ", found " + node.Scalar());
      return;
    }
    out = sim::Distribution::fixed(value);
    return;
  }
  const std::string expected =
      "expected a number, {mean, std}, {min, max} or {mean, std, min, max}";
  if (!node.IsMap()) {
    error_at(node, path, expected + ", found " + describe(node));
    return;
  }
  const std::size_t errors_before = errors_.size();
  const bool has_mean = static_cast<bool>(node["mean"]), has_std = static_cast<bool>(node["std"]);
  const bool has_min = static_cast<bool>(node["min"]), has_max = static_cast<bool>(node["max"]);
  sim::Distribution d;
  push(node, path, where);
  number("mean", d.mean, range, unit, Need::kOptional);
  number("std", d.std, between(0.0, range.max - range.min), unit, Need::kOptional);
  number("min", d.min, range, unit, Need::kOptional);
  number("max", d.max, range, unit, Need::kOptional);
  pop();
  if (errors_.size() != errors_before) return;
  if (has_mean && has_std && !has_min && !has_max) {
    out = sim::Distribution::normal(d.mean, d.std);
  } else if (!has_mean && !has_std && has_min && has_max) {
    out = sim::Distribution::uniform(d.min, d.max);
  } else if (has_mean && has_std && has_min && has_max) {
    out = sim::Distribution::truncated_normal(d.mean, d.std, d.min, d.max);
  } else {
    error_at(where, path, expected + ", found a mapping with a different set of keys");
    return;
  }
  if ((has_min || has_max) && !(d.min < d.max)) {
    error_at(where, path,
             "min " + format_number(d.min) + " must be below max " + format_number(d.max));
  }
}

void YamlReader::bad_choice(const YAML::Node& node, const char* key,
                            const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string message = "expected one of " + list + ", found " + describe(node);
  if (node.IsScalar()) {
    const std::string suggestion = nearest(node.Scalar(), names);
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
  }
  error_at(node, path_of(key), message);
}

}  // namespace hoop::config
