// The planning model's per-knot costs: what every SLQ rollout and linearization pays.
#include <benchmark/benchmark.h>

#include "core/model/quad_model.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::model {
namespace {

using hoop::testing::shipped_vehicle;

State sample_state() {
  State x;
  x << 0.1, -0.2, 2.0, 0.15, -0.1, 0.3, 1.0, 0.5, -0.2, 0.4, -0.3, 0.1;
  return x;
}

void BM_ModelDerivative(benchmark::State& state) {
  const QuadModel model{shipped_vehicle()};
  State x = sample_state();
  const Input u = model.hover_input();
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(model.derivative(x, u));
  }
}
BENCHMARK(BM_ModelDerivative);

void BM_ModelJacobians(benchmark::State& state) {
  const QuadModel model{shipped_vehicle()};
  State x = sample_state();
  const Input u = model.hover_input();
  Jacobians jac;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(model.derivative(x, u, jac));
    benchmark::DoNotOptimize(jac);
  }
}
BENCHMARK(BM_ModelJacobians);

void BM_Rk4Step(benchmark::State& state) {
  const QuadModel model{shipped_vehicle()};
  State x = sample_state();
  const Input u = model.hover_input();
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(model.step(x, u, 0.01));
  }
}
BENCHMARK(BM_Rk4Step);

void BM_Rk4StepWithJacobians(benchmark::State& state) {
  const QuadModel model{shipped_vehicle()};
  State x = sample_state();
  const Input u = model.hover_input();
  Jacobians jac;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(model.step(x, u, 0.01, jac));
    benchmark::DoNotOptimize(jac);
  }
}
BENCHMARK(BM_Rk4StepWithJacobians);

}  // namespace
}  // namespace hoop::model
