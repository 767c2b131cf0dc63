#include "daemon/flight_log_columns.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "io/status/status_keys.hpp"

namespace hoop::daemon {

namespace {

constexpr double kDeg = 180.0 / M_PI;

void number(std::string& out, double v, int digits) {
  if (std::isfinite(v)) fmt::format_to(std::back_inserter(out), "{:.{}f}", v, digits);
}
void integer(std::string& out, long long v) {
  fmt::format_to(std::back_inserter(out), "{}", v);
}
void flag(std::string& out, bool v) {
  out += v ? '1' : '0';
}

using Vector = std::function<const double*(const TelemetryRow&)>;
using Scalar = std::function<double(const TelemetryRow&)>;

struct Table {
  std::vector<FlightLogColumn> columns;

  void add(std::string name, std::string unit, std::string meaning,
           std::function<void(std::string&, const TelemetryRow&)> write, std::string status = "",
           bool text = false) {
    columns.push_back({std::move(name), std::move(unit), std::move(meaning), std::move(status),
                       text, std::move(write)});
  }
  // A column of a fact the status reports: its unit and meaning are the status key's.
  void add(const status::Key& key, std::string name,
           std::function<void(std::string&, const TelemetryRow&)> write, bool text = false) {
    add(std::move(name), std::string(key.unit), std::string(key.meaning), std::move(write),
        std::string(key.path), text);
  }
  void real(std::string name, std::string unit, std::string meaning, Scalar get, int digits) {
    add(std::move(name), std::move(unit), std::move(meaning),
        [get = std::move(get), digits](std::string& o, const TelemetryRow& r) {
          number(o, get(r), digits);
        });
  }
  // NAME_x, NAME_y, NAME_z.
  void axes(const std::string& name, const std::string& unit, const std::string& meaning,
            const Vector& get, int digits, const std::string& status = "") {
    static constexpr const char* kAxis[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      add(
          name + "_" + kAxis[i], unit, meaning + " (" + kAxis[i] + ")",
          [get, i, digits](std::string& o, const TelemetryRow& r) { number(o, get(r)[i], digits); },
          status);
    }
  }
  // The same of a status key whose value is an [x, y, z] array.
  void axes(const status::Key& key, const std::string& name, const Vector& get, int digits) {
    std::string meaning(key.meaning);
    const std::string array = " [x, y, z]";
    if (meaning.ends_with(array)) meaning.resize(meaning.size() - array.size());
    axes(name, std::string(key.unit), meaning, get, digits, std::string(key.path));
  }
};

std::vector<FlightLogColumn> build() {
  Table t;
  const auto d = [](const TelemetryRow& r) -> const flight::TickRecord& { return r.decisions; };
  t.real(
      "t", "s", "daemon time of the tick", [](const TelemetryRow& r) { return r.t; }, 4);
  t.add(
      "flight", "", "flights begun this session (arms and take-overs); each has its own file",
      [](std::string& o, const TelemetryRow& r) { integer(o, static_cast<long long>(r.flight)); });
  t.add(
      status::key("state"), "state",
      [](std::string& o, const TelemetryRow& r) { o += trial::to_string(r.state); }, true);
  // The inputs: the last mocap sample of each body that the outlier gate believed.
  t.add(status::key("quad.tracked"), "quad_tracked",
        [](std::string& o, const TelemetryRow& r) { flag(o, r.quad_valid); });
  t.axes(
      status::key("quad.position"), "quad", [](const TelemetryRow& r) { return r.quad; }, 4);
  t.add(status::key("hoop.tracked"), "hoop_tracked",
        [](std::string& o, const TelemetryRow& r) { flag(o, r.hoop_valid); });
  t.axes(
      status::key("hoop.position"), "hoop", [](const TelemetryRow& r) { return r.hoop; }, 4);
  // What went to the vehicle, in its own terms.
  t.real(
      "roll_deg", "deg", "the legacy setpoint's roll, as sent",
      [](const TelemetryRow& r) { return r.setpoint.roll_deg; }, 3);
  t.real(
      "pitch_deg", "deg", "the legacy setpoint's pitch, as sent (the firmware's: nose up positive)",
      [](const TelemetryRow& r) { return r.setpoint.pitch_deg; }, 3);
  t.real(
      "yaw_rate_deg_s", "deg/s", "the legacy setpoint's yaw rate, as sent (the firmware's sign)",
      [](const TelemetryRow& r) { return r.setpoint.yaw_rate_deg_s; }, 3);
  t.add("thrust", "", "the legacy setpoint's thrust command, as sent (0 to 60000)",
        [](std::string& o, const TelemetryRow& r) { integer(o, r.setpoint.thrust); });
  t.add(status::key("replans"), "replans",
        [d](std::string& o, const TelemetryRow& r) { integer(o, d(r).replans); });
  t.add("plan", "", "the number of the plan in flight (plans flown since start-up; 0: none)",
        [d](std::string& o, const TelemetryRow& r) {
          integer(o, static_cast<long long>(d(r).plan));
        });
  // What the pipeline decided.
  t.axes(
      "est", "m",
      "the quad's position the loop flew on (coasting: the reference plus the last error)",
      [d](const TelemetryRow& r) { return d(r).quad_position.data(); }, 4);
  t.axes(
      "est_v", "m/s", "the quad's velocity the loop flew on",
      [d](const TelemetryRow& r) { return d(r).quad_velocity.data(); }, 3);
  t.real(
      "est_roll_deg", "deg", "the quad's estimated roll",
      [d](const TelemetryRow& r) { return d(r).quad_euler[0] * kDeg; }, 2);
  t.real(
      "est_pitch_deg", "deg", "the quad's estimated pitch (right-handed: tilted to +x positive)",
      [d](const TelemetryRow& r) { return d(r).quad_euler[1] * kDeg; }, 2);
  t.real(
      "est_yaw_deg", "deg", "the quad's estimated yaw",
      [d](const TelemetryRow& r) { return d(r).quad_euler[2] * kDeg; }, 2);
  t.add("coasting", "", "no new quad sample for 50 ms: the loop flew on the plan",
        [d](std::string& o, const TelemetryRow& r) { flag(o, d(r).coasting); });
  t.axes(
      "hoop_est", "m", "the hoop's fitted position (the motion fit a replan starts from)",
      [d](const TelemetryRow& r) { return d(r).hoop_position.data(); }, 4);
  t.axes(
      "hoop_v", "m/s", "the hoop's fitted velocity",
      [d](const TelemetryRow& r) { return d(r).hoop_velocity.data(); }, 3);
  t.real(
      "t_wp", "s", "the crossing time the plan in flight aims at",
      [d](const TelemetryRow& r) { return d(r).t_wp; }, 4);
  t.axes(
      "predicted", "m", "the hoop's centre at t_wp, as the last plan predicted it",
      [d](const TelemetryRow& r) { return d(r).predicted_centre.data(); }, 4);
  t.axes(
      "ref", "m", "the reference position tracked",
      [d](const TelemetryRow& r) { return d(r).reference_position.data(); }, 4);
  t.axes(
      "ref_v", "m/s", "the reference velocity tracked",
      [d](const TelemetryRow& r) { return d(r).reference_velocity.data(); }, 3);
  t.real(
      "cmd_thrust_n", "N", "the collective thrust commanded, through the thrust scale",
      [d](const TelemetryRow& r) { return d(r).command.thrust; }, 4);
  t.real(
      "cmd_roll_deg", "deg", "the roll commanded (right-handed)",
      [d](const TelemetryRow& r) { return d(r).command.roll * kDeg; }, 3);
  t.real(
      "cmd_pitch_deg", "deg", "the pitch commanded (right-handed: tilted to +x positive)",
      [d](const TelemetryRow& r) { return d(r).command.pitch * kDeg; }, 3);
  t.real(
      "cmd_yaw_rate_deg_s", "deg/s", "the yaw rate commanded (right-handed)",
      [d](const TelemetryRow& r) { return d(r).command.yaw_rate * kDeg; }, 3);
  t.real(
      "thrust_scale", "", "the thrust scale learned in hover (the vehicle's need over nominal)",
      [d](const TelemetryRow& r) { return d(r).thrust_scale; }, 4);
  t.add(status::key("link.alive"), "link_alive",
        [d](std::string& o, const TelemetryRow& r) { flag(o, d(r).link_alive); });
  t.add(status::key("link.battery_v"), "battery_v",
        [d](std::string& o, const TelemetryRow& r) { number(o, d(r).battery_v, 3); });
  t.add(
      "fault", "", "the last fault raised (none before the first)",
      [d](std::string& o, const TelemetryRow& r) { o += flight::to_string(d(r).last_fault); }, "",
      true);
  t.add("outliers", "", "mocap samples of either body not believed so far",
        [d](std::string& o, const TelemetryRow& r) { integer(o, d(r).outliers); });
  return std::move(t.columns);
}

}  // namespace

std::span<const FlightLogColumn> flight_log_columns() {
  static const std::vector<FlightLogColumn> columns = build();
  return columns;
}

std::string flight_log_header() {
  std::string out;
  for (const FlightLogColumn& c : flight_log_columns()) {
    if (!out.empty()) out += ',';
    out += c.name;
  }
  out += '\n';
  return out;
}

std::string flight_log_row(const TelemetryRow& row) {
  std::string out;
  bool first = true;
  for (const FlightLogColumn& c : flight_log_columns()) {
    if (!first) out += ',';
    first = false;
    c.write(out, row);
  }
  out += '\n';
  return out;
}

}  // namespace hoop::daemon
