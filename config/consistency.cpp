#include "config/consistency.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "config/text_util.hpp"
#include "core/firmware/external_pose.hpp"
#include "core/firmware/release.hpp"
#include "core/firmware/thrust_map.hpp"

namespace hoop::config {

namespace {

class Reporter {
 public:
  Reporter(const std::string& file, const std::map<std::string, Place>& places,
           const std::vector<std::string>& rejected, ConfigErrors& errors)
      : file_(file), places_(places), errors_(errors), rejected_(rejected) {}

  // True when `path`, a key under it, or a section above it was rejected while reading (a
  // section's missing key is reported at the section).
  bool rejected(const std::string& path) const {
    auto within = [](const std::string& inner, const std::string& outer) {
      return inner.rfind(outer, 0) == 0 &&
             (inner.size() == outer.size() || inner[outer.size()] == '.' ||
              inner[outer.size()] == '[');
    };
    for (const std::string& r : rejected_) {
      if (within(r, path) || within(path, r)) return true;
    }
    return false;
  }

  // `paths` are the keys involved, most to blame first. The error names the first of them that
  // the file contains (a default is nobody's doing), or else the first, placed at the nearest
  // section the file has.
  void operator()(std::initializer_list<std::string> paths, const std::string& message) {
    for (const std::string& p : paths) {
      if (rejected(p)) return;
    }
    for (const std::string& p : paths) {
      if (auto it = places_.find(p); it != places_.end()) {
        add(it->second, p, message);
        return;
      }
    }
    const std::string& blamed = *paths.begin();
    for (std::string p = blamed; !p.empty();) {
      const auto dot = p.rfind('.');
      p = dot == std::string::npos ? std::string() : p.substr(0, dot);
      if (auto it = places_.find(p); it != places_.end()) {
        add(it->second, blamed, message);
        return;
      }
    }
    add(Place{1, 1}, blamed, message);
  }

 private:
  void add(Place where, const std::string& path, const std::string& message) {
    errors_.push_back(ConfigError{file_, where.line, where.column, path, message});
  }

  const std::string& file_;
  const std::map<std::string, Place>& places_;
  ConfigErrors& errors_;
  const std::vector<std::string>& rejected_;
};

std::string vec(const Vec3& v) {
  return "[" + format_number(v[0]) + ", " + format_number(v[1]) + ", " + format_number(v[2]) + "]";
}

bool inside(const Vec3& p, const Geofence& g) {
  return (p.array() >= g.min.array()).all() && (p.array() <= g.max.array()).all();
}

void check_vehicle(const VehicleConfig& v, Reporter& report) {
  // The model's invariants tie all of its fields together.
  if (report.rejected("vehicle")) return;
  for (const model::ParamProblem& problem : model::validate(v.model)) {
    report({"vehicle." + problem.field, "vehicle.mass"}, problem.message);
  }
  const double physical_max =
      firmware::ThrustMap(v.power_path, v.rotor.thrust_coefficients).collective_max();
  const std::string path(firmware::power_path_name(v.power_path));
  if (v.model.thrust_max > physical_max) {
    report({"vehicle.thrust_max", "vehicle.power_path"},
           "thrust_max " + format_number(v.model.thrust_max) +
               " N is more than the rotors give at the legacy setpoint's cap of 60000 (" +
               format_number(std::round(physical_max * 1e4) / 1e4) + " N on power path " + path +
               ")");
  }
}

void check_planner(const PlannerConfig& p, Reporter& report) {
  const double ratio = p.horizon / p.step;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
    report({"planner.horizon", "planner.step"}, "horizon " + format_number(p.horizon) +
                                                    " s is not a whole number of steps of " +
                                                    format_number(p.step) + " s");
  } else if (p.knots() < 10 || p.knots() > 1000) {
    report({"planner.horizon", "planner.step"},
           "horizon / step gives " + std::to_string(p.knots()) + " knots; expected 10..1000");
  }
  if (p.replan_period >= p.horizon) {
    report({"planner.replan_period", "planner.horizon"},
           "replan_period " + format_number(p.replan_period) +
               " s must be shorter than the horizon " + format_number(p.horizon) + " s");
  }
  if (p.replan_period < p.step) {
    report({"planner.replan_period", "planner.step"},
           "replan_period " + format_number(p.replan_period) + " s is shorter than one step (" +
               format_number(p.step) + " s)");
  }
  if (p.commit.window >= p.horizon) {
    report({"planner.commit.window", "planner.horizon"},
           "commit window " + format_number(p.commit.window) +
               " s must be shorter than the horizon " + format_number(p.horizon) + " s");
  }
  if (p.pass_speed_max < p.pass_speed) {
    report({"planner.pass_speed_max", "planner.pass_speed"},
           "pass_speed_max " + format_number(p.pass_speed_max) + " m/s is below pass_speed " +
               format_number(p.pass_speed) + " m/s");
  }
  if (p.solver.regularization_max < p.solver.regularization_min) {
    report({"planner.solver.regularization_max", "planner.solver.regularization_min"},
           "regularization_max " + format_number(p.solver.regularization_max) +
               " is below regularization_min " + format_number(p.solver.regularization_min));
  }
}

void check_trial(const TrialConfig& t, Reporter& report) {
  if (t.start_threshold >= t.passage_height) {
    report({"trial.start_threshold", "trial.passage_height"},
           "start_threshold " + format_number(t.start_threshold) +
               " m must be below passage_height " + format_number(t.passage_height) +
               " m: the hoop rises past the threshold before it comes down through the passage");
  }
  const Geofence& g = t.geofence;
  static const char* kAxis[] = {"x", "y", "z"};
  bool fence_ok = true;
  for (int i = 0; i < 3; ++i) {
    if (g.min[i] >= g.max[i]) {
      report({"trial.geofence.max", "trial.geofence.min"},
             std::string("geofence max.") + kAxis[i] + " = " + format_number(g.max[i]) +
                 " must be above min." + kAxis[i] + " = " + format_number(g.min[i]));
      fence_ok = false;
    }
  }
  if (!fence_ok || report.rejected("trial.geofence")) return;
  if (!inside(t.start, g)) {
    report(
        {"trial.start", "trial.geofence.min", "trial.geofence.max"},
        "start " + vec(t.start) + " is outside the geofence " + vec(g.min) + " .. " + vec(g.max));
  }
  if (!inside(t.goal, g)) {
    report({"trial.goal"},
           "goal " + vec(t.goal) + " is outside the geofence " + vec(g.min) + " .. " + vec(g.max));
  }
  if (t.passage_height <= g.min[2] || t.passage_height >= g.max[2]) {
    report({"trial.passage_height", "trial.geofence.max"},
           "passage_height " + format_number(t.passage_height) +
               " m is outside the geofence's height range " + format_number(g.min[2]) + " .. " +
               format_number(g.max[2]) + " m");
  }
}

}  // namespace

using firmware::kMinPoseRateHz;

void check_consistency(const Config& c, const std::string& file,
                       const std::map<std::string, Place>& places,
                       const std::vector<std::string>& rejected, ConfigErrors& errors) {
  Reporter report(file, places, rejected, errors);
  check_vehicle(c.vehicle, report);
  check_planner(c.planner, report);
  check_trial(c.trial, report);
  // The quad's centre passes clean inside hoop_radius − tube − quad radius: none is left.
  if (c.trial.hoop_tube_radius + c.vehicle.radius >= c.trial.hoop_radius) {
    report({"trial.hoop_tube_radius", "vehicle.radius", "trial.hoop_radius"},
           "hoop_tube_radius " + format_number(c.trial.hoop_tube_radius) +
               " m and vehicle.radius " + format_number(c.vehicle.radius) +
               " m leave no clean passage inside hoop_radius " +
               format_number(c.trial.hoop_radius) + " m");
  }
  if (c.transports.quad_body == c.transports.hoop_body) {
    report({"transports.hoop_body", "transports.quad_body"},
           "quad_body and hoop_body are both '" + c.transports.quad_body +
               "': they must name two different rigid bodies");
  }
  if (const std::string& p = c.transports.trigger_param; !p.empty()) {
    const auto dot = p.find('.');
    // A CRTP param set by name, [0][group\0][name\0][type][u8], must fit 30 payload bytes.
    if (dot == std::string::npos || dot == 0 || dot + 1 == p.size() ||
        p.find('.', dot + 1) != std::string::npos || p.size() + 4 > 30) {
      report({"transports.trigger_param"},
             "trigger_param must be \"group.name\" (one dot, at most 26 characters), found '" + p +
                 "'");
    }
  }
  // The estimator is tuned for mocap at 50 Hz and more; slower, it drifts between poses.
  if (const double r = c.transports.pose_rate_hz; r > 0.0 && r < kMinPoseRateHz) {
    report({"transports.pose_rate_hz"},
           "pose_rate_hz " + format_number(r) + " Hz is below " + format_number(kMinPoseRateHz) +
               " Hz: the external pose is streamed at 50 Hz or more, or 0 for every mocap frame");
  }
  if (c.failsafes.battery.land >= c.failsafes.battery.arm_min) {
    report({"failsafes.battery.land", "failsafes.battery.arm_min"},
           "battery land limit " + format_number(c.failsafes.battery.land) +
               " V must be below the arming limit " + format_number(c.failsafes.battery.arm_min) +
               " V");
  }
  // sockaddr_un holds 108 bytes including the terminating zero.
  if (c.control.socket.empty() || c.control.socket.size() > 107) {
    report({"control.socket"}, "socket path must be 1..107 bytes (a Unix socket's limit), found " +
                                   std::to_string(c.control.socket.size()) + " bytes");
  }
}

}  // namespace hoop::config
