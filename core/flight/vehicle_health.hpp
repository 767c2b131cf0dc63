#pragma once
// What the flight software knows of the vehicle beyond mocap, as its link reports it: whether
// the link is up, the battery, and the firmware release found at connect. The caller reports
// it before every tick (FlightPipeline::on_vehicle): the daemon from its link's status, the
// virtual-time trials from the simulated link and a scenario's injected faults. Typed, so the
// arming checks and the failsafes in core never read a transport's types.

#include <cmath>
#include <optional>

#include "core/firmware/release.hpp"

namespace hoop::flight {

struct FirmwareFinding {
  bool pending = false;                      // the link is still asking
  std::optional<firmware::Release> release;  // the release the answer named, if it named one
  bool operator==(const FirmwareFinding&) const = default;
};

struct VehicleHealth {
  // A pipeline that is told nothing flies as if the link were up with an unknown battery:
  // every caller reports the real health before its first tick.
  bool link_alive = true;
  double battery_v = NAN;  // V; NaN when not known
  FirmwareFinding firmware;
};

}  // namespace hoop::flight
