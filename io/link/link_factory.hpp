#pragma once
// Opens the link a config's transports.link URI names (all but sim://, which is the daemon's
// in-process world): the carrier (PacketPipe) under the CRTP protocol logic (CrtpLink).

#include <memory>

#include "core/uri/endpoint.hpp"
#include "core/util/result.hpp"
#include "io/radio_link.hpp"

namespace hoop::io {

Result<std::unique_ptr<RadioLink>> open_link(const uri::LinkEndpoint& endpoint);

}  // namespace hoop::io
