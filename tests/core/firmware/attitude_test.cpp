// The estimator and the attitude loops against the firmware's figures (sensfusion6.c twoKp
// 0.8; crtp_localization_service.c extQuatStdDev 4.5e-3; pid.c's D on the measurement;
// attitude_pid_controller.c yaw kd 0.35).

#include <gtest/gtest.h>

#include <cmath>

#include "core/firmware/attitude_controller.hpp"
#include "core/firmware/attitude_estimator.hpp"
#include "core/math/euler_zyx.hpp"

namespace hoop::firmware {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180.0;

Quaterniond roll(double rad) {
  return Quaterniond(Eigen::AngleAxisd(rad, Vector3d::UnitX()));
}

// At rest the accelerometer reads gravity: a wrong tilt converges to the truth, within about
// 1 / Kp = 2.5 s (Kp = twoKp / 2 = 0.4).
TEST(AttitudeEstimator, TheComplementaryFilterLevelsOnGravityAtRest) {
  AttitudeEstimator e;
  e.reset();
  const Vector3d at_rest(0.0, std::sin(5 * kDeg), std::cos(5 * kDeg));  // rolled +5°
  for (int i = 0; i <= 2500; ++i) e.update_imu(i * 0.001, Vector3d::Zero(), at_rest);
  const double after_2_5s = math::euler_zyx(e.attitude().toRotationMatrix())[0] / kDeg;
  EXPECT_NEAR(after_2_5s, 5.0 * (1.0 - std::exp(-1.0)), 0.4);
  for (int i = 2501; i <= 15000; ++i) e.update_imu(i * 0.001, Vector3d::Zero(), at_rest);
  EXPECT_NEAR(math::euler_zyx(e.attitude().toRotationMatrix())[0] / kDeg, 5.0, 0.1);
}

// Each pose pulls by K = P / (P + R); with 120 Hz poses the gain settles near
// sqrt(Q / R) ≈ 0.2 per pose (Q = (0.1 rad/s × 10 ms)², R = 4.5e-3²): a 2° error is gone
// within about 20 poses.
TEST(AttitudeEstimator, TheKalmanFilterConvergesOnThePose) {
  AttitudeEstimator e;
  e.reset();
  e.select(Estimator::kKalman);
  const Quaterniond truth = roll(2 * kDeg);
  double t = 0.0;
  e.update_imu(t, Vector3d::Zero(), Vector3d::UnitZ());
  for (int pose = 0; pose < 24; ++pose) {
    for (int i = 0; i < 8; ++i) e.update_imu(t += 0.001, Vector3d::Zero(), Vector3d::UnitZ());
    e.update_pose(t, {Vector3d::Zero(), truth, true});
  }
  EXPECT_LT(e.attitude().angularDistance(truth) / kDeg, 0.2);
  EXPECT_GT(e.attitude().angularDistance(Quaterniond::Identity()) / kDeg, 1.8);
  // A position-only packet carries no attitude.
  AttitudeEstimator p;
  p.select(Estimator::kKalman);
  p.update_pose(0.0, {Vector3d::Zero(), truth, false});
  EXPECT_LT(p.attitude().angularDistance(Quaterniond::Identity()), 1e-12);
}

TEST(AttitudeEstimator, TheComplementaryFilterIgnoresPoses) {
  AttitudeEstimator e;
  e.update_pose(0.0, {Vector3d::Zero(), roll(10 * kDeg), true});
  EXPECT_LT(e.attitude().angularDistance(Quaterniond::Identity()), 1e-12);
}

// pid.c differentiates the measurement: a yaw-rate command on a still vehicle gives the yaw
// loop no kick of kd × rate (0.35 × 90 = 31.5 deg/s, which would put about 3800 units of yaw
// on the mixer).
TEST(AttitudeController, TheYawDTermActsOnTheMeasurementNotTheError) {
  AttitudeController c;
  const firmware::LegacySetpoint hover{0, 0, 0, 40000};
  c.update(hover, Quaterniond::Identity(), Vector3d::Zero());
  const firmware::LegacySetpoint turn{0, 0, -90.0f, 40000};  // wire yaw rate is negated
  const auto m = c.update(turn, Quaterniond::Identity(), Vector3d::Zero());
  const double yaw = (m[0] - m[1] + m[2] - m[3]) / 4.0;
  EXPECT_LT(std::abs(yaw), 500.0) << yaw;
  EXPECT_GT(std::abs(yaw), 0.0) << "the P term still acts on the moved target";
}

// Before 2024.10 the D term differentiated the error: the same command kicks the yaw loop by
// about kd × rate.
TEST(AttitudeController, OlderReleasesDifferentiatedTheError) {
  AttitudeController c({}, false);
  const firmware::LegacySetpoint hover{0, 0, 0, 40000};
  c.update(hover, Quaterniond::Identity(), Vector3d::Zero());
  const auto m = c.update({0, 0, -90.0f, 40000}, Quaterniond::Identity(), Vector3d::Zero());
  const double yaw = (m[0] - m[1] + m[2] - m[3]) / 4.0;
  EXPECT_GT(std::abs(yaw), 3000.0) << yaw;
}

TEST(AttitudeController, ZeroThrustResetsAndGivesNothing) {
  AttitudeController c;
  const auto m = c.update({10, 0, 0, 0}, roll(5 * kDeg), Vector3d(1, 0, 0));
  for (double mi : m) EXPECT_EQ(mi, 0.0);
}

}  // namespace
}  // namespace hoop::firmware
