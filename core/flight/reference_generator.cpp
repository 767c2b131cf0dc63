#include "core/flight/reference_generator.hpp"

#include <algorithm>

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

void ReferenceGenerator::land(const Eigen::Vector3d& at) {
  landing_from_ = at[2];
  hold_ = at;
  landing_started_ = -1.0;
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
    case State::kGoalHover:
      if (dry) return control::hover_reference(hold_, 0.0, hover_thrust_);  // held
      if (flying.valid && t <= flying.time(flying.knots())) {
        control::Reference r = control::reference_at(flying, t + lookahead_);
        const control::Reference ahead = control::reference_at(flying, t + feedforward_lookahead_);
        r.roll = ahead.roll;
        r.pitch = ahead.pitch;
        r.thrust = ahead.thrust;
        return r;
      }
      return control::hover_reference(flying.valid ? goal : hold_, 0.0, hover_thrust_);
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
      Eigen::Vector3d p = hold_;
      p[2] = std::max(0.0, landing_height(t));
      control::Reference r = control::hover_reference(p, 0.0, hover_thrust_);
      r.velocity[2] = p[2] > 0.0 ? -kLandingSpeed : 0.0;
      return r;
    }
    default:
      return control::hover_reference(hold_, 0.0, hover_thrust_);
  }
}

}  // namespace hoop::flight
