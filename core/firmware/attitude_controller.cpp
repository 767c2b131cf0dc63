// The stock PID attitude controller and mixer (core/firmware/attitude_controller.hpp).

#include "core/firmware/attitude_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/euler_zyx.hpp"

namespace hoop::firmware {

namespace {

constexpr double kDeg = 180.0 / M_PI;

double clamp_int16(double x) {
  return std::clamp(x, -32768.0, 32767.0);
}

// An angle difference in degrees, wrapped to (-180, 180] as pid.c wraps the yaw.
double wrap_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0.0) a += 360.0;
  return a - 180.0;
}

}  // namespace

void AttitudeController::idle(const Eigen::Vector3d& e, const Eigen::Vector3d& rate) {
  att_integral_.setZero();
  rate_integral_.setZero();
  yaw_target_ = e[2];
  last_rate_ = rate;
  last_rate_error_.setZero();
  last_yaw_ = e[2];
  last_yaw_error_ = 0.0;
}

std::array<double, 4> AttitudeController::update(const firmware::LegacySetpoint& s,
                                                 const Eigen::Quaterniond& estimate,
                                                 const Eigen::Vector3d& gyro) {
  const double dt = kPeriod;
  const Eigen::Vector3d rpy = math::euler_zyx(estimate.toRotationMatrix());
  // Firmware conventions: degrees; the legacy pitch is the negative of the right-handed one.
  const Eigen::Vector3d e(rpy[0] * kDeg, -rpy[1] * kDeg, rpy[2] * kDeg);
  const Eigen::Vector3d rate(gyro[0] * kDeg, -gyro[1] * kDeg, gyro[2] * kDeg);
  const firmware::LegacyTarget target = firmware::from_legacy(s);
  if (target.motor_command == 0.0) {
    // At zero thrust the firmware zeroes its outputs and resets its PIDs and yaw target.
    idle(e, rate);
    return {0.0, 0.0, 0.0, 0.0};
  }
  // The wire yaw rate is negated by the firmware (legacy_setpoint.hpp): target.yaw_rate is the
  // right-handed rate, which the yaw target integrates.
  yaw_target_ = wrap_deg(yaw_target_ + target.yaw_rate * kDeg * dt);

  // Attitude loop: angle error → rate setpoint; yaw's D on the measured yaw.
  const Eigen::Vector3d att_error(target.roll * kDeg - e[0], -target.pitch * kDeg - e[1],
                                  wrap_deg(yaw_target_ - e[2]));
  att_integral_[0] =
      std::clamp(att_integral_[0] + att_error[0] * dt, -gains_.att_i_limit, gains_.att_i_limit);
  att_integral_[1] =
      std::clamp(att_integral_[1] + att_error[1] * dt, -gains_.att_i_limit, gains_.att_i_limit);
  att_integral_[2] =
      std::clamp(att_integral_[2] + att_error[2] * dt, -gains_.yaw_i_limit, gains_.yaw_i_limit);
  // The D term's input: minus the measurement's change, or (before 2024.10) the error's.
  const double yaw_change =
      d_on_measurement_ ? wrap_deg(e[2] - last_yaw_) / dt : -(att_error[2] - last_yaw_error_) / dt;
  last_yaw_ = e[2];
  last_yaw_error_ = att_error[2];
  const Eigen::Vector3d rate_des(
      gains_.att_kp * att_error[0] + gains_.att_ki * att_integral_[0],
      gains_.att_kp * att_error[1] + gains_.att_ki * att_integral_[1],
      gains_.yaw_kp * att_error[2] + gains_.yaw_ki * att_integral_[2] - gains_.yaw_kd * yaw_change);

  // Rate loop on the gyro, D on the measurement.
  const Eigen::Vector3d rate_error = rate_des - rate;
  const Eigen::Vector3d rate_change = d_on_measurement_
                                          ? Eigen::Vector3d((rate - last_rate_) / dt)
                                          : Eigen::Vector3d(-(rate_error - last_rate_error_) / dt);
  last_rate_ = rate;
  last_rate_error_ = rate_error;
  rate_integral_[0] =
      std::clamp(rate_integral_[0] + rate_error[0] * dt, -gains_.rate_i_limit, gains_.rate_i_limit);
  rate_integral_[1] =
      std::clamp(rate_integral_[1] + rate_error[1] * dt, -gains_.rate_i_limit, gains_.rate_i_limit);
  rate_integral_[2] = std::clamp(rate_integral_[2] + rate_error[2] * dt, -gains_.yaw_rate_i_limit,
                                 gains_.yaw_rate_i_limit);
  const double roll_out =
      clamp_int16(gains_.rate_kp * rate_error[0] + gains_.rate_ki * rate_integral_[0] -
                  gains_.rate_kd * rate_change[0]);
  const double pitch_out =
      clamp_int16(gains_.rate_kp * rate_error[1] + gains_.rate_ki * rate_integral_[1] -
                  gains_.rate_kd * rate_change[1]);
  const double yaw_out =
      -clamp_int16(gains_.yaw_rate_kp * rate_error[2] + gains_.yaw_rate_ki * rate_integral_[2]);

  // Quad-X legacy mixer (M1 front-right, M2 rear-right, M3 rear-left, M4 front-left).
  const double thrust = target.motor_command, r = roll_out / 2, p = pitch_out / 2, y = yaw_out;
  return {thrust - r + p + y, thrust - r - p - y, thrust + r - p + y, thrust + r + p - y};
}

}  // namespace hoop::firmware
