#include "tools/hoopctl/render.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "io/status/status_keys.hpp"

namespace hoop::hoopctl {

namespace {

using io::Json;

// Every key is read through the status description (io/status/status_keys.hpp): a key it
// does not describe does not compile. The hoop's object has the quad's members.
#define K(path) ::hoop::status::status_key(path)
static_assert(K("hoop.tracked") == K("quad.tracked") && K("hoop.age_ms") == K("quad.age_ms") &&
              K("hoop.position") == K("quad.position"));

std::optional<double> number(const Json& j, std::string_view key) {
  const Json* v = io::find_member(j, key);
  if (!v || !v->is_number()) return std::nullopt;
  return v->get<double>();
}
std::optional<bool> flag(const Json& j, std::string_view key) {
  const Json* v = io::find_member(j, key);
  if (!v || !v->is_boolean()) return std::nullopt;
  return v->get<bool>();
}
std::optional<std::string> text(const Json& j, std::string_view key) {
  const Json* v = io::find_member(j, key);
  if (!v || !v->is_string()) return std::nullopt;
  return v->get_ref<const std::string&>();
}

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (const auto& p : parts) {
    if (!out.empty()) out += separator;
    out += p;
  }
  return out;
}

// Columns count characters, not bytes: "µ" is two bytes and one column.
std::size_t display_width(std::string_view s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string pad(const std::string& s, std::size_t width, bool left) {
  const std::string fill(width - std::min(width, display_width(s)), ' ');
  return left ? s + fill : fill + s;
}

// The first column left-aligned, the others right-aligned, two spaces between.
std::string table(const std::vector<std::vector<std::string>>& rows, std::string_view indent) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t i = 0; i < row.size(); ++i) {
      widths[i] = std::max(widths[i], display_width(row[i]));
    }
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line(indent);
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) line += "  ";
      line += pad(row[i], widths[i], i == 0);
    }
    line.erase(line.find_last_not_of(' ') + 1);
    out += line + "\n";
  }
  return out;
}

// "2/5/9" from a statistics object's fields, "-" for each one missing.
std::string triple(const Json& task, std::string_view key, std::array<std::string_view, 3> fields) {
  const Json* stats = io::find_member(task, key);
  std::vector<std::string> parts;
  for (const auto f : fields)
    parts.push_back(format_number(stats ? io::find_member(*stats, f) : nullptr));
  return join(parts, "/");
}

std::string position(const Json& body) {
  const Json* p = io::find_member(body, K("quad.position"));
  if (!p || !p->is_array() || p->size() != 3) return "";
  std::vector<std::string> xyz;
  for (const Json& c : *p) {
    xyz.push_back(c.is_number() ? fmt::format("{:.2f}", c.get<double>()) : "?");
  }
  return "at (" + join(xyz, ", ") + ") m";
}

std::string duration(double s) {
  if (s < 60) return fmt::format("{:.1f} s", s);
  const auto total = static_cast<long long>(s);
  if (total < 3600) return fmt::format("{} min {} s", total / 60, total % 60);
  if (total < 86400) return fmt::format("{} h {} min", total / 3600, total % 3600 / 60);
  return fmt::format("{} d {} h", total / 86400, total % 86400 / 3600);
}

std::string labelled(std::string_view label, const std::vector<std::string>& parts) {
  std::string line = fmt::format("{:<11}{}", label, join(parts, "  "));
  line.erase(line.find_last_not_of(' ') + 1);
  return line + "\n";
}

std::string body_line(std::string_view label, const Json& body) {
  std::vector<std::string> parts;
  if (const auto tracked = flag(body, K("quad.tracked")))
    parts.push_back(*tracked ? "tracked" : "LOST");
  if (number(body, K("quad.age_ms")))
    parts.push_back(format_number(io::find_member(body, K("quad.age_ms"))) + " ms old");
  if (auto at = position(body); !at.empty()) parts.push_back(std::move(at));
  return labelled(label, parts);
}

std::string link_line(const Json& link) {
  std::vector<std::string> parts;
  if (auto uri = text(link, K("link.uri"))) parts.push_back(std::move(*uri));
  if (const auto alive = flag(link, K("link.alive"))) parts.push_back(*alive ? "alive" : "DOWN");
  if (const auto q = number(link, K("link.quality")))
    parts.push_back(fmt::format("quality {:.0f} %", *q * 100));
  if (io::find_member(link, K("link.sent")))
    parts.push_back("sent " + format_number(io::find_member(link, K("link.sent"))));
  if (io::find_member(link, K("link.lost")))
    parts.push_back("lost " + format_number(io::find_member(link, K("link.lost"))));
  const auto up = number(link, K("link.up_per_s"));
  const auto down = number(link, K("link.down_per_s"));
  if (up && down && (*up > 0 || *down > 0)) {
    parts.push_back(fmt::format("{:.0f}/s up, {:.0f}/s down", *up, *down));
  }
  if (const auto r = number(link, K("link.rssi_dbm")))
    parts.push_back(fmt::format("RSSI {:.0f} dBm", *r));
  if (const auto v = number(link, K("link.battery_v")))
    parts.push_back(fmt::format("battery {:.2f} V", *v));
  // The release the connect found, and its power path (the arming check's); nothing for a
  // link without firmware to ask (sim://).
  if (const Json* fw = io::find_member(link, K("link.firmware")); fw && fw->is_object()) {
    const auto query = text(*fw, K("link.firmware.query"));
    const auto version = text(*fw, K("link.firmware.version"));
    const auto path = text(*fw, K("link.firmware.power_path"));
    if (query == "answered" && version) {
      parts.push_back("firmware " + *version + (path ? " (" + *path + ")" : " (no release)"));
    } else if (query == "pending" || query == "no answer") {
      parts.push_back("firmware " + *query);
    }
  }
  return labelled("link", parts);
}

std::string mocap_line(const Json& mocap) {
  std::vector<std::string> parts;
  if (auto uri = text(mocap, K("mocap.uri"))) parts.push_back(std::move(*uri));
  if (io::find_member(mocap, K("mocap.frames")))
    parts.push_back("frames " + format_number(io::find_member(mocap, K("mocap.frames"))));
  if (io::find_member(mocap, K("mocap.dropped")))
    parts.push_back("dropped " + format_number(io::find_member(mocap, K("mocap.dropped"))));
  return labelled("mocap", parts);
}

std::string realtime_lines(const Json& rt) {
  const auto yes_no = [](bool b) { return b ? "yes" : "no"; };
  std::vector<std::string> parts;
  if (const auto fifo = flag(rt, K("realtime.fifo")))
    parts.push_back(fmt::format("SCHED_FIFO {}", yes_no(*fifo)));
  if (const auto locked = flag(rt, K("realtime.memory_locked"))) {
    parts.push_back(fmt::format("memory locked {}", yes_no(*locked)));
  }
  std::string out = labelled("real time", {join(parts, ", ")});
  if (const Json* warnings = io::find_member(rt, K("realtime.warnings"));
      warnings && warnings->is_array()) {
    for (const Json& w : *warnings) {
      if (w.is_string()) out += "  warning: " + w.get_ref<const std::string&>() + "\n";
    }
  }
  return out;
}

std::string tasks_table(const Json& tasks, std::string_view indent) {
  if (!tasks.is_array() || tasks.empty()) return std::string(indent) + "no tasks\n";
  // Two header rows keep the table inside 80 columns.
  std::vector<std::vector<std::string>> rows{
      {"task", "period", "runs", "overruns", "run µs", "wake µs", "interval ms"},
      {"", "", "", "", "p50/p99/max", "p50/p99/max", "min/p99/max"}};
  for (const Json& task : tasks) {
    if (!task.is_object()) continue;
    rows.push_back(
        {text(task, K("tasks[].name")).value_or("?"),
         format_number(io::find_member(task, K("tasks[].period_ms"))) + " ms",
         format_number(io::find_member(task, K("tasks[].runs"))),
         format_number(io::find_member(task, K("tasks[].overruns"))),
         triple(task, K("tasks[].run_us"),
                {K("tasks[].run_us.p50"), K("tasks[].run_us.p99"), K("tasks[].run_us.max")}),
         triple(task, K("tasks[].wake_us"),
                {K("tasks[].wake_us.p50"), K("tasks[].wake_us.p99"), K("tasks[].wake_us.max")}),
         triple(task, K("tasks[].interval_ms"),
                {K("tasks[].interval_ms.min"), K("tasks[].interval_ms.p99"),
                 K("tasks[].interval_ms.max")})});
  }
  std::string out = table(rows, indent);
  // Rare and serious: a line of its own rather than a column that is almost always 0.
  for (const Json& task : tasks) {
    const Json* caught =
        task.is_object() ? io::find_member(task, K("tasks[].exceptions")) : nullptr;
    if (!caught || !caught->is_number() || caught->get<double>() <= 0) continue;
    out += std::string(indent) + text(task, K("tasks[].name")).value_or("?") + ": " +
           format_number(caught) + " exception(s) caught by the scheduler (the log has them)\n";
  }
  return out;
}

}  // namespace

std::string format_number(const Json* value) {
  if (!value || !value->is_number()) return "-";
  const double x = value->get<double>();
  if (!std::isfinite(x)) return "-";
  const double a = std::abs(x);
  if ((x == std::floor(x) && a < 1e15) || a >= 100) return fmt::format("{:.0f}", x);
  if (a >= 10) return fmt::format("{:.1f}", x);
  return fmt::format("{:.3g}", x);
}

std::string render_tasks(const Json& tasks) {
  return tasks_table(tasks, "");
}

// A dry run: a line, then one per replan's forecast.
std::string render_dry(const Json& trial) {
  const auto passed = flag(trial, K("last_trial.passed"));
  std::string out = "dry run";
  if (io::find_member(trial, K("last_trial.replans")))
    out += ", " + format_number(io::find_member(trial, K("last_trial.replans"))) + " replans";
  if (!passed.value_or(false)) return out + ", the hoop's passage was not seen\n";
  out += ", forecasts of the hoop's passage against it:\n";
  const Json* list = io::find_member(trial, K("last_trial.forecasts"));
  if (!list || !list->is_array()) return out;
  for (const Json& f : *list) {
    out += fmt::format(
        "  replan {:>2}  {:>6} s before  time {:>7} ms  position {:>6} cm\n",
        format_number(io::find_member(f, K("last_trial.forecasts[].replan"))),
        format_number(io::find_member(f, K("last_trial.forecasts[].before_passage_s"))),
        format_number(io::find_member(f, K("last_trial.forecasts[].time_error_ms"))),
        format_number(io::find_member(f, K("last_trial.forecasts[].position_error_cm"))));
  }
  return out;
}

std::string render_trial(const Json& trial) {
  if (!trial.is_object()) return "no trial flown yet\n";
  if (text(trial, K("last_trial.outcome")) == std::optional<std::string>("dry"))
    return render_dry(trial);
  std::vector<std::string> parts;
  if (auto outcome = text(trial, K("last_trial.outcome"))) parts.push_back(std::move(*outcome));
  if (auto estimate = text(trial, K("last_trial.estimated_outcome"))) {
    const bool crossed = flag(trial, K("last_trial.crossed")).value_or(false);
    parts.push_back(std::string("the hoop untracked ") +
                    (crossed ? "at the crossing (" : "at the trial's end (") +
                    format_number(io::find_member(trial, K("last_trial.hoop_age_s"))) +
                    " s old); estimate " + *estimate);
  }
  if (io::find_member(trial, K("last_trial.error_cm"))) {
    parts.push_back("error " + format_number(io::find_member(trial, K("last_trial.error_cm"))) +
                    " cm");
  }
  if (const auto crossed = flag(trial, K("last_trial.crossed"))) {
    parts.push_back(*crossed ? "crossed" : "did not cross");
  }
  if (const auto contact = flag(trial, K("last_trial.contact"))) {
    parts.push_back(*contact ? "touched the hoop" : "no contact");
  }
  if (io::find_member(trial, K("last_trial.replans")))
    parts.push_back(format_number(io::find_member(trial, K("last_trial.replans"))) + " replans");
  if (io::find_member(trial, K("last_trial.at_s")))
    parts.push_back("at " + format_number(io::find_member(trial, K("last_trial.at_s"))) + " s");
  return (parts.empty() ? std::string("a trial (no details)") : join(parts, ", ")) + "\n";
}

std::string render_status(const Json& data) {
  if (!data.is_object()) return "no status\n";
  std::vector<std::string> head{text(data, K("state")).value_or("?")};
  if (const auto up = number(data, K("uptime_s"))) head.push_back("up " + duration(*up));
  if (auto config = text(data, K("config"))) head.push_back("config " + *config);
  std::string out = labelled("hoopd", head);
  const auto section = [&](std::string_view key) -> const Json* {
    const Json* v = io::find_member(data, key);
    return v && v->is_object() ? v : nullptr;
  };
  if (const Json* rt = section(K("realtime"))) out += realtime_lines(*rt);
  if (const Json* quad = section(K("quad"))) out += body_line("quad", *quad);
  if (const Json* hoop = section(K("hoop"))) out += body_line("hoop", *hoop);
  if (const Json* link = section(K("link"))) out += link_line(*link);
  if (const Json* mocap = section(K("mocap"))) out += mocap_line(*mocap);
  if (const Json* tasks = io::find_member(data, K("tasks")))
    out += "tasks\n" + tasks_table(*tasks, "  ");
  if (const Json* trial = io::find_member(data, K("last_trial"))) {
    std::string line = render_trial(*trial);
    line.pop_back();  // labelled() ends the line
    out += labelled("last trial", {line});
  }
  return out;
}

std::string render_answer(control_socket::Command command, const control_socket::Reply& reply) {
  using control_socket::Command;
  switch (command) {
    case Command::kStatus:
      if (reply.data.is_object()) return render_status(reply.data);
      return "hoopd  " + (reply.state.empty() ? std::string("?") : reply.state) + "\n";
    case Command::kStats: {
      const Json* tasks = io::find_member(reply.data, K("tasks"));
      return render_tasks(tasks ? *tasks : Json());
    }
    case Command::kTrial:
      return render_trial(reply.data);
    default:
      if (!reply.message.empty()) return reply.message + "\n";
      return reply.state.empty() ? "ok\n" : "ok (" + reply.state + ")\n";
  }
}

#undef K

}  // namespace hoop::hoopctl
