// libFuzzer target: MODELDEF decoding of any bytes, as the version the first byte picks. The
// rigid bodies kept must be consistent with the count.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "io/wire/natnet_modeldef.hpp"
#include "tests/fuzz/natnet_fuzz_version.hpp"

using namespace hoop::io::wire;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const NatnetVersion version = fuzz_version(data[0]);
  static NatnetModelDef model;
  const auto status = decode_modeldef({data + 1, size - 1}, version, model);
  if (status) {
    if (!version.supported()) std::abort();
    if (model.rigid_body_count > kNatnetMaxRigidBodyDescriptions) std::abort();
    if (static_cast<std::int64_t>(model.rigid_body_count) + model.rigid_bodies_dropped >
        model.description_count) {
      std::abort();
    }
    for (const auto& b : model.bodies()) {
      if (b.name.length > kNatnetMaxNameLength || b.name.chars[b.name.length] != '\0') {
        std::abort();
      }
      (void)model.find(b.name.view());
    }
  } else {
    (void)status.error().to_string();
  }
  return 0;
}
