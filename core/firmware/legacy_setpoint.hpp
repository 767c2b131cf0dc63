#pragma once
// The Crazyflie's legacy RPYT setpoint (CRTP port 3, channel 0) as its firmware receives it:
// roll and pitch in degrees, yaw rate in deg/s, thrust as the base motor command. The
// firmware model (commander.hpp, attitude_controller.hpp) flies it; the ground station
// builds it from core's generic attitude command in the wire code (io/wire/crtp_commander.hpp,
// to_legacy). The firmware's conventions, as its source has them (crtp_commander_rpyt.c,
// controller_pid.c, kalman_core.c, power_distribution_quadrotor.c in
// bitcraze/crazyflie-firmware):
//   - wire roll is the right-handed roll: +roll puts the right side down (accelerates to −y);
//   - wire pitch is the firmware's legacy pitch, positive nose UP, the negative of the
//     model's right-handed pitch (+θ in core tilts thrust to +x, nose down);
//   - the firmware negates the wire yaw rate, so wire +w turns clockwise (yaw decreases);
//   - thrust below 1000 is cut to 0, above 60000 clamped; thrust stays locked until one
//     setpoint with thrust 0 arrives.
// (cflib's send_setpoint negates pitch itself; this is the wire, not cflib's API.)

#include <cstdint>

namespace hoop::firmware {

struct LegacySetpoint {
  float roll_deg = 0.0f;
  float pitch_deg = 0.0f;
  float yaw_rate_deg_s = 0.0f;
  std::uint16_t thrust = 0;
  bool operator==(const LegacySetpoint&) const = default;
};

inline constexpr std::uint16_t kLegacyThrustMin = 1000;   // below: 0
inline constexpr std::uint16_t kLegacyThrustMax = 60000;  // above: clamped

// What the firmware makes of a setpoint, in the model's convention (for the simulated
// vehicle): the inverse of the ground's to_legacy up to the thrust map.
struct LegacyTarget {
  double roll = 0.0;           // rad, right-handed
  double pitch = 0.0;          // rad, right-handed (the model's θ)
  double yaw_rate = 0.0;       // rad/s, right-handed about +z
  double motor_command = 0.0;  // base PWM after the firmware's cut and clamp
};
LegacyTarget from_legacy(const LegacySetpoint& setpoint);

}  // namespace hoop::firmware
