#pragma once
// The Crazyflie's onboard firmware as one model: the commander and supervisor
// (commander.hpp), the attitude estimate (attitude_estimator.hpp), the PID attitude loops and
// mixer (attitude_controller.hpp) and the power path of its release (power_distribution.hpp),
// run on the stabilizer's 1 kHz tick. The simulated vehicle (core/sim/crazyflie_plant) steps it
// with its IMU and battery; the packet emulator (io/emulation) feeds it setpoints, poses and
// parameters. One instance per vehicle, one thread, no allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "core/firmware/attitude_controller.hpp"
#include "core/firmware/attitude_estimator.hpp"
#include "core/firmware/commander.hpp"
#include "core/firmware/external_pose.hpp"
#include "core/firmware/power_distribution.hpp"
#include "core/firmware/release.hpp"

namespace hoop::firmware {

struct FirmwareSettings {
  Release release = kModelledRelease;
  bool requires_arming = false;  // brushless platforms; brushed ones arm themselves
  PidGains gains;
};

class CrazyflieFirmware {
 public:
  static constexpr double kTick = 0.001;     // s: the stabilizer loop
  static constexpr int kControlDivider = 2;  // attitude loops at 500 Hz

  explicit CrazyflieFirmware(const FirmwareSettings& settings = {});
  // A reboot: commander, estimator, controller and filters back to power-on. The estimator
  // choice is a parameter and survives only if persisted; here it goes back to the default.
  void reboot();

  Commander& commander() { return commander_; }
  const Commander& commander() const { return commander_; }
  const Release& release() const { return settings_.release; }
  PowerPath power_path() const { return power_.path(); }

  // The parameter stabilizer.estimator: 0 automatic (complementary, with no positioning deck),
  // 1 complementary, 2 Kalman; other values are refused (false), as the firmware keeps its
  // estimator for an unknown type.
  bool select_estimator(int type);
  Estimator estimator() const { return estimator_.selected(); }
  void receive_pose(const ExternalPose& pose, double t);

  // One stabilizer tick at t: the gyro (rad/s) and accelerometer (g) in the body frame and
  // the battery voltage as measured. Returns each motor's duty in [0, 65535].
  const std::array<double, 4>& tick(double t, const Eigen::Vector3d& gyro,
                                    const Eigen::Vector3d& acc_g, double battery_v);

  const std::array<double, 4>& duty() const { return duty_; }
  const Eigen::Quaterniond& attitude_estimate() const { return estimator_.attitude(); }
  double battery_voltage() const { return battery_v_; }  // the last measured

 private:
  FirmwareSettings settings_;
  Commander commander_;
  AttitudeEstimator estimator_;
  AttitudeController controller_;
  PowerDistribution power_;
  long ticks_ = 0;
  std::array<double, 4> mixer_{};
  std::array<double, 4> duty_{};
  double battery_v_ = PowerDistribution::kBootVoltage;
};

}  // namespace hoop::firmware
