#pragma once
// A pose the ground station streams to the vehicle (CRTP localization port, external pose:
// position and quaternion; docs/protocols/crtp.md). The onboard Kalman filter fuses it; the
// complementary filter ignores it. World frame Z-up, as the mocap gives it.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hoop::firmware {

// Hz: the slowest pose stream hoopd sends (transports.pose_rate_hz), declared once for the
// config's check and the daemon's stream. A dash changes the attitude by tens of degrees in
// a few tenths of a second; the design keeps at least five poses in each tenth.
inline constexpr double kMinPoseRateHz = 50.0;

struct ExternalPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  bool has_attitude = true;  // false: an external position only (no quaternion)
};

}  // namespace hoop::firmware
