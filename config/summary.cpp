#include "config/summary.hpp"

#include <fmt/format.h>

#include "config/schema_visit.hpp"

namespace hoop::config {

namespace {

std::string vec(const Vec3& v) {
  return fmt::format("[{:g}, {:g}, {:g}]", v[0], v[1], v[2]);
}

template <class E, std::size_t N>
std::string_view name_of(E value, const ChoiceTable<E, N>& table) {
  for (const auto& [n, v] : table) {
    if (v == value) return n;
  }
  return "?";
}

std::string task(const char* name, const TaskSchedule& t) {
  const std::string cpu = t.cpu < 0 ? "any CPU" : fmt::format("CPU {}", t.cpu);
  return t.priority == 0 ? fmt::format("{} normal, {}", name, cpu)
                         : fmt::format("{} FIFO {}, {}", name, t.priority, cpu);
}

}  // namespace

std::string summarize(const Config& c, const std::string& source) {
  const auto& v = c.vehicle;
  const auto& p = c.planner;
  const auto& t = c.trial;
  const auto& s = c.scheduler;
  std::string out = fmt::format("hoopd config {}: valid\n", source);
  out += fmt::format(
      "  vehicle     '{}': {:g} g, hover thrust {:.3f} N of {:.3f} N planned max (T/W {:.2f})\n",
      v.name, v.model.mass * 1e3, v.model.hover_thrust(), v.model.thrust_max,
      v.model.thrust_max / v.model.hover_thrust());
  out += fmt::format(
      "  planner     {:g} s horizon in {:g} ms steps ({} knots), {} SLQ iteration(s) per replan,\n"
      "              replan every {:g} ms, commit after {} replans or {:g} ms before t_wp,\n"
      "              rho {:g}, {} steps\n",
      p.horizon, p.step * 1e3, p.knots(), p.iterations, p.replan_period * 1e3,
      p.commit.after_replans, p.commit.window * 1e3, p.rho, name_of(p.integrator, kIntegrators));
  out += fmt::format(
      "  tracking    altitude PID {:g}/{:g}/{:g}, lateral PD {:g}/{:g}, look-ahead {:g}/{:g} ms, "
      "tilt <= {:g} deg\n",
      c.tracking.altitude.kp, c.tracking.altitude.ki, c.tracking.altitude.kd, c.tracking.lateral.kp,
      c.tracking.lateral.kd, c.tracking.lookahead * 1e3, c.tracking.feedforward_lookahead * 1e3,
      c.tracking.max_tilt_deg);
  out += fmt::format(
      "  trial       hoop radius {:g} m; react above {:g} m, cross at {:g} m on the way down\n"
      "              start {} -> goal {}, geofence {} .. {}\n",
      t.hoop_radius, t.start_threshold, t.passage_height, vec(t.start), vec(t.goal),
      vec(t.geofence.min), vec(t.geofence.max));
  out += fmt::format("  transports  mocap {} (quad '{}', hoop '{}')\n              link  {}\n",
                     c.transports.mocap, c.transports.quad_body, c.transports.hoop_body,
                     c.transports.link);
  out += fmt::format(
      "  failsafes   mocap stale {:g} ms, link loss {:g} ms, battery arm >= {:g} V, "
      "failsafe < {:g} V; action: {}\n",
      c.failsafes.mocap_stale * 1e3, c.failsafes.link_loss * 1e3, c.failsafes.battery.arm_min,
      c.failsafes.battery.land, name_of(c.failsafes.action, kFailsafeActions));
  out +=
      fmt::format("  scheduler   control {:g} Hz{}; {}, {}, {}, {}; real time {}; mlockall {}\n",
                  s.control_rate_hz, s.tick_on_mocap ? " and on each mocap frame" : "",
                  task("ingest", s.ingest), task("planner", s.planner), task("control", s.control),
                  task("radio", s.radio), s.require_realtime ? "required" : "when permitted",
                  s.lock_memory ? "on" : "off");
  out += fmt::format("  logging     level {}, trial logs {}, telemetry {:g} Hz\n",
                     name_of(c.logging.level, kLogLevels),
                     c.logging.directory.empty() ? "off" : "in " + c.logging.directory + "/",
                     c.logging.telemetry_rate_hz);
  out += fmt::format("  control     socket {} (group {}), at most {} clients\n", c.control.socket,
                     c.control.group, c.control.max_clients);
  out += fmt::format("  sim         world {}, seed {}, throw {:g} s after the trigger\n",
                     c.sim.scenario.empty() ? "built in" : c.sim.scenario, c.sim.seed,
                     c.sim.throw_delay);
  return out;
}

}  // namespace hoop::config
