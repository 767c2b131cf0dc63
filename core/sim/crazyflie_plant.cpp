#include "core/sim/crazyflie_plant.hpp"

#include <algorithm>
#include <cmath>

#include "core/estimation/velocity_observer.hpp"
#include "core/math/euler_zyx.hpp"
#include "core/model/thrust_map.hpp"

namespace hoop::sim {

namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr double kLevelOutAfter = 0.5;  // s without a setpoint
constexpr double kCutOffAfter = 2.0;

double clamp_int16(double x) {
  return std::clamp(x, -32768.0, 32767.0);
}

}  // namespace

CrazyfliePlant::CrazyfliePlant(const model::QuadParams& body, const RotorParams& rotors,
                               const FirmwareGains& gains)
    : body_(body), rotors_(rotors), gains_(gains), inertia_inv_(body.inertia.cwiseInverse()) {
  reset(Eigen::Vector3d::Zero());
}

void CrazyfliePlant::reset(const Eigen::Vector3d& position, double yaw) {
  t_ = 0.0;
  steps_ = 0;
  p_ = position;
  v_.setZero();
  q_ = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  w_.setZero();
  f_.fill(0.0);
  pwm_.fill(0.0);
  on_ground_ = position[2] <= 0.0;
  setpoint_ = {};
  setpoint_time_ = -1e9;
  thrust_locked_ = true;
  cut_off_ = false;
  yaw_target_ = yaw * kDeg;
  att_integral_.setZero();
  rate_integral_.setZero();
  last_rate_.setZero();
  last_yaw_error_ = 0.0;
}

Eigen::Vector3d CrazyfliePlant::euler() const {
  return math::euler_zyx(q_.toRotationMatrix());
}

void CrazyfliePlant::receive(const control::LegacySetpoint& setpoint) {
  if (setpoint.thrust == 0) thrust_locked_ = false;
  setpoint_ = setpoint;
  setpoint_time_ = t_;
}

void CrazyfliePlant::receive_pose(const firmware::ExternalPose& pose) {
  last_pose_ = pose;
  pose_time_ = t_;
}

void CrazyfliePlant::advance_to(double t) {
  while (t_ + 0.5 * kPhysicsDt < t) step();
}

void CrazyfliePlant::run_controller() {
  const double dt = kPhysicsDt * kControlDivider;
  const double silence = t_ - setpoint_time_;
  if (silence > kCutOffAfter && setpoint_time_ > -1e8) cut_off_ = true;

  control::LegacyTarget target = control::from_legacy(setpoint_);
  if (thrust_locked_ || cut_off_ || setpoint_time_ < -1e8) target.motor_command = 0.0;
  if (silence > kLevelOutAfter) {  // level out, keep the thrust
    target.roll = target.pitch = target.yaw_rate = 0.0;
  }

  const Eigen::Vector3d e = euler();
  if (target.motor_command == 0.0) {
    // The firmware zeroes its outputs and resets its PIDs and yaw target at zero thrust.
    pwm_.fill(0.0);
    att_integral_.setZero();
    rate_integral_.setZero();
    yaw_target_ = e[2] * kDeg;
    last_rate_ = Eigen::Vector3d(w_[0], -w_[1], w_[2]) * kDeg;
    last_yaw_error_ = 0.0;
    return;
  }

  // Firmware conventions: degrees; the legacy pitch is the negative of the right-handed one.
  const double roll = e[0] * kDeg, pitch = -e[1] * kDeg, yaw = e[2] * kDeg;
  const double roll_des = target.roll * kDeg, pitch_des = -target.pitch * kDeg;
  yaw_target_ =
      estimation::angle_difference((yaw_target_ + target.yaw_rate * kDeg * dt) / kDeg, 0.0) * kDeg;

  // Attitude loop: angle error → rate setpoint.
  const Eigen::Vector3d att_error(
      roll_des - roll, pitch_des - pitch,
      estimation::angle_difference(yaw_target_ / kDeg, yaw / kDeg) * kDeg);
  att_integral_[0] =
      std::clamp(att_integral_[0] + att_error[0] * dt, -gains_.att_i_limit, gains_.att_i_limit);
  att_integral_[1] =
      std::clamp(att_integral_[1] + att_error[1] * dt, -gains_.att_i_limit, gains_.att_i_limit);
  att_integral_[2] =
      std::clamp(att_integral_[2] + att_error[2] * dt, -gains_.yaw_i_limit, gains_.yaw_i_limit);
  const double yaw_error_rate = (att_error[2] - last_yaw_error_) / dt;
  last_yaw_error_ = att_error[2];
  const Eigen::Vector3d rate_des(gains_.att_kp * att_error[0] + gains_.att_ki * att_integral_[0],
                                 gains_.att_kp * att_error[1] + gains_.att_ki * att_integral_[1],
                                 gains_.yaw_kp * att_error[2] + gains_.yaw_ki * att_integral_[2] +
                                     gains_.yaw_kd * yaw_error_rate);

  // Rate loop on the gyro (pitch rate negated to the legacy sign), D on the measurement.
  const Eigen::Vector3d rate(w_[0] * kDeg, -w_[1] * kDeg, w_[2] * kDeg);
  const Eigen::Vector3d rate_error = rate_des - rate;
  const Eigen::Vector3d rate_change = (rate - last_rate_) / dt;
  last_rate_ = rate;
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

  // Quad-X mixer (M1 front-right, M2 rear-right, M3 rear-left, M4 front-left), capped so that
  // an overflow lowers all four alike.
  const double thrust = target.motor_command, r = roll_out / 2, p = pitch_out / 2, y = yaw_out;
  std::array<double, 4> m{thrust - r + p + y, thrust - r - p - y, thrust + r - p + y,
                          thrust + r + p - y};
  const double over = *std::max_element(m.begin(), m.end()) - model::kMotorCommandMax;
  for (double& mi : m) mi = std::max(0.0, over > 0 ? mi - over : mi);
  pwm_ = m;
}

void CrazyfliePlant::step() {
  if (steps_ % kControlDivider == 0) run_controller();
  ++steps_;
  const double dt = kPhysicsDt;

  // Motors: first-order lag towards the static map's thrust.
  const double blend = 1.0 - std::exp(-dt / rotors_.time_constant);
  double speed_sum = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double target =
        pwm_[i] > 0.0 ? model::motor_thrust(rotors_.thrust_coefficients, pwm_[i]) : 0.0;
    f_[i] += blend * (target - f_[i]);
    if (pwm_[i] > 0.0) speed_sum += rotors_.speed_gain * pwm_[i] + rotors_.speed_offset;
  }

  const Eigen::Matrix3d r = q_.toRotationMatrix();
  const double total = f_[0] + f_[1] + f_[2] + f_[3];
  const Eigen::Vector3d v_body = r.transpose() * v_;
  const Eigen::Vector3d drag_body = -(rotors_.drag.array() * v_body.array()).matrix() * speed_sum;
  const Eigen::Vector3d force = r * (Eigen::Vector3d(0, 0, total) + drag_body) -
                                Eigen::Vector3d(0, 0, body_.mass * body_.gravity);

  const double arm = rotors_.arm_length / std::sqrt(2.0);
  const Eigen::Vector3d torque(arm * (f_[2] + f_[3] - f_[0] - f_[1]),
                               arm * (f_[1] + f_[2] - f_[0] - f_[3]),
                               rotors_.yaw_torque_per_thrust * (-f_[0] + f_[1] - f_[2] + f_[3]));

  // Semi-implicit Euler at 1 kHz: velocities first, then positions with the new velocities.
  v_ += dt * force / body_.mass;
  const Eigen::Vector3d j_w = body_.inertia.cwiseProduct(w_);
  w_ += dt * inertia_inv_.cwiseProduct(torque - w_.cross(j_w));
  p_ += dt * v_;
  const Eigen::Vector3d half_angle = 0.5 * dt * w_;
  const double angle = half_angle.norm();
  const Eigen::Quaterniond dq =
      angle > 1e-12 ? Eigen::Quaterniond(Eigen::AngleAxisd(2 * angle, half_angle / angle))
                    : Eigen::Quaterniond::Identity();
  q_ = (q_ * dq).normalized();

  // The floor: no sinking through it, and friction enough to stop sliding.
  on_ground_ = p_[2] <= 0.0;
  if (on_ground_) {
    p_[2] = 0.0;
    if (v_[2] < 0.0) v_.setZero();
    if (total < body_.mass * body_.gravity) w_.setZero();
  }
  t_ += dt;
}

}  // namespace hoop::sim
