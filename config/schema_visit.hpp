#pragma once
// The YAML schema, written once: every key, its range and unit, and whether it is required.
// A visitor V (the reader, the writer) provides
//   number(key, double&, Range, unit, Need)      integer(key, int&, Range, Need)
//   vec3(key, Vec3&, Range, unit, Need)          flag(key, bool&)
//   name(key, std::string&)  identifier          text(key, std::string&)  free text
//   uri(key, std::string&, UriKind, Need)        choice(key, E&, const ChoiceTable<E, N>&)
//   section(key, T&, Need)   a nested map, which calls visit(V&, T&) again.

#include <array>
#include <limits>
#include <string_view>
#include <utility>

#include "config/schema.hpp"

namespace hoop::config {

// An interval with open or closed ends, checked on every number (and element of a vec3).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  bool contains(double x) const {
    return (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max);
  }
};
inline constexpr Range positive_up_to(double max) {
  return {0.0, max, true, false};
}
inline constexpr Range between(double min, double max) {
  return {min, max, false, false};
}

enum class Need { kOptional, kRequired };
enum class UriKind { kMocap, kLink };

template <class E, std::size_t N>
using ChoiceTable = std::array<std::pair<std::string_view, E>, N>;

inline constexpr ChoiceTable<FailsafeAction, 2> kFailsafeActions{
    {{"land", FailsafeAction::kLand}, {"stop", FailsafeAction::kStop}}};
inline constexpr ChoiceTable<slq::Integrator, 2> kIntegrators{
    {{"constant_acceleration", slq::Integrator::kConstantAcceleration},
     {"rk4", slq::Integrator::kRk4}}};
inline constexpr ChoiceTable<flight::CrossingRule, 2> kCrossingRules{
    {{"reachable", flight::CrossingRule::kReachable}, {"passage", flight::CrossingRule::kPassage}}};
inline constexpr ChoiceTable<LogLevel, 5> kLogLevels{{{"trace", LogLevel::kTrace},
                                                      {"debug", LogLevel::kDebug},
                                                      {"info", LogLevel::kInfo},
                                                      {"warn", LogLevel::kWarn},
                                                      {"error", LogLevel::kError}}};

inline constexpr ChoiceTable<firmware::PowerPath, 4> kPowerPaths{
    {{"raw_duty", firmware::PowerPath::kRawDuty},
     {"battery_scaled", firmware::PowerPath::kBatteryScaled},
     {"linear_0.1125", firmware::PowerPath::kLinear1125},
     {"linear_0.120", firmware::PowerPath::kLinear120}}};

constexpr auto kRequired = Need::kRequired;
constexpr auto kOptional = Need::kOptional;

template <class V>
void visit(V& v, RotorConfig& c) {
  v.vec3("thrust_coefficients", c.thrust_coefficients, between(0.0, 1.0),
         "N per motor: a p^2 + b p + c", kOptional);
  v.number("yaw_torque_per_thrust", c.yaw_torque_per_thrust, positive_up_to(0.1), "m", kOptional);
  v.number("time_constant", c.time_constant, between(0.0, 1.0), "s", kOptional);
  v.number("arm_length", c.arm_length, positive_up_to(1.0), "m", kOptional);
}

template <class V>
void visit(V& v, VehicleConfig& c) {
  v.name("name", c.name);
  v.number("mass", c.model.mass, positive_up_to(10.0), "kg", kOptional);
  v.vec3("inertia", c.model.inertia, positive_up_to(1.0), "kg m^2", kOptional);
  v.vec3("drag", c.model.drag, between(0.0, 10.0), "N s/m", kOptional);
  v.number("gravity", c.model.gravity, between(1.0, 20.0), "m/s^2", kOptional);
  v.number("thrust_max", c.model.thrust_max, positive_up_to(100.0), "N", kOptional);
  v.number("thrust_min", c.model.thrust_min, between(0.0, 100.0), "N", kOptional);
  v.vec3("torque_max", c.model.torque_max, positive_up_to(10.0), "N m", kOptional);
  v.number("radius", c.radius, positive_up_to(1.0), "m", kOptional);
  v.choice("power_path", c.power_path, kPowerPaths);
  v.section("rotor", c.rotor, kOptional);
}

template <class V>
void visit(V& v, EstimationConfig& c) {
  v.number("cutoff_hz", c.cutoff_hz, positive_up_to(500.0), "Hz", kOptional);
  v.number("max_gap", c.max_gap, positive_up_to(2.0), "s", kOptional);
  v.number("horizontal_velocity_factor", c.horizontal_velocity_factor, between(0.0, 2.0), "",
           kOptional);
  v.flag("learn_thrust_scale", c.learn_thrust_scale);
}

template <class V>
void visit(V& v, StateWeights& c) {
  v.vec3("position", c.position, between(0.0, 1e9), "", kOptional);
  v.vec3("attitude", c.attitude, between(0.0, 1e9), "", kOptional);
  v.vec3("velocity", c.velocity, between(0.0, 1e9), "", kOptional);
  v.vec3("rates", c.rates, between(0.0, 1e9), "", kOptional);
}

template <class V>
void visit(V& v, InputWeights& c) {
  v.number("thrust", c.thrust, positive_up_to(1e12), "", kOptional);
  v.vec3("torque", c.torque, positive_up_to(1e12), "", kOptional);
}

template <class V>
void visit(V& v, PlannerWeights& c) {
  v.section("Q", c.q, kOptional);
  v.section("R", c.r, kOptional);
  v.section("H", c.h, kOptional);
  v.section("W_p", c.w_p, kOptional);
}

template <class V>
void visit(V& v, CommitRule& c) {
  v.integer("after_replans", c.after_replans, between(1, 1000), kOptional);
  v.number("window", c.window, between(0.0, 10.0), "s", kOptional);
}

template <class V>
void visit(V& v, slq::SolverKnobs& c) {
  v.number("seed_position_error_limit", c.seed_position_error_limit, between(0.01, 100.0), "m",
           kOptional);
  v.integer("line_search_steps", c.line_search_steps, between(1, 100), kOptional);
  v.number("line_search_factor", c.line_search_factor, between(0.01, 0.99), "", kOptional);
  v.number("regularization_min", c.regularization_min, between(1e-15, 1.0), "", kOptional);
  v.number("regularization_growth", c.regularization_growth, between(1.1, 1000.0), "", kOptional);
  v.number("regularization_max", c.regularization_max, between(1e-6, 1e15), "", kOptional);
}

template <class V>
void visit(V& v, PlannerConfig& c) {
  v.number("horizon", c.horizon, positive_up_to(20.0), "s", kOptional);
  v.number("step", c.step, between(0.001, 0.1), "s", kOptional);
  v.integer("iterations", c.iterations, between(1, 100), kOptional);
  v.number("tolerance", c.tolerance, between(0.0, 1.0), "", kOptional);
  v.number("replan_period", c.replan_period, positive_up_to(10.0), "s", kOptional);
  v.number("rho", c.rho, positive_up_to(1e6), "1/s^2", kOptional);
  v.number("hoop_velocity_match", c.hoop_velocity_match, between(0.0, 1.0), "", kOptional);
  v.number("pass_speed", c.pass_speed, between(0.0, 10.0), "m/s", kOptional);
  v.number("pass_speed_share", c.pass_speed_share, between(0.0, 1.5), "", kOptional);
  v.number("pass_speed_max", c.pass_speed_max, between(0.0, 10.0), "m/s", kOptional);
  v.number("compute_delay", c.compute_delay, between(0.0, 1.0), "s", kOptional);
  v.number("reach_delay", c.reach_delay, between(0.0, 0.5), "s", kOptional);
  v.choice("integrator", c.integrator, kIntegrators);
  v.choice("crossing", c.crossing, kCrossingRules);
  v.section("weights", c.weights, kOptional);
  v.section("commit", c.commit, kOptional);
  v.section("solver", c.solver, kOptional);
}

template <class V>
void visit(V& v, AltitudeGains& c) {
  v.number("kp", c.kp, between(0.0, 100.0), "N/m", kOptional);
  v.number("ki", c.ki, between(0.0, 100.0), "N/(m s)", kOptional);
  v.number("kd", c.kd, between(0.0, 100.0), "N s/m", kOptional);
  v.number("i_limit", c.i_limit, between(0.0, 10.0), "N", kOptional);
}

template <class V>
void visit(V& v, LateralGains& c) {
  v.number("kp", c.kp, between(0.0, 100.0), "rad/m", kOptional);
  v.number("kd", c.kd, between(0.0, 100.0), "rad s/m", kOptional);
}

template <class V>
void visit(V& v, TrackingConfig& c) {
  v.section("altitude", c.altitude, kOptional);
  v.section("lateral", c.lateral, kOptional);
  v.number("yaw_kp", c.yaw_kp, between(0.0, 100.0), "1/s", kOptional);
  v.number("lookahead", c.lookahead, between(0.0, 1.0), "s", kOptional);
  v.number("feedforward_lookahead", c.feedforward_lookahead, between(0.0, 1.0), "s", kOptional);
  v.number("max_tilt_deg", c.max_tilt_deg, positive_up_to(60.0), "deg", kOptional);
}

template <class V>
void visit(V& v, Geofence& c) {
  v.vec3("min", c.min, between(-1000.0, 1000.0), "m", kRequired);
  v.vec3("max", c.max, between(-1000.0, 1000.0), "m", kRequired);
}

template <class V>
void visit(V& v, TrialConfig& c) {
  v.number("hoop_radius", c.hoop_radius, positive_up_to(5.0), "m", kOptional);
  v.number("hoop_tube_radius", c.hoop_tube_radius, positive_up_to(0.2), "m", kOptional);
  v.number("start_threshold", c.start_threshold, between(0.0, 20.0), "m", kOptional);
  v.number("passage_height", c.passage_height, positive_up_to(20.0), "m", kOptional);
  v.number("throw_timeout", c.throw_timeout, positive_up_to(3600.0), "s", kOptional);
  v.vec3("start", c.start, between(-1000.0, 1000.0), "m", kRequired);
  v.vec3("goal", c.goal, between(-1000.0, 1000.0), "m", kRequired);
  v.section("geofence", c.geofence, kRequired);
}

template <class V>
void visit(V& v, TransportConfig& c) {
  v.uri("mocap", c.mocap, UriKind::kMocap, kRequired);
  v.uri("link", c.link, UriKind::kLink, kRequired);
  v.name("quad_body", c.quad_body);
  v.name("hoop_body", c.hoop_body);
  v.text("trigger_param", c.trigger_param);
  // 0 or 50..1000: the gap below 50 is check_consistency's (a range has one interval).
  v.number("pose_rate_hz", c.pose_rate_hz, between(0.0, 1000.0), "Hz", kOptional);
  v.number("pose_max_age", c.pose_max_age, positive_up_to(1.0), "s", kOptional);
  v.flag("stream_pose", c.stream_pose);
}

template <class V>
void visit(V& v, BatteryLimits& c) {
  v.number("arm_min", c.arm_min, between(0.0, 5.0), "V", kOptional);
  v.number("land", c.land, between(0.0, 5.0), "V", kOptional);
}

template <class V>
void visit(V& v, FailsafeConfig& c) {
  v.number("mocap_stale", c.mocap_stale, positive_up_to(2.0), "s", kOptional);
  v.number("link_loss", c.link_loss, positive_up_to(2.0), "s", kOptional);
  v.number("takeoff_timeout", c.takeoff_timeout, between(4.0, 120.0), "s", kOptional);
  v.number("landing_timeout", c.landing_timeout, between(1.0, 60.0), "s", kOptional);
  // At most 0.35 s: with the unit's 100 ms restart it stays inside the 500 ms level-out.
  v.number("startup_hold", c.startup_hold, between(0.05, 0.35), "s", kOptional);
  v.section("battery", c.battery, kOptional);
  v.choice("action", c.action, kFailsafeActions);
}

template <class V>
void visit(V& v, TaskSchedule& c) {
  v.integer("priority", c.priority, between(0, 99), kOptional);
  v.integer("cpu", c.cpu, between(-1, 1023), kOptional);
}

template <class V>
void visit(V& v, SchedulerConfig& c) {
  v.number("control_rate_hz", c.control_rate_hz, between(10.0, 1000.0), "Hz", kOptional);
  v.flag("tick_on_mocap", c.tick_on_mocap);
  v.flag("require_realtime", c.require_realtime);
  v.flag("lock_memory", c.lock_memory);
  v.section("ingest", c.ingest, kOptional);
  v.section("planner", c.planner, kOptional);
  v.section("control", c.control, kOptional);
  v.section("radio", c.radio, kOptional);
}

template <class V>
void visit(V& v, LoggingConfig& c) {
  v.choice("level", c.level, kLogLevels);
  v.text("directory", c.directory);
  v.number("telemetry_rate_hz", c.telemetry_rate_hz, between(0.0, 1000.0), "Hz", kOptional);
}

template <class V>
void visit(V& v, ControlConfig& c) {
  v.text("socket", c.socket);
  v.name("group", c.group);
  v.integer("max_clients", c.max_clients, between(1, 64), kOptional);
}

template <class V>
void visit(V& v, SimConfig& c) {
  v.text("scenario", c.scenario);
  v.integer("seed", c.seed, between(0, 2147483647), kOptional);
  v.number("throw_delay", c.throw_delay, between(0.0, 60.0), "s", kOptional);
}

template <class V>
void visit(V& v, TelemetryConfig& c) {
  v.flag("dds", c.dds);
  v.integer("domain", c.domain, between(0, 232), kOptional);
  v.number("pose_rate_hz", c.pose_rate_hz, between(1.0, 1000.0), "Hz", kOptional);
}

template <class V>
void visit(V& v, Config& c) {
  v.section("vehicle", c.vehicle, kOptional);
  v.section("estimation", c.estimation, kOptional);
  v.section("planner", c.planner, kOptional);
  v.section("tracking", c.tracking, kOptional);
  v.section("trial", c.trial, kRequired);
  v.section("transports", c.transports, kRequired);
  v.section("failsafes", c.failsafes, kOptional);
  v.section("scheduler", c.scheduler, kOptional);
  v.section("logging", c.logging, kOptional);
  v.section("control", c.control, kOptional);
  v.section("sim", c.sim, kOptional);
  v.section("telemetry", c.telemetry, kOptional);
}

}  // namespace hoop::config
