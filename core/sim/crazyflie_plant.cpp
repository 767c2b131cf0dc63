#include "core/sim/crazyflie_plant.hpp"

#include <algorithm>
#include <cmath>

#include "core/firmware/thrust_map.hpp"
#include "core/math/euler_zyx.hpp"
#include "core/util/check.hpp"

namespace hoop::sim {

namespace {

// Thrust per squared rotor speed (N s²): Förster's thrust and speed maps at hover.
constexpr double kThrustPerSpeedSquared = 1.82e-8;

}  // namespace

CrazyfliePlant::CrazyfliePlant(const model::QuadParams& body, const RotorParams& rotors,
                               const firmware::FirmwareSettings& firmware,
                               const BatteryParams& battery)
    : body_(body),
      rotors_(rotors),
      firmware_(firmware),
      battery_(battery),
      inertia_inv_(body.inertia.cwiseInverse()) {
  // What the physics divides by. Not model::validate(): the thrust and torque limits are the
  // planner's, not the plant's, and a drawn truth may be heavier than they allow.
  HOOP_CHECK(std::isfinite(body.mass) && body.mass > 0.0, "body.mass = " << body.mass << " kg");
  HOOP_CHECK(std::isfinite(body.gravity) && body.gravity > 0.0,
             "body.gravity = " << body.gravity << " m/s^2");
  HOOP_CHECK(body.inertia.allFinite() && (body.inertia.array() > 0.0).all(),
             "body.inertia = [" << body.inertia.transpose() << "] kg m^2");
  // A lag of 0 is a motor without lag (a scenario may draw one); below 0 or unset is not a motor.
  HOOP_CHECK(std::isfinite(rotors.time_constant) && rotors.time_constant >= 0.0,
             "rotors.time_constant = " << rotors.time_constant << " s");
  HOOP_CHECK(std::isfinite(rotors.yaw_torque_per_thrust),
             "rotors.yaw_torque_per_thrust = " << rotors.yaw_torque_per_thrust << " m");
  HOOP_CHECK(std::isfinite(rotors.arm_length) && rotors.arm_length > 0.0,
             "rotors.arm_length = " << rotors.arm_length << " m");
  reset(Eigen::Vector3d::Zero());
}

void CrazyfliePlant::reset(const Eigen::Vector3d& position, double yaw, double charge) {
  t_ = 0.0;
  p_ = position;
  v_.setZero();
  q_ = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  w_.setZero();
  specific_force_ = Eigen::Vector3d(0.0, 0.0, body_.gravity);
  f_.fill(0.0);
  on_ground_ = position[2] <= 0.0;
  firmware_.reboot();
  battery_.set_charge(charge);
}

Eigen::Vector3d CrazyfliePlant::euler() const {
  return math::euler_zyx(q_.toRotationMatrix());
}

void CrazyfliePlant::receive(const firmware::LegacySetpoint& setpoint) {
  firmware_.commander().legacy(setpoint, t_);
}

void CrazyfliePlant::receive_pose(const firmware::ExternalPose& pose) {
  firmware_.receive_pose(pose, t_);
}

void CrazyfliePlant::advance_to(double t) {
  while (t_ + 0.5 * kPhysicsDt < t) step();
}

void CrazyfliePlant::step() {
  const double dt = kPhysicsDt;
  const Eigen::Matrix3d r = q_.toRotationMatrix();

  // The firmware's tick on this instant's IMU and battery.
  const Eigen::Vector3d acc_g = r.transpose() * specific_force_ / body_.gravity;
  const std::array<double, 4>& duty = firmware_.tick(t_, w_, acc_g, battery_.voltage());

  // Motors: first-order lag towards the thrust the motor voltage gives.
  const double blend = 1.0 - std::exp(-dt / rotors_.time_constant);
  double speed_sum = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double volts = duty[i] / firmware::kMotorCommandMax * battery_.voltage();
    const double target =
        duty[i] > 0.0 ? rotors_.thrust_scale * std::max(0.0, firmware::thrust_from_voltage(volts))
                      : 0.0;
    f_[i] += blend * (target - f_[i]);
    speed_sum += std::sqrt(std::max(0.0, f_[i]) / kThrustPerSpeedSquared);
  }
  battery_.advance(dt, f_);

  const double total = f_[0] + f_[1] + f_[2] + f_[3];
  const Eigen::Vector3d v_body = r.transpose() * v_;
  const Eigen::Vector3d drag_body = -(rotors_.drag.array() * v_body.array()).matrix() * speed_sum;
  const Eigen::Vector3d force = r * (Eigen::Vector3d(0, 0, total) + drag_body);

  const double arm = rotors_.arm_length / std::sqrt(2.0);
  const Eigen::Vector3d torque(arm * (f_[2] + f_[3] - f_[0] - f_[1]),
                               arm * (f_[1] + f_[2] - f_[0] - f_[3]),
                               rotors_.yaw_torque_per_thrust * (-f_[0] + f_[1] - f_[2] + f_[3]));

  // Semi-implicit Euler at 1 kHz: velocities first, then positions with the new velocities.
  const Eigen::Vector3d v_before = v_;
  v_ += dt * (force / body_.mass - Eigen::Vector3d(0, 0, body_.gravity));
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
  // What the accelerometer reads next tick: the acceleration plus gravity (the floor's push
  // included, so a vehicle at rest reads 1 g up).
  specific_force_ = (v_ - v_before) / dt + Eigen::Vector3d(0, 0, body_.gravity);
  t_ += dt;
}

}  // namespace hoop::sim
