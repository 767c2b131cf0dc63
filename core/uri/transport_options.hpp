#pragma once
// What opening a transport needs besides its URI (endpoint.hpp): the link's loss time and the
// parameters it sets at connect, and the mocap bodies to follow. Declared here, beside the
// typed URIs, so that config/ can fill them (config/runtime_settings.hpp) and io/ can open
// from them: io and config are siblings and may not include each other. The values are the
// config's, none of their own: io refuses a link loss left unset.

#include <cmath>
#include <string>

namespace hoop::uri {

struct LinkOptions {
  // s without a sign of the vehicle: the link is lost (failsafes.link_loss)
  double link_loss = NAN;
  std::string trigger_param;  // "group.name" set to 1 on an accepted trigger; "" = none
  // stabilizer.estimator = 2 (the Kalman filter) at connect, since poses are streamed
  // (transports.stream_pose); a flag has no unset value, so false until the config says.
  bool select_kalman = false;
};

struct MocapBodies {
  std::string quad;  // rigid-body name, or its numeric id (transports.quad_body)
  std::string hoop;  // (transports.hoop_body)
};

}  // namespace hoop::uri
