#include "core/scoring/mocap_trial_scorer.hpp"

#include <algorithm>

namespace hoop::scoring {

MocapTrialScorer::MocapTrialScorer(double hoop_radius, double tube_radius, double quad_radius,
                                   double gravity)
    : scorer_(hoop_radius, tube_radius, quad_radius), gravity_(gravity) {}

void MocapTrialScorer::hoop(double t, const Eigen::Vector3d& position,
                            const Eigen::Vector3d& normal) {
  if (has_hoop_ && t > hoop_t_) {
    hoop_v_ = (position - hoop_p_) / (t - hoop_t_);
    has_velocity_ = true;
  }
  has_hoop_ = true;
  hoop_t_ = t;
  hoop_p_ = position;
  hoop_n_ = normal;
}

void MocapTrialScorer::quad(double t, const Eigen::Vector3d& position) {
  if (!has_hoop_) return;
  const double age = t - hoop_t_;
  if (age < 0.0) return;
  last_age_ = age;
  Eigen::Vector3d centre = hoop_p_;
  if (has_velocity_) {
    centre += hoop_v_ * age;
    centre.z() -= 0.5 * gravity_ * age * age;
  }
  const bool before = scorer_.crossed();
  scorer_.update(t, position, centre, hoop_n_);
  if (!before && scorer_.crossed()) {
    crossed_ = true;
    crossing_age_ = age;
    stale_crossing_ = age > kHoopTrust;
  }
}

TrialScore MocapTrialScorer::score() const {
  TrialScore s;
  s.score = scorer_.score();
  if (crossed_) {
    s.hoop_age = crossing_age_;
    s.scored = !stale_crossing_;
  } else {
    // The quad never reached the plane the hoop was seen in: a miss only if the hoop was seen
    // at all, and recently enough at the end that the plane is measured, not extrapolated.
    s.hoop_age = last_age_;
    s.scored = has_hoop_ && last_age_ <= kHoopTrust;
  }
  return s;
}

}  // namespace hoop::scoring
