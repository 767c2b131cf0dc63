// Decoding one NatNet 4.1 frame as the ingest thread does for every datagram: two rigid
// bodies (the quad and the hoop) and 40 labelled markers, which are skipped by their size.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "io/wire/natnet_frame.hpp"

namespace hoop::io::wire {
namespace {

std::vector<std::uint8_t> sample_frame() {
  const NatnetRigidBody bodies[2] = {{1, {0.1f, -0.2f, 1.5f}, {0.0f, 0.0f, 0.1f, 0.995f}, 3e-4f, 1},
                                     {2, {2.0f, 0.5f, 2.4f}, {0.0f, 0.0f, 0.0f, 1.0f}, 5e-4f, 1}};
  std::vector<NatnetLabeledMarker> markers(40);
  for (std::size_t i = 0; i < markers.size(); ++i) {
    markers[i].id = static_cast<std::int32_t>(i);
    markers[i].position = {0.01f * static_cast<float>(i), 1.0f, 2.0f};
    markers[i].size = 0.014f;
  }
  NatnetFrameContent c;
  c.frame_number = 123456;
  c.rigid_bodies = bodies;
  c.labeled_markers = markers;
  c.timestamp = 1234.5;
  c.camera_mid_exposure = 1'000'000;
  c.camera_data_received = 1'020'000;
  c.transmit = 1'040'000;
  std::vector<std::uint8_t> out(4096);
  const auto n = encode_frame(c, {4, 1}, out);
  out.resize(n ? *n : 0);
  return out;
}

void BM_NatnetDecodeFrame41(benchmark::State& state) {
  const std::vector<std::uint8_t> datagram = sample_frame();
  NatnetFrame frame;
  for (auto _ : state) {
    benchmark::DoNotOptimize(datagram.data());
    const auto status = decode_frame(datagram, {4, 1}, frame);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(frame);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(datagram.size()));
  state.counters["datagram_bytes"] = static_cast<double>(datagram.size());
}
BENCHMARK(BM_NatnetDecodeFrame41);

}  // namespace
}  // namespace hoop::io::wire
