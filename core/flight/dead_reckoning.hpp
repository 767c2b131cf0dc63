#pragma once
// What the quad is doing while its mocap is silent: its position, velocity and attitude carried
// on from the last sample by the commands the loop went on sending. The blind descent
// (blind_descent.hpp) brakes the velocity it starts with; after 0.25 s without frames, neither
// the last sample nor the loop's coasting guess (the reference plus the last error, which
// assumes the quad followed) is that velocity. A cut just after a crossing (the fault suite's
// Committed_ForGood) had the quad braking at 40° of pitch from 4 m/s: the coasting guess said
// 2.1 m/s, the last sample said a 38° forward tilt, the brake held 1.2 s for a 3.65 m/s quad
// and it touched down at 2.06 m/s backwards and down. The height matters as much: a cut in a
// take-off's climb at 0.9 m/s left the quad 0.2 m above its last sample when the descent
// began, and the motors, timed from that sample's height, stopped 0.17 m above the floor.
//
// The model is the vehicle's, as the flight software knows it: the thrust commanded along the
// thrust axis as a share of the thrust it hovers on, the config's drag over its nominal mass,
// and roll and pitch following their
// commands through the onboard attitude loop, fitted to the simulated firmware as
// η̈ = 250 (η_cmd − η) − 40 η̇ (docs/performance.md, "The shipped config": the step answered
// in about 0.16 s, 0.7° rms). Allocation-free.

#include <Eigen/Core>

#include "core/control/attitude_command.hpp"
#include "core/model/quad_model.hpp"

namespace hoop::flight {

class DeadReckoning {
 public:
  // The attitude loop's fit: stiffness (1/s²) and damping (1/s).
  static constexpr double kStiffness = 250.0;
  static constexpr double kDamping = 40.0;
  // Integration step: the fit's fast pole is at about 32 /s.
  static constexpr double kStep = 0.002;  // s
  // The most one advance() counts: a gap longer than this is past any use of the estimate (the
  // blind descent starts after the mocap's stale limit, 0.25 s by default).
  static constexpr double kLongestStep = 1.0;  // s

  // Throws std::invalid_argument unless mass > 0, gravity > 0 and drag ≥ 0, all finite.
  DeadReckoning(double mass, double gravity, const Eigen::Vector3d& drag);

  // A fresh sample: the estimate starts again from it. A sample with a non-finite position,
  // velocity, attitude or rate is ignored.
  void reset(const model::State& x);
  // `dt` seconds flown under `command`, whose thrust is in the same newtons as `hover`, the
  // thrust that holds this vehicle up (the loop's, before the learned thrust scale: nominal
  // hover plus the altitude integral, which holds the mass and battery error). A dt or hover
  // that is not positive and finite, or a command that is not finite, is ignored; a dt over
  // kLongestStep counts as kLongestStep.
  void advance(const control::AttitudeCommand& command, double dt, double hover);

  const Eigen::Vector3d& position() const { return position_; }  // m, world
  const Eigen::Vector3d& velocity() const { return velocity_; }  // m/s, world
  const Eigen::Vector3d& euler() const { return euler_; }        // rad, ZYX roll, pitch, yaw

 private:
  double mass_, gravity_;
  Eigen::Vector3d drag_;  // N per m/s, per world axis
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d tilt_rate_ = Eigen::Vector2d::Zero();  // roll and pitch rates, rad/s
};

}  // namespace hoop::flight
