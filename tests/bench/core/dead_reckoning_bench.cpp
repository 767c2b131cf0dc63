// What carrying the quad's state through a tick costs: every control tick without a new mocap
// sample pays one 10 ms advance (five 2 ms steps), on the 100 Hz path.
#include <benchmark/benchmark.h>

#include "core/flight/dead_reckoning.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::flight {
namespace {

void BM_DeadReckoningTick(benchmark::State& state) {
  const model::QuadParams vehicle = hoop::testing::shipped_vehicle();
  DeadReckoning reckoning(vehicle.mass, vehicle.gravity, vehicle.drag);
  model::State x = model::State::Zero();
  x.segment<3>(model::kVel) << 3.0, -0.4, -0.7;
  x.segment<3>(model::kEuler) << 0.05, -0.6, 0.1;
  reckoning.reset(x);
  control::AttitudeCommand c;
  c.thrust = vehicle.mass * vehicle.gravity * 1.2;
  c.pitch = -0.5;
  const double hover = vehicle.mass * vehicle.gravity;
  for (auto _ : state) {
    reckoning.advance(c, 0.01, hover);
    benchmark::DoNotOptimize(reckoning.velocity());
    if (!reckoning.velocity().allFinite()) reckoning.reset(x);
  }
}
BENCHMARK(BM_DeadReckoningTick);

}  // namespace
}  // namespace hoop::flight
