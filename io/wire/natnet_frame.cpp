// FRAMEOFDATA decoding and encoding (layout in natnet_frame.hpp).

#include "io/wire/natnet_frame.hpp"

#include <string>

#include "io/wire/natnet_bytes.hpp"

namespace hoop::io::wire {

using natnet_detail::Reader;
using natnet_detail::Writer;

namespace {

constexpr std::size_t kVec3Bytes = 12;

// A section's count and, from 4.1 on, its byte size. `min_item` is the fewest bytes one item
// can take (a count that cannot fit is refused before any loop over it); `exact_item`, when
// not 0, is the size every item has, which the byte size must then match exactly.
struct Section {
  std::int32_t count = 0;
  std::int32_t bytes = -1;  // -1: no size in this version
  std::size_t size_at = 0;  // offset of the size field
};

bool read_section(Reader& r, bool sized, const char* count_field, const char* size_field,
                  std::size_t min_item, std::size_t exact_item, Section& s) {
  if (!r.count(count_field, min_item, s.count)) return false;
  if (!sized) return true;
  s.size_at = r.offset();
  if (!r.size(size_field, s.bytes)) return false;
  const auto content = static_cast<std::int64_t>(s.count) *
                       static_cast<std::int64_t>(exact_item != 0 ? exact_item : min_item);
  if (exact_item != 0 ? s.bytes != content : s.bytes < content) {
    return r.fail(NatnetProblem::kSizeMismatch, size_field, s.size_at, s.bytes, content, 0);
  }
  return true;
}

// Skips a 4.1+ section by its size.
bool skip_sized(Reader& r, const Section& s, const char* field) {
  return r.skip(field, static_cast<std::size_t>(s.bytes));
}

bool read_rigid_body(Reader& r, NatnetRigidBody& b) {
  return r.read("rigid body id", b.id) && r.read("rigid body x", b.position.x) &&
         r.read("rigid body y", b.position.y) && r.read("rigid body z", b.position.z) &&
         r.read("rigid body qx", b.orientation.x) && r.read("rigid body qy", b.orientation.y) &&
         r.read("rigid body qz", b.orientation.z) && r.read("rigid body qw", b.orientation.w) &&
         r.read("rigid body mean error", b.mean_error) && r.read("rigid body params", b.params);
}

// Marker sets before 4.1: name, then a count of positions.
bool skip_marker_sets(Reader& r, std::int32_t count) {
  for (std::int32_t i = 0; i < count; ++i) {
    std::string_view name;
    std::int32_t n = 0;
    if (!r.string("marker set name", name, kNatnetMaxNameLength)) return false;
    if (!r.count("marker set marker count", kVec3Bytes, n)) return false;
    if (!r.skip("marker set markers", static_cast<std::size_t>(n) * kVec3Bytes)) return false;
  }
  return true;
}

bool skip_skeletons(Reader& r, std::int32_t count) {
  for (std::int32_t i = 0; i < count; ++i) {
    std::int32_t id = 0, n = 0;
    if (!r.read("skeleton id", id)) return false;
    if (!r.count("skeleton rigid body count", kNatnetRigidBodyBytes, n)) return false;
    if (!r.skip("skeleton rigid bodies", static_cast<std::size_t>(n) * kNatnetRigidBodyBytes)) {
      return false;
    }
  }
  return true;
}

// Force plates and devices share a layout: id, channels, per channel a count of f32 samples.
bool skip_channels(Reader& r, std::int32_t count, const char* id_field, const char* channels,
                   const char* frames) {
  for (std::int32_t i = 0; i < count; ++i) {
    std::int32_t id = 0, n_channels = 0;
    if (!r.read(id_field, id)) return false;
    if (!r.count(channels, 4, n_channels)) return false;
    for (std::int32_t c = 0; c < n_channels; ++c) {
      std::int32_t n = 0;
      if (!r.count(frames, 4, n)) return false;
      if (!r.skip(frames, static_cast<std::size_t>(n) * 4)) return false;
    }
  }
  return true;
}

bool read_suffix(Reader& r, bool sized, NatnetFrame& out) {
  if (!r.read("timecode", out.timecode) || !r.read("timecode subframe", out.timecode_subframe) ||
      !r.read("timestamp", out.timestamp) ||
      !r.read("camera mid-exposure stamp", out.camera_mid_exposure) ||
      !r.read("camera data-received stamp", out.camera_data_received) ||
      !r.read("transmit stamp", out.transmit)) {
    return false;
  }
  if (sized && (!r.read("precision timestamp seconds", out.precision_seconds) ||
                !r.read("precision timestamp fraction", out.precision_fraction))) {
    return false;
  }
  std::int32_t end_of_data = 0;
  return r.read("frame params", out.params) && r.read("end of data", end_of_data);
}

}  // namespace

NatnetStatus decode_frame(std::span<const std::uint8_t> datagram, NatnetVersion version,
                          NatnetFrame& out) {
  auto header = decode_header(datagram);
  if (!header) return header.error();
  Reader r(datagram.subspan(kNatnetHeaderBytes, header->payload_bytes), kNatnetHeaderBytes,
           "NatNet frame");
  if (header->message_id != static_cast<std::uint16_t>(NatnetMessage::kFrameOfData)) {
    r.fail(NatnetProblem::kWrongMessage, "message id", 0, header->message_id,
           static_cast<std::int64_t>(NatnetMessage::kFrameOfData), 0);
    return r.error();
  }
  if (!version.supported()) {
    r.fail(NatnetProblem::kUnsupportedVersion, "version", 0, version.major, version.minor, 0);
    return r.error();
  }
  const bool sized = version.has_sizes();
  out.rigid_body_count = 0;
  out.labeled_marker_count = 0;
  out.precision_seconds = 0;
  out.precision_fraction = 0;
  if (!r.read("frame number", out.frame_number)) return r.error();

  Section s;
  if (!read_section(r, sized, "marker set count", "marker set section size", 5, 0, s)) {
    return r.error();
  }
  if (!(sized ? skip_sized(r, s, "marker sets") : skip_marker_sets(r, s.count))) {
    return r.error();
  }

  if (!read_section(r, sized, "other marker count", "other marker section size", kVec3Bytes,
                    kVec3Bytes, s) ||
      !r.skip("other markers", static_cast<std::size_t>(s.count) * kVec3Bytes)) {
    return r.error();
  }

  if (!read_section(r, sized, "rigid body count", "rigid body section size", kNatnetRigidBodyBytes,
                    kNatnetRigidBodyBytes, s)) {
    return r.error();
  }
  out.rigid_body_count = s.count;
  for (std::int32_t i = 0; i < s.count; ++i) {
    NatnetRigidBody scratch;
    auto& body = static_cast<std::size_t>(i) < kNatnetMaxRigidBodies
                     ? out.rigid_bodies[static_cast<std::size_t>(i)]
                     : scratch;
    if (!read_rigid_body(r, body)) return r.error();
  }

  if (!read_section(r, sized, "skeleton count", "skeleton section size", 8, 0, s)) {
    return r.error();
  }
  if (!(sized ? skip_sized(r, s, "skeletons") : skip_skeletons(r, s.count))) return r.error();

  if (sized) {
    if (!read_section(r, sized, "asset count", "asset section size", 12, 0, s) ||
        !skip_sized(r, s, "assets")) {
      return r.error();
    }
  }

  if (!read_section(r, sized, "labeled marker count", "labeled marker section size",
                    kNatnetLabeledMarkerBytes, kNatnetLabeledMarkerBytes, s) ||
      !r.skip("labeled markers", static_cast<std::size_t>(s.count) * kNatnetLabeledMarkerBytes)) {
    return r.error();
  }
  out.labeled_marker_count = s.count;

  if (!read_section(r, sized, "force plate count", "force plate section size", 8, 0, s)) {
    return r.error();
  }
  if (!(sized ? skip_sized(r, s, "force plates")
              : skip_channels(r, s.count, "force plate id", "force plate channel count",
                              "force plate frame count"))) {
    return r.error();
  }

  if (!read_section(r, sized, "device count", "device section size", 8, 0, s)) {
    return r.error();
  }
  if (!(sized ? skip_sized(r, s, "devices")
              : skip_channels(r, s.count, "device id", "device channel count",
                              "device frame count"))) {
    return r.error();
  }

  if (!read_suffix(r, sized, out)) return r.error();
  out.trailing_bytes = r.remaining();
  return std::monostate{};
}

namespace {

// Count, then (4.1+) a size patched in once the items are written.
class SectionWriter {
 public:
  SectionWriter(Writer& w, bool sized, std::size_t count) : w_(w), sized_(sized) {
    w_.put(static_cast<std::int32_t>(count));
    size_at_ = w_.position();
    if (sized_) w_.put(std::int32_t{0});
  }
  ~SectionWriter() {
    if (sized_) {
      w_.patch_i32(size_at_, static_cast<std::int32_t>(w_.position() - size_at_ - 4));
    }
  }
  SectionWriter(const SectionWriter&) = delete;
  SectionWriter& operator=(const SectionWriter&) = delete;

 private:
  Writer& w_;
  bool sized_;
  std::size_t size_at_ = 0;
};

void put_vec3(Writer& w, const NatnetVec3& v) {
  w.put(v.x);
  w.put(v.y);
  w.put(v.z);
}

}  // namespace

Result<std::size_t> encode_frame(const NatnetFrameContent& content, NatnetVersion version,
                                 std::span<std::uint8_t> out) {
  if (!version.supported()) {
    return Error{"NatNet frame: cannot encode version " + std::to_string(version.major) + "." +
                 std::to_string(version.minor) + " (3.0 and later)"};
  }
  const bool sized = version.has_sizes();
  Writer w(out);
  w.put(static_cast<std::uint16_t>(NatnetMessage::kFrameOfData));
  w.put(std::uint16_t{0});  // n_data_bytes, patched below
  w.put(content.frame_number);
  { SectionWriter marker_sets(w, sized, 0); }
  { SectionWriter other_markers(w, sized, 0); }
  {
    SectionWriter bodies(w, sized, content.rigid_bodies.size());
    for (const auto& b : content.rigid_bodies) {
      w.put(b.id);
      put_vec3(w, b.position);
      w.put(b.orientation.x);
      w.put(b.orientation.y);
      w.put(b.orientation.z);
      w.put(b.orientation.w);
      w.put(b.mean_error);
      w.put(b.params);
    }
  }
  { SectionWriter skeletons(w, sized, 0); }
  if (sized) {
    SectionWriter assets(w, sized, 0);
  }
  {
    SectionWriter markers(w, sized, content.labeled_markers.size());
    for (const auto& m : content.labeled_markers) {
      w.put(m.id);
      put_vec3(w, m.position);
      w.put(m.size);
      w.put(m.params);
      w.put(m.residual);
    }
  }
  { SectionWriter force_plates(w, sized, 0); }
  { SectionWriter devices(w, sized, 0); }
  w.put(content.timecode);
  w.put(content.timecode_subframe);
  w.put(content.timestamp);
  w.put(content.camera_mid_exposure);
  w.put(content.camera_data_received);
  w.put(content.transmit);
  if (sized) {
    w.put(content.precision_seconds);
    w.put(content.precision_fraction);
  }
  w.put(content.params);
  w.put(std::int32_t{0});  // end of data
  const std::size_t payload = w.position() - kNatnetHeaderBytes;
  if (payload > 0xFFFF) {
    return Error{"NatNet frame: a payload of " + std::to_string(payload) +
                 " bytes does not fit n_data_bytes (at most 65535)"};
  }
  if (w.overflowed()) {
    return Error{"NatNet frame: needs " + std::to_string(w.position()) + " bytes, the buffer has " +
                 std::to_string(out.size())};
  }
  out[2] = static_cast<std::uint8_t>(payload & 0xFF);
  out[3] = static_cast<std::uint8_t>(payload >> 8);
  return w.position();
}

}  // namespace hoop::io::wire
