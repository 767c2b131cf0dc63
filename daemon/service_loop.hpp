#pragma once
// hoopd in the foreground, as systemd runs it (Type=notify): start a session from the config,
// say READY=1 once it is up, ping the watchdog only while the control loop ticks, keep
// STATUS= current, and handle signals: SIGTERM/SIGINT stop (disarmed: at once; flying: land
// first, with a bounded wait, then stop the motors if it has not landed), SIGHUP reloads the
// config when disarmed and is refused while flying.

#include <string>

namespace hoop::daemon {

struct ServiceOptions {
  std::string config_path;  // "" = the embedded sim.yaml
  std::string socket;       // "" = the config's control.socket
  // s a stop signal waits for the landing before it stops the motors and exits: a bound on
  // the process's exit (a landing that never comes down is core's failsafe,
  // failsafes.landing_timeout, docs/failsafes.md), not a setting of the flight.
  double landing_timeout_s = 20.0;
};

// The process's exit code.
int run_service(const ServiceOptions& options);

}  // namespace hoop::daemon
