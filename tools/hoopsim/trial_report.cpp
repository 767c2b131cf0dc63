#include "tools/hoopsim/trial_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/wire/json.hpp"

namespace hoop::tools {

namespace {

// A dash or its braking that comes this low has too little room left for a quad falling at
// metres per second (it brakes at about 3 m/s² on the thrust limit).
constexpr double kLowHeight = 0.5;  // m

constexpr sim::Outcome kOutcomes[] = {sim::Outcome::kClean, sim::Outcome::kClippedThrough,
                                      sim::Outcome::kClippedMiss, sim::Outcome::kMiss};

// JSON has no spelling for a missing figure; null says "not measured".
io::Json number(double x) {
  return std::isfinite(x) ? io::Json(x) : io::Json();
}

io::Json vec(const Eigen::Vector3d& v) {
  return io::Json::array({number(v[0]), number(v[1]), number(v[2])});
}

// The vehicle the trial truly flew (the scenario's vehicle section drawn).
io::Json vehicle_json(const sim::VehicleTruth& v) {
  io::Json j = io::Json::object();
  j["mass_kg"] = number(v.body.mass);
  j["inertia"] = vec(v.body.inertia);
  j["thrust_scale"] = number(v.rotors.thrust_scale);
  j["motor_lag_s"] = number(v.rotors.time_constant);
  j["marker_offset_m"] = vec(v.marker_offset);
  j["firmware"] = firmware::to_string(v.release);
  j["battery_charge"] = number(v.battery_charge);
  return j;
}

io::Json throw_json(const sim::HoopThrow& h) {
  io::Json j = io::Json::object();
  j["position"] = vec(h.position);
  j["velocity"] = vec(h.velocity);
  j["yaw_deg"] = number(h.yaw * 180 / M_PI);
  j["spin_deg_s"] = vec(h.spin * 180 / M_PI);
  j["apex_height"] = number(h.apex_height);
  return j;
}

io::Json trial_json(const sim::TrialResult& t) {
  io::Json j = io::Json::object();
  j["index"] = t.index;
  j["throw"] = throw_json(t.draw.hoop);
  j["mocap_latency_s"] = number(t.draw.mocap_latency);
  j["radio_latency_s"] = number(t.draw.radio_latency);
  j["vehicle"] = vehicle_json(t.draw.vehicle);
  j["outcome"] = sim::to_string(t.score.outcome);
  j["reason"] = sim::to_string(t.score.reason);
  j["crossed"] = t.score.crossed;
  j["crossing_point_m"] = io::Json::array({number(t.score.point[0]), number(t.score.point[1])});
  j["error_cm"] = t.score.crossed ? number(100 * t.score.error) : io::Json();
  j["crossing_time_s"] = t.score.crossed ? number(t.score.time - t.release_time) : io::Json();
  j["replans"] = t.replans;
  io::Json solves = io::Json::array();
  for (int k = 0; k < std::min<int>(t.replans, flight::PipelineStats::kMaxSolves); ++k) {
    solves.push_back(number(t.solve_ms[static_cast<std::size_t>(k)]));
  }
  j["solve_ms"] = std::move(solves);
  j["crashed"] = t.crashed;
  j["lowest_m"] = number(t.lowest_height);
  if (t.failsafe.injected != sim::InjectedFault::kNone) {
    j["failsafe"] = {{"injected", sim::to_string(t.failsafe.injected)},
                     {"at_s", t.failsafe.outcome == sim::FailsafeOutcome::kNone
                                  ? io::Json()
                                  : number(t.failsafe.at - t.release_time)},
                     {"raised", flight::to_string(t.failsafe.raised)},
                     {"outcome", sim::to_string(t.failsafe.outcome)}};
  }
  if (t.dry) {
    j["dry"] = true;
    io::Json forecasts = io::Json::array();
    for (int k = 0; k < (t.forecasts.passed() ? t.forecasts.count() : 0); ++k) {
      const scoring::Forecast& f = t.forecasts.at(k);
      io::Json one = io::Json::object();
      one["before_passage_s"] = number(t.forecasts.passage_time() - f.asked_at);
      one["time_error_ms"] = number(f.time_error * 1e3);
      one["position_error_cm"] = number(f.position_error * 100.0);
      forecasts.push_back(std::move(one));
    }
    j["forecasts"] = std::move(forecasts);
  }
  return j;
}

}  // namespace

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(at));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (at - static_cast<double>(i)) * (v[j] - v[i]);
}

RunStatistics statistics(const std::vector<sim::TrialResult>& trials, const RunInfo& info) {
  RunStatistics s;
  s.count = static_cast<int>(trials.size());
  std::vector<double> errors, solves, lowest;
  double replans = 0.0;
  for (const auto& t : trials) {
    ++s.outcomes[static_cast<std::size_t>(t.score.outcome)];
    if (t.crashed) {
      ++s.crashed;
      if (t.score.outcome == sim::Outcome::kClean) ++s.crashed_after_clean;
    }
    if (std::isfinite(t.lowest_height)) {
      lowest.push_back(t.lowest_height);
      if (t.lowest_height < kLowHeight) ++s.below_half_metre;
    }
    if (t.score.crossed) errors.push_back(100.0 * t.score.error);
    replans += t.replans;
    for (int i = 0; i < std::min<int>(t.replans, flight::PipelineStats::kMaxSolves); ++i) {
      solves.push_back(t.solve_ms[static_cast<std::size_t>(i)]);
    }
    s.simulated_seconds += t.simulated_seconds;
    if (t.failsafe.injected != sim::InjectedFault::kNone) s.injected = t.failsafe.injected;
    ++s.failsafes[static_cast<std::size_t>(t.failsafe.outcome)];
    if (t.failsafe.outcome != sim::FailsafeOutcome::kNone) {
      ++s.raised[static_cast<std::size_t>(t.failsafe.raised)];
    }
  }
  s.clean_rate = s.count ? static_cast<double>(s.outcomes[0]) / s.count : 0.0;
  s.crossed = static_cast<int>(errors.size());
  if (!errors.empty()) {
    double sum = 0.0, sum2 = 0.0;
    for (const double e : errors) sum += e;
    s.error_mean_cm = sum / static_cast<double>(errors.size());
    for (const double e : errors) sum2 += (e - s.error_mean_cm) * (e - s.error_mean_cm);
    s.error_std_cm = std::sqrt(sum2 / static_cast<double>(errors.size()));
    s.error_p95_cm = quantile(errors, 0.95);
  }
  s.replans_mean = s.count ? replans / s.count : 0.0;
  // None flew a dash (every trial failed before it): not a height of 0, which is the floor.
  s.lowest_p05_m = lowest.empty() ? std::nan("") : quantile(lowest, 0.05);
  s.solve_median_ms = quantile(solves, 0.5);
  s.solve_p99_ms = quantile(solves, 0.99);
  s.realtime_factor = info.cpu_seconds > 0 ? s.simulated_seconds / info.cpu_seconds : 0.0;
  return s;
}

std::string summary_table(const RunStatistics& s, const RunInfo& info) {
  std::string out = fmt::format("scenario {}: {} trials, seed {}, {} job(s)\n", info.scenario,
                                s.count, info.seed, info.jobs);
  out += fmt::format("  {:<16} {:>6} {:>7}\n", "outcome", "count", "%");
  for (const sim::Outcome o : kOutcomes) {
    const int n = s.outcomes[static_cast<std::size_t>(o)];
    out += fmt::format("  {:<16} {:>6} {:>7.1f}\n", sim::to_string(o), n,
                       s.count ? 100.0 * n / s.count : 0.0);
  }
  out += fmt::format("  crossing error (cm): mean {:.1f}, std {:.1f}, p95 {:.1f} ({} crossed)\n",
                     s.error_mean_cm, s.error_std_cm, s.error_p95_cm, s.crossed);
  out += fmt::format("  replans per trial: {:.1f}\n", s.replans_mean);
  out += fmt::format(
      "  floor: {} crashed ({} after a clean crossing); {} came below {:.1f} m; lowest height "
      "p5 {}\n",
      s.crashed, s.crashed_after_clean, s.below_half_metre, kLowHeight,
      std::isnan(s.lowest_p05_m) ? "none (no trial flew a dash)"
                                 : fmt::format("{:.2f} m", s.lowest_p05_m));
  out += fmt::format("  planner solve (ms): median {:.3f}, p99 {:.3f}\n", s.solve_median_ms,
                     s.solve_p99_ms);
  if (s.injected != sim::InjectedFault::kNone) {
    const int reached = s.count - s.failsafes[0];
    out += fmt::format("  injected {}: reached {} of {} flights; after it:",
                       sim::to_string(s.injected), reached, s.count);
    for (std::size_t i = 1; i < s.failsafes.size(); ++i) {
      out += fmt::format(" {} {}{}", sim::to_string(static_cast<sim::FailsafeOutcome>(i)),
                         s.failsafes[i], i + 1 < s.failsafes.size() ? "," : "\n");
    }
    std::string raised;
    for (std::size_t i = 0; i < s.raised.size(); ++i) {
      if (s.raised[i] == 0) continue;
      raised += fmt::format("{}{} {}", raised.empty() ? "" : ", ",
                            flight::to_string(static_cast<flight::Fault>(i)), s.raised[i]);
    }
    out += "  last fault raised: " + (raised.empty() ? std::string("none") : raised) + "\n";
  }
  out += fmt::format("  {:.0f} s simulated in {:.2f} s of wall time: {:.0f}x real time per core\n",
                     s.simulated_seconds, info.wall_seconds, s.realtime_factor);
  return out;
}

std::vector<ForecastRow> forecast_statistics(const std::vector<sim::TrialResult>& trials) {
  std::vector<ForecastRow> rows;
  for (int k = 0; k < scoring::ForecastScorer::kMaxForecasts; ++k) {
    std::vector<double> before, dt, dp;
    for (const sim::TrialResult& t : trials) {
      if (!t.dry || !t.forecasts.passed() || t.forecasts.count() <= k) continue;
      const scoring::Forecast& f = t.forecasts.at(k);
      before.push_back(t.forecasts.passage_time() - f.asked_at);
      dt.push_back(std::abs(f.time_error) * 1e3);
      dp.push_back(f.position_error * 100.0);
    }
    if (dt.empty()) break;
    rows.push_back({k + 1, static_cast<int>(dt.size()), quantile(before, 0.5), quantile(dt, 0.5),
                    quantile(dt, 0.95), quantile(dp, 0.5), quantile(dp, 0.95)});
  }
  return rows;
}

std::string forecast_table(const std::vector<ForecastRow>& rows, int trials) {
  std::string out = fmt::format(
      "  dry runs: every replan's forecast of the hoop's passage, against it ({} trials)\n"
      "  {:>6} {:>6} {:>10} {:>22} {:>22}\n",
      trials, "replan", "trials", "before (s)", "time error (ms) p50/p95", "position (cm) p50/p95");
  for (const ForecastRow& r : rows) {
    out += fmt::format("  {:>6} {:>6} {:>10.2f} {:>13.1f} / {:>6.1f} {:>13.1f} / {:>6.1f}\n",
                       r.replan, r.count, r.before_s, r.time_median_ms, r.time_p95_ms,
                       r.position_median_cm, r.position_p95_cm);
  }
  return out;
}

io::Json report_json(const std::vector<sim::TrialResult>& trials, const RunStatistics& s,
                     const RunInfo& info) {
  io::Json j = io::Json::object();
  j["scenario"] = info.scenario;
  j["count"] = s.count;
  j["seed"] = info.seed;
  io::Json outcomes = io::Json::object();
  for (std::size_t i = 0; i < 4; ++i) outcomes[sim::to_string(kOutcomes[i])] = s.outcomes[i];
  j["outcomes"] = std::move(outcomes);
  j["clean_rate"] = number(s.clean_rate);
  j["error_cm"] = {{"mean", number(s.error_mean_cm)},
                   {"std", number(s.error_std_cm)},
                   {"p95", number(s.error_p95_cm)}};
  j["replans_mean"] = number(s.replans_mean);
  j["floor"] = {{"crashed", s.crashed},
                {"crashed_after_clean", s.crashed_after_clean},
                {"below_0_5_m", s.below_half_metre},
                {"lowest_p5_m", number(s.lowest_p05_m)}};
  j["solve_ms"] = {{"median", number(s.solve_median_ms)}, {"p99", number(s.solve_p99_ms)}};
  j["realtime_factor"] = number(s.realtime_factor);
  if (s.injected != sim::InjectedFault::kNone) {
    io::Json ends = io::Json::object();
    for (std::size_t i = 0; i < s.failsafes.size(); ++i) {
      ends[std::string(sim::to_string(static_cast<sim::FailsafeOutcome>(i)))] = s.failsafes[i];
    }
    j["failsafes"] = {{"injected", sim::to_string(s.injected)}, {"outcomes", std::move(ends)}};
  }
  io::Json list = io::Json::array();
  for (const sim::TrialResult& t : trials) list.push_back(trial_json(t));
  j["trials"] = std::move(list);
  return j;
}

// One member a line and one trial a line: a report of a thousand trials stays readable with
// grep and a pager, and any JSON reader takes it whole.
std::string to_json(const std::vector<sim::TrialResult>& trials, const RunStatistics& s,
                    const RunInfo& info) {
  const io::Json report = report_json(trials, s, info);
  std::string out = "{";
  bool first = true;
  for (const auto& [key, value] : report.items()) {
    out += first ? "\n  " : ",\n  ";
    first = false;
    out += io::dump_json(key) + ": ";
    if (key != "trials") {
      out += io::dump_json(value);
      continue;
    }
    out += "[";
    for (std::size_t i = 0; i < value.size(); ++i) {
      out += (i ? ",\n    " : "\n    ") + io::dump_json(value[i]);
    }
    out += value.empty() ? "]" : "\n  ]";
  }
  out += "\n}\n";
  return out;
}

std::string power_path_warning(const std::vector<sim::TrialResult>& trials,
                               firmware::PowerPath configured) {
  int others = 0;
  const sim::TrialResult* first = nullptr;
  for (const sim::TrialResult& t : trials) {
    if (firmware::power_path_of(t.draw.vehicle.release) == configured) continue;
    if (!first) first = &t;
    ++others;
  }
  if (!first) return "";
  const firmware::Release& r = first->draw.vehicle.release;
  return fmt::format(
      "warning: {} of {} trials flew firmware on another power path than vehicle.power_path "
      "({}; trial {}: {}, {}): they were flown on the wrong thrust map, where hoopd on a real "
      "link refuses to arm\n",
      others, trials.size(), firmware::power_path_name(configured), first->index,
      firmware::to_string(r), firmware::power_path_name(firmware::power_path_of(r)));
}

}  // namespace hoop::tools
