// CRTP codecs on the radio thread's path: a legacy setpoint and an external pose encoded
// (every control tick and every mocap frame), a log data packet decoded (the battery).
#include <benchmark/benchmark.h>

#include "io/wire/crtp_commander.hpp"
#include "io/wire/crtp_downlink.hpp"
#include "io/wire/crtp_localization.hpp"

namespace hoop::io::wire {
namespace {

void BM_EncodeLegacySetpoint(benchmark::State& state) {
  firmware::LegacySetpoint s{1.5f, -2.25f, 0.0f, 36000};
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    CrtpPacket p = encode_legacy_setpoint(s);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_EncodeLegacySetpoint);

void BM_EncodeExternalPose(benchmark::State& state) {
  ExternalPose pose{0.5f, -1.25f, 1.8f, 0.01f, -0.02f, 0.6f, 0.8f};
  for (auto _ : state) {
    benchmark::DoNotOptimize(pose);
    CrtpPacket p = encode_external_pose(pose);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_EncodeExternalPose);

void BM_DecodeLogData(benchmark::State& state) {
  // Block 1, t = 1000 ms, pm.vbat = 3.7f (as the firmware sends it).
  CrtpPacket p;
  p.header = 0x52;
  p.size = 8;
  const std::uint8_t bytes[] = {0x01, 0xE8, 0x03, 0x00, 0xCD, 0xCC, 0x6C, 0x40};
  std::copy(std::begin(bytes), std::end(bytes), p.payload.begin());
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    auto d = decode_downlink(p);
    double v = 0;
    if (d.ok()) {
      if (const auto* data = std::get_if<LogData>(&*d))
        v = log_value(*data, 0, LogType::kFloat).value_or(0);
    }
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_DecodeLogData);

}  // namespace
}  // namespace hoop::io::wire
