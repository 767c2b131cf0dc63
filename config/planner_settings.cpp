#include "config/planner_settings.hpp"

#include <cmath>

#include "core/firmware/thrust_map.hpp"
#include "core/model/quad_model.hpp"

namespace hoop::config {

int PlannerConfig::knots() const {
  return static_cast<int>(std::lround(horizon / step));
}

slq::StateWeights state_weights(const StateWeights& w) {
  slq::StateWeights out;
  out.segment<3>(model::kPos) = w.position;
  out.segment<3>(model::kEuler) = w.attitude;
  out.segment<3>(model::kVel) = w.velocity;
  out.segment<3>(model::kEulerRate) = w.rates;
  return out;
}

slq::InputWeights input_weights(const InputWeights& w) {
  slq::InputWeights out;
  out << w.thrust, w.torque;
  return out;
}

slq::SlqSettings slq_settings(const PlannerConfig& p) {
  slq::SlqSettings s;
  s.knots = p.knots();
  s.dt = p.step;
  s.max_iterations = p.iterations;
  s.tolerance = p.tolerance;
  s.integrator = p.integrator;
  s.weights.q = state_weights(p.weights.q);
  s.weights.r = input_weights(p.weights.r);
  s.weights.h = state_weights(p.weights.h);
  s.weights.w_p = state_weights(p.weights.w_p);
  s.weights.rho = p.rho;
  s.solver = p.solver;
  return s;
}

flight::PipelineSettings pipeline_settings(const Config& c) {
  flight::PipelineSettings s;
  s.vehicle = c.vehicle.model;
  s.thrust_map = firmware::ThrustMap(c.vehicle.power_path, c.vehicle.rotor.thrust_coefficients);
  s.planner = slq_settings(c.planner);
  s.replan_period = c.planner.replan_period;
  s.hoop_velocity_match = c.planner.hoop_velocity_match;
  s.pass_speed = c.planner.pass_speed;
  s.pass_speed_share = c.planner.pass_speed_share;
  s.pass_speed_max = c.planner.pass_speed_max;
  s.reach_delay = c.planner.reach_delay;
  s.commit_after_replans = c.planner.commit.after_replans;
  s.commit_window = c.planner.commit.window;
  s.crossing = c.planner.crossing;
  s.tracking = c.tracking;
  s.observer_cutoff_hz = c.estimation.cutoff_hz;
  s.observer_max_gap = c.estimation.max_gap;
  s.horizontal_velocity_factor = c.estimation.horizontal_velocity_factor;
  s.learn_thrust_scale = c.estimation.learn_thrust_scale;
  s.start_threshold = c.trial.start_threshold;
  s.passage_height = c.trial.passage_height;
  s.throw_timeout = c.trial.throw_timeout;
  s.start = c.trial.start;
  s.goal = c.trial.goal;
  s.geofence_min = c.trial.geofence.min;
  s.geofence_max = c.trial.geofence.max;
  s.mocap_stale = c.failsafes.mocap_stale;
  s.battery_arm_min = c.failsafes.battery.arm_min;
  s.battery_land = c.failsafes.battery.land;
  s.takeoff_timeout = c.failsafes.takeoff_timeout;
  s.landing_timeout = c.failsafes.landing_timeout;
  s.startup_hold = c.failsafes.startup_hold;
  s.failsafe = c.failsafes.action;
  s.control_period = 1.0 / c.scheduler.control_rate_hz;
  return s;
}

sim::RotorParams rotor_params(const VehicleConfig& v) {
  sim::RotorParams r;
  r.yaw_torque_per_thrust = v.rotor.yaw_torque_per_thrust;
  r.time_constant = v.rotor.time_constant;
  r.arm_length = v.rotor.arm_length;
  return r;
}

}  // namespace hoop::config
