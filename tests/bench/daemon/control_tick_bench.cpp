// The real-time daemon's 100 Hz control tick as the control thread runs it: a mocap frame
// through the ingest ring, operator commands and frames drained, the pipeline's tick (here
// hovering: the position loop), the setpoint into the radio ring, the state published; and
// the radio task's ten runs (1 kHz) that send it and supervise the link. The target is p99 ≤ 20 µs
// in the daemon (its own statistics, `hoopctl stats`); this is the compute without the scheduler's
// noise, with warm caches and, as the daemon finds them, cold ones.

#include <benchmark/benchmark.h>

#include <chrono>
#include <future>
#include <thread>
#include <vector>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/runtime_settings.hpp"
#include "daemon/flight_runtime.hpp"

namespace {

using hoop::daemon::FlightRuntime;

enum Caches : int { kHot = 0, kAfterSleep = 1, kAfterEviction = 2 };

class NullLink final : public hoop::io::VehicleLink {
 public:
  void send(double, const hoop::firmware::LegacySetpoint& s) override { last = s.thrust; }
  void send_stop(double) override {}
  void send_pose(double, const hoop::firmware::ExternalPose&) override {}
  void service(double) override {}
  void resume_airborne() override {}
  hoop::io::LinkStatus status(double) const override {
    hoop::io::LinkStatus s;
    s.alive = true;
    return s;
  }
  int last = 0;
};

class OneFrame final : public hoop::io::MocapSource {
 public:
  OneFrame(const hoop::flight::MocapFrame& f, std::atomic<bool>& stop) : f_(f), stop_(stop) {}
  std::optional<hoop::flight::MocapFrame> receive(double) override {
    stop_ = true;
    return f_;
  }
  hoop::io::MocapSourceStats stats() const override { return {}; }

 private:
  hoop::flight::MocapFrame f_;
  std::atomic<bool>& stop_;
};

// The quad at its start, on the floor (`height` 0) or at the hover point: a daemon that starts
// up seeing it in the air takes it over into a landing, and no arm is accepted.
hoop::flight::MocapFrame frame(double t, double height) {
  hoop::flight::MocapFrame f;
  f.capture_time = t;
  f.quad.valid = f.hoop.valid = true;
  f.quad.position = {-1, 0, height};
  f.hoop.position = {0, 0, 1.1};
  return f;
}

void BM_ControlTick(benchmark::State& state) {
  const auto config = hoop::config::load_embedded_sim_config();
  NullLink link;
  hoop::flight::FlightSoftware flight(hoop::config::pipeline_settings(*config),
                                      hoop::config::trial_scoring(*config));
  FlightRuntime runtime(flight, hoop::config::runtime_limits(*config), link, nullptr);
  double t = 0.0, height = 0.0;
  auto step = [&] {
    std::atomic<bool> stop{false};
    OneFrame source(frame(t, height), stop);
    runtime.ingest(source, stop);
    runtime.control_task().run(t);
    for (int i = 0; i < 10; ++i) runtime.radio_task().run(t + 0.001 * i);  // 1 kHz
    t += 0.01;
  };
  for (int i = 0; i < 5; ++i) step();  // both bodies tracked, the link up
  for (const auto e : {hoop::trial::Event::kArm, hoop::trial::Event::kTakeoff}) {
    auto answer = std::async(std::launch::async, [&] { return runtime.command(e, 2.0); });
    while (answer.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) step();
    const auto ack = answer.get();
    if (!ack.ok) state.SkipWithError(std::string(ack.reason).c_str());
  }
  height = 2.0;
  for (int i = 0; i < 100; ++i) step();  // at the hover point
  if (state.range(0) == kHot) {
    for (auto _ : state) step();
  } else {
    // As the daemon's control thread finds its caches: it slept 8 ms (other threads and
    // processes ran), or the other flight threads' working set went through them.
    std::vector<unsigned char> other(std::size_t{16} << 20);
    for (auto _ : state) {
      state.PauseTiming();
      if (state.range(0) == kAfterSleep) {
        std::this_thread::sleep_for(std::chrono::milliseconds(8));
      } else {
        for (std::size_t i = 0; i < other.size(); i += 64) other[i] += 1;
        benchmark::ClobberMemory();
      }
      state.ResumeTiming();
      step();
    }
  }
  benchmark::DoNotOptimize(link.last);
}
// Arg 0: hot (back to back); 1: after an 8 ms sleep; 2: after 16 MiB went through the caches.
BENCHMARK(BM_ControlTick)->Arg(kHot);
BENCHMARK(BM_ControlTick)->Arg(kAfterSleep)->Iterations(500);
BENCHMARK(BM_ControlTick)->Arg(kAfterEviction)->Iterations(500);

}  // namespace
