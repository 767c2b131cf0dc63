#pragma once
// What `hoopsim serve` says in NatNet, as pure functions: the world's mocap frame as a
// FRAMEOFDATA's content (the quad and the hoop as two rigid bodies), the MODELDEF's rigid-body
// descriptions that name them, and the SERVERINFO that answers CONNECT (NatNet 4.1, app
// "hoopsim", a nanosecond high-resolution clock).
//
// The suffix's stamps are CLOCK_MONOTONIC nanoseconds: camera mid-exposure is the frame's
// capture time, data received and transmit are when it is sent. A natnet:// client takes
// transmit - mid-exposure as Motive's latency, so it sees the world's modelled mocap latency
// (plus at most a tick of this server's loop).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/flight/mocap_frame.hpp"
#include "core/util/result.hpp"
#include "io/wire/natnet_frame.hpp"
#include "io/wire/natnet_message.hpp"
#include "io/wire/natnet_modeldef.hpp"
#include "tools/hoopsim/serve/serve_endpoints.hpp"

namespace hoop::tools {

inline constexpr io::wire::NatnetVersion kServeNatnetVersion{4, 1};
inline constexpr std::uint64_t kServeClockHz = 1'000'000'000;  // stamps in ns

// The two rigid bodies. By default the quad is streaming id 1 and the hoop id 2, named as the
// config's transports.quad_body and hoop_body; a body the config names by a numeric id ("7")
// streams with that id (and is described as "quad" or "hoop"), and a named body takes the
// next id when a numbered one has its default.
struct ServedBodies {
  std::int32_t quad_id = 1;
  std::int32_t hoop_id = 2;
  std::string quad_name = "cf1";
  std::string hoop_name = "hoop";
};
// Errors: an empty spec, or both bodies on one id.
Result<ServedBodies> served_bodies(const std::string& quad_spec, const std::string& hoop_spec);

struct FrameStamps {
  std::int32_t frame_number = 0;
  std::int64_t capture_ns = 0;   // CLOCK_MONOTONIC of the capture (mid-exposure)
  std::int64_t transmit_ns = 0;  // CLOCK_MONOTONIC now
  double timestamp_s = 0.0;      // the frame's capture time in the world's seconds
};

// Fills `bodies` (quad, hoop) and returns the content that views them: a body is tracking
// valid (params bit 0) when the frame's pose is valid; an invalid body keeps the pose the
// frame holds for it.
io::wire::NatnetFrameContent frame_content(const flight::MocapFrame& frame,
                                           const ServedBodies& served, const FrameStamps& stamps,
                                           std::array<io::wire::NatnetRigidBody, 2>& bodies);

std::vector<io::wire::NatnetRigidBodyDescription> model_descriptions(const ServedBodies& served);

io::wire::NatnetServerInfo server_info(const NatnetListen& listen);

}  // namespace hoop::tools
