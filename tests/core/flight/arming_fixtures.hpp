#pragma once
// Arming facts that pass every check (core/flight/arming_checks.hpp), for the tests of the
// checks and of the trial commander that runs them.

#include "core/flight/arming_checks.hpp"

namespace hoop::flight::testing {

inline ArmingFacts ready() {
  ArmingFacts f;
  f.quad_tracked = true;
  f.quad_on_ground = true;
  f.hoop_tracked = true;
  f.vehicle.link_alive = true;
  f.vehicle.battery_v = 4.1;
  f.vehicle.firmware.release = firmware::Release{2026, 8};
  return f;
}

}  // namespace hoop::flight::testing
