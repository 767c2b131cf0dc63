#pragma once
// The config's values for the daemon's own settings: the runtime's limits, the external-pose
// stream, a virtual-time trial's options, the control socket's and the transports' options. The
// core's settings are mapped in config/planner_settings.hpp; these are the threads' and the trial
// runner's, declared here beside their mapping so that every config-to-runtime mapping lives in
// config/. hoopd (daemon/session.cpp) and hoopsim trials both map through here, so a virtual trial
// flies what the daemon would with the same config, and the schema stays the one declaration of
// each default: the structs below carry none of their own.

#include <cmath>
#include <string>

#include "config/schema.hpp"
#include "core/flight/pose_stream.hpp"
#include "core/scoring/trial_follower.hpp"
#include "core/uri/transport_options.hpp"

namespace hoop::config {

// Unset, a number is NaN and the runtime refuses to be built on it; a count or a flag reads 0
// or false (no rows, the timer's ticks only), which is no claim about the config's default.
struct RuntimeLimits {
  int telemetry_every = 0;  // control ticks per telemetry row; 0 = none (logging.*)
  // Tick on every mocap frame (the control period is then the longest wait), or only on the
  // control period's timer (scheduler.tick_on_mocap).
  bool tick_on_mocap = false;
  // The quad's mocap pose streamed to the vehicle's estimator (transports.pose_rate_hz).
  flight::PoseStreamSettings pose_stream{};
};

// How long a solve takes in virtual time: a configured figure, or the solve's own measured
// time (which needs the replanner's clock, and makes runs depend on the machine).
struct ComputeDelay {
  double seconds = NAN;  // planner.compute_delay
  bool measured = false;
};

// What a virtual-time trial takes from the config; run_trial refuses it unset.
struct TrialSettings {
  ComputeDelay compute_delay;
  // The quad's mocap poses streamed to the vehicle's estimator, by the daemon's rule
  // (core/flight/pose_stream.hpp; transports.pose_rate_hz).
  flight::PoseStreamSettings pose_stream{};
  // s of silence after which the daemon's link reports itself down (failsafes.link_loss): when
  // a scenario's injected link loss reaches the link-lost failsafe.
  double link_loss = NAN;
  // s from the accepted trigger to the throw (sim.throw_delay), as under sim:// and serve.
  double throw_delay = NAN;
};

// The control socket's options that are the config's: none of their own (an empty path and a
// most of 0 are refused when the socket opens; an empty group is the daemon's own primary one).
struct ControlSocketSettings {
  std::string path;     // control.socket, or hoopd --socket
  std::string group;    // control.group: may connect, with root and the daemon's own user
  int max_clients = 0;  // control.max_clients
};

// transports.pose_rate_hz, transports.pose_max_age and transports.stream_pose.
flight::PoseStreamSettings pose_stream_settings(const Config& config);
// scheduler.tick_on_mocap, the pose stream, and a telemetry row every round(control rate /
// logging.telemetry_rate_hz) ticks (none without logging.directory or with a rate of 0).
RuntimeLimits runtime_limits(const Config& config);
// What a real trial is scored by from mocap: trial.hoop_radius, trial.hoop_tube_radius,
// vehicle.radius, vehicle.gravity and trial.passage_height.
scoring::TrialFollowerSettings trial_scoring(const Config& config);
// What the link is opened with: failsafes.link_loss, transports.trigger_param, and the Kalman
// filter selected at connect when transports.stream_pose is on.
uri::LinkOptions link_options(const Config& config);
// transports.quad_body and transports.hoop_body.
uri::MocapBodies mocap_bodies(const Config& config);
// control.*, with `socket` for control.socket when it is not empty (hoopd --socket).
ControlSocketSettings control_socket_settings(const Config& config, const std::string& socket = "");
// planner.compute_delay (`measured`: each solve's own time instead), the pose stream,
// failsafes.link_loss and sim.throw_delay.
TrialSettings trial_settings(const Config& config, bool measured_delay = false);

}  // namespace hoop::config
