#include "core/flight/reference_generator.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::flight {

using trial::State;

ReferenceGenerator::ReferenceGenerator(const Eigen::Vector3d& hold, double hover_thrust,
                                       double lookahead, double feedforward_lookahead)
    : hold_(hold),
      hover_thrust_(hover_thrust),
      lookahead_(lookahead),
      feedforward_lookahead_(feedforward_lookahead) {}

void ReferenceGenerator::take_off(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  takeoff_from_ = from;
  hold_ = to;
  takeoff_started_ = -1.0;
}

void ReferenceGenerator::land(const Eigen::Vector3d& at, const Eigen::Vector3d& velocity) {
  landing_from_ = at;
  landing_velocity_ = velocity.allFinite() ? velocity : Eigen::Vector3d::Zero();
  const double across_speed = landing_velocity_.head<2>().norm();
  if (across_speed > kLandingBrakesAtMostAcross) {
    landing_velocity_.head<2>() *= kLandingBrakesAtMostAcross / across_speed;
  }
  landing_velocity_[2] =
      std::clamp(landing_velocity_[2], -kLandingBrakesAtMostVertical, kLandingBrakesAtMostVertical);
  landing_started_ = -1.0;
  // The hold is where the braking stops: the landing's column.
  const Eigen::Vector2d across = landing_velocity_.head<2>();
  hold_ = at;
  hold_.head<2>() += across * (across.norm() / (2.0 * kLandingBrakeAcross));
}

ReferenceGenerator::Motion ReferenceGenerator::landing_at(double t) const {
  const double tau = landing_started_ < 0.0 ? 0.0 : std::max(0.0, t - landing_started_);
  Motion m{landing_from_, Eigen::Vector3d::Zero()};
  // Across: a straight stop along the motion.
  const Eigen::Vector2d across = landing_velocity_.head<2>();
  const double speed = across.norm();
  if (speed > 0.0) {
    const Eigen::Vector2d along = across / speed;
    const double a = kLandingBrakeAcross;
    const double braking = std::min(tau, speed / a);
    m.position.head<2>() += along * (speed * braking - 0.5 * a * braking * braking);
    m.velocity.head<2>() = along * (speed - a * braking);
  }
  // Down: the vertical speed brought to kLandingSpeed down, then held.
  const double v0 = landing_velocity_[2];
  const double change = -kLandingSpeed - v0;
  const double accel = change < 0.0 ? -kLandingBrakeVertical : kLandingBrakeVertical;
  const double ramp = std::min(tau, std::abs(change) / kLandingBrakeVertical);
  m.position[2] += v0 * ramp + 0.5 * accel * ramp * ramp - kLandingSpeed * (tau - ramp);
  m.velocity[2] = v0 + accel * ramp;
  return m;
}

void ReferenceGenerator::stamp(State state, double t) {
  if (state == State::kLanding && landing_started_ < 0.0) landing_started_ = t;
  if (state == State::kTakingOff && takeoff_started_ < 0.0) takeoff_started_ = t;
}

control::Reference ReferenceGenerator::at(State state, double t, const slq::Plan& flying,
                                          const Eigen::Vector3d& goal, bool dry) const {
  switch (state) {
    case State::kTracking:
    case State::kCommitted:
    case State::kGoalHover: {
      control::Reference r =
          control::hover_reference(flying.valid ? goal : hold_, 0.0, hover_thrust_);
      if (dry) {
        r = control::hover_reference(hold_, 0.0, hover_thrust_);  // held
      } else if (flying.valid && t <= flying.time(flying.knots())) {
        r = control::reference_at(flying, t + lookahead_);
        const control::Reference ahead = control::reference_at(flying, t + feedforward_lookahead_);
        r.roll = ahead.roll;
        r.pitch = ahead.pitch;
        r.thrust = ahead.thrust;
      }
      // Past the hoop, the fence comes before the height (control::Reference::least_tilt).
      if (state == State::kGoalHover) r.least_tilt = control::Reference::kBrakingTilt;
      return r;
    }
    case State::kTakingOff: {
      const Eigen::Vector3d path = hold_ - takeoff_from_;
      const double length = path.norm();
      const double along = takeoff_started_ < 0.0 ? 0.0 : kTakeoffSpeed * (t - takeoff_started_);
      if (length < 1e-6 || along >= length) {
        return control::hover_reference(hold_, 0.0, hover_thrust_);
      }
      control::Reference r =
          control::hover_reference(takeoff_from_ + path * (along / length), 0.0, hover_thrust_);
      r.velocity = path * (kTakeoffSpeed / length);
      return r;
    }
    case State::kLanding: {
      const Motion m = landing_at(t);
      Eigen::Vector3d p = m.position;
      p[2] = std::max(0.0, p[2]);
      control::Reference r = control::hover_reference(p, 0.0, hover_thrust_);
      r.velocity = m.velocity;
      if (p[2] <= 0.0) r.velocity[2] = 0.0;
      r.least_tilt = control::Reference::kBrakingTilt;  // it brakes what it was doing
      return r;
    }
    default:
      return control::hover_reference(hold_, 0.0, hover_thrust_);
  }
}

}  // namespace hoop::flight
