#include "daemon/daemon_commands.hpp"

#include <string>

#include "io/status/status_keys.hpp"

namespace hoop::daemon {

namespace {

constexpr double kAnswerTimeout = 0.25;  // s: 25 control periods

// The commands that are trial events, and what an accepted one answers.
struct StateCommand {
  control_socket::Command command;
  trial::Event event;
  const char* accepted;
};
constexpr StateCommand kStateCommands[] = {
    {control_socket::Command::kArm, trial::Event::kArm, "armed"},
    {control_socket::Command::kDisarm, trial::Event::kDisarm, "disarmed"},
    {control_socket::Command::kTakeoff, trial::Event::kTakeoff, "taking off"},
    {control_socket::Command::kTrigger, trial::Event::kTrigger, "waiting for the throw"},
    {control_socket::Command::kLand, trial::Event::kLand, "landing"},
};

const StateCommand* state_command(control_socket::Command c) {
  for (const StateCommand& s : kStateCommands) {
    if (s.command == c) return &s;
  }
  return nullptr;
}

}  // namespace

DaemonCommands::DaemonCommands(FlightRuntime& runtime, const rt::RealtimeScheduler& scheduler,
                               const rt::DaemonClock& clock, const SimWorldTask* world,
                               DaemonFacts facts, const LogWriter* log)
    : runtime_(runtime),
      scheduler_(scheduler),
      clock_(clock),
      world_(world),
      facts_(std::move(facts)),
      log_(log) {}

std::vector<rt::TaskStatsSummary> DaemonCommands::tasks() const {
  std::vector<rt::TaskStatsSummary> out;
  for (std::size_t i = 0; i < scheduler_.size(); ++i) out.push_back(scheduler_.stats(i));
  return out;
}

std::optional<SimTruth> DaemonCommands::truth() const {
  if (!world_) return std::nullopt;
  return world_->truth();
}

control_socket::Reply DaemonCommands::handle(const control_socket::Request& request,
                                             const control_socket::PeerCredentials&) {
  using control_socket::Command;
  const Command command = request.command;
  control_socket::Reply reply;
  if (command == Command::kKill) {
    runtime_.kill();
    reply.ok = true;
    reply.state = std::string(trial::to_string(trial::State::kEmergency));
    reply.message = "motors stopped";
    return reply;
  }
  if (const StateCommand* sc = state_command(command)) {
    const CommandAck ack = runtime_.command(sc->event, kAnswerTimeout, request.dry);
    reply.ok = ack.ok;
    reply.state = std::string(trial::to_string(ack.state));
    if (ack.ok) {
      reply.message =
          request.dry ? "dry run: holding the hover, waiting for the throw" : sc->accepted;
    } else {
      // As the state machine words it: "trigger is refused in TakingOff: it is accepted ...".
      reply.error = std::string(control_socket::to_string(command)) + " is refused in " +
                    reply.state + ": " + std::string(ack.reason);
    }
    return reply;
  }
  const ControlSnapshot snap = runtime_.snapshot();
  reply.state = std::string(trial::to_string(snap.state));
  switch (command) {
    case Command::kStatus:
      reply.ok = true;
      reply.data =
          status_json(facts_, clock_.now(), snap, runtime_.link_status(), runtime_.frame_to_link(),
                      runtime_.kill_to_stop_ms(), tasks(), truth());
      if (log_) reply.data[std::string(status::status_key("log"))] = log_json(log_->status());
      break;
    case Command::kStats: {
      reply.ok = true;
      io::Json data = io::Json::object();
      data[std::string(status::status_key("tasks"))] = tasks_json(tasks());
      reply.data = std::move(data);
      break;
    }
    case Command::kTrial:
      if (snap.last_trial.number == 0) {
        reply.error = "no trial has been flown yet";
      } else {
        reply.ok = true;
        reply.data = trial_json(snap.last_trial, truth());
      }
      break;
    default:
      reply.error = "unhandled command";
  }
  return reply;
}

}  // namespace hoop::daemon
