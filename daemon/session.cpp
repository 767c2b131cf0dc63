#include "daemon/session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "config/planner_settings.hpp"
#include "config/runtime_settings.hpp"
#include "config/site.hpp"
#include "core/uri/endpoint.hpp"
#include "core/util/check.hpp"
#include "daemon/rt/rt_setup.hpp"
#include "daemon/status_json.hpp"
#include "io/link/link_factory.hpp"
#include "io/mocap/mocap_factory.hpp"

namespace hoop::daemon {

namespace {

// With sim://, a trigger makes the simulated thrower throw; the world throws once.
class SimThrower final : public TrialHooks {
 public:
  SimThrower(SimWorldTask& world, double delay) : world_(world), delay_(delay) {
    HOOP_CHECK(std::isfinite(delay) && delay >= 0.0, "sim.throw_delay = " << delay << " s");
  }
  std::string_view trigger_refusal() const override {
    return world_.thrown() ? "the simulated hoop was thrown already: each simulated world "
                             "throws once (restart hoopd, or send SIGHUP when disarmed)"
                           : std::string_view{};
  }
  void on_trigger(double now) override { world_.throw_at(now + delay_); }

 private:
  SimWorldTask& world_;
  double delay_;
};

rt::ThreadPolicy policy(const config::TaskSchedule& s) {
  return {s.priority, s.cpu};
}

control_socket::Logger server_log() {
  return [](control_socket::LogLevel level, std::string_view text) {
    switch (level) {
      case control_socket::LogLevel::kDebug:
        spdlog::debug("control socket: {}", text);
        break;
      case control_socket::LogLevel::kInfo:
        spdlog::info("control socket: {}", text);
        break;
      case control_socket::LogLevel::kWarning:
        spdlog::warn("control socket: {}", text);
        break;
      case control_socket::LogLevel::kError:
        spdlog::error("control socket: {}", text);
        break;
    }
  };
}

}  // namespace

Session::Session(const config::Config& config, const SessionOptions& options)
    : config_(config), options_(options) {}

Result<std::unique_ptr<Session>> Session::start(const config::Config& config,
                                                const SessionOptions& options) {
  std::unique_ptr<Session> s(new Session(config, options));
  const auto opened = s->open(options.socket);
  if (!opened) {
    s->shut_down();
    return opened.error();
  }
  return s;
}

Result<bool> Session::open(const std::string& socket) {
  const config::SchedulerConfig& sc = config_.scheduler;
  const int top = std::max(
      {sc.ingest.priority, sc.planner.priority, sc.control.priority, sc.radio.priority, 1});
  const auto rt = rt::prepare_realtime({sc.lock_memory, sc.require_realtime, top});
  if (!rt) return Error{"scheduler.require_realtime is set, but " + rt.error().message};
  rt_ = *rt;
  for (const auto& w : rt_.warnings) spdlog::warn("{}", w);

  const auto mocap_uri = uri::parse_mocap_uri(config_.transports.mocap);
  const auto link_uri = uri::parse_link_uri(config_.transports.link);
  if (!mocap_uri) return Error{"transports.mocap: " + mocap_uri.error().message};
  if (!link_uri) return Error{"transports.link: " + link_uri.error().message};
  const bool sim_mocap = std::holds_alternative<uri::SimEndpoint>(*mocap_uri);
  const bool sim_link = std::holds_alternative<uri::SimEndpoint>(*link_uri);
  if (sim_mocap != sim_link) {
    // The simulated world is both the room and the vehicle: half of it flies nothing.
    return Error{
        "sim:// is the in-process simulated world: use it for both transports or for "
        "neither (transports.mocap is " +
        std::string(uri::scheme_name(*mocap_uri)) + "://, transports.link is " +
        std::string(uri::scheme_name(*link_uri)) + "://)"};
  }
  if (sim_mocap) {
    const auto scenario = config::sim_world_scenario(config_);
    if (!scenario) return scenario.error();
    scenario_ = *scenario;
    world_ = std::make_unique<SimWorldTask>(scenario_, config_.vehicle.model,
                                            config::rotor_params(config_.vehicle),
                                            static_cast<std::uint64_t>(config_.sim.seed));
    mocap_ = std::make_unique<SimMocapSource>(*world_);
    link_ = std::make_unique<SimVehicleLink>(*world_);
    // What the CRTP link sets at connect: the Kalman filter, which fuses the streamed pose.
    if (config::link_options(config_).select_kalman) world_->select_kalman();
    hooks_ = std::make_unique<SimThrower>(*world_, config_.sim.throw_delay);
  } else {
    auto link = io::open_link(*link_uri, config::link_options(config_));
    if (!link)
      return Error{"transports.link " + config_.transports.link + ": " + link.error().message};
    link_ = std::move(link).value();
    auto mocap =
        io::open_mocap(*mocap_uri, config::mocap_bodies(config_), io::TimeBase{clock_.epoch_ns()},
                       [](bool warning, std::string_view text) {
                         if (warning) {
                           spdlog::warn("mocap: {}", text);
                         } else {
                           spdlog::info("mocap: {}", text);
                         }
                       });
    if (!mocap) {
      return Error{"transports.mocap " + config_.transports.mocap + ": " + mocap.error().message};
    }
    mocap_ = std::move(mocap).value();
  }

  const RuntimeLimits limits = config::runtime_limits(config_);
  flight_ = std::make_unique<flight::FlightSoftware>(
      config::pipeline_settings(config_), config::trial_scoring(config_), &rt::monotonic_ns);
  runtime_ = std::make_unique<FlightRuntime>(*flight_, limits, *link_, hooks_.get());
  if (options_.last_trial.number > 0) runtime_->seed_last_trial(options_.last_trial);

  scheduler_ = std::make_unique<rt::RealtimeScheduler>(clock_, rt_.fifo_permitted);
  ExceptionSink& sink = runtime_->exception_sink();
  auto add = [&](Task& task, const config::TaskSchedule& schedule) {
    HOOP_CHECK(FlightRuntime::has_exception_board(task.name()),
               "task " << task.name() << " has no exception board (kExceptionThreads)");
    scheduler_->add(task, policy(schedule), &sink);
  };
  add(runtime_->control_task(), sc.control);
  add(runtime_->planner_task(), sc.planner);
  add(runtime_->radio_task(), sc.radio);
  // The world stands in for the room: it runs beside the flight threads, below the control
  // task, and its lateness is the world's own (it catches up in physics steps).
  if (world_) add(*world_, sc.ingest);

  DaemonFacts facts;
  facts.config = options_.config_name;
  facts.mocap_uri = config_.transports.mocap;
  facts.link_uri = config_.transports.link;
  facts.fifo = rt_.fifo_permitted;
  facts.memory_locked = rt_.memory_locked;
  facts.warnings = rt_.warnings;
  if (limits.telemetry_every > 0) {
    const SimWorldTask* world = world_.get();
    log_writer_ = std::make_unique<LogWriter>(
        *runtime_, config_.logging.directory, config_.vehicle.name, [world](const TrialRecord& t) {
          return trial_json(t, world ? std::optional(world->truth()) : std::nullopt);
        });
  }
  commands_ = std::make_unique<DaemonCommands>(*runtime_, *scheduler_, clock_, world_.get(),
                                               std::move(facts), log_writer_.get());

  control_socket::ControlServerOptions so;
  const config::ControlSocketSettings socket_settings =
      config::control_socket_settings(config_, socket);
  so.path = socket_settings.path;
  so.group = socket_settings.group;
  so.max_clients = socket_settings.max_clients;
  auto server = control_socket::ControlServer::open(so, *commands_, server_log());
  if (!server) return Error{"control socket: " + server.error().message};
  server_ = std::move(server).value();

  const auto started = scheduler_->start();
  if (!started) return Error{"scheduler: " + started.error().message};
  for (const auto& w : *started) spdlog::warn("{}", w);

  auto ingest = rt::start_thread("ingest", policy(sc.ingest), rt_.fifo_permitted,
                                 [this] { runtime_->ingest(*mocap_, stop_); });
  if (!ingest) return Error{"ingest thread: " + ingest.error().message};
  if (!ingest->warning.empty()) spdlog::warn("{}", ingest->warning);
  ingest_ = std::move(ingest.value().thread);
  auto sock = rt::start_thread("control-socket", {}, false, [this] { server_->run(stop_); });
  if (!sock) return Error{"control socket thread: " + sock.error().message};
  control_socket_ = std::move(sock.value().thread);
  if (log_writer_) {
    auto writer = rt::start_thread("log-writer", {}, false, [this] { log_writer_->run(stop_); });
    if (!writer) return Error{"log writer thread: " + writer.error().message};
    log_thread_ = std::move(writer.value().thread);
  }

  if (config_.telemetry.dds) {
    auto publisher = io::TelemetryPublisher::open(config_.telemetry.domain, config_.vehicle.name,
                                                  io::TimeBase{clock_.epoch_ns()});
    if (!publisher) return Error{"telemetry.dds: " + publisher.error().message};
    spdlog::info("DDS telemetry on domain {} under {}", config_.telemetry.domain,
                 (*publisher)->topic_prefix());
    telemetry_ = std::make_unique<DdsTelemetry>(*runtime_, clock_, std::move(publisher).value(),
                                                config_.telemetry.pose_rate_hz);
    auto thread = rt::start_thread("telemetry", {}, false, [this] { telemetry_->run(stop_); });
    if (!thread) return Error{"telemetry thread: " + thread.error().message};
    telemetry_thread_ = std::move(thread.value().thread);
  }

  spdlog::info("flying {} with mocap {} and link {}; control socket {}", options_.config_name,
               config_.transports.mocap, config_.transports.link, socket);
  return true;
}

void Session::shut_down() {
  stop_.store(true, std::memory_order_release);
  if (server_) server_->wake();
  if (control_socket_.joinable()) control_socket_.join();
  if (ingest_.joinable()) ingest_.join();
  if (scheduler_) scheduler_->stop();
  if (log_thread_.joinable()) log_thread_.join();  // after the control task's last rows
  if (telemetry_thread_.joinable()) telemetry_thread_.join();
}

Session::~Session() {
  shut_down();
}

}  // namespace hoop::daemon
