#include "daemon/status_json.hpp"

#include <cmath>

#include "core/sim/crossing_scorer.hpp"

namespace hoop::daemon {

namespace {

io::Json summary_json(const rt::DurationSummary& d, double scale) {
  io::Json j = io::Json::object();
  j["min"] = d.min_us * scale;
  j["mean"] = d.mean_us * scale;
  j["p50"] = d.p50_us * scale;
  j["p99"] = d.p99_us * scale;
  j["max"] = d.max_us * scale;
  return j;
}

io::Json body_json(const BodyStatus& b) {
  io::Json j = io::Json::object();
  j["tracked"] = b.tracked;
  j["age_ms"] = b.age < 0.0 ? io::Json() : io::Json(b.age * 1e3);
  io::Json p = io::Json::array();
  for (double x : b.position) p.push_back(x);
  j["position"] = std::move(p);
  return j;
}

std::string_view outcome_name(int outcome) {
  return sim::to_string(static_cast<sim::Outcome>(outcome));
}

}  // namespace

io::Json task_json(const rt::TaskStatsSummary& s) {
  io::Json j = io::Json::object();
  j["name"] = std::string_view(s.name);
  j["period_ms"] = s.period_s * 1e3;
  j["runs"] = s.runs;
  j["overruns"] = s.overruns;
  j["woken"] = s.woken;
  j["run_us"] = summary_json(s.run, 1.0);
  j["wake_us"] = summary_json(s.wake, 1.0);
  j["interval_ms"] = summary_json(s.interval, 1e-3);
  return j;
}

io::Json tasks_json(const std::vector<rt::TaskStatsSummary>& tasks) {
  io::Json j = io::Json::array();
  for (const auto& t : tasks) j.push_back(task_json(t));
  return j;
}

// A dry run's forecasts, by replan: how long before the passage each was asked for, and how
// far off its passage time and hoop centre were.
io::Json dry_json(const TrialRecord& t) {
  io::Json j = io::Json::object();
  j["number"] = t.number;
  j["outcome"] = std::string_view("dry");
  j["passed"] = t.passed;
  if (t.passed) j["passage_at_s"] = t.passage_time;
  io::Json list = io::Json::array();
  for (int i = 0; i < t.forecasts && t.passed; ++i) {
    const TrialRecord::Forecast& f = t.forecast[i];
    io::Json one = io::Json::object();
    one["replan"] = i + 1;
    one["before_passage_s"] = t.passage_time - f.asked_at;
    one["time_error_ms"] = f.time_error * 1e3;
    one["position_error_cm"] = f.position_error * 100.0;
    list.push_back(std::move(one));
  }
  j["forecasts"] = std::move(list);
  j["replans"] = t.replans;
  j["at_s"] = t.ended_at;
  return j;
}

io::Json trial_json(const TrialRecord& t, const std::optional<SimTruth>& truth) {
  if (t.number == 0) return {};
  if (t.dry) return dry_json(t);
  io::Json j = io::Json::object();
  j["number"] = t.number;
  // Unscored: the hoop was not tracked at the crossing; the estimate is kept beside it.
  j["outcome"] = t.scored ? outcome_name(t.outcome) : std::string_view("unscored");
  if (!t.scored) {
    j["estimated_outcome"] = outcome_name(t.outcome);
    j["hoop_age_s"] = t.hoop_age;
  }
  j["error_cm"] = t.error * 100.0;
  j["crossed"] = t.crossed;
  j["contact"] = t.contact;
  j["replans"] = t.replans;
  j["at_s"] = t.ended_at;
  if (truth && truth->thrown) {
    io::Json s = io::Json::object();
    s["outcome"] = outcome_name(truth->outcome);
    s["error_cm"] = truth->error * 100.0;
    s["crossed"] = truth->crossed;
    s["contact"] = truth->contact;
    s["final"] = truth->hoop_down;
    j["sim_truth"] = std::move(s);
  }
  return j;
}

io::Json log_json(const FlightLogStatus& log) {
  io::Json j = io::Json::object();
  j["directory"] = log.directory;
  j["file"] = log.file;
  j["files"] = log.files;
  j["rows_written"] = log.rows_written;
  j["rows_lost"] = log.rows_lost;
  j["write_errors"] = log.write_errors;
  j["trials_written"] = log.trials_written;
  j["last_error"] = log.last_error;
  return j;
}

io::Json status_json(const DaemonFacts& facts, double uptime, const ControlSnapshot& snap,
                     const io::LinkStatus& link, const rt::DurationSummary& frame_to_link,
                     double kill_to_stop_ms, const std::vector<rt::TaskStatsSummary>& tasks,
                     const std::optional<SimTruth>& truth) {
  io::Json j = io::Json::object();
  j["state"] = trial::to_string(snap.state);
  j["uptime_s"] = uptime;
  j["config"] = facts.config;

  io::Json rt = io::Json::object();
  rt["fifo"] = facts.fifo;
  rt["memory_locked"] = facts.memory_locked;
  io::Json warnings = io::Json::array();
  for (const auto& w : facts.warnings) warnings.push_back(w);
  rt["warnings"] = std::move(warnings);
  j["realtime"] = std::move(rt);

  j["quad"] = body_json(snap.quad);
  j["hoop"] = body_json(snap.hoop);

  io::Json l = io::Json::object();
  l["uri"] = facts.link_uri;
  l["alive"] = link.alive;
  l["quality"] = link.quality;  // NaN (not measured) prints as null
  l["sent"] = link.sent;
  l["lost"] = link.lost;
  l["battery_v"] = link.battery_v;
  l["received"] = link.received;
  l["retries"] = link.retries;
  l["up_per_s"] = link.up_per_s;
  l["down_per_s"] = link.down_per_s;
  l["rssi_dbm"] = link.rssi_dbm;
  l["poses"] = link.poses;
  // The release the connect found (the arming check compares its power path with the
  // config's): null when this link has none to ask.
  io::Json fw = io::Json::object();
  fw["query"] = std::string(io::firmware_query_name(link.firmware.query));
  fw["version"] = std::string(link.firmware.version());
  if (const auto r = link.firmware.known_release()) {
    fw["power_path"] = std::string(firmware::power_path_name(firmware::power_path_of(*r)));
  } else {
    fw["power_path"] = io::Json();
  }
  l["firmware"] = std::move(fw);
  j["link"] = std::move(l);

  io::Json m = io::Json::object();
  m["uri"] = facts.mocap_uri;
  m["frames"] = snap.frames;
  m["dropped"] = snap.frames_dropped;
  j["mocap"] = std::move(m);

  io::Json latency = io::Json::object();
  latency["frame_to_link_us"] = summary_json(frame_to_link, 1.0);
  latency["kill_to_stop_ms"] = kill_to_stop_ms < 0.0 ? io::Json() : io::Json(kill_to_stop_ms);
  j["latency"] = std::move(latency);

  j["tasks"] = tasks_json(tasks);
  j["replans"] = snap.replans;
  j["faults"] = snap.faults;
  j["last_trial"] = trial_json(snap.last_trial, truth);
  return j;
}

}  // namespace hoop::daemon
