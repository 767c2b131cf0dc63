// NatNet frame rewrites for the fault relay (natnet_rewrite.hpp).

#include "tests/faults/natnet_rewrite.hpp"

#include "io/wire/natnet_frame.hpp"
#include "io/wire/natnet_message.hpp"

namespace hoop::testing {

namespace {

constexpr io::wire::NatnetVersion kVersion{4, 1};  // what hoopsim serve streams

// Decodes a frame, lets `edit` change it, encodes it back; false from `edit`: unchanged.
bool edit_frame(std::vector<std::uint8_t>& bytes,
                const std::function<bool(io::wire::NatnetFrame&)>& edit) {
  const auto header = io::wire::decode_header(bytes);
  if (!header ||
      header->message_id != static_cast<std::uint16_t>(io::wire::NatnetMessage::kFrameOfData)) {
    return false;
  }
  io::wire::NatnetFrame frame;
  if (!io::wire::decode_frame(bytes, kVersion, frame)) return false;
  if (!edit(frame)) return false;
  io::wire::NatnetFrameContent c;
  c.frame_number = frame.frame_number;
  c.rigid_bodies = frame.bodies();
  c.timecode = frame.timecode;
  c.timecode_subframe = frame.timecode_subframe;
  c.timestamp = frame.timestamp;
  c.camera_mid_exposure = frame.camera_mid_exposure;
  c.camera_data_received = frame.camera_data_received;
  c.transmit = frame.transmit;
  c.precision_seconds = frame.precision_seconds;
  c.precision_fraction = frame.precision_fraction;
  c.params = frame.params;
  std::vector<std::uint8_t> out(bytes.size() + 256);
  const auto n = io::wire::encode_frame(c, kVersion, out);
  if (!n) return false;
  out.resize(*n);
  bytes = std::move(out);
  return true;
}

io::wire::NatnetRigidBody* body(io::wire::NatnetFrame& f, std::int32_t id) {
  for (std::size_t i = 0; i < f.body_count(); ++i) {
    if (f.rigid_bodies[i].id == id) return &f.rigid_bodies[i];
  }
  return nullptr;
}

}  // namespace

Rewrite shift_body_once(std::int32_t id, float dx) {
  auto done = std::make_shared<bool>(false);
  return [=](std::vector<std::uint8_t>& bytes) {
    if (!*done) {
      *done = edit_frame(bytes, [&](io::wire::NatnetFrame& f) {
        auto* b = body(f, id);
        if (!b) return false;
        b->position.x += dx;
        return true;
      });
    }
    return true;
  };
}

Rewrite untrack_body(std::int32_t id) {
  return [=](std::vector<std::uint8_t>& bytes) {
    edit_frame(bytes, [&](io::wire::NatnetFrame& f) {
      auto* b = body(f, id);
      if (!b) return false;
      b->params = static_cast<std::int16_t>(b->params & ~0x01);
      return true;
    });
    return true;
  };
}

}  // namespace hoop::testing
