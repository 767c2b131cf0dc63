// hoopd: the flight-control daemon. With a config (or the embedded sim.yaml) it runs in the
// foreground until SIGTERM/SIGINT, as systemd runs it (systemd/hoopd.service); the control
// socket takes hoopctl's commands. --check-config and --dump-config only read configs.

#include <CLI/CLI.hpp>
#include <iostream>

#include "config/schema.hpp"
#include "daemon/config_commands.hpp"
#include "daemon/service_loop.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "hoopd: real-time flight control that flies a Crazyflie through a thrown hoop.\n"
      "Runs in the foreground (logs on stderr) until SIGTERM or SIGINT: disarmed it exits at "
      "once, flying it lands first. SIGHUP reloads the config when disarmed. Operate it with "
      "hoopctl (arm, takeoff, trigger, land, kill, status) over its control socket."};
  app.set_version_flag("--version", std::string("hoopd ") + HOOP_VERSION);

  hoop::daemon::ServiceOptions options;
  std::string check_path;
  bool dump = false;
  app.add_option("--config", options.config_path,
                 "Config file to run with (default: the built-in config/sim.yaml, which flies "
                 "the simulated world)")
      ->check(CLI::ExistingFile);
  app.add_option("--socket", options.socket,
                 "Control socket path (default: the config's control.socket, " +
                     hoop::config::ControlConfig{}.socket +
                     " in the built-in one); lets tests and a second daemon run without root")
      ->option_text("PATH");
  app.add_option("--check-config", check_path,
                 "Validate FILE and exit: a summary and exit 0, or every problem "
                 "(file:line:column: key: what was expected, what was found) and exit 2")
      ->option_text("FILE");
  app.add_flag("--dump-config", dump,
               "Print the effective config (every key, defaults filled in) of --config, or of "
               "the built-in sim.yaml, and exit");
  app.footer(
      "Exit status: 0 after a clean stop, 1 when the daemon cannot start (transports, "
      "socket, real-time rights when scheduler.require_realtime is set), 2 for an invalid "
      "config.");
  CLI11_PARSE(app, argc, argv);

  using namespace hoop::daemon;
  if (!check_path.empty()) return check_config(check_path, std::cout, std::cerr);
  if (dump) return dump_config(options.config_path, std::cout, std::cerr);
  return run_service(options);
}
