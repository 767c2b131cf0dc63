#pragma once
// Opens the link a config's transports.link URI names (all but sim://, which is the daemon's
// in-process world): the carrier (a PacketPipe: Crazyradio, UDP or SocketCAN) under the CRTP
// protocol logic every carrier shares (CrtpLink).

#include <memory>
#include <string>

#include "core/uri/endpoint.hpp"
#include "core/uri/transport_options.hpp"
#include "core/util/result.hpp"
#include "io/link/crtp_link_options.hpp"
#include "io/vehicle_link.hpp"

namespace hoop::io {

// The options are core's (core/uri/transport_options.hpp), filled from the config by
// config::link_options.
using uri::LinkOptions;

// The CRTP link's options for these: the parameters set at connect (stabilizer.estimator = 2,
// the Kalman filter that fuses the streamed external pose, unless !select_kalman) and the
// trigger's. A link loss that is not a positive number of seconds is an error that names it.
Result<CrtpLinkOptions> crtp_link_options(const LinkOptions& options);

Result<std::unique_ptr<VehicleLink>> open_link(const uri::LinkEndpoint& endpoint,
                                               const LinkOptions& options);

}  // namespace hoop::io
