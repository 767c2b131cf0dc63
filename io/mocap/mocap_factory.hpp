#pragma once
// Opens the mocap source a config's transports.mocap URI names (all but sim://, which is the
// daemon's in-process world): NatNet or DDS.

#include <memory>
#include <string>

#include "core/uri/endpoint.hpp"
#include "core/util/result.hpp"
#include "io/mocap_source.hpp"
#include "io/monotonic_clock.hpp"

namespace hoop::io {

struct MocapBodies {
  std::string quad;  // rigid-body name, or its numeric id (transports.quad_body)
  std::string hoop;
};

// Frames' capture times are reported in seconds of `time` (the daemon's clock).
Result<std::unique_ptr<MocapSource>> open_mocap(const uri::MocapEndpoint& endpoint,
                                                const MocapBodies& bodies, TimeBase time);

}  // namespace hoop::io
