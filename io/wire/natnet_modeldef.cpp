// MODELDEF decoding and encoding (layout in natnet_modeldef.hpp).

#include "io/wire/natnet_modeldef.hpp"

#include <string>

#include "io/wire/natnet_bytes.hpp"

namespace hoop::io::wire {

using natnet_detail::Reader;
using natnet_detail::Writer;

const NatnetRigidBodyDescription* NatnetModelDef::find(std::string_view name) const {
  for (const auto& body : bodies()) {
    if (body.name == name) return &body;
  }
  return nullptr;
}

namespace {

// The fewest bytes a description can take, which bounds the counts of nested ones.
constexpr std::size_t kMinRigidBodyBytes = 1 + 4 + 4 + 12;  // name\0, ids, offset
constexpr std::size_t kMinMarkerDescriptionBytes = 1 + 4 + 12 + 4 + 2;

class Parser {
 public:
  explicit Parser(NatnetVersion version) : version_(version) {}

  bool rigid_body(Reader& r, NatnetRigidBodyDescription& d) const {
    std::string_view name;
    if (!r.string("rigid body name", name, kNatnetMaxNameLength)) return false;
    d.name.assign(name);
    if (!r.read("rigid body id", d.id) || !r.read("rigid body parent id", d.parent_id) ||
        !r.read("rigid body offset x", d.offset.x) || !r.read("rigid body offset y", d.offset.y) ||
        !r.read("rigid body offset z", d.offset.z)) {
      return false;
    }
    d.rotation_offset = NatnetQuat{};
    if (version_.at_least(4, 2) &&
        (!r.read("rigid body rotation offset qx", d.rotation_offset.x) ||
         !r.read("rigid body rotation offset qy", d.rotation_offset.y) ||
         !r.read("rigid body rotation offset qz", d.rotation_offset.z) ||
         !r.read("rigid body rotation offset qw", d.rotation_offset.w))) {
      return false;
    }
    d.marker_count = 0;
    const bool marker_names = version_.at_least(4, 0);
    if (!r.count("rigid body marker count", marker_names ? 17 : 16, d.marker_count) ||
        !r.skip("rigid body marker positions", static_cast<std::size_t>(d.marker_count) * 12) ||
        !r.skip("rigid body marker labels", static_cast<std::size_t>(d.marker_count) * 4)) {
      return false;
    }
    return !marker_names || names(r, d.marker_count, "rigid body marker name");
  }

  // A description of any type but the rigid body, parsed only to find its end.
  bool skip(Reader& r, std::int32_t type, std::size_t type_at) const {
    switch (static_cast<NatnetDescriptionType>(type)) {
      case NatnetDescriptionType::kMarkerSet:
        return marker_set(r);
      case NatnetDescriptionType::kRigidBody: {
        NatnetRigidBodyDescription unused;
        return rigid_body(r, unused);
      }
      case NatnetDescriptionType::kSkeleton:
        return skeleton(r);
      case NatnetDescriptionType::kForcePlate:
        return force_plate(r);
      case NatnetDescriptionType::kDevice:
        return device(r);
      case NatnetDescriptionType::kCamera:
        return camera(r);
      case NatnetDescriptionType::kAsset:
        return asset(r);
    }
    return r.fail(NatnetProblem::kUnknownType, "description type", type_at, type, 0, 0);
  }

 private:
  static bool names(Reader& r, std::int32_t n, const char* field) {
    for (std::int32_t i = 0; i < n; ++i) {
      std::string_view name;
      if (!r.string(field, name, kNatnetMaxNameLength)) return false;
    }
    return true;
  }

  static bool name(Reader& r, const char* field) { return names(r, 1, field); }

  static bool marker_set(Reader& r) {
    std::int32_t n = 0;
    return name(r, "marker set name") && r.count("marker set marker count", 1, n) &&
           names(r, n, "marker set marker name");
  }

  bool rigid_bodies(Reader& r, const char* count_field) const {
    std::int32_t n = 0;
    if (!r.count(count_field, kMinRigidBodyBytes, n)) return false;
    for (std::int32_t i = 0; i < n; ++i) {
      NatnetRigidBodyDescription unused;
      if (!rigid_body(r, unused)) return false;
    }
    return true;
  }

  bool skeleton(Reader& r) const {
    std::int32_t id = 0;
    return name(r, "skeleton name") && r.read("skeleton id", id) &&
           rigid_bodies(r, "skeleton rigid body count");
  }

  static bool force_plate(Reader& r) {
    std::int32_t id = 0, n = 0;
    // width, length, origin[3], calibration[12][12], corners[4][3], plate type, data type
    constexpr std::size_t kFixed = 4 * (2 + 3 + 144 + 12) + 4 + 4;
    return r.read("force plate id", id) && name(r, "force plate serial number") &&
           r.skip("force plate geometry", kFixed) && r.count("force plate channel count", 1, n) &&
           names(r, n, "force plate channel name");
  }

  static bool device(Reader& r) {
    std::int32_t id = 0, type = 0, data_type = 0, n = 0;
    return r.read("device id", id) && name(r, "device name") && name(r, "device serial number") &&
           r.read("device type", type) && r.read("device channel data type", data_type) &&
           r.count("device channel count", 1, n) && names(r, n, "device channel name");
  }

  static bool camera(Reader& r) { return name(r, "camera name") && r.skip("camera pose", 12 + 16); }

  bool asset(Reader& r) const {
    std::int32_t type = 0, id = 0, n = 0;
    if (!name(r, "asset name") || !r.read("asset type", type) || !r.read("asset id", id) ||
        !rigid_bodies(r, "asset rigid body count") ||
        !r.count("asset marker count", kMinMarkerDescriptionBytes, n)) {
      return false;
    }
    for (std::int32_t i = 0; i < n; ++i) {
      if (!name(r, "asset marker name") || !r.skip("asset marker", 4 + 12 + 4 + 2)) return false;
    }
    return true;
  }

  NatnetVersion version_;
};

}  // namespace

NatnetStatus decode_modeldef(std::span<const std::uint8_t> datagram, NatnetVersion version,
                             NatnetModelDef& out) {
  auto header = decode_header(datagram);
  if (!header) return header.error();
  Reader r(datagram.subspan(kNatnetHeaderBytes, header->payload_bytes), kNatnetHeaderBytes,
           "NatNet MODELDEF");
  if (header->message_id != static_cast<std::uint16_t>(NatnetMessage::kModelDef)) {
    r.fail(NatnetProblem::kWrongMessage, "message id", 0, header->message_id,
           static_cast<std::int64_t>(NatnetMessage::kModelDef), 0);
    return r.error();
  }
  if (!version.supported()) {
    r.fail(NatnetProblem::kUnsupportedVersion, "version", 0, version.major, version.minor, 0);
    return r.error();
  }
  out.description_count = 0;
  out.rigid_body_count = 0;
  out.rigid_bodies_dropped = 0;
  const bool sized = version.has_sizes();
  const Parser parser(version);
  if (!r.count("description count", sized ? 8 : 5, out.description_count)) return r.error();
  for (std::int32_t i = 0; i < out.description_count; ++i) {
    const std::size_t type_at = r.offset();
    std::int32_t type = 0;
    if (!r.read("description type", type)) return r.error();
    const bool is_body = type == static_cast<std::int32_t>(NatnetDescriptionType::kRigidBody);
    NatnetRigidBodyDescription body;
    if (sized) {
      const std::size_t size_at = r.offset();
      std::int32_t size = 0;
      if (!r.size("description size", size)) return r.error();
      Reader content = r.take(static_cast<std::size_t>(size));
      if (!is_body) continue;  // skipped by its size
      if (!parser.rigid_body(content, body)) return content.error();
      if (content.remaining() != 0) {
        content.fail(NatnetProblem::kSizeMismatch, "rigid body description size", size_at, size,
                     size - content.remaining_signed(), 0);
        return content.error();
      }
    } else if (is_body) {
      if (!parser.rigid_body(r, body)) return r.error();
    } else {
      if (!parser.skip(r, type, type_at)) return r.error();
      continue;
    }
    if (out.rigid_body_count < kNatnetMaxRigidBodyDescriptions) {
      out.rigid_bodies[out.rigid_body_count++] = body;
    } else {
      ++out.rigid_bodies_dropped;
    }
  }
  return std::monostate{};
}

Result<std::size_t> encode_modeldef(std::span<const NatnetRigidBodyDescription> bodies,
                                    NatnetVersion version, std::span<std::uint8_t> out) {
  if (!version.supported()) {
    return Error{"NatNet MODELDEF: cannot encode version " + std::to_string(version.major) + "." +
                 std::to_string(version.minor) + " (3.0 and later)"};
  }
  Writer w(out);
  w.put(static_cast<std::uint16_t>(NatnetMessage::kModelDef));
  w.put(std::uint16_t{0});  // n_data_bytes, patched below
  w.put(static_cast<std::int32_t>(bodies.size()));
  for (const auto& b : bodies) {
    w.put(static_cast<std::int32_t>(NatnetDescriptionType::kRigidBody));
    const std::size_t size_at = w.position();
    if (version.has_sizes()) w.put(std::int32_t{0});
    w.string(b.name.view());
    w.put(b.id);
    w.put(b.parent_id);
    w.put(b.offset.x);
    w.put(b.offset.y);
    w.put(b.offset.z);
    if (version.at_least(4, 2)) {
      w.put(b.rotation_offset.x);
      w.put(b.rotation_offset.y);
      w.put(b.rotation_offset.z);
      w.put(b.rotation_offset.w);
    }
    w.put(std::int32_t{0});  // markers
    if (version.has_sizes()) {
      w.patch_i32(size_at, static_cast<std::int32_t>(w.position() - size_at - 4));
    }
  }
  const std::size_t payload = w.position() - kNatnetHeaderBytes;
  if (payload > 0xFFFF) {
    return Error{"NatNet MODELDEF: a payload of " + std::to_string(payload) +
                 " bytes does not fit n_data_bytes (at most 65535)"};
  }
  if (w.overflowed()) {
    return Error{"NatNet MODELDEF: needs " + std::to_string(w.position()) +
                 " bytes, the buffer has " + std::to_string(out.size())};
  }
  out[2] = static_cast<std::uint8_t>(payload & 0xFF);
  out[3] = static_cast<std::uint8_t>(payload >> 8);
  return w.position();
}

}  // namespace hoop::io::wire
