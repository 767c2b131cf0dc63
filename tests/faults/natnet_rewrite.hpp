#pragma once
// Rewrites of NatNet FRAMEOFDATA datagrams for the relay (udp_relay.hpp), through the project's
// own codec: other messages pass untouched, and so does a frame that does not decode.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace hoop::testing {

using Rewrite = std::function<bool(std::vector<std::uint8_t>&)>;

// The next frame only: rigid body `id` moved by `dx` metres along Motive's x (a glitch).
Rewrite shift_body_once(std::int32_t id, float dx);
// Every frame from now: rigid body `id` reported untracked (Motive lost it).
Rewrite untrack_body(std::int32_t id);

}  // namespace hoop::testing
