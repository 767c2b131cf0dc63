// Motive Y-up to Z-up (the mapping is documented in natnet_axes.hpp).

#include "io/wire/natnet_axes.hpp"

namespace hoop::io::wire {

NatnetPose y_up_to_z_up(const NatnetVec3& position, const NatnetQuat& orientation) {
  return {{position.x, -position.z, position.y},
          {orientation.x, -orientation.z, orientation.y, orientation.w}};
}

}  // namespace hoop::io::wire
