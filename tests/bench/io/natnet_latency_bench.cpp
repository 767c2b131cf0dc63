// A mocap datagram over loopback to the observers, as the daemon's ingest path takes it: a
// NatNet 4.1 frame (two rigid bodies, 40 labelled markers) sent to the multicast group on
// 127.0.0.1, received and decoded by the natnet:// source, and the quad's position given to
// its velocity observer. Each iteration is one frame, from just before sendto() to the
// observer updated; the p50 and p99 of those times are reported as counters (µs), beside
// Google Benchmark's mean.

#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/estimation/velocity_observer.hpp"
#include "core/uri/endpoint.hpp"
#include "io/mocap/natnet_source.hpp"
#include "io/monotonic_clock.hpp"
#include "io/wire/natnet_frame.hpp"
#include "tests/free_ports.hpp"

namespace hoop::io {
namespace {

std::vector<std::uint8_t> frame_bytes(std::int32_t number, float x) {
  const wire::NatnetRigidBody bodies[2] = {
      {1, {x, -0.2f, 1.5f}, {0.0f, 0.0f, 0.0f, 1.0f}, 3e-4f, 1},
      {2, {2.0f, 0.5f, 2.4f}, {0.0f, 0.0f, 0.0f, 1.0f}, 5e-4f, 1}};
  std::vector<wire::NatnetLabeledMarker> markers(40);
  for (std::size_t i = 0; i < markers.size(); ++i) {
    markers[i].id = static_cast<std::int32_t>(i);
    markers[i].position = {0.01f * static_cast<float>(i), 1.0f, 2.0f};
    markers[i].size = 0.014f;
  }
  wire::NatnetFrameContent c;
  c.frame_number = number;
  c.rigid_bodies = bodies;
  c.labeled_markers = markers;
  c.timestamp = number / 120.0;
  std::vector<std::uint8_t> out(4096);
  const auto n = wire::encode_frame(c, {4, 1}, out);
  out.resize(n ? *n : 0);
  return out;
}

void BM_NatnetDatagramToObserver(benchmark::State& state) {
  // A port of its own per process, so that parallel runs do not share a group and port.
  const auto port = hoop::testing::free_udp_port();
  const std::string uri_text =
      "natnet://239.255.42.99:" + std::to_string(port) + "?server=127.0.0.1&iface=127.0.0.1";
  const auto endpoint = uri::parse_mocap_uri(uri_text);
  if (!endpoint) {
    state.SkipWithError(endpoint.error().message.c_str());
    return;
  }
  auto source = open_natnet_source(std::get<uri::NatnetEndpoint>(*endpoint), {"1", "2"},
                                   TimeBase{monotonic_ns()});
  if (!source) {
    state.SkipWithError(source.error().message.c_str());
    return;
  }
  const int tx = socket(AF_INET, SOCK_DGRAM, 0);
  in_addr loopback{};
  inet_pton(AF_INET, "127.0.0.1", &loopback);
  setsockopt(tx, IPPROTO_IP, IP_MULTICAST_IF, &loopback, sizeof loopback);
  const unsigned char loop = 1;
  setsockopt(tx, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  sockaddr_in group{};
  group.sin_family = AF_INET;
  group.sin_port = htons(port);
  inet_pton(AF_INET, "239.255.42.99", &group.sin_addr);

  estimation::VelocityObserver observer(10.0, 0.1);
  std::vector<double> us;
  us.reserve(1 << 16);
  std::int32_t number = 1;
  std::vector<std::uint8_t> bytes = frame_bytes(number, 0.0f);
  for (auto _ : state) {
    const std::int64_t t0 = monotonic_ns();
    sendto(tx, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&group),
           sizeof group);
    const auto frame = (*source)->receive(1.0);
    if (!frame || !frame->quad.valid) {
      state.SkipWithError("no frame came back over loopback within 1 s");
      break;
    }
    observer.update(frame->capture_time, frame->quad.position);
    const std::int64_t t1 = monotonic_ns();
    benchmark::DoNotOptimize(observer.velocity());
    if (us.size() < us.capacity()) us.push_back(static_cast<double>(t1 - t0) * 1e-3);
    state.PauseTiming();
    ++number;
    bytes = frame_bytes(number, 0.001f * static_cast<float>(number % 1000));
    state.ResumeTiming();
  }
  close(tx);
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  state.counters["frames"] = static_cast<double>(us.size());
}
BENCHMARK(BM_NatnetDatagramToObserver)->Iterations(5000)->UseRealTime();

}  // namespace
}  // namespace hoop::io
