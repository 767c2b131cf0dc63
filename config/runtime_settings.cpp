#include "config/runtime_settings.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::config {

flight::PoseStreamSettings pose_stream_settings(const Config& c) {
  flight::PoseStreamSettings p;
  p.rate_hz = c.transports.pose_rate_hz;
  p.max_age = c.transports.pose_max_age;
  p.enabled = c.transports.stream_pose;
  return p;
}

RuntimeLimits runtime_limits(const Config& c) {
  RuntimeLimits limits;
  limits.tick_on_mocap = c.scheduler.tick_on_mocap;
  limits.pose_stream = pose_stream_settings(c);
  const double log_rate = c.logging.telemetry_rate_hz;
  limits.telemetry_every =
      c.logging.directory.empty() || log_rate <= 0.0
          ? 0
          : std::max(1, static_cast<int>(std::lround(c.scheduler.control_rate_hz / log_rate)));
  return limits;
}

scoring::TrialFollowerSettings trial_scoring(const Config& c) {
  scoring::TrialFollowerSettings s;
  s.hoop_radius = c.trial.hoop_radius;
  s.tube_radius = c.trial.hoop_tube_radius;
  s.quad_radius = c.vehicle.radius;
  s.gravity = c.vehicle.model.gravity;
  s.passage_height = c.trial.passage_height;
  return s;
}

TrialSettings trial_settings(const Config& c, bool measured_delay) {
  TrialSettings o;
  o.compute_delay = {c.planner.compute_delay, measured_delay};
  o.pose_stream = pose_stream_settings(c);
  o.link_loss = c.failsafes.link_loss;
  o.throw_delay = c.sim.throw_delay;
  return o;
}

uri::LinkOptions link_options(const Config& c) {
  uri::LinkOptions o;
  o.link_loss = c.failsafes.link_loss;
  o.trigger_param = c.transports.trigger_param;
  o.select_kalman = c.transports.stream_pose;
  return o;
}

uri::MocapBodies mocap_bodies(const Config& c) {
  return {c.transports.quad_body, c.transports.hoop_body};
}

ControlSocketSettings control_socket_settings(const Config& c, const std::string& socket) {
  ControlSocketSettings s;
  s.path = socket.empty() ? c.control.socket : socket;
  s.group = c.control.group;
  s.max_clients = c.control.max_clients;
  return s;
}

}  // namespace hoop::config
