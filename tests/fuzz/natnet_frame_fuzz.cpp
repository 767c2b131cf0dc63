// libFuzzer target: FRAMEOFDATA (and the header and SERVERINFO) decoding of any bytes, as the
// version the first byte picks. A decoded frame must be consistent with itself.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "io/wire/natnet_frame.hpp"
#include "io/wire/natnet_message.hpp"
#include "tests/fuzz/natnet_fuzz_version.hpp"

using namespace hoop::io::wire;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const NatnetVersion version = fuzz_version(data[0]);
  const std::span<const std::uint8_t> datagram(data + 1, size - 1);
  static NatnetFrame frame;
  const auto status = decode_frame(datagram, version, frame);
  if (status) {
    if (!version.supported()) std::abort();
    if (frame.rigid_body_count < 0 || frame.labeled_marker_count < 0) std::abort();
    if (frame.body_count() > kNatnetMaxRigidBodies) std::abort();
    // Every body takes 38 bytes of the datagram.
    if (static_cast<std::size_t>(frame.rigid_body_count) * kNatnetRigidBodyBytes >
        datagram.size()) {
      std::abort();
    }
    for (const auto& b : frame.bodies()) (void)b.tracking_valid();
  } else {
    (void)status.error().to_string();
  }
  const auto info = decode_server_info(datagram);
  if (info && info->app_name.length > kNatnetMaxNameLength) std::abort();
  return 0;
}
