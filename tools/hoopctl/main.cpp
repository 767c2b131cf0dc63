// hoopctl: the operator's command line for a running hoopd, over its control socket
// (daemon/control/protocol.hpp). One command per run; `status --watch` keeps one connection
// and redraws the status until Ctrl-C or until the daemon goes away.

#include <unistd.h>

#include <fmt/format.h>
#include <poll.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>

#include "config/schema.hpp"
#include "daemon/control/protocol.hpp"
#include "tools/hoopctl/connection.hpp"
#include "tools/hoopctl/exit_status.hpp"
#include "tools/hoopctl/render.hpp"

namespace {

using hoop::control_socket::Command;
namespace hc = hoop::hoopctl;

struct Options {
  std::string socket = hoop::config::ControlConfig{}.socket;  // control.socket's default
  bool json = false;
  double timeout_s = 2;
  bool watch = false;
  double interval_s = 0.5;
  bool dry = false;  // trigger --dry
};

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void on_interrupt(int) {
  g_interrupted = true;
}

int fail(const hc::Failure& failure) {
  std::cerr << "hoopctl: " << failure.message << "\n";
  return failure.status;
}

// One request and its reply on `connection`; the reply's raw line goes to `raw`.
hoop::Result<hoop::control_socket::Reply, hc::Failure> exchange(hc::Connection& connection,
                                                                Command command, std::uint64_t id,
                                                                double timeout_s, std::string& raw,
                                                                bool dry = false) {
  auto line = connection.call(hoop::control_socket::encode_request({id, command, dry}), timeout_s);
  if (!line) return line.error();
  raw = *line;
  auto reply = hoop::control_socket::parse_reply(raw);
  if (!reply) return hc::Failure{hc::kProtocolError, "protocol error: " + reply.error()};
  // A null id is the daemon answering before it read the request (refused, or too many).
  if (reply->id && *reply->id != id) {
    return hc::Failure{hc::kProtocolError, "protocol error: the reply is for request " +
                                               std::to_string(*reply->id) + ", not " +
                                               std::to_string(id)};
  }
  return std::move(reply).value().reply;
}

int run_once(const Options& o, Command command) {
  auto connection = hc::Connection::open(o.socket, o.timeout_s);
  if (!connection) return fail(connection.error());
  std::string raw;
  const auto reply = exchange(connection.value(), command, 1, o.timeout_s, raw, o.dry);
  if (!reply) return fail(reply.error());
  if (o.json) {
    std::cout << raw << "\n";
  } else if (reply->ok) {
    std::cout << hc::render_answer(command, *reply);
  } else {
    std::cerr << "refused: " << reply->error << "\n";
  }
  return hc::reply_status(*reply);
}

// Sleeps for `seconds` unless Ctrl-C comes first; true when it did.
bool interrupted_during(double seconds) {
  ::poll(nullptr, 0, static_cast<int>(seconds * 1000));
  return g_interrupted;
}

int watch(const Options& o) {
  struct sigaction action {};
  action.sa_handler = on_interrupt;  // no SA_RESTART: the wait in progress must end
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  auto connection = hc::Connection::open(o.socket, o.timeout_s);
  if (!connection) return fail(connection.error());
  connection.value().set_interrupt_flag(&g_interrupted);
  const bool terminal = isatty(STDOUT_FILENO) != 0;
  for (std::uint64_t id = 1;; ++id) {
    std::string raw;
    const auto reply = exchange(connection.value(), Command::kStatus, id, o.timeout_s, raw);
    if (g_interrupted) return hc::kAccepted;
    if (!reply) return fail(reply.error());
    if (!reply->ok) {  // the daemon turned us away, and has closed the connection
      if (o.json) std::cout << raw << "\n";
      std::cerr << "refused: " << reply->error << "\n";
      return hc::reply_status(*reply);
    }
    if (o.json) {
      std::cout << raw << "\n";
    } else {
      // Home and clear, then the screen: the previous frame never shows through.
      if (terminal) std::cout << "\x1b[H\x1b[2J";
      std::cout << hc::render_answer(Command::kStatus, *reply)
                << (terminal ? fmt::format("\n(every {:g} s; Ctrl-C to stop)\n", o.interval_s)
                             : "\n");
    }
    std::cout.flush();
    if (interrupted_during(o.interval_s)) return hc::kAccepted;
  }
}

struct CommandHelp {
  Command command;
  const char* help;
};

constexpr CommandHelp kHelp[] = {
    {Command::kStatus,
     "Show the trial state, tracking, link, real-time tasks and the last trial on one screen"},
    {Command::kArm,
     "Run the preflight checks (both bodies tracked and fresh, link alive, battery above its "
     "limit) and arm; accepted only in Disarmed"},
    {Command::kDisarm, "Disarm: from Armed on the ground, or to leave Emergency after a kill"},
    {Command::kTakeoff, "Take off and hover at the trial's start point; accepted only in Armed"},
    {Command::kTrigger,
     "Wait for the throw and fly through the hoop; accepted only in Hovering. With --dry the "
     "vehicle holds its hover while the throw is tracked, predicted and replanned, and `trial` "
     "then shows how far each replan's forecast of the hoop's passage was off"},
    {Command::kLand, "Land where the vehicle is; accepted in flight, before Landing"},
    {Command::kKill,
     "Stop the motors at once, in any state (the vehicle falls); then disarm to fly again"},
    {Command::kStats, "Print the real-time tasks' timing table (run time, wake-up, interval)"},
    {Command::kTrial, "Print the last trial's outcome, crossing error and replans"},
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hoopctl: command a running hoopd through its control socket. Prints a short answer "
      "(or, with --json, the daemon's reply line as it came)."};
  app.require_subcommand(1);
  app.fallthrough();
  Options o;
  app.add_option("--socket", o.socket, "The daemon's control socket")
      ->capture_default_str()
      ->type_name("PATH")
      ->capture_default_str();
  app.add_flag("--json", o.json, "Print the raw JSON reply line instead of the human answer");
  app.add_option("--timeout", o.timeout_s, "Seconds to wait for the daemon's reply")
      ->type_name("S")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.footer(hc::exit_status_help());

  std::vector<std::pair<CLI::App*, Command>> subcommands;
  for (const auto& [command, help] : kHelp) {
    auto* sub = app.add_subcommand(std::string(hoop::control_socket::to_string(command)), help);
    subcommands.emplace_back(sub, command);
    if (command == Command::kTrigger) {
      sub->add_flag("--dry", o.dry,
                    "A dry run: hold the hover and score every replan's forecast against the "
                    "hoop's real passage");
    }
    if (command == Command::kStatus) {
      auto* watch_flag =
          sub->add_flag("--watch", o.watch,
                        "Redraw the status every --interval until Ctrl-C (exit 0) or until the "
                        "daemon goes away (exit 3)");
      sub->add_option("--interval", o.interval_s, "Seconds between redraws with --watch")
          ->type_name("S")
          ->check(CLI::Range(0.05, 3600.0))
          ->capture_default_str()
          ->needs(watch_flag);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 reads an unknown command as a missing one; say what was wrong.
    if (app.get_subcommands().empty() && app.remaining_size() > 0 &&
        dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
      std::cerr << "hoopctl: unknown command '" << app.remaining().front()
                << "'; commands: " << hoop::control_socket::command_list() << "\n";
      return hc::kUsage;
    }
    return app.exit(e) == 0 ? hc::kAccepted : hc::kUsage;
  }
  for (const auto& [sub, command] : subcommands) {
    if (!sub->parsed()) continue;
    if (command == Command::kStatus && o.watch) return watch(o);
    return run_once(o, command);
  }
  return hc::kUsage;
}
