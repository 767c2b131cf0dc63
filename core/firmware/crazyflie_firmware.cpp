// The onboard firmware's 1 kHz loop (core/firmware/crazyflie_firmware.hpp).

#include "core/firmware/crazyflie_firmware.hpp"

namespace hoop::firmware {

CrazyflieFirmware::CrazyflieFirmware(const FirmwareSettings& settings)
    : settings_(settings),
      commander_(settings.requires_arming, has_supervisor_lock(settings.release)),
      controller_(settings.gains, differentiates_measurement(settings.release)),
      power_(power_path_of(settings.release), caps_after_compensation(settings.release)) {}

void CrazyflieFirmware::reboot() {
  commander_.reset();
  estimator_ = AttitudeEstimator();
  controller_ = AttitudeController(settings_.gains, differentiates_measurement(settings_.release));
  power_.reset();
  ticks_ = 0;
  mixer_.fill(0.0);
  duty_.fill(0.0);
}

bool CrazyflieFirmware::select_estimator(int type) {
  // 0 is the firmware's automatic choice: the complementary filter with no positioning deck.
  if (type == 0) type = static_cast<int>(Estimator::kComplementary);
  if (type != static_cast<int>(Estimator::kComplementary) &&
      type != static_cast<int>(Estimator::kKalman)) {
    return false;
  }
  estimator_.select(static_cast<Estimator>(type));
  return true;
}

void CrazyflieFirmware::receive_pose(const ExternalPose& pose, double t) {
  estimator_.update_pose(t, pose);
}

const std::array<double, 4>& CrazyflieFirmware::tick(double t, const Eigen::Vector3d& gyro,
                                                     const Eigen::Vector3d& acc_g,
                                                     double battery_v) {
  battery_v_ = battery_v;
  commander_.sense(acc_g[0], acc_g[1], acc_g[2]);
  commander_.advance(t);
  estimator_.update_imu(t, gyro, acc_g);
  if (ticks_++ % kControlDivider == 0) {
    mixer_ = controller_.update(commander_.in_effect(t), estimator_.attitude(), gyro);
  }
  // A vehicle whose commander cuts the motors gets zero at once, not at the next 500 Hz update.
  if (commander_.in_effect(t).thrust == 0) mixer_.fill(0.0);
  duty_ = power_.duty(mixer_, battery_v);
  return duty_;
}

}  // namespace hoop::firmware
