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

// The project's one JSON string writer: escapes, and replaces bytes that are not UTF-8 (a
// scenario's name is free text), so the report is always valid JSON.
std::string json_string(const std::string& s) {
  return io::Json(s).dump();
}

std::string json_number(double x) {
  return std::isfinite(x) ? fmt::format("{}", x) : "null";
}

std::string json_vec(const Eigen::Vector3d& v) {
  return fmt::format("[{}, {}, {}]", json_number(v[0]), json_number(v[1]), json_number(v[2]));
}

// The vehicle the trial truly flew (the scenario's vehicle section drawn).
std::string json_vehicle(const sim::VehicleTruth& v) {
  return fmt::format(
      "{{\"mass_kg\": {}, \"inertia\": {}, \"thrust_scale\": {}, \"motor_lag_s\": {}, "
      "\"marker_offset_m\": {}, \"firmware\": \"{}\", \"battery_charge\": {}}}",
      json_number(v.body.mass), json_vec(v.body.inertia), json_number(v.rotors.thrust_scale),
      json_number(v.rotors.time_constant), json_vec(v.marker_offset),
      firmware::to_string(v.release), json_number(v.battery_charge));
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

std::string to_json(const std::vector<sim::TrialResult>& trials, const RunStatistics& s,
                    const RunInfo& info) {
  std::string out = "{\n";
  out += fmt::format("  \"scenario\": {},\n  \"count\": {},\n  \"seed\": {},\n",
                     json_string(info.scenario), s.count, info.seed);
  out += "  \"outcomes\": {";
  for (std::size_t i = 0; i < 4; ++i) {
    out += fmt::format("{}\"{}\": {}", i ? ", " : "", sim::to_string(kOutcomes[i]), s.outcomes[i]);
  }
  out += "},\n";
  out += fmt::format("  \"clean_rate\": {},\n", json_number(s.clean_rate));
  out += fmt::format("  \"error_cm\": {{\"mean\": {}, \"std\": {}, \"p95\": {}}},\n",
                     json_number(s.error_mean_cm), json_number(s.error_std_cm),
                     json_number(s.error_p95_cm));
  out += fmt::format("  \"replans_mean\": {},\n", json_number(s.replans_mean));
  out += fmt::format(
      "  \"floor\": {{\"crashed\": {}, \"crashed_after_clean\": {}, \"below_0_5_m\": {}, "
      "\"lowest_p5_m\": {}}},\n",
      s.crashed, s.crashed_after_clean, s.below_half_metre, json_number(s.lowest_p05_m));
  out += fmt::format("  \"solve_ms\": {{\"median\": {}, \"p99\": {}}},\n",
                     json_number(s.solve_median_ms), json_number(s.solve_p99_ms));
  out += fmt::format("  \"realtime_factor\": {},\n", json_number(s.realtime_factor));
  out += "  \"trials\": [";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const sim::TrialResult& t = trials[i];
    const sim::HoopThrow& h = t.draw.hoop;
    std::string solves;
    for (int k = 0; k < std::min<int>(t.replans, flight::PipelineStats::kMaxSolves); ++k) {
      solves += (k ? ", " : "") + json_number(t.solve_ms[static_cast<std::size_t>(k)]);
    }
    out += fmt::format(
        "{}\n    {{\"index\": {}, \"throw\": {{\"position\": {}, \"velocity\": {}, "
        "\"yaw_deg\": {}, \"spin_deg_s\": {}, \"apex_height\": {}}}, \"mocap_latency_s\": {}, "
        "\"radio_latency_s\": {}, \"vehicle\": {}, \"outcome\": \"{}\", \"reason\": {}, "
        "\"crossed\": {}, "
        "\"crossing_point_m\": [{}, {}], \"error_cm\": {}, \"crossing_time_s\": {}, "
        "\"replans\": {}, \"solve_ms\": [{}], \"crashed\": {}, \"lowest_m\": {}}}",
        i ? "," : "", t.index, json_vec(h.position), json_vec(h.velocity),
        json_number(h.yaw * 180 / M_PI), json_vec(h.spin * 180 / M_PI), json_number(h.apex_height),
        json_number(t.draw.mocap_latency), json_number(t.draw.radio_latency),
        json_vehicle(t.draw.vehicle), sim::to_string(t.score.outcome),
        json_string(sim::to_string(t.score.reason)), t.score.crossed ? "true" : "false",
        json_number(t.score.point[0]), json_number(t.score.point[1]),
        t.score.crossed ? json_number(100 * t.score.error) : "null",
        t.score.crossed ? json_number(t.score.time - t.release_time) : "null", t.replans, solves,
        t.crashed ? "true" : "false", json_number(t.lowest_height));
    if (t.dry) {
      // The object's closing brace is the last character written: the forecasts go before it.
      out.pop_back();
      out += ", \"dry\": true, \"forecasts\": [";
      for (int k = 0; k < (t.forecasts.passed() ? t.forecasts.count() : 0); ++k) {
        const scoring::Forecast& f = t.forecasts.at(k);
        out += fmt::format(
            "{}{{\"before_passage_s\": {}, \"time_error_ms\": {}, \"position_error_cm\": {}}}",
            k ? ", " : "", json_number(t.forecasts.passage_time() - f.asked_at),
            json_number(f.time_error * 1e3), json_number(f.position_error * 100.0));
      }
      out += "]}";
    }
  }
  out += "\n  ]\n}\n";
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
