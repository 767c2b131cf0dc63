// hoopsim: the simulated world as a tool. `hoopsim trials` runs Monte Carlo trials of a
// scenario file in virtual time and reports them, optionally with the paper's Fig. 9 and 10 as
// PNG or SVG files drawn with cairo (tools/hoopsim/plot/); `hoopsim serve` runs the world in
// real time over the real protocols (NatNet and CRTP over UDP: tools/hoopsim/serve/serve.hpp),
// for hoopd with config/hoopsim.yaml; `hoopsim replay` plays a flight log back
// (tools/hoopsim/flight_replay.hpp).

#include <unistd.h>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/runtime_settings.hpp"
#include "config/scenario_loader.hpp"
#include "daemon/flight_log_reader.hpp"
#include "daemon/virtual_trial.hpp"
#include "tools/hoopsim/flight_replay.hpp"
#include "tools/hoopsim/plot/figure_files.hpp"
#include "tools/hoopsim/plot/figures.hpp"
#include "tools/hoopsim/serve/serve.hpp"
#include "tools/hoopsim/sweep.hpp"
#include "tools/hoopsim/trial_report.hpp"

namespace {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void print_errors(const hoop::config::ConfigErrors& errors) {
  for (const auto& e : errors) std::cerr << e.to_string() << "\n";
}

void progress(int done, int total) {
  const int width = 40;
  const int filled = total ? width * done / total : width;
  std::fprintf(stderr, "\r[%s%s] %d/%d", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total);
  std::fflush(stderr);
}

struct Options {
  std::string scenario, config, json, plots, sweep;
  hoop::plot::Format plot_format = hoop::plot::Format::kPng;
  int count = 100, jobs = 1, plot_trial = 0;
  std::uint64_t seed = 1;
  bool measured_delay = false;
  bool dry = false;
};

// Fig. 9 from the whole run; Fig. 10 from trial `plot_trial` flown again with a recording
// (a trial is reproducible from (scenario, seed, index), and the Monte Carlo run records
// nothing, so that it allocates nothing per tick). Returns the exit status.
int write_plots(const Options& o, const hoop::sim::Scenario& scenario,
                const hoop::flight::PipelineSettings& settings,
                const hoop::sim::RotorParams& rotors, const hoop::daemon::ComputeDelay& delay,
                const hoop::daemon::TrialOptions& from_config,
                const std::vector<hoop::sim::TrialResult>& results,
                const hoop::tools::RunStatistics& stats) {
  try {
    hoop::sim::TrialRecording recording;
    hoop::daemon::TrialOptions options = from_config;
    options.clock = delay.measured ? &steady_ns : nullptr;
    options.compute_delay = delay;
    options.recording = &recording;
    const hoop::sim::TrialResult trial =
        hoop::daemon::run_trial(scenario, settings, rotors, o.seed, o.plot_trial, options);
    std::vector<hoop::plot::NamedFigure> figures;
    figures.push_back(
        {hoop::plot::kCrossingsStem, hoop::plot::crossings_figure(scenario, results, stats)});
    figures.push_back(
        {hoop::plot::kReplansStem, hoop::plot::replans_figure(scenario, trial, recording)});
    const auto written = hoop::plot::write_figures(o.plots, figures, o.plot_format);
    if (!written) {
      std::cerr << "hoopsim: --plots: " << written.error().message << "\n";
      return 1;
    }
    for (const auto& path : *written) std::cout << "wrote " << path.string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hoopsim: --plots " << o.plots << ": cannot draw the figures: " << e.what()
              << "\n";
    return 1;
  }
}

struct Batch {
  std::vector<hoop::sim::TrialResult> results;
  hoop::tools::RunInfo info;
};

// Trials 0..count-1 of (scenario, seed) on `jobs` threads, with a progress bar on a terminal.
Batch run_batch(const Options& o, const hoop::sim::Scenario& scenario,
                const hoop::flight::PipelineSettings& settings,
                const hoop::sim::RotorParams& rotors, const hoop::daemon::ComputeDelay& delay,
                const hoop::daemon::TrialOptions& from_config) {
  const int count = o.count, jobs = o.jobs;
  hoop::daemon::TrialOptions options = from_config;
  options.clock = &steady_ns;
  options.compute_delay = delay;
  options.dry = o.dry;
  Batch batch;
  batch.results.resize(static_cast<std::size_t>(count));
  std::vector<double> cpu(static_cast<std::size_t>(count), 0.0);
  std::atomic<int> next{0}, done{0};
  const auto start = std::chrono::steady_clock::now();
  // A trial that fails (an exception in the flight software: daemon/virtual_trial.cpp) stops
  // the run; its text is the run's error, in the main thread.
  std::mutex failed_mutex;
  std::string failed;
  std::atomic<bool> aborted{false};
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        batch.results[static_cast<std::size_t>(i)] =
            hoop::daemon::run_trial(scenario, settings, rotors, o.seed, i, options);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(failed_mutex);
        if (failed.empty()) failed = e.what();
        next = count;
        aborted = true;
      }
      cpu[static_cast<std::size_t>(i)] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++done;
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  const bool terminal = isatty(STDERR_FILENO) != 0;
  while (terminal && done.load() < count && !aborted.load()) {
    progress(done.load(), count);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (auto& t : pool) t.join();
  if (!failed.empty()) throw std::runtime_error(failed);
  if (terminal) {
    progress(count, count);
    std::fprintf(stderr, "\n");
  }
  batch.info.scenario = scenario.name;
  batch.info.seed = o.seed;
  batch.info.jobs = jobs;
  batch.info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const double c : cpu) batch.info.cpu_seconds += c;
  return batch;
}

// The sweep: every value's scenario is loaded (and so checked) before any trial runs.
int run_sweep(const Options& o, const hoop::flight::PipelineSettings& settings,
              const hoop::sim::RotorParams& rotors, const hoop::daemon::ComputeDelay& delay,
              const hoop::daemon::TrialOptions& from_config) {
  const auto spec = hoop::tools::parse_sweep(o.sweep);
  if (!spec) {
    std::cerr << "hoopsim: " << spec.error().message << "\n";
    return 2;
  }
  std::vector<hoop::sim::Scenario> scenarios;
  for (int i = 0; i < spec->steps; ++i) {
    auto scenario = hoop::config::load_scenario_file_with(o.scenario, spec->key, spec->value(i));
    if (!scenario) {
      print_errors(scenario.error());
      return 2;
    }
    scenarios.push_back(std::move(scenario).value());
  }
  std::vector<hoop::tools::SweepRow> rows;
  for (int i = 0; i < spec->steps; ++i) {
    const Batch batch =
        run_batch(o, scenarios[static_cast<std::size_t>(i)], settings, rotors, delay, from_config);
    rows.push_back({spec->value(i), hoop::tools::statistics(batch.results, batch.info)});
  }
  const std::string name = scenarios.front().name;
  std::cout << hoop::tools::sweep_table(*spec, rows, name);
  if (o.plots.empty()) return 0;
  try {
    const auto written = hoop::plot::write_figures(
        o.plots, {{hoop::plot::kSweepStem, hoop::plot::sweep_figure(name, *spec, rows)}},
        o.plot_format);
    if (!written) {
      std::cerr << "hoopsim: --plots: " << written.error().message << "\n";
      return 1;
    }
    for (const auto& path : *written) std::cout << "wrote " << path.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "hoopsim: --plots " << o.plots << ": cannot draw the sweep: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

int run_trials(const Options& o) {
  const auto config = o.config.empty() ? hoop::config::load_embedded_sim_config()
                                       : hoop::config::load_config_file(o.config);
  if (!config) {
    print_errors(config.error());
    return 2;
  }
  const auto settings = hoop::config::pipeline_settings(*config);
  const auto rotors = hoop::config::rotor_params(config->vehicle);
  // What the daemon's planner, radio thread and link would do with this config.
  const hoop::daemon::TrialOptions from_config =
      hoop::daemon::TrialOptions(hoop::config::trial_settings(*config, o.measured_delay));
  const hoop::daemon::ComputeDelay delay = from_config.compute_delay;
  if (!o.sweep.empty()) return run_sweep(o, settings, rotors, delay, from_config);
  const auto scenario = hoop::config::load_scenario_file(o.scenario);
  if (!scenario) {
    print_errors(scenario.error());
    return 2;
  }

  const Batch batch = run_batch(o, *scenario, settings, rotors, delay, from_config);
  const auto& results = batch.results;
  const auto& info = batch.info;
  const auto stats = hoop::tools::statistics(results, info);
  std::cout << hoop::tools::summary_table(stats, info);
  std::cerr << hoop::tools::power_path_warning(results, settings.thrust_map.path());
  if (o.dry) {
    std::cout << hoop::tools::forecast_table(hoop::tools::forecast_statistics(results), o.count);
  }
  // A failure to write one output does not stop the others: each says what went wrong.
  int status = 0;
  if (!o.json.empty()) {
    std::ofstream out(o.json);
    out << hoop::tools::to_json(results, stats, info);
    if (!out) {
      std::cerr << "hoopsim: cannot write " << o.json << "\n";
      status = 1;
    }
  }
  if (!o.plots.empty() &&
      write_plots(o, *scenario, settings, rotors, delay, from_config, results, stats) != 0) {
    status = 1;
  }
  return status;
}

}  // namespace

namespace {

// `hoopsim serve`'s options (the behaviour is in tools/hoopsim/serve/).
CLI::App* add_serve(CLI::App& app, hoop::tools::ServeOptions& s) {
  auto* serve = app.add_subcommand(
      "serve",
      "Run the simulated world in real time: NatNet 4.1 frames of the quad and the hoop, and a "
      "Crazyflie on a CRTP UDP port; fly it with hoopd --config config/hoopsim.yaml. Prints one "
      "line per event (listening, client connected, throw at, result)");
  // Not checked as an existing file here: a bad path is the loader's clear error (exit 2).
  serve->add_option("--scenario", s.scenario,
                    "Scenario file (default: the config's sim.scenario, or the built-in world)");
  serve->add_option("--config", s.config,
                    "hoopd config for the vehicle, the trial's start and goal and the body names "
                    "(default: the built-in config/sim.yaml)");
  serve
      ->add_option("--natnet", s.natnet,
                   "NatNet command port ADDR:PORT; a multicast ADDR streams to the group at "
                   "PORT+1")
      ->capture_default_str();
  serve->add_option("--crtp", s.crtp, "The Crazyflie's CRTP port, udp://HOST:PORT")
      ->capture_default_str();
  serve->add_option("--seed", s.seed,
                    "The world's draws: throw, latencies, noise (default: the "
                    "config's sim.seed)");
  serve
      ->add_option("--throw-after", s.throw_after,
                   "Throw S seconds after the quad first hovers at the start (within 0.1 m of "
                   "it for 1 s)")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  serve
      ->add_option(
          "--throw-delay", s.throw_delay,
          "From a param (hoopsim.throw = 1) or SIGUSR1 trigger to the throw (default: "
          "the config's sim.throw_delay, " +
              [] {
                std::ostringstream o;
                o << hoop::config::SimConfig{}.throw_delay;
                return o.str();
              }() +
              " s in the built-in one)")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  serve->add_option("--duration", s.duration, "Exit after S seconds (default: run until SIGINT)")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  serve->add_flag("--exit-after-trial", s.exit_after_trial, "Exit 1 s after the result line");
  auto* dds_poses =
      serve
          ->add_option("--dds-poses", s.dds_poses,
                       "Also publish every mocap frame on DDS on this topic (e.g. rt/poses, ROS "
                       "2's /poses) as motion_capture_tracking does: a NamedPoseArray of the "
                       "tracked bodies, reliable, keep-last 1")
          ->type_name("TOPIC");
  serve
      ->add_option("--dds-domain", s.dds_domain,
                   "DDS domain of --dds-poses (ROS_DOMAIN_ID), 0 to 232; Cyclone reads "
                   "CYCLONEDDS_URI for its settings")
      ->type_name("N")
      ->capture_default_str()
      ->needs(dds_poses);
  serve
      ->add_option("--truth", s.truth,
                   "Write the world's truth to FILE as CSV every 10 ms, flushed row by row: t, "
                   "position, velocity, on the floor, thrust in effect, motors locked (for "
                   "judging a failsafe from outside the daemon)")
      ->type_name("FILE");
  return serve;
}

// `hoopsim replay LOG`: the account of one flight log. Exit 0; 1 for a log that cannot be read
// or is not this version's (the message names the file, the line and the column); 2 for a
// --config that does not load.
int run_replay(const std::string& file, const std::string& config_file) {
  const auto config = config_file.empty() ? hoop::config::load_embedded_sim_config()
                                          : hoop::config::load_config_file(config_file);
  if (!config) {
    print_errors(config.error());
    return 2;
  }
  const auto log = hoop::daemon::FlightLog::read(file);
  if (!log) {
    std::cerr << "hoopsim: replay: " << log.error().message << "\n";
    return 1;
  }
  std::cout << file << ": "
            << hoop::tools::describe(hoop::tools::replay(*log, config->vehicle.model.gravity));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hoopsim: hoopd's simulated world (a Crazyflie and a thrown hoop)."};
  app.require_subcommand(1);
  auto* trials = app.add_subcommand(
      "trials",
      "Run Monte Carlo trials of a scenario in virtual time and print the statistics; optionally "
      "write them as JSON and draw the paper's Fig. 9 and 10");
  Options o;
  trials->add_option("--scenario", o.scenario, "Scenario file (scenarios/README.md form)")
      ->required()
      ->check(CLI::ExistingFile);
  trials
      ->add_option("--config", o.config,
                   "hoopd config to fly with (default: the built-in config/sim.yaml)")
      ->check(CLI::ExistingFile);
  trials->add_option("--count", o.count, "Number of trials")->check(CLI::Range(1, 1000000));
  trials->add_option("--seed", o.seed, "Seed of the run; trial i draws from (seed, i)");
  trials->add_option("--jobs", o.jobs, "Trials run in parallel")->check(CLI::Range(1, 256));
  trials->add_option("--json", o.json, "Write every trial and the statistics as JSON to this file");
  auto* plots =
      trials
          ->add_option(
              "--plots", o.plots,
              "Write the paper's figures as PNG files (SVG with --plot-format svg) into this "
              "directory (created if missing): fig9_crossings.png, every crossed trial's "
              "crossing point in the hoop's plane by outcome, and fig10_replans.png, the plans "
              "one trial flew (see --plot-trial) from the side; with --sweep instead sweep.png, "
              "the clean rate and the mean error against the swept value")
          ->type_name("DIR");
  std::string plot_format = "png";
  trials
      ->add_option("--plot-format", plot_format,
                   "The files --plots writes: png (pixels, default) or svg (vector: lines, "
                   "markers and text as outlines; the same figures with .svg names)")
      ->type_name("FORMAT")
      ->check(CLI::IsMember({"png", "svg"}))
      ->needs(plots);
  trials
      ->add_option("--plot-trial", o.plot_trial,
                   "The trial fig10_replans.png (or .svg) shows, 0 to --count minus 1 (default "
                   "0); flown again with a recording after the run")
      ->type_name("K")
      ->needs(plots);
  trials->add_flag("--measured-delay", o.measured_delay,
                   "Fly each plan after its own measured solve time instead of the config's "
                   "planner.compute_delay (the run then depends on this machine and its load)");
  trials->add_flag("--dry", o.dry,
                   "Dry runs: the quad holds its hover while each throw is tracked, predicted "
                   "and replanned, and every replan's forecast of the hoop's passage is scored "
                   "against the true one (a table by replan; the JSON has every forecast)");
  auto* sweep =
      trials
          ->add_option(
              "--sweep", o.sweep,
              "Fly --count trials (the same seed and indices) at each of STEPS evenly spaced "
              "values from FROM to TO (both included, 2 to 100 values) of the scenario key KEY, "
              "as the loader's messages name it (mocap.position_noise, vehicle.thrust_scale, "
              "task.passage_height, radio.loss_probability, hoop.release.position[2]); a "
              "distribution is replaced by the constant value. Prints value, clean rate, mean "
              "crossing error, crossed and trials per value")
          ->type_name("KEY=FROM:TO:STEPS");
  hoop::tools::ServeOptions serve_options;
  auto* serve = add_serve(app, serve_options);
  std::string replay_log;
  auto* replay = app.add_subcommand(
      "replay",
      "Play a flight log of hoopd back (docs/flight_log.md): the states it passed through and "
      "for how long, each plan flown and what it expected of the hoop against what the hoop's "
      "fit then saw, the tracking error in each state, the commands' extremes and how the "
      "flight ended. An account of what the log recorded: it does not fly the pipeline again");
  replay->add_option("log", replay_log, "A flight log file hoopd wrote (logging.directory)")
      ->required();
  std::string replay_config;
  replay
      ->add_option("--config", replay_config,
                   "The hoopd config it flew with, for vehicle.gravity (default: the built-in "
                   "config/sim.yaml)")
      ->check(CLI::ExistingFile);
  sweep->excludes(trials->get_option("--json"))->excludes(trials->get_option("--dry"));
  sweep->excludes(trials->get_option("--plot-trial"));
  CLI11_PARSE(app, argc, argv);
  if (serve->parsed()) return hoop::tools::run_serve(serve_options);
  if (replay->parsed()) return run_replay(replay_log, replay_config);
  o.plot_format = *hoop::plot::parse_format(plot_format);  // one of the two, checked above
  if (plots->count() > 0 && o.plots.empty()) {
    std::cerr << "hoopsim: --plots needs a directory name\n";
    return 2;
  }
  if (o.plot_trial < 0 || o.plot_trial >= o.count) {
    std::cerr << "hoopsim: --plot-trial " << o.plot_trial << " is out of range: the run has "
              << o.count << " trial(s), numbered 0 to " << o.count - 1 << "\n";
    return 2;
  }
  try {
    return run_trials(o);
  } catch (const std::exception& e) {
    std::cerr << "hoopsim: " << e.what() << "\n";
    return 1;
  }
}
