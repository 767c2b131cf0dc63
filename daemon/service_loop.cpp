#include "daemon/service_loop.hpp"

#include <spdlog/spdlog.h>
#include <time.h>
#include <array>

#include <csignal>
#include <memory>

#include "config/loader.hpp"
#include "daemon/config_commands.hpp"
#include "daemon/logging.hpp"
#include "daemon/service/notify.hpp"
#include "daemon/service/signals.hpp"
#include "daemon/service/watchdog_gate.hpp"
#include "daemon/session.hpp"

namespace hoop::daemon {

namespace {

struct Loaded {
  config::Config config;
  std::string name;
};

Result<Loaded> load(const std::string& path) {
  const auto c = path.empty() ? config::load_embedded_sim_config() : config::load_config_file(path);
  if (!c) {
    std::string text = "the config is not valid:";
    for (const auto& e : c.error()) text += "\n  " + e.to_string();
    return Error{text};
  }
  return Loaded{*c, path.empty() ? "<embedded sim.yaml>" : path};
}

Result<std::unique_ptr<Session>> start(const Loaded& l, const ServiceOptions& o,
                                       const TrialRecord& last_trial = {}) {
  set_up_logging(l.config.logging.level);
  return Session::start(l.config, {l.name, o.socket, last_trial});
}

// The last resort before exit: the stop, and time for the radio thread to send it.
void stop_motors(FlightRuntime& rt) {
  rt.kill();
  const timespec settle{0, 50'000'000};
  nanosleep(&settle, nullptr);
}

// Five control ticks and their sends: the disarmed pipeline's thrust-0 setpoints go out.
void settle_zero_thrust() {
  const timespec settle{0, 50'000'000};
  nanosleep(&settle, nullptr);
}

std::string status_text(trial::State s) {
  return "state " + std::string(trial::to_string(s));
}

}  // namespace

int run_service(const ServiceOptions& options) {
  SignalWatcher signals;  // before any thread starts, so that all inherit the mask
  ServiceNotifier notifier;
  set_up_logging(config::LogLevel::kInfo);

  auto loaded = load(options.config_path);
  if (!loaded) {
    spdlog::error("{}", loaded.error().message);
    return kExitBadConfig;
  }
  auto started = start(*loaded, options);
  if (!started) {
    spdlog::error("cannot start: {}", started.error().message);
    return kExitFailure;
  }
  std::unique_ptr<Session> session = std::move(started).value();
  notifier.ready();
  notifier.status(status_text(session->state()));

  const double period = 1.0 / loaded->config.scheduler.control_rate_hz;
  WatchdogGate gate(3.0 * period + 0.05);
  // Look often enough for both the watchdog (a quarter of its interval) and the signals.
  const double poll =
      notifier.watchdog_enabled() ? std::min(0.05, notifier.watchdog_interval_s() / 4.0) : 0.05;
  trial::State shown = session->state();
  double landing_deadline = -1.0;
  std::array<std::uint64_t, kExceptionThreads.size()> exceptions_logged{};

  for (;;) {
    const auto sig = signals.wait(poll);
    const double now = session->clock().now();
    FlightRuntime& rt = session->runtime();
    if (notifier.watchdog_enabled() && gate.should_ping(now, rt.heartbeat(), rt.last_tick())) {
      notifier.watchdog();
    }
    Transition change;
    while (rt.take_transition(change)) {
      if (change.fault.empty()) {
        spdlog::info("state {} -> {} at {:.3f} s", trial::to_string(change.from),
                     trial::to_string(change.to), change.t);
      } else {
        spdlog::warn("state {} -> {} at {:.3f} s: fault: {}", trial::to_string(change.from),
                     trial::to_string(change.to), change.t, change.fault);
      }
    }
    // What a real-time thread caught (the failsafe has acted on it already): said here, in a
    // thread that may allocate; the last of each thread since the last look.
    const auto caught = rt.exceptions();
    for (std::size_t i = 0; i < caught.size(); ++i) {
      if (caught[i].count == exceptions_logged[i]) continue;
      spdlog::error("exception on the {} thread at {:.3f} s{}: {} ({} there so far)",
                    caught[i].task, caught[i].t, caught[i].stopped ? ", motors stopped" : "",
                    caught[i].what, caught[i].count);
      exceptions_logged[i] = caught[i].count;
    }
    const trial::State state = session->state();
    if (state != shown) {
      notifier.status(status_text(state));
      shown = state;
    }
    if (landing_deadline >= 0.0) {
      if (!trial::is_flying(state)) {
        // Landed: the ticks after the landing send thrust 0, and those must reach the vehicle
        // before the link closes, or it keeps the landing's last thrust a few centimetres up
        // until its own 2 s watchdog (the fault harness caught that race).
        settle_zero_thrust();
        break;
      }
      if (now > landing_deadline) {
        spdlog::error("not landed {:g} s after the stop signal: stopping the motors",
                      options.landing_timeout_s);
        stop_motors(rt);
        break;
      }
    }
    if (!sig) continue;

    if (*sig == SIGTERM || *sig == SIGINT) {
      if (!trial::is_flying(state)) break;
      if (landing_deadline >= 0.0) {
        // Said, not ignored; and not a stop: the vehicle is in the air and on its way down.
        spdlog::warn(
            "{} again: already landing before exit ({:.0f} s left before the motors are "
            "stopped); `hoopctl kill` stops them now",
            *sig == SIGTERM ? "SIGTERM" : "SIGINT", landing_deadline - now);
        continue;
      }
      spdlog::warn("{} while {}: landing before exit", *sig == SIGTERM ? "SIGTERM" : "SIGINT",
                   trial::to_string(state));
      notifier.stopping();
      const CommandAck ack = rt.command(trial::Event::kLand, 0.25);
      if (!ack.ok && ack.state != trial::State::kLanding) {
        spdlog::error("land refused ({}): stopping the motors", ack.reason.view());
        stop_motors(rt);
        break;
      }
      landing_deadline = now + options.landing_timeout_s;
    } else if (*sig == SIGHUP) {
      if (trial::is_flying(state) || state != trial::State::kDisarmed) {
        spdlog::warn("SIGHUP refused: the config is reloaded only when disarmed (now {})",
                     trial::to_string(state));
        continue;
      }
      notifier.reloading();
      auto next = load(options.config_path);
      if (!next) {
        spdlog::error("SIGHUP: keeping the running config: {}", next.error().message);
        notifier.ready();
        continue;
      }
      const TrialRecord last_trial = session->runtime().snapshot().last_trial;
      session.reset();  // stops every thread, closes the control socket
      auto restarted = start(*next, options, last_trial);
      if (!restarted) {
        spdlog::error("SIGHUP: the new config does not start ({}); back to the old one",
                      restarted.error().message);
        restarted = start(*loaded, options, last_trial);
        if (!restarted) {
          spdlog::error("the old config does not start either: {}", restarted.error().message);
          return kExitFailure;
        }
      } else {
        loaded = std::move(next);
        spdlog::info("config reloaded");
      }
      session = std::move(restarted).value();
      shown = session->state();
      exceptions_logged = {};  // the new runtime counts from 0
      notifier.ready();
      notifier.status(status_text(shown));
    }
  }
  notifier.stopping();
  spdlog::info("stopping");
  session.reset();
  return kExitOk;
}

}  // namespace hoop::daemon
