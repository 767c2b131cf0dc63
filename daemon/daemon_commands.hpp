#pragma once
// What the control socket's commands do in the daemon: `kill` goes straight to the radio
// thread and the control task (before anything queued); the other state commands go to the
// control task through its command ring and are answered with its verdict; `status`, `stats`
// and `trial` are read from the boards the real-time threads publish. Runs on the control
// socket's thread, which logs every command with its peer.

#include <optional>

#include "daemon/control/control_server.hpp"
#include "daemon/flight_runtime.hpp"
#include "daemon/log_writer.hpp"
#include "daemon/rt/realtime_scheduler.hpp"
#include "daemon/sim_world_task.hpp"
#include "daemon/status_json.hpp"

namespace hoop::daemon {

class DaemonCommands final : public control_socket::CommandHandler {
 public:
  // `world` is null unless the transports are sim://; `log` when the flight log is on.
  DaemonCommands(FlightRuntime& runtime, const rt::RealtimeScheduler& scheduler,
                 const rt::DaemonClock& clock, const SimWorldTask* world, DaemonFacts facts,
                 const LogWriter* log = nullptr);
  control_socket::Reply handle(const control_socket::Request& request,
                               const control_socket::PeerCredentials& peer) override;

 private:
  std::vector<rt::TaskStatsSummary> tasks() const;
  std::optional<SimTruth> truth() const;

  FlightRuntime& runtime_;
  const rt::RealtimeScheduler& scheduler_;
  const rt::DaemonClock& clock_;
  const SimWorldTask* world_;
  DaemonFacts facts_;
  const LogWriter* log_;
};

}  // namespace hoop::daemon
