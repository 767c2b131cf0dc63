// hoopsim serve: set-up, the 1 kHz real-time loop and the signals (serve.hpp).

#include "tools/hoopsim/serve/serve.hpp"

#include <signal.h>
#include <time.h>

#include <atomic>
#include <cstdio>
#include <memory>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/site.hpp"
#include "daemon/session.hpp"
#include "io/link/udp_pipe.hpp"
#include "io/monotonic_clock.hpp"
#include "tools/hoopsim/serve/dds_pose_publisher.hpp"
#include "tools/hoopsim/serve/natnet_server.hpp"
#include "tools/hoopsim/serve/serve_endpoints.hpp"
#include "tools/hoopsim/serve/serve_session.hpp"

namespace hoop::tools {

namespace {

constexpr std::int64_t kTickNs = 1'000'000;  // the world's physics step
// Further behind than this (the process was stopped, the machine suspended): the world jumps
// to now instead of racing through the backlog.
constexpr std::int64_t kMaxLagNs = 100'000'000;

std::atomic<bool> g_stop{false};
std::atomic<int> g_throw_signals{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void on_stop(int) {
  g_stop.store(true);
}
extern "C" void on_throw(int) {
  g_throw_signals.fetch_add(1);
}

void install(int signal, void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the sleep returns early and the loop sees the flag
  sigaction(signal, &sa, nullptr);
}

// One event line on stdout, flushed: a pipe or file reader sees it at once.
void say(const std::string& line) {
  std::fputs(line.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

int fail(const std::string& message) {
  std::fprintf(stderr, "hoopsim serve: %s\n", message.c_str());
  return 2;
}

int fail(const config::ConfigErrors& errors) {
  std::string text = "the config is not valid:";
  for (const auto& e : errors) text += "\n  " + e.to_string();
  return fail(text);
}

std::string crtp_text(const uri::UdpEndpoint& e, std::uint16_t port) {
  return "udp://" + e.host + ":" + std::to_string(port);
}

}  // namespace

int run_serve(const ServeOptions& o) {
  const auto loaded =
      o.config.empty() ? config::load_embedded_sim_config() : config::load_config_file(o.config);
  if (!loaded) return fail(loaded.error());
  config::Config c = *loaded;
  if (!o.scenario.empty()) c.sim.scenario = o.scenario;
  const auto scenario = config::sim_world_scenario(c);
  if (!scenario) {
    return fail((o.scenario.empty() ? "" : "--scenario " + o.scenario + ": ") +
                scenario.error().message);
  }
  const auto bodies = served_bodies(c.transports.quad_body, c.transports.hoop_body);
  if (!bodies) return fail(bodies.error().message);
  const auto natnet_at = parse_natnet_listen(o.natnet);
  if (!natnet_at) return fail(natnet_at.error().message);
  const auto crtp_at = parse_crtp_listen(o.crtp);
  if (!crtp_at) return fail(crtp_at.error().message);

  install(SIGINT, on_stop);
  install(SIGTERM, on_stop);
  install(SIGUSR1, on_throw);

  auto natnet = NatnetServer::open(*natnet_at, *bodies, say);
  if (!natnet) return fail(natnet.error().message);
  auto crtp = io::UdpCrtpServer::bind(*crtp_at);
  if (!crtp) return fail("--crtp " + crtp.error().message);
  // No participant at all without --dds-poses: a NatNet-only run never touches DDS.
  std::unique_ptr<DdsPosePublisher> dds_poses;
  if (o.dds_poses) {
    auto opened = DdsPosePublisher::open(*o.dds_poses, o.dds_domain, *bodies);
    if (!opened) return fail(opened.error().message);
    dds_poses = std::move(opened).value();
  }

  std::unique_ptr<TruthLog> truth;
  if (!o.truth.empty()) {
    auto opened = TruthLog::open(o.truth);
    if (!opened) return fail(opened.error().message);
    truth = std::move(opened).value();
  }

  ServeWorldSettings settings;
  settings.vehicle = c.vehicle.model;
  settings.rotors = config::rotor_params(c.vehicle);
  settings.seed = o.seed.value_or(static_cast<std::uint64_t>(c.sim.seed));
  settings.throw_delay_s = o.throw_delay.value_or(c.sim.throw_delay);
  settings.throw_after_s = o.throw_after;
  settings.bodies = *bodies;
  settings.epoch_ns = io::monotonic_ns();
  ServeSession session(*scenario, settings, **natnet, **crtp, say, dds_poses.get(), truth.get());

  const NatnetListen& n = *natnet_at;
  std::string listening = "listening natnet " + n.address + ":" + std::to_string((*natnet)->port());
  if (n.multicast) {
    listening += " frames " + n.address + ":" + std::to_string((*natnet)->port() + 1);
  }
  say(listening + " crtp " + crtp_text(*crtp_at, (*crtp)->port()));
  if (dds_poses) {
    say("publishing dds " + dds_poses->topic() + " domain " + std::to_string(dds_poses->domain()));
  }
  char world[200];
  std::snprintf(world, sizeof world,
                "world scenario=%s seed=%llu mocap=%g Hz start=[%g, %g, %g] throw_delay=%g s",
                scenario->name.c_str(), static_cast<unsigned long long>(settings.seed),
                scenario->mocap.rate_hz, scenario->quad.start.x(), scenario->quad.start.y(),
                scenario->quad.start.z(), settings.throw_delay_s);
  say(world);

  std::int64_t tick = 0;
  int throw_signals = 0;
  const char* reason = "signal";
  while (!g_stop.load()) {
    ++tick;
    const std::int64_t deadline = settings.epoch_ns + tick * kTickNs;
    const timespec at{static_cast<time_t>(deadline / 1'000'000'000),
                      static_cast<long>(deadline % 1'000'000'000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr) == EINTR &&
           !g_stop.load()) {
    }
    if (g_stop.load()) break;
    const std::int64_t lag = io::monotonic_ns() - deadline;
    if (lag > kMaxLagNs) tick += lag / kTickNs;
    const double t = static_cast<double>(tick) * 1e-3;
    if (const int s = g_throw_signals.load(); s != throw_signals) {
      throw_signals = s;
      session.signal_throw(t);
    }
    session.tick(t);
    if (o.duration > 0.0 && t >= o.duration) {
      reason = "duration";
      break;
    }
    if (o.exit_after_trial && session.result_time() && t >= *session.result_time() + 1.0) {
      reason = "trial";
      break;
    }
  }
  say(std::string("exit reason=") + reason);
  return 0;
}

}  // namespace hoop::tools
