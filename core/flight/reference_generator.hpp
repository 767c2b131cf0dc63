#pragma once
// The reference the position loop tracks, by trial state: the plan in a trial's flight (its
// position and velocity at t + tracking.lookahead, its attitude and thrust feed-forward at
// t + tracking.feedforward_lookahead), a climb to the start along a line at kTakeoffSpeed, a
// landing that brakes the quad's motion and descends at kLandingSpeed, and a still hover at
// the hold point otherwise (docs/design.md "The controller"). It keeps the profiles' start points
// and times; the pipeline says when a profile begins. Allocation-free; never throws.

#include <Eigen/Core>

#include "core/control/position_controller.hpp"
#include "core/slq/plan.hpp"
#include "core/trial/state_machine.hpp"

namespace hoop::flight {

class ReferenceGenerator {
 public:
  // A take-off climbs to the start along a reference at this speed rather than stepping to
  // it: a step saturated the thrust (60000 for 0.4 s, 3.7 m/s up at 0.6 m), and a fault in
  // that climb left the vehicle metres above its hover (docs/failsafes.md).
  static constexpr double kTakeoffSpeed = 0.6;  // m/s
  static constexpr double kLandingSpeed = 0.4;  // m/s down
  // m/s²: a landing begun while the quad moves (2 m/s past the hoop in GoalHover, 0.6 m/s up
  // in a take-off's climb) starts from the quad's position and velocity and brakes them: the
  // motion across at kLandingBrakeAcross (about 22° of tilt; 0.5 m to stop from 2 m/s, inside
  // the 0.77 m the quad overshot a reference that stepped to still), the vertical at
  // kLandingBrakeVertical (thrust within 20 % of hover). A stepped reference was chased: 77 cm
  // behind after a crossing, and a take-off's landing touched down at up to 0.6 m/s.
  static constexpr double kLandingBrakeAcross = 4.0;
  static constexpr double kLandingBrakeVertical = 2.0;
  // The motion a landing brakes is bounded: across to 3 m/s (a stop within 1.1 m; a plan's
  // dash is under 3 m/s at the crossing), in height to 1 m/s either way (25 cm of coasting up,
  // and a descent faster than that is the blind descent's to brake, not a landing's).
  static constexpr double kLandingBrakesAtMostAcross = 3.0;    // m/s
  static constexpr double kLandingBrakesAtMostVertical = 1.0;  // m/s

  // `hold`: the first hold point (the start); `hover_thrust` (N) is every hover's feed-forward.
  ReferenceGenerator(const Eigen::Vector3d& hold, double hover_thrust, double lookahead,
                     double feedforward_lookahead);

  const Eigen::Vector3d& hold_point() const { return hold_; }
  void hold(const Eigen::Vector3d& point) { hold_ = point; }
  // A take-off from `from` up to the hold point `to`; its climb is timed from the next stamp.
  void take_off(const Eigen::Vector3d& from, const Eigen::Vector3d& to);
  // A landing from `at` moving at `velocity`: the horizontal motion braked to a stop, which
  // it then holds, the vertical brought to kLandingSpeed down; timed from the next stamp.
  void land(const Eigen::Vector3d& at, const Eigen::Vector3d& velocity);
  // The tick's time, in `state`: a take-off's or a landing's profile begins at the first tick
  // of its state.
  void stamp(trial::State state, double t);

  double takeoff_started() const { return takeoff_started_; }
  const Eigen::Vector3d& takeoff_from() const { return takeoff_from_; }
  // s the take-off's climb takes at kTakeoffSpeed.
  double takeoff_duration() const { return (hold_ - takeoff_from_).norm() / kTakeoffSpeed; }
  // m: where the landing's reference is at t (below 0: the profile is past the floor).
  double landing_height(double t) const { return landing_at(t).position[2]; }

  // The reference at t in `state`. `flying` is the plan in flight (invalid: none); past its
  // end a trial holds `goal`. `dry`: a dry-run trial, which holds the hover throughout.
  control::Reference at(trial::State state, double t, const slq::Plan& flying,
                        const Eigen::Vector3d& goal, bool dry) const;

 private:
  Eigen::Vector3d hold_;
  double hover_thrust_;
  double lookahead_, feedforward_lookahead_;
  Eigen::Vector3d takeoff_from_ = Eigen::Vector3d::Zero();
  double takeoff_started_ = -1.0;
  struct Motion {
    Eigen::Vector3d position, velocity;
  };
  // The landing's profile at t, unclamped.
  Motion landing_at(double t) const;

  Eigen::Vector3d landing_from_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d landing_velocity_ = Eigen::Vector3d::Zero();
  double landing_started_ = -1.0;
};

}  // namespace hoop::flight
