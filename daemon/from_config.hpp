#pragma once
// The config's values for the daemon's own settings: the runtime's limits and the virtual-time
// trial's options. The core's settings come from config/planner_settings.hpp; these are the
// daemon layer's, which config/ (below the daemon) cannot name. hoopd (daemon/session.cpp)
// and hoopsim trials both map through here, so a virtual trial flies what the daemon would
// with the same config, and the schema stays the one declaration of each default.

#include "config/schema.hpp"
#include "daemon/flight_runtime.hpp"
#include "daemon/pose_stream.hpp"
#include "daemon/virtual_trial.hpp"

namespace hoop::daemon {

// transports.pose_rate_hz and transports.stream_pose.
PoseStreamSettings pose_stream_settings(const config::Config& config);
// failsafes.mocap_stale (a body is tracked while younger), trial.hoop_radius,
// trial.hoop_tube_radius, vehicle.radius,
// scheduler.tick_on_mocap, the pose stream, and a telemetry row every round(control rate /
// logging.telemetry_rate_hz) ticks (none without logging.directory or with a rate of 0).
RuntimeLimits runtime_limits(const config::Config& config);
// planner.compute_delay (`measured`: each solve's own time instead), the pose stream and
// failsafes.link_loss; the clock, recording and dry run are the caller's.
TrialOptions trial_options(const config::Config& config, bool measured_delay = false);

}  // namespace hoop::daemon
