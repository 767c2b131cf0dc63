#pragma once
// The Crazyflie's onboard attitude estimate, the one its attitude loop flies on
// (docs/protocols/crazyflie.md "Onboard attitude estimate"):
//   - complementary (estimator 1, the default with no deck and no external pose): Mahony's
//     filter on gyro and accelerometer at 250 Hz with twoKp 0.8 and twoKi 0.002
//     (sensfusion6.c). On a quadrotor the accelerometer reads the thrust direction, not
//     gravity, so under sustained acceleration the estimate is pulled towards "level" and the
//     vehicle flies a different tilt from the one commanded;
//   - Kalman (estimator 2) fed by the streamed external pose: gyro propagation, and each pose's
//     quaternion pulls the estimate with the gain of a scalar Kalman filter whose attitude
//     variance grows by (0.1 rad/s × 10 ms)² per 100 Hz prediction (measNoiseGyro_rollpitch)
//     and whose measurement deviation is 4.5e-3 rad (extQuatStdDev); the pose is as old as its
//     mocap and radio latency, and as noisy as the mocap. Without poses the Kalman estimate
//     is the gyro's integral (the simulated gyro has no bias).
// The full EKF (position, velocity, accelerometer bias) is not modelled: only its attitude
// matters to a legacy attitude setpoint. The IMU's own low-pass filters (gyro 80 Hz,
// accelerometer 30 Hz) are left out: their effect is under 1 cm on a dash.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/firmware/external_pose.hpp"

namespace hoop::firmware {

enum class Estimator : int { kComplementary = 1, kKalman = 2 };

class AttitudeEstimator {
 public:
  static constexpr double kComplementaryPeriod = 1.0 / 250.0;  // s
  static constexpr double kTwoKp = 0.8, kTwoKi = 0.002;
  static constexpr double kGyroNoise = 0.1;       // rad/s, measNoiseGyro_rollpitch
  static constexpr double kPredictPeriod = 0.01;  // s, the Kalman's 100 Hz prediction
  static constexpr double kPoseQuatStd = 4.5e-3;  // rad, extQuatStdDev
  static constexpr double kInitialStd = 0.01;     // rad, the Kalman's initial attitude deviation

  // Boot: level, yaw 0 (the estimate has no heading until a pose gives one).
  void reset();
  void select(Estimator e) { estimator_ = e; }
  Estimator selected() const { return estimator_; }

  // One IMU sample at t (s): gyro in rad/s and accelerometer in g, body frame.
  void update_imu(double t, const Eigen::Vector3d& gyro, const Eigen::Vector3d& acc_g);
  // A streamed pose arriving at t.
  void update_pose(double t, const ExternalPose& pose);

  const Eigen::Quaterniond& attitude() const { return q_; }

 private:
  void integrate(const Eigen::Vector3d& rate, double dt);
  void mahony(const Eigen::Vector3d& gyro, const Eigen::Vector3d& acc_g, double dt);

  Estimator estimator_ = Estimator::kComplementary;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();  // Mahony's integral feedback
  double t_ = 0.0;                                      // last IMU sample
  bool started_ = false;
  double next_complementary_ = 0.0;
  Eigen::Vector3d gyro_sum_ = Eigen::Vector3d::Zero();  // since the last 250 Hz update
  int gyro_count_ = 0;
  double variance_ = kInitialStd * kInitialStd;  // the Kalman's attitude variance, rad²
  double last_predict_ = 0.0;
};

}  // namespace hoop::firmware
