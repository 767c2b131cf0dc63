#pragma once
// `hoopsim serve`: the simulated world in real time as a process of its own, over the real
// protocols - NatNet 4.1 frames of the quad and the hoop, and a Crazyflie on a CRTP UDP port -
// so that hoopd flies against it with natnet:// and udp:// transports (config/hoopsim.yaml);
// with --dds-poses the same frames also go out on DDS as motion_capture_tracking's /poses.
// Output: one line per event on stdout (listening, client connected, throw at, result);
// errors on stderr.

#include <cstdint>
#include <optional>
#include <string>

namespace hoop::tools {

struct ServeOptions {
  std::string scenario;  // "" = the config's sim.scenario, or the built-in scenarios/paper.yaml
  std::string config;    // "" = the built-in config/sim.yaml
  std::string natnet = "127.0.0.1:1510";
  std::string crtp = "udp://127.0.0.1:19850";
  std::optional<std::uint64_t> seed;  // default: the config's sim.seed
  std::optional<double> throw_delay;  // default: the config's sim.throw_delay
  double throw_after = -1.0;          // < 0: no timer
  double duration = 0.0;              // s; 0 = until SIGINT or SIGTERM
  bool exit_after_trial = false;      // exit 1 s after the result line
  // The mocap frames also on DDS on this topic (dds_pose_publisher.hpp); none: no DDS at all.
  std::optional<std::string> dds_poses;
  int dds_domain = 0;
  std::string truth;  // the world's truth as CSV to this file (truth_log.hpp); "": none
};

// Runs until SIGINT/SIGTERM (0), --duration (0), or 1 s after the result with
// exit_after_trial (0); a set-up error (bad config or scenario, a port in use, a DDS topic or
// domain that cannot be opened) is reported on stderr and returns 2.
int run_serve(const ServeOptions& options);

}  // namespace hoop::tools
