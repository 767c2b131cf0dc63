#pragma once
// The simulated Crazyflie: what the planner's model is not. A quaternion rigid body with four
// rotors (the PWM → thrust map, first-order motor lag, rotor drag proportional to the summed
// rotor speed), flown by a model of the stock firmware: the legacy RPYT commander (thrust
// lock, 1000 cut, 60000 clamp, yaw-rate negation, 500 ms level-out and 2 s cut-off), the PID
// attitude and rate loops at 500 Hz with the default gains, and the quad-X mixer
// (docs/protocols/crazyflie.md; sign conventions in core/control/legacy_setpoint.hpp).
//
// Physics steps at 1 kHz. World Z-up; body x forward, y left, z up. No allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "core/control/legacy_setpoint.hpp"
#include "core/firmware/external_pose.hpp"
#include "core/model/quad_params.hpp"

namespace hoop::sim {

struct RotorParams {
  Eigen::Vector3d thrust_coefficients{2.130295e-11, 1.032633e-6, 5.484560e-4};  // N(p)
  double speed_gain = 0.04076521;  // ω = gain p + offset (rad/s)
  double speed_offset = 380.8359;
  Eigen::Vector3d drag{9.1785e-7, 9.1785e-7, 10.311e-7};  // F = −K (Σω) v_body
  double yaw_torque_per_thrust = 0.006;                   // m
  // First-order command-to-thrust lag: Förster's identified poles (64.7 / 77.5 ms) and the
  // firmware's INDI actuator model (62.5 ms) agree on about 62 ms.
  double time_constant = 0.0625;  // s
  // The true thrust over the nominal (battery, propeller wear, a heavier motor): the scenario's
  // vehicle section draws it per trial; the flight software never sees it.
  double thrust_scale = 1.0;
  double arm_length = 0.046;                              // m, motor to centre
};

// The stock PID controller's defaults (controller_pid.c, attitude_pid_controller.c).
struct FirmwareGains {
  double att_kp = 6, att_ki = 3, att_i_limit = 20;  // roll, pitch (deg → deg/s)
  double yaw_kp = 6, yaw_ki = 1, yaw_kd = 0.35, yaw_i_limit = 360;
  double rate_kp = 250, rate_ki = 500, rate_kd = 2.5, rate_i_limit = 33.3;  // roll, pitch
  double yaw_rate_kp = 120, yaw_rate_ki = 16.7, yaw_rate_i_limit = 166.7;
};

class CrazyfliePlant {
 public:
  static constexpr double kPhysicsDt = 0.001;  // s
  static constexpr int kControlDivider = 2;    // attitude and rate loops at 500 Hz

  CrazyfliePlant(const model::QuadParams& body, const RotorParams& rotors,
                 const FirmwareGains& gains = {});

  // Place the vehicle at rest, motors off, thrust locked, firmware reset.
  void reset(const Eigen::Vector3d& position, double yaw = 0.0);

  // A setpoint arriving over the radio at the plant's current time.
  void receive(const control::LegacySetpoint& setpoint);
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
  bool thrust_locked() const { return thrust_locked_; }
  bool cut_off() const { return cut_off_; }  // the 2 s watchdog fired: locked until reset

  // Contact with the ground plane z = 0: the vehicle rests there instead of sinking.
  bool on_ground() const { return on_ground_; }

 private:
  void step();
  void run_controller();

  model::QuadParams body_;
  RotorParams rotors_;
  FirmwareGains gains_;
  Eigen::Vector3d inertia_inv_;

  double t_ = 0.0;
  long steps_ = 0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_ = Eigen::Vector3d::Zero();
  std::array<double, 4> f_{};    // motor thrusts, N
  std::array<double, 4> pwm_{};  // motor commands
  bool on_ground_ = false;

  // Commander.
  control::LegacySetpoint setpoint_{};
  double setpoint_time_ = -1e9;
  bool thrust_locked_ = true;
  firmware::ExternalPose last_pose_{};
  double pose_time_ = -1e9;
  bool cut_off_ = false;

  // Controller state (firmware units: degrees, deg/s).
  double yaw_target_ = 0.0;
  Eigen::Vector3d att_integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_rate_ = Eigen::Vector3d::Zero();
  double last_yaw_error_ = 0.0;
};

}  // namespace hoop::sim
