#pragma once
// What core asks of a vehicle's onboard attitude loop, in the model's conventions and SI
// units: the collective thrust and a roll, pitch and yaw-rate target. The flight pipeline and
// the blind descent emit it; a vehicle's wire code encodes it (for a Crazyflie the legacy RPYT
// setpoint: io/wire/crtp_commander.hpp, to_legacy).

namespace hoop::control {

struct AttitudeCommand {
  double thrust = 0.0;    // N, collective; 0 is motors off
  double roll = 0.0;      // rad, right-handed about +x
  double pitch = 0.0;     // rad, right-handed about +y (+θ tilts thrust to +x)
  double yaw_rate = 0.0;  // rad/s, right-handed about +z
  bool operator==(const AttitudeCommand&) const = default;
};

}  // namespace hoop::control
