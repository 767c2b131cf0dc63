#pragma once
// Motive's Y-up frame to the daemon's Z-up world frame.
//
// Motive streams Y-up by default: x to the right, y up, z toward the viewer (right-handed).
// The daemon's world is Z-up (gravity along -z). The conversion is the proper rotation of
// +90 degrees about x, which keeps x, takes Motive's up (y) to z and Motive's z to -y:
//   (x, y, z) -> (x, -z, y)
// A body's attitude q (body to world) becomes c q c^-1 with c that rotation, which rotates the
// quaternion's vector part the same way and keeps w: (qx, qy, qz, qw) -> (qx, -qz, qy, qw).
// So a rigid body created level in Motive (its local axes on Motive's) is level here too,
// with its local up on z. (mocap_optitrack's "y & z swapped" flips one axis instead, a
// reflection with determinant -1, which no attitude can represent; this is not that.)

#include "io/wire/natnet_frame.hpp"

namespace hoop::io::wire {

struct NatnetPose {
  NatnetVec3 position;
  NatnetQuat orientation;
};

NatnetPose y_up_to_z_up(const NatnetVec3& position, const NatnetQuat& orientation);

}  // namespace hoop::io::wire
