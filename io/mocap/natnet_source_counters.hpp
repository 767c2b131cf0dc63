#pragma once
// The natnet:// source's counters (internal to io/mocap/natnet_source*): written by the
// receiving thread, read by any (relaxed atomics: each figure is exact, a set of them is not a
// snapshot of one instant).

#include <atomic>
#include <cstdint>

#include "io/mocap/natnet_source.hpp"

namespace hoop::io {

struct NatnetSource::Counters {
  std::atomic<std::uint64_t> datagrams{0};
  std::atomic<std::uint64_t> bytes{0};
  std::atomic<std::uint64_t> frames{0};
  std::atomic<std::uint64_t> late{0};
  std::atomic<std::uint64_t> malformed{0};
  std::atomic<std::uint64_t> other_messages{0};
  std::atomic<std::uint64_t> server_infos{0};
  std::atomic<std::uint64_t> model_defs{0};
  std::atomic<std::uint64_t> connects_sent{0};
  std::atomic<std::uint64_t> keepalives_sent{0};
  std::atomic<std::uint64_t> model_requests_sent{0};
  std::atomic<std::uint64_t> body_overflows{0};
  std::atomic<std::int32_t> last_frame_number{0};
  std::atomic<std::int64_t> last_receive_ns{0};
  std::atomic<double> last_latency_s{0.0};
};

inline void bump(std::atomic<std::uint64_t>& counter) {
  counter.store(counter.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
}

}  // namespace hoop::io
