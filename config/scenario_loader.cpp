#include "config/scenario_loader.hpp"
#include "config/yaml_document.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <optional>
#include <vector>

#include "config/document.hpp"
#include "config/text_util.hpp"
#include "core/firmware/release.hpp"

namespace hoop::sim {

// The scenario schema, for config::YamlReader (found by argument-dependent lookup).
using config::between;
using config::kOptional;
using config::kRequired;
using config::positive_up_to;

template <class V>
void visit(V& v, Scenario::Quad& c) {
  v.vec3("start", c.start, between(-1000, 1000), "m", kRequired);
  v.vec3("goal", c.goal, between(-1000, 1000), "m", kRequired);
  v.number("radius", c.radius, positive_up_to(1.0), "m", kRequired);
}

template <class V>
void visit(V& v, Scenario::Hoop::Release& c) {
  v.distribution3("position", c.position, between(-1000, 1000), "m");
  v.distribution("apex_height", c.apex_height, between(0, 100), "m");
  v.distribution("velocity_in_plane", c.velocity_in_plane, between(-50, 50), "m/s");
  v.distribution("velocity_normal", c.velocity_normal, between(-50, 50), "m/s");
  v.distribution("yaw_deg", c.yaw_deg, between(-360, 360), "deg");
  v.distribution3("spin_deg_s", c.spin_deg_s, between(-3600, 3600), "deg/s");
}

template <class V>
void visit(V& v, Scenario::Hoop& c) {
  v.number("radius", c.radius, positive_up_to(5.0), "m", kRequired);
  v.number("tube_radius", c.tube_radius, positive_up_to(0.5), "m", kRequired);
  v.section("release", c.release, kRequired);
}

template <class V>
void visit(V& v, Scenario::Task& c) {
  v.number("start_threshold", c.start_threshold, between(0, 100), "m", kRequired);
  v.number("passage_height", c.passage_height, positive_up_to(100), "m", kRequired);
}

template <class V>
void visit(V& v, Scenario::Mocap& c) {
  v.number("rate_hz", c.rate_hz, between(1, 10000), "Hz", kRequired);
  v.distribution("latency_s", c.latency_s, between(0, 1), "s");
  v.distribution("position_noise", c.position_noise, between(0, 1), "m");
  v.distribution("attitude_noise_deg", c.attitude_noise_deg, between(0, 90), "deg");
  v.number("dropout_probability", c.dropout_probability, between(0, 1), "", kRequired);
  v.number("degraded_above", c.degraded_above, between(-1000, 1000), "m", kRequired);
  v.number("degraded_dropout_probability", c.degraded_dropout_probability, between(0, 1), "",
           kRequired);
}

template <class V>
void visit(V& v, Scenario::Radio& c) {
  v.distribution("latency_s", c.latency_s, between(0, 1), "s");
  v.number("loss_probability", c.loss_probability, between(0, 1), "", kRequired);
}

// Every key optional: the defaults are the config's vehicle as it is.
template <class V>
void visit(V& v, Scenario::Vehicle& c) {
  v.distribution("mass_factor", c.mass_factor, positive_up_to(10), "", kOptional);
  v.distribution("thrust_scale", c.thrust_scale, positive_up_to(10), "", kOptional);
  v.distribution("motor_lag_s", c.motor_lag_s, between(0, 1), "s");
  v.distribution("inertia_factor", c.inertia_factor, positive_up_to(10), "", kOptional);
  v.distribution3("marker_offset", c.marker_offset, between(-0.5, 0.5), "m", kOptional);
  v.text("firmware", c.firmware, kOptional);
  v.distribution("battery_charge", c.battery_charge, between(0, 1), "", kOptional);
}

inline constexpr config::ChoiceTable<InjectedFault, 4> kInjectedFaults{
    {{"none", InjectedFault::kNone},
     {"link_loss", InjectedFault::kLinkLoss},
     {"low_battery", InjectedFault::kLowBattery},
     {"mocap_stale", InjectedFault::kMocapStale}}};

// Every key but the kind optional: at the release, for the rest of the trial, 3.3 V.
template <class V>
void visit(V& v, FaultSpec& c) {
  v.choice("kind", c.kind, kInjectedFaults);
  v.number("at_s", c.at_s, between(-0.5, 10), "s", kOptional);
  v.number("duration_s", c.duration_s, positive_up_to(1000), "s", kOptional);
  v.number("battery_v", c.battery_v, between(0, 5), "V", kOptional);
}

template <class V>
void visit(V& v, Scenario& c) {
  v.text("name", c.name, kRequired);
  v.section("quad", c.quad, kRequired);
  v.section("hoop", c.hoop, kRequired);
  v.section("task", c.task, kRequired);
  v.section("mocap", c.mocap, kRequired);
  v.section("radio", c.radio, kRequired);
  v.section("vehicle", c.vehicle, kOptional);
  v.section("fault", c.fault, kOptional);
}

}  // namespace hoop::sim

namespace hoop::config {

namespace {

void error_at_key(const std::string& file, const std::map<std::string, Place>& places,
                  const std::string& key, std::string message, ConfigErrors& errors) {
  const auto it = places.find(key);
  const Place where = it == places.end() ? Place{1, 1} : it->second;
  errors.push_back(ConfigError{file, where.line, where.column, key, std::move(message)});
}

// Only when both values were read: a rejected one stands in as a default.
void check_heights(const sim::Scenario& s, const std::string& file,
                   const std::map<std::string, Place>& places, ConfigErrors& errors) {
  if (s.task.start_threshold >= s.task.passage_height) {
    error_at_key(file, places, "task.start_threshold",
                 "start_threshold " + format_number(s.task.start_threshold) +
                     " m must be below passage_height " + format_number(s.task.passage_height) +
                     " m",
                 errors);
  }
}

void check_release(const sim::Scenario& s, const std::string& file,
                   const std::map<std::string, Place>& places, ConfigErrors& errors) {
  if (!firmware::parse_release(s.vehicle.firmware)) {
    error_at_key(
        file, places, "vehicle.firmware",
        "expected a firmware release YYYY.MM (such as 2026.08), found '" + s.vehicle.firmware + "'",
        errors);
  }
}

}  // namespace

ScenarioResult load_scenario_text(std::string_view yaml, const std::string& name) {
  sim::Scenario scenario;
  ConfigErrors errors =
      read_document(yaml, name, "the scenario's sections", scenario,
                    [&](const sim::Scenario& s, const std::map<std::string, Place>& places,
                        const std::vector<std::string>&, ConfigErrors& out) {
                      if (out.empty()) check_heights(s, name, places, out);
                      check_release(s, name, places, out);
                    });
  if (!errors.empty()) return errors;
  return scenario;
}

ScenarioResult load_scenario_file(const std::string& path) {
  return load_file<ScenarioResult>(path, load_scenario_text);
}

namespace {

// One step of a key path: a mapping's key, and an index when the step names a list's item.
struct Step {
  std::string key;
  std::optional<std::size_t> index;
};

std::optional<std::vector<Step>> parse_key_path(std::string_view path) {
  std::vector<Step> steps;
  for (std::string_view rest = path;;) {
    const std::size_t dot = rest.find('.');
    std::string_view part = rest.substr(0, dot);
    Step step;
    if (const std::size_t open = part.find('['); open != std::string_view::npos) {
      const std::string_view digits = part.substr(open + 1, part.size() - open - 2);
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (part.back() != ']' || digits.empty() || ec != std::errc() ||
          end != digits.data() + digits.size()) {
        return std::nullopt;
      }
      step.index = index;
      part = part.substr(0, open);
    }
    if (part.empty()) return std::nullopt;
    step.key = std::string(part);
    steps.push_back(std::move(step));
    if (dot == std::string_view::npos) return steps;
    rest.remove_prefix(dot + 1);
  }
}

}  // namespace

ScenarioResult load_scenario_text_with(std::string_view yaml, const std::string& name,
                                       std::string_view key, double value) {
  const std::string what = name + " with " + std::string(key) + "=" + format_number(value);
  auto refuse = [&](const std::string& message) {
    return ScenarioResult(ConfigErrors{ConfigError{name, 0, 0, std::string(key), message}});
  };
  const auto steps = parse_key_path(key);
  if (!steps) {
    return refuse("'" + std::string(key) +
                  "' is not a key path (keys joined by '.', a list item as key[N])");
  }
  const auto document = parse_one_document(yaml, name);
  // A broken file, or one that is not a mapping: the loader's own message for it.
  if (!document || !document->IsMap()) return load_scenario_text(yaml, name);
  YAML::Node root = *document;
  YAML::Node at = root;  // reset(), not assignment: a yaml-cpp node assigned copies the value
  for (const Step& step : *steps) {
    if (at.IsDefined() && !at.IsNull() && !at.IsMap()) {
      return refuse("cannot set '" + step.key + "' inside a value that is not a section");
    }
    at.reset(at[step.key]);
    if (step.index) {
      if (!at.IsSequence() || *step.index >= at.size()) {
        return refuse("'" + step.key + "' has no item [" + std::to_string(*step.index) + "]");
      }
      at.reset(at[*step.index]);
    }
  }
  at = format_number(value);  // the shortest text that reads back as the same double
  YAML::Emitter out;
  out << root;
  return load_scenario_text(out.c_str(), what);
}

ScenarioResult load_scenario_file_with(const std::string& path, std::string_view key,
                                       double value) {
  return load_file<ScenarioResult>(path, [&](std::string_view text, const std::string& name) {
    return load_scenario_text_with(text, name, key, value);
  });
}

}  // namespace hoop::config
