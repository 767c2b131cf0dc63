#pragma once
// The simulated Crazyflie: what the planner's model is not. A quaternion rigid body with four
// rotors, a battery, and the onboard firmware flying it (core/firmware/crazyflie_firmware.hpp:
// commander and supervisor, attitude estimate, PID loops, the power path of its release).
//   - Rotors: each motor's thrust is the firmware's own cubic fit of thrust to motor voltage
//     (duty × battery voltage under load; platform_defaults_cf2.h), times the vehicle's thrust
//     scale, reached through a first-order lag of about 62 ms (Förster 2015's identified poles,
//     64.7 / 77.5 ms; the firmware's INDI actuator model, 62.5 ms); rotor drag is
//     proportional to the summed rotor speed (Förster), the speed being sqrt(f / 1.82e-8)
//     rad/s (Förster's two maps agree on that constant at hover).
//   - Battery: core/sim/battery.hpp.
//   - IMU: the gyro reads the true body rates, the accelerometer the true specific force.
// Physics steps at 1 kHz with the firmware's tick. World Z-up; body x forward, y left, z up.
// No allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "core/firmware/crazyflie_firmware.hpp"
#include "core/firmware/external_pose.hpp"
#include "core/firmware/legacy_setpoint.hpp"
#include "core/model/quad_params.hpp"
#include "core/sim/battery.hpp"

namespace hoop::sim {

// The rotors' nominal figures come from the config (config::rotor_params over vehicle.rotor,
// whose schema holds their defaults and sources: a 62.5 ms lag, Förster's and the firmware's
// INDI model); they are NaN here until it fills them, and the plant refuses them unset. The
// drag has no config key: it is the plant's own (Förster's rotor drag).
struct RotorParams {
  Eigen::Vector3d drag{9.1785e-7, 9.1785e-7, 10.311e-7};  // F = −K (Σω) v_body
  double yaw_torque_per_thrust = NAN;                     // m (vehicle.rotor.…)
  double time_constant = NAN;  // s, first-order command-to-thrust lag (vehicle.rotor.…)
  // The true thrust over the nominal (battery, propeller wear, a heavier motor): the scenario's
  // vehicle section draws it per trial; the flight software never sees it.
  double thrust_scale = 1.0;
  double arm_length = NAN;  // m, motor to centre (vehicle.rotor.arm_length)
};

class CrazyfliePlant {
 public:
  static constexpr double kPhysicsDt = firmware::CrazyflieFirmware::kTick;  // s

  CrazyfliePlant(const model::QuadParams& body, const RotorParams& rotors,
                 const firmware::FirmwareSettings& firmware = {},
                 const BatteryParams& battery = {});

  // Place the vehicle at rest, motors off, the firmware rebooted, the battery at `charge`.
  void reset(const Eigen::Vector3d& position, double yaw = 0.0, double charge = 1.0);

  // A setpoint arriving over the radio at the plant's current time.
  void receive(const firmware::LegacySetpoint& setpoint);
  // An external pose arriving over the radio at the plant's current time.
  void receive_pose(const firmware::ExternalPose& pose);

  // Advance by whole physics steps until `t` (s).
  void advance_to(double t);
  double time() const { return t_; }

  const Eigen::Vector3d& position() const { return p_; }
  const Eigen::Vector3d& velocity() const { return v_; }
  const Eigen::Quaterniond& attitude() const { return q_; }
  const Eigen::Vector3d& body_rates() const { return w_; }  // rad/s
  Eigen::Vector3d euler() const;                            // ZYX right-handed φ θ ψ
  const std::array<double, 4>& motor_thrusts() const { return f_; }
  bool thrust_locked() const { return firmware_.commander().thrust_locked(); }
  bool cut_off() const { return firmware_.commander().locked(); }  // locked until reboot

  // The onboard firmware (the emulator feeds it packets in `hoopsim serve`) and the battery.
  firmware::CrazyflieFirmware& firmware() { return firmware_; }
  const firmware::CrazyflieFirmware& firmware() const { return firmware_; }
  const Battery& battery() const { return battery_; }

  // Contact with the ground plane z = 0: the vehicle rests there instead of sinking.
  bool on_ground() const { return on_ground_; }

 private:
  void step();

  model::QuadParams body_;
  RotorParams rotors_;
  firmware::CrazyflieFirmware firmware_;
  Battery battery_;
  Eigen::Vector3d inertia_inv_;

  double t_ = 0.0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_ = Eigen::Vector3d::Zero();  // world frame, m/s², last step
  std::array<double, 4> f_{};                                 // motor thrusts, N
  bool on_ground_ = false;
};

}  // namespace hoop::sim
