#include "tools/hoopsim/flight_replay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/firmware/legacy_setpoint.hpp"

namespace hoop::tools {

namespace {

constexpr long kThrustCap = firmware::kLegacyThrustMax;

// A count or number column's value, 0 when the field was empty.
long whole(double v) {
  return std::isfinite(v) ? std::lround(v) : 0;
}

struct Columns {
  explicit Columns(const daemon::FlightLog& log)
      : t(log.column("t")),
        state(log.column("state")),
        thrust(log.column("thrust")),
        replans(log.column("replans")),
        plan(log.column("plan")),
        coasting(log.column("coasting")),
        t_wp(log.column("t_wp")),
        cmd_roll(log.column("cmd_roll_deg")),
        cmd_pitch(log.column("cmd_pitch_deg")),
        link_alive(log.column("link_alive")),
        battery(log.column("battery_v")),
        fault(log.column("fault")),
        outliers(log.column("outliers")) {
    for (int i = 0; i < 3; ++i) {
      static constexpr const char* kAxis[] = {"_x", "_y", "_z"};
      est[i] = log.column(std::string("est") + kAxis[i]);
      ref[i] = log.column(std::string("ref") + kAxis[i]);
      hoop[i] = log.column(std::string("hoop_est") + kAxis[i]);
      hoop_v[i] = log.column(std::string("hoop_v") + kAxis[i]);
      predicted[i] = log.column(std::string("predicted") + kAxis[i]);
    }
  }
  std::size_t t, state, thrust, replans, plan, coasting, t_wp, cmd_roll, cmd_pitch, link_alive,
      battery, fault, outliers;
  std::size_t est[3], ref[3], hoop[3], hoop_v[3], predicted[3];
};

Eigen::Vector3d vector(const daemon::FlightLog& log, std::size_t row, const std::size_t (&c)[3]) {
  return {log.number(row, c[0]), log.number(row, c[1]), log.number(row, c[2])};
}

// The hoop's fit at t, from the row nearest it, if it was known there and t is within the log.
Eigen::Vector3d hoop_seen_at(const daemon::FlightLog& log, const Columns& c, double t,
                             double gravity) {
  const Eigen::Vector3d unknown = Eigen::Vector3d::Constant(NAN);
  if (!std::isfinite(t) || log.rows() == 0) return unknown;
  if (t < log.number(0, c.t) || t > log.number(log.rows() - 1, c.t)) return unknown;
  std::size_t best = 0;
  for (std::size_t r = 1; r < log.rows(); ++r) {
    if (std::abs(log.number(r, c.t) - t) < std::abs(log.number(best, c.t) - t)) best = r;
  }
  const double dt = t - log.number(best, c.t);
  return vector(log, best, c.hoop) + vector(log, best, c.hoop_v) * dt -
         Eigen::Vector3d(0, 0, 0.5 * gravity * dt * dt);
}

}  // namespace

FlightReplay replay(const daemon::FlightLog& log, double gravity) {
  FlightReplay out;
  out.rows = log.rows();
  if (log.rows() == 0) return out;
  const Columns c(log);
  std::vector<double> sum_sq;  // per tracking entry
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const double t = log.number(r, c.t);
    const std::string& state = log.text(r, c.state);
    if (r == 0) out.t_first = t;
    out.t_last = t;
    if (out.states.empty() || out.states.back().state != state) {
      out.states.push_back({state, t, t});
    }
    out.states.back().to = t;  // until the next state's first row, below

    const long plan = whole(log.number(r, c.plan));
    if (plan > 0 && (out.plans.empty() || out.plans.back().number != plan)) {
      PlanFlown p;
      p.number = plan;
      p.first_t = t;
      p.replans = whole(log.number(r, c.replans));
      p.t_wp = log.number(r, c.t_wp);
      p.predicted = vector(log, r, c.predicted);
      out.plans.push_back(p);
    }

    const Eigen::Vector3d error = vector(log, r, c.est) - vector(log, r, c.ref);
    if (error.allFinite()) {
      auto it = std::find_if(out.tracking.begin(), out.tracking.end(),
                             [&](const TrackingInState& s) { return s.state == state; });
      if (it == out.tracking.end()) {
        out.tracking.push_back({state, 0, 0.0, 0.0});
        sum_sq.push_back(0.0);
        it = std::prev(out.tracking.end());
      }
      const auto k = static_cast<std::size_t>(it - out.tracking.begin());
      ++it->rows;
      sum_sq[k] += error.squaredNorm();
      it->max = std::max(it->max, error.norm());
    }

    const double roll = log.number(r, c.cmd_roll), pitch = log.number(r, c.cmd_pitch);
    if (std::isfinite(roll) && std::isfinite(pitch)) {
      // The tilt of a roll-then-pitch attitude: the angle of its body z from the vertical.
      const double kRad = M_PI / 180.0;
      const double tilt =
          std::acos(std::clamp(std::cos(roll * kRad) * std::cos(pitch * kRad), -1.0, 1.0));
      out.max_tilt_deg = std::max(out.max_tilt_deg, tilt / kRad);
    }
    const long thrust = whole(log.number(r, c.thrust));
    out.max_thrust = std::max(out.max_thrust, thrust);
    if (thrust >= kThrustCap) ++out.rows_at_thrust_cap;
    if (log.number(r, c.coasting) > 0.5) ++out.coasting_rows;
  }
  // A state lasts until the next one's first row (the last state, to the last row).
  for (std::size_t k = 0; k + 1 < out.states.size(); ++k) out.states[k].to = out.states[k + 1].from;
  for (std::size_t k = 0; k < out.tracking.size(); ++k) {
    out.tracking[k].rms = std::sqrt(sum_sq[k] / out.tracking[k].rows);
  }
  for (PlanFlown& p : out.plans) p.seen = hoop_seen_at(log, c, p.t_wp, gravity);
  const std::size_t last = log.rows() - 1;
  out.last_state = log.text(last, c.state);
  out.last_fault = log.text(last, c.fault);
  out.link_alive_at_end = log.number(last, c.link_alive) > 0.5;
  out.battery_at_end = log.number(last, c.battery);
  out.outliers = whole(log.number(last, c.outliers));
  return out;
}

namespace {

std::string maybe(double v, const char* format_with_unit) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format_with_unit), v) : "unknown";
}

}  // namespace

std::string describe(const FlightReplay& f) {
  std::string o;
  auto out = std::back_inserter(o);
  if (f.rows == 0) return "no rows: the flight log has its header only\n";
  fmt::format_to(out, "{} rows, t = {:.3f} to {:.3f} s ({:.3f} s)\n", f.rows, f.t_first, f.t_last,
                 f.t_last - f.t_first);
  fmt::format_to(out, "states:\n");
  for (const StateSpan& s : f.states) {
    fmt::format_to(out, "  {:>8.3f} s  {:<16} {:.3f} s\n", s.from, s.state, s.to - s.from);
  }
  fmt::format_to(out, "plans flown: {}\n", f.plans.size());
  for (const PlanFlown& p : f.plans) {
    fmt::format_to(out,
                   "  plan {} from {:.3f} s (replan {}): crossing at {} aimed at the hoop at "
                   "[{:.3f}, {:.3f}, {:.3f}] m; the hoop's fit then {}\n",
                   p.number, p.first_t, p.replans, maybe(p.t_wp, "{:.3f} s"), p.predicted[0],
                   p.predicted[1], p.predicted[2],
                   p.seen.allFinite()
                       ? fmt::format("[{:.3f}, {:.3f}, {:.3f}] m, {:.1f} cm off", p.seen[0],
                                     p.seen[1], p.seen[2], 100.0 * p.forecast_error())
                       : std::string("unknown"));
  }
  fmt::format_to(out, "tracking error (|estimate - reference|):\n");
  for (const TrackingInState& s : f.tracking) {
    fmt::format_to(out, "  {:<16} rms {:.1f} cm, max {:.1f} cm over {} rows\n", s.state,
                   100.0 * s.rms, 100.0 * s.max, s.rows);
  }
  fmt::format_to(out,
                 "commands: tilt up to {:.1f} deg; thrust up to {} ({} rows at {}); {} rows "
                 "coasting\n",
                 f.max_tilt_deg, f.max_thrust, f.rows_at_thrust_cap, kThrustCap, f.coasting_rows);
  fmt::format_to(out,
                 "end: {}, last fault {}, link {}, battery {}, {} mocap samples not believed\n",
                 f.last_state, f.last_fault, f.link_alive_at_end ? "alive" : "down",
                 maybe(f.battery_at_end, "{:.2f} V"), f.outliers);
  return o;
}

}  // namespace hoop::tools
