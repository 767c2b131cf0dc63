#pragma once
// The schema visitor that reads a YAML document into a Config, collecting every problem
// (wrong type, out of range, unknown or duplicate key, missing required key) instead of
// stopping at the first, and remembering where each key stood for later consistency checks.

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/config_error.hpp"
#include "config/schema_visit.hpp"
#include "core/sim/distribution.hpp"

namespace hoop::config {

class YamlReader {
 public:
  YamlReader(std::string file, ConfigErrors& errors) : file_(std::move(file)), errors_(errors) {}

  // Reads the document's top-level mapping into `out` (a Config, a sim::Scenario: anything
  // with a visit() schema). `what` names the top level in messages.
  template <class T>
  void read(const YAML::Node& root, T& out, std::string_view what) {
    if (begin_document(root, what)) {
      visit(*this, out);
      pop();
    }
  }

  // Where each key that was present stood, by dotted path ("trial.start").
  const std::map<std::string, Place>& places() const { return places_; }
  // The paths of keys that were rejected or required but missing: their values are stand-in
  // defaults, which later checks must not judge.
  const std::vector<std::string>& rejected() const { return rejected_; }

  // The visitor interface of schema_visit.hpp.
  void number(const char* key, double& out, Range range, std::string_view unit, Need need);
  void integer(const char* key, int& out, Range range, Need need);
  void vec3(const char* key, Vec3& out, Range range, std::string_view unit, Need need);
  void flag(const char* key, bool& out);
  void name(const char* key, std::string& out);
  void text(const char* key, std::string& out, Need need = Need::kOptional);
  void distribution(const char* key, sim::Distribution& out, Range range, std::string_view unit,
                    Need need = Need::kRequired);
  // An optional distribution whose absence means something else (set only when present).
  void distribution(const char* key, std::optional<sim::Distribution>& out, Range range,
                    std::string_view unit);
  void distribution3(const char* key, sim::Distribution3& out, Range range, std::string_view unit,
                     Need need = Need::kRequired);
  void uri(const char* key, std::string& out, UriKind kind, Need need);

  template <class E, std::size_t N>
  void choice(const char* key, E& out, const ChoiceTable<E, N>& table) {
    const YAML::Node* node = find(key, Need::kOptional);
    if (node == nullptr) return;
    std::vector<std::string> names;
    for (const auto& [n, value] : table) {
      names.emplace_back(n);
      if (node->IsScalar() && node->Scalar() == n) {
        out = value;
        return;
      }
    }
    bad_choice(*node, key, names);
  }

  template <class T>
  void section(const char* key, T& out, Need need) {
    const YAML::Node* node = find(key, need);
    if (node == nullptr) return;
    if (!node->IsMap()) {
      error_at(*node, path_of(key), "expected a mapping of keys, found " + describe(*node));
      return;
    }
    push(*node, path_of(key), place_of(key));
    visit(*this, out);
    pop();
  }

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
    bool used = false;
  };
  struct Frame {
    std::string path;
    Place place;  // of the key that opened this mapping
    std::vector<Entry> entries;
    std::vector<std::string> asked;  // the schema's keys at this level, in order
  };

  bool begin_document(const YAML::Node& root, std::string_view what);
  void parse_distribution(const YAML::Node& node, const std::string& path, Place where, Range range,
                          std::string_view unit, sim::Distribution& out);
  void push(const YAML::Node& map, std::string path, Place place);
  void pop();  // reports the keys nobody asked for
  const YAML::Node* find(const char* key, Need need);
  std::string path_of(std::string_view key) const;
  Place place_of(std::string_view key) const;

  bool parse_number(const YAML::Node& node, const std::string& path, double& out);
  void bad_choice(const YAML::Node& node, const char* key, const std::vector<std::string>& names);
  static std::string describe(const YAML::Node& node);
  void error_at(const YAML::Node& node, const std::string& path, std::string message);
  void error_at(Place place, const std::string& path, std::string message);

  std::string file_;
  ConfigErrors& errors_;
  std::vector<Frame> frames_;
  std::map<std::string, Place> places_;
  Place last_key_place_;  // of the key `find` returned last
  std::vector<std::string> rejected_;
};

// "in (0, 10] kg"
std::string describe_range(Range range, std::string_view unit);

}  // namespace hoop::config
