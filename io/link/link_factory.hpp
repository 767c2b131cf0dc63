#pragma once
// Opens the link a config's transports.link URI names (all but sim://, which is the daemon's
// in-process world): the carrier (a PacketPipe: Crazyradio, UDP or SocketCAN) under the CRTP
// protocol logic every carrier shares (CrtpLink).

#include <memory>
#include <string>

#include "core/uri/endpoint.hpp"
#include "core/util/result.hpp"
#include "io/link/crtp_link_options.hpp"
#include "io/vehicle_link.hpp"

namespace hoop::io {

struct LinkOptions {
  double link_loss = 0.25;    // s without a sign of the vehicle: the link is lost
  std::string trigger_param;  // "group.name" set to 1 by notify_trigger(); "" = none
  bool select_kalman = true;  // set stabilizer.estimator = 2 at connect (poses are streamed)
};

// The CRTP link's options for these: the parameters set at connect (stabilizer.estimator = 2,
// the Kalman filter that fuses the streamed external pose, unless !select_kalman) and the
// trigger's.
Result<CrtpLinkOptions> crtp_link_options(const LinkOptions& options);

Result<std::unique_ptr<VehicleLink>> open_link(const uri::LinkEndpoint& endpoint,
                                               const LinkOptions& options);

}  // namespace hoop::io
