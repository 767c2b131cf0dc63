#pragma once
// MODELDEF (message 5, the data descriptions): decoded for its rigid-body descriptions, which
// map Motive's rigid-body names to the streaming ids frames carry; every other description is
// skipped. Encoded (rigid bodies only) for the simulator.
//
// Payload: i32 count, then per description i32 type, (4.1+) i32 byte size, and the body:
//   0 marker set   name\0, i32 n, n x name\0
//   1 rigid body   name\0, i32 id, i32 parent id, f32 offset x y z,
//                  (4.2+) f32 rotation offset qx qy qz qw,
//                  (3.0+) i32 n markers, n x f32[3] positions, n x i32 active labels,
//                  (4.0+) n x marker name\0
//   2 skeleton     name\0, i32 id, i32 n, n x rigid body description
//   3 force plate  i32 id, serial\0, f32 width, f32 length, f32[3] origin, f32[12][12]
//                  calibration, f32[4][3] corners, i32 plate type, i32 channel data type,
//                  i32 n channels, n x name\0
//   4 device       i32 id, name\0, serial\0, i32 device type, i32 channel data type,
//                  i32 n channels, n x name\0
//   5 camera       name\0, f32 position x y z, f32 orientation qx qy qz qw
//   6 asset        name\0, i32 asset type, i32 id, i32 n, n x rigid body description, i32 m,
//                  m x marker (name\0, i32 id, f32[3] position, f32 size, i16 params)
// From 4.1 a description the decoder does not use is skipped by its size (so types added
// later are skipped too); a rigid-body description must match its size exactly.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "core/util/result.hpp"
#include "io/wire/natnet_error.hpp"
#include "io/wire/natnet_frame.hpp"
#include "io/wire/natnet_message.hpp"

namespace hoop::io::wire {

// Rigid-body descriptions kept; more are counted in rigid_bodies_dropped.
inline constexpr std::size_t kNatnetMaxRigidBodyDescriptions = 128;

enum class NatnetDescriptionType : std::int32_t {
  kMarkerSet = 0,
  kRigidBody = 1,
  kSkeleton = 2,
  kForcePlate = 3,
  kDevice = 4,
  kCamera = 5,
  kAsset = 6,
};

struct NatnetRigidBodyDescription {
  NatnetName name;
  std::int32_t id = 0;
  std::int32_t parent_id = -1;
  NatnetVec3 offset;
  NatnetQuat rotation_offset;     // 4.2+; identity before
  std::int32_t marker_count = 0;  // decoded (3.0+); the encoder writes no markers
};

struct NatnetModelDef {
  std::int32_t description_count = 0;  // of every type, as the datagram says
  std::size_t rigid_body_count = 0;    // kept in rigid_bodies
  std::int32_t rigid_bodies_dropped = 0;
  std::array<NatnetRigidBodyDescription, kNatnetMaxRigidBodyDescriptions> rigid_bodies{};

  std::span<const NatnetRigidBodyDescription> bodies() const {
    return {rigid_bodies.data(), rigid_body_count};
  }
  // The first rigid-body description with this name, or null.
  const NatnetRigidBodyDescription* find(std::string_view name) const;
};

// Decodes a whole datagram (header included) laid out as `version` into `out`; refuses
// malformed input with the field and offset, never reads outside `datagram`, does not
// allocate.
NatnetStatus decode_modeldef(std::span<const std::uint8_t> datagram, NatnetVersion version,
                             NatnetModelDef& out);

// The datagram for these rigid bodies (each with no markers): bytes written, or an error when
// `out` is too small or the payload would not fit n_data_bytes.
Result<std::size_t> encode_modeldef(std::span<const NatnetRigidBodyDescription> bodies,
                                    NatnetVersion version, std::span<std::uint8_t> out);

}  // namespace hoop::io::wire
