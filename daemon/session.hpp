#pragma once
// One run of the daemon with one config: the real-time set-up, the transports (and, with
// sim://, the simulated world), the flight runtime on the real-time scheduler, the ingest
// thread, and the control socket with its thread. A reload (SIGHUP) ends the session and
// starts a new one from the new config; destruction stops every thread.

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "config/schema.hpp"
#include "core/sim/scenario.hpp"
#include "core/util/result.hpp"
#include "daemon/control/control_server.hpp"
#include "daemon/daemon_commands.hpp"
#include "daemon/dds_telemetry.hpp"
#include "daemon/flight_runtime.hpp"
#include "daemon/log_writer.hpp"
#include "daemon/rt/clock.hpp"
#include "daemon/rt/realtime_scheduler.hpp"
#include "daemon/rt/rt_setup.hpp"
#include "daemon/sim_world_task.hpp"

namespace hoop::daemon {

struct SessionOptions {
  std::string config_name;  // for status and logs
  std::string socket;       // hoopd --socket: the control socket's path; "" = control.socket
  TrialRecord last_trial;   // the previous session's, shown until the next trial (SIGHUP)
};

class Session {
 public:
  // Everything up and running, or an Error saying what could not be started.
  static Result<std::unique_ptr<Session>> start(const config::Config& config,
                                                const SessionOptions& options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  FlightRuntime& runtime() { return *runtime_; }
  const rt::DaemonClock& clock() const { return clock_; }
  trial::State state() const { return runtime_->snapshot().state; }

 private:
  Session(const config::Config& config, const SessionOptions& options);
  Result<bool> open(const std::string& socket);
  void shut_down();

  config::Config config_;
  SessionOptions options_;
  rt::DaemonClock clock_;
  rt::RtReport rt_;
  sim::Scenario scenario_;
  std::unique_ptr<SimWorldTask> world_;
  std::unique_ptr<io::MocapSource> mocap_;
  std::unique_ptr<io::VehicleLink> link_;
  std::unique_ptr<TrialHooks> hooks_;
  std::unique_ptr<flight::FlightSoftware> flight_;  // run by runtime_'s tasks
  std::unique_ptr<FlightRuntime> runtime_;
  std::unique_ptr<rt::RealtimeScheduler> scheduler_;
  std::unique_ptr<DaemonCommands> commands_;
  std::unique_ptr<control_socket::ControlServer> server_;
  std::unique_ptr<LogWriter> log_writer_;
  std::unique_ptr<DdsTelemetry> telemetry_;
  std::atomic<bool> stop_{false};
  std::thread ingest_, control_socket_, log_thread_, telemetry_thread_;
};

}  // namespace hoop::daemon
