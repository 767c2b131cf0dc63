#pragma once
// Opens the mocap source a config's transports.mocap URI names (all but sim://, which is the
// daemon's in-process world): NatNet or DDS.

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/uri/endpoint.hpp"
#include "core/uri/transport_options.hpp"
#include "core/util/result.hpp"
#include "io/mocap_source.hpp"
#include "io/monotonic_clock.hpp"

namespace hoop::io {

// The bodies are core's (core/uri/transport_options.hpp), filled from the config by
// config::mocap_bodies.
using uri::MocapBodies;

// Rare events worth a log line (the server's version learned, a body not in the model,
// malformed datagrams); called on the receiving thread.
using MocapLog = std::function<void(bool warning, std::string_view text)>;

// Frames' capture times are reported in seconds of `time` (the daemon's clock).
Result<std::unique_ptr<MocapSource>> open_mocap(const uri::MocapEndpoint& endpoint,
                                                const MocapBodies& bodies, TimeBase time,
                                                MocapLog log = {});

}  // namespace hoop::io
