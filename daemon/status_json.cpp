#include "daemon/status_json.hpp"

#include <cmath>

#include "core/sim/crossing_scorer.hpp"

namespace hoop::daemon {

namespace {

io::Json summary_json(const rt::DurationSummary& d, double scale) {
  io::Json j = io::Json::object();
  j.set("min", d.min_us * scale);
  j.set("mean", d.mean_us * scale);
  j.set("p50", d.p50_us * scale);
  j.set("p99", d.p99_us * scale);
  j.set("max", d.max_us * scale);
  return j;
}

io::Json body_json(const BodyStatus& b) {
  io::Json j = io::Json::object();
  j.set("tracked", b.tracked);
  j.set("age_ms", b.age < 0.0 ? io::Json() : io::Json(b.age * 1e3));
  io::Json p = io::Json::array();
  for (double x : b.position) p.push(x);
  j.set("position", std::move(p));
  return j;
}

std::string_view outcome_name(int outcome) {
  return sim::to_string(static_cast<sim::Outcome>(outcome));
}

}  // namespace

io::Json task_json(const rt::TaskStatsSummary& s) {
  io::Json j = io::Json::object();
  j.set("name", std::string_view(s.name));
  j.set("period_ms", s.period_s * 1e3);
  j.set("runs", s.runs);
  j.set("overruns", s.overruns);
  j.set("woken", s.woken);
  j.set("run_us", summary_json(s.run, 1.0));
  j.set("wake_us", summary_json(s.wake, 1.0));
  j.set("interval_ms", summary_json(s.interval, 1e-3));
  return j;
}

io::Json tasks_json(const std::vector<rt::TaskStatsSummary>& tasks) {
  io::Json j = io::Json::array();
  for (const auto& t : tasks) j.push(task_json(t));
  return j;
}

// A dry run's forecasts, by replan: how long before the passage each was asked for, and how
// far off its passage time and hoop centre were.
io::Json dry_json(const TrialRecord& t) {
  io::Json j = io::Json::object();
  j.set("number", t.number);
  j.set("outcome", std::string_view("dry"));
  j.set("passed", t.passed);
  if (t.passed) j.set("passage_at_s", t.passage_time);
  io::Json list = io::Json::array();
  for (int i = 0; i < t.forecasts && t.passed; ++i) {
    const TrialRecord::Forecast& f = t.forecast[i];
    io::Json one = io::Json::object();
    one.set("replan", i + 1);
    one.set("before_passage_s", t.passage_time - f.asked_at);
    one.set("time_error_ms", f.time_error * 1e3);
    one.set("position_error_cm", f.position_error * 100.0);
    list.push(std::move(one));
  }
  j.set("forecasts", std::move(list));
  j.set("replans", t.replans);
  j.set("at_s", t.ended_at);
  return j;
}

io::Json trial_json(const TrialRecord& t, const std::optional<SimTruth>& truth) {
  if (t.number == 0) return {};
  if (t.dry) return dry_json(t);
  io::Json j = io::Json::object();
  j.set("number", t.number);
  // Unscored: the hoop was not tracked at the crossing; the estimate is kept beside it.
  j.set("outcome", t.scored ? outcome_name(t.outcome) : std::string_view("unscored"));
  if (!t.scored) {
    j.set("estimated_outcome", outcome_name(t.outcome));
    j.set("hoop_age_s", t.hoop_age);
  }
  j.set("error_cm", t.error * 100.0);
  j.set("crossed", t.crossed);
  j.set("contact", t.contact);
  j.set("replans", t.replans);
  j.set("at_s", t.ended_at);
  if (truth && truth->thrown) {
    io::Json s = io::Json::object();
    s.set("outcome", outcome_name(truth->outcome));
    s.set("error_cm", truth->error * 100.0);
    s.set("crossed", truth->crossed);
    s.set("contact", truth->contact);
    s.set("final", truth->hoop_down);
    j.set("sim_truth", std::move(s));
  }
  return j;
}

io::Json log_json(const FlightLogStatus& log) {
  io::Json j = io::Json::object();
  j.set("directory", log.directory);
  j.set("file", log.file);
  j.set("files", log.files);
  j.set("rows_written", log.rows_written);
  j.set("rows_lost", log.rows_lost);
  j.set("write_errors", log.write_errors);
  j.set("trials_written", log.trials_written);
  j.set("last_error", log.last_error);
  return j;
}

io::Json status_json(const DaemonFacts& facts, double uptime, const ControlSnapshot& snap,
                     const io::LinkStatus& link, const rt::DurationSummary& frame_to_link,
                     double kill_to_stop_ms, const std::vector<rt::TaskStatsSummary>& tasks,
                     const std::optional<SimTruth>& truth) {
  io::Json j = io::Json::object();
  j.set("state", trial::to_string(snap.state));
  j.set("uptime_s", uptime);
  j.set("config", facts.config);

  io::Json rt = io::Json::object();
  rt.set("fifo", facts.fifo);
  rt.set("memory_locked", facts.memory_locked);
  io::Json warnings = io::Json::array();
  for (const auto& w : facts.warnings) warnings.push(w);
  rt.set("warnings", std::move(warnings));
  j.set("realtime", std::move(rt));

  j.set("quad", body_json(snap.quad));
  j.set("hoop", body_json(snap.hoop));

  io::Json l = io::Json::object();
  l.set("uri", facts.link_uri);
  l.set("alive", link.alive);
  l.set("quality", link.quality);  // NaN (not measured) prints as null
  l.set("sent", link.sent);
  l.set("lost", link.lost);
  l.set("battery_v", link.battery_v);
  l.set("received", link.received);
  l.set("retries", link.retries);
  l.set("up_per_s", link.up_per_s);
  l.set("down_per_s", link.down_per_s);
  l.set("rssi_dbm", link.rssi_dbm);
  l.set("poses", link.poses);
  // The release the connect found (the arming check compares its power path with the
  // config's): null when this link has none to ask.
  io::Json fw = io::Json::object();
  fw.set("query", std::string(io::firmware_query_name(link.firmware.query)));
  fw.set("version", std::string(link.firmware.version()));
  if (const auto r = link.firmware.known_release()) {
    fw.set("power_path", std::string(firmware::power_path_name(firmware::power_path_of(*r))));
  } else {
    fw.set("power_path", io::Json());
  }
  l.set("firmware", std::move(fw));
  j.set("link", std::move(l));

  io::Json m = io::Json::object();
  m.set("uri", facts.mocap_uri);
  m.set("frames", snap.frames);
  m.set("dropped", snap.frames_dropped);
  j.set("mocap", std::move(m));

  io::Json latency = io::Json::object();
  latency.set("frame_to_link_us", summary_json(frame_to_link, 1.0));
  latency.set("kill_to_stop_ms", kill_to_stop_ms < 0.0 ? io::Json() : io::Json(kill_to_stop_ms));
  j.set("latency", std::move(latency));

  j.set("tasks", tasks_json(tasks));
  j.set("replans", snap.replans);
  j.set("faults", snap.faults);
  j.set("last_trial", trial_json(snap.last_trial, truth));
  return j;
}

}  // namespace hoop::daemon
