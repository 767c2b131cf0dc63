#include "daemon/status_json.hpp"

#include <cmath>

#include "core/scoring/crossing_scorer.hpp"
#include "io/status/status_keys.hpp"

namespace hoop::daemon {

namespace {

// Every key through the status description (io/status/status_keys.hpp).
#define K(path) std::string(status::status_key(path))

// Every duration summary has frame_to_link_us's members; the table describes each one's.
io::Json summary_json(const rt::DurationSummary& d, double scale) {
  io::Json j = io::Json::object();
  j[K("latency.frame_to_link_us.min")] = d.min_us * scale;
  j[K("latency.frame_to_link_us.mean")] = d.mean_us * scale;
  j[K("latency.frame_to_link_us.p50")] = d.p50_us * scale;
  j[K("latency.frame_to_link_us.p99")] = d.p99_us * scale;
  j[K("latency.frame_to_link_us.max")] = d.max_us * scale;
  return j;
}

// The quad's and the hoop's objects have the same members.
io::Json body_json(const BodyStatus& b) {
  io::Json j = io::Json::object();
  j[K("quad.tracked")] = b.tracked;
  j[K("quad.age_ms")] = b.age < 0.0 ? io::Json() : io::Json(b.age * 1e3);
  io::Json p = io::Json::array();
  for (double x : b.position) p.push_back(x);
  j[K("quad.position")] = std::move(p);
  return j;
}

std::string_view outcome_name(int outcome) {
  return sim::to_string(static_cast<sim::Outcome>(outcome));
}

}  // namespace

io::Json task_json(const rt::TaskStatsSummary& s) {
  io::Json j = io::Json::object();
  j[K("tasks[].name")] = std::string_view(s.name);
  j[K("tasks[].period_ms")] = s.period_s * 1e3;
  j[K("tasks[].runs")] = s.runs;
  j[K("tasks[].overruns")] = s.overruns;
  j[K("tasks[].woken")] = s.woken;
  j[K("tasks[].exceptions")] = s.exceptions;
  j[K("tasks[].run_us")] = summary_json(s.run, 1.0);
  j[K("tasks[].wake_us")] = summary_json(s.wake, 1.0);
  j[K("tasks[].interval_ms")] = summary_json(s.interval, 1e-3);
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
  j[K("last_trial.number")] = t.number;
  j[K("last_trial.outcome")] = std::string_view("dry");
  j[K("last_trial.passed")] = t.passed;
  if (t.passed) j[K("last_trial.passage_at_s")] = t.passage_time;
  io::Json list = io::Json::array();
  for (int i = 0; i < t.forecasts && t.passed; ++i) {
    const TrialRecord::Forecast& f = t.forecast[i];
    io::Json one = io::Json::object();
    one[K("last_trial.forecasts[].replan")] = i + 1;
    one[K("last_trial.forecasts[].before_passage_s")] = t.passage_time - f.asked_at;
    one[K("last_trial.forecasts[].time_error_ms")] = f.time_error * 1e3;
    one[K("last_trial.forecasts[].position_error_cm")] = f.position_error * 100.0;
    list.push_back(std::move(one));
  }
  j[K("last_trial.forecasts")] = std::move(list);
  j[K("last_trial.replans")] = t.replans;
  j[K("last_trial.at_s")] = t.ended_at;
  return j;
}

io::Json trial_json(const TrialRecord& t, const std::optional<SimTruth>& truth) {
  if (t.number == 0) return {};
  if (t.dry) return dry_json(t);
  io::Json j = io::Json::object();
  j[K("last_trial.number")] = t.number;
  // Unscored: the hoop was not tracked at the crossing; the estimate is kept beside it.
  j[K("last_trial.outcome")] = t.scored ? outcome_name(t.outcome) : std::string_view("unscored");
  if (!t.scored) {
    j[K("last_trial.estimated_outcome")] = outcome_name(t.outcome);
    j[K("last_trial.hoop_age_s")] = t.hoop_age;
  }
  j[K("last_trial.error_cm")] = t.error * 100.0;
  j[K("last_trial.crossed")] = t.crossed;
  j[K("last_trial.contact")] = t.contact;
  j[K("last_trial.replans")] = t.replans;
  j[K("last_trial.at_s")] = t.ended_at;
  if (truth && truth->thrown) {
    io::Json s = io::Json::object();
    s[K("last_trial.sim_truth.outcome")] = outcome_name(truth->outcome);
    s[K("last_trial.sim_truth.error_cm")] = truth->error * 100.0;
    s[K("last_trial.sim_truth.crossed")] = truth->crossed;
    s[K("last_trial.sim_truth.contact")] = truth->contact;
    s[K("last_trial.sim_truth.final")] = truth->hoop_down;
    j[K("last_trial.sim_truth")] = std::move(s);
  }
  return j;
}

io::Json log_json(const FlightLogStatus& log) {
  io::Json j = io::Json::object();
  j[K("log.directory")] = log.directory;
  j[K("log.file")] = log.file;
  j[K("log.files")] = log.files;
  j[K("log.rows_written")] = log.rows_written;
  j[K("log.rows_lost")] = log.rows_lost;
  j[K("log.write_errors")] = log.write_errors;
  j[K("log.trials_written")] = log.trials_written;
  j[K("log.last_error")] = log.last_error;
  return j;
}

io::Json status_json(const DaemonFacts& facts, double uptime, const ControlSnapshot& snap,
                     const io::LinkStatus& link, const rt::DurationSummary& frame_to_link,
                     double kill_to_stop_ms, const std::vector<rt::TaskStatsSummary>& tasks,
                     const std::optional<SimTruth>& truth) {
  io::Json j = io::Json::object();
  j[K("state")] = trial::to_string(snap.state);
  j[K("uptime_s")] = uptime;
  j[K("config")] = facts.config;

  io::Json rt = io::Json::object();
  rt[K("realtime.fifo")] = facts.fifo;
  rt[K("realtime.memory_locked")] = facts.memory_locked;
  io::Json warnings = io::Json::array();
  for (const auto& w : facts.warnings) warnings.push_back(w);
  rt[K("realtime.warnings")] = std::move(warnings);
  j[K("realtime")] = std::move(rt);

  j[K("quad")] = body_json(snap.quad);
  j[K("hoop")] = body_json(snap.hoop);

  io::Json l = io::Json::object();
  l[K("link.uri")] = facts.link_uri;
  l[K("link.alive")] = link.alive;
  l[K("link.quality")] = link.quality;  // NaN (not measured) prints as null
  l[K("link.sent")] = link.sent;
  l[K("link.lost")] = link.lost;
  l[K("link.battery_v")] = link.battery_v;
  l[K("link.received")] = link.received;
  l[K("link.retries")] = link.retries;
  l[K("link.up_per_s")] = link.up_per_s;
  l[K("link.down_per_s")] = link.down_per_s;
  l[K("link.rssi_dbm")] = link.rssi_dbm;
  l[K("link.poses")] = link.poses;
  // The release the connect found (the arming check compares its power path with the
  // config's): null when this link has none to ask.
  io::Json fw = io::Json::object();
  fw[K("link.firmware.query")] = std::string(io::firmware_query_name(link.firmware.query));
  fw[K("link.firmware.version")] = std::string(link.firmware.version());
  if (const auto r = link.firmware.known_release()) {
    fw[K("link.firmware.power_path")] =
        std::string(firmware::power_path_name(firmware::power_path_of(*r)));
  } else {
    fw[K("link.firmware.power_path")] = io::Json();
  }
  l[K("link.firmware")] = std::move(fw);
  j[K("link")] = std::move(l);

  io::Json m = io::Json::object();
  m[K("mocap.uri")] = facts.mocap_uri;
  m[K("mocap.frames")] = snap.frames;
  m[K("mocap.dropped")] = snap.frames_dropped;
  j[K("mocap")] = std::move(m);

  io::Json latency = io::Json::object();
  latency[K("latency.frame_to_link_us")] = summary_json(frame_to_link, 1.0);
  latency[K("latency.kill_to_stop_ms")] =
      kill_to_stop_ms < 0.0 ? io::Json() : io::Json(kill_to_stop_ms);
  j[K("latency")] = std::move(latency);

  j[K("tasks")] = tasks_json(tasks);
  j[K("replans")] = snap.replans;
  j[K("faults")] = snap.faults;
  j[K("last_trial")] = trial_json(snap.last_trial, truth);
  return j;
}

#undef K

}  // namespace hoop::daemon
