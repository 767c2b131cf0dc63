#pragma once
// The stock PID attitude and rate loops at 500 Hz and the quad-X legacy mixer, with the
// firmware's default gains (controller_pid.c, attitude_pid_controller.c, pid.c,
// platform_defaults_cf2.h, power_distribution_quadrotor.c; docs/protocols/crazyflie.md).
// From 2024.10 every PID differentiates the measurement, not the error (pid.c), so a yaw-rate
// command is no feed-forward of kd × rate; earlier releases differentiated the error. Units are the
// firmware's: degrees, deg/s, and the legacy pitch, positive nose up (the negative of the
// right-handed pitch). The rate PIDs' D low-pass filter is left out. Outputs saturate to int16, as
// the firmware's do.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "core/firmware/legacy_setpoint.hpp"

namespace hoop::firmware {

struct PidGains {
  double att_kp = 6, att_ki = 3, att_i_limit = 20;  // roll, pitch (deg → deg/s)
  double yaw_kp = 6, yaw_ki = 1, yaw_kd = 0.35, yaw_i_limit = 360;
  double rate_kp = 250, rate_ki = 500, rate_kd = 2.5, rate_i_limit = 33.3;  // roll, pitch
  double yaw_rate_kp = 120, yaw_rate_ki = 16.7, yaw_rate_i_limit = 166.7;
};

class AttitudeController {
 public:
  static constexpr double kPeriod = 0.002;  // s: 500 Hz

  explicit AttitudeController(const PidGains& gains = {}, bool d_on_measurement = true)
      : gains_(gains), d_on_measurement_(d_on_measurement) {}

  // One 500 Hz update: the setpoint in effect, the estimated attitude and the gyro (rad/s,
  // right-handed body frame). Returns the mixer's four motor commands, uncapped (they may
  // exceed 65535 or go below 0: the power distribution caps them).
  std::array<double, 4> update(const firmware::LegacySetpoint& setpoint,
                               const Eigen::Quaterniond& estimate, const Eigen::Vector3d& gyro);

 private:
  void idle(const Eigen::Vector3d& euler_deg, const Eigen::Vector3d& rate_deg);

  PidGains gains_;
  bool d_on_measurement_;
  double yaw_target_ = 0.0;  // deg
  Eigen::Vector3d att_integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_rate_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_rate_error_ = Eigen::Vector3d::Zero();
  double last_yaw_ = 0.0;  // deg, the measured yaw of the last update
  double last_yaw_error_ = 0.0;
};

}  // namespace hoop::firmware
