// The onboard attitude estimate (core/firmware/attitude_estimator.hpp).

#include "core/firmware/attitude_estimator.hpp"

#include <cmath>

namespace hoop::firmware {

void AttitudeEstimator::reset() {
  const Estimator keep = estimator_;
  *this = AttitudeEstimator();
  estimator_ = keep;
}

void AttitudeEstimator::integrate(const Eigen::Vector3d& rate, double dt) {
  const Eigen::Vector3d half = 0.5 * dt * rate;
  const double angle = half.norm();
  if (angle < 1e-15) return;
  q_ = (q_ * Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * angle, half / angle))).normalized();
}

void AttitudeEstimator::mahony(const Eigen::Vector3d& gyro, const Eigen::Vector3d& acc, double dt) {
  Eigen::Vector3d rate = gyro;
  const double norm = acc.norm();
  if (norm > 1e-9) {
    // Gravity's direction in the body frame as the estimate has it, against the measured one:
    // their cross product is the correction (Mahony, Hamel, Pflimlin 2008).
    const Eigen::Vector3d up = q_.conjugate() * Eigen::Vector3d::UnitZ();
    // The firmware's gains act on half the error (its "twoKp" times half-vectors).
    const Eigen::Vector3d half_error = 0.5 * (acc / norm).cross(up);
    integral_ += kTwoKi * half_error * dt;
    rate += integral_ + kTwoKp * half_error;
  }
  integrate(rate, dt);
}

void AttitudeEstimator::update_imu(double t, const Eigen::Vector3d& gyro,
                                   const Eigen::Vector3d& acc_g) {
  if (!started_) {
    started_ = true;
    t_ = t;
    next_complementary_ = t + kComplementaryPeriod;
    last_predict_ = t;
    return;
  }
  const double dt = t - t_;
  t_ = t;
  if (!(dt > 0.0)) return;
  if (estimator_ == Estimator::kKalman) {
    integrate(gyro, dt);
    while (t - last_predict_ >= kPredictPeriod - 1e-12) {
      last_predict_ += kPredictPeriod;
      variance_ += (kGyroNoise * kPredictPeriod) * (kGyroNoise * kPredictPeriod);
    }
    return;
  }
  // The complementary filter runs on the mean gyro of its 4 ms period.
  gyro_sum_ += gyro;
  ++gyro_count_;
  if (t + 1e-12 >= next_complementary_) {
    mahony(gyro_sum_ / gyro_count_, acc_g, kComplementaryPeriod);
    gyro_sum_.setZero();
    gyro_count_ = 0;
    next_complementary_ += kComplementaryPeriod;
  }
}

void AttitudeEstimator::update_pose(double /*t*/, const ExternalPose& pose) {
  if (estimator_ != Estimator::kKalman || !pose.has_attitude) return;
  const double r = kPoseQuatStd * kPoseQuatStd;
  const double gain = variance_ / (variance_ + r);
  variance_ *= 1.0 - gain;
  // The error as a rotation vector in the body frame, scaled by the gain.
  Eigen::Quaterniond error = q_.conjugate() * pose.attitude.normalized();
  if (error.w() < 0.0) error.coeffs() = -error.coeffs();
  const Eigen::AngleAxisd aa(error);
  if (aa.angle() < 1e-15) return;
  q_ = (q_ * Eigen::Quaterniond(Eigen::AngleAxisd(gain * aa.angle(), aa.axis()))).normalized();
}

}  // namespace hoop::firmware
