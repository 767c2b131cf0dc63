#pragma once
// A real trial scored from what mocap saw (the daemon's score; the simulated world's own truth
// is CrossingScorer fed at 1 kHz). Mocap frames come at 100-240 Hz and either body may be
// missing from a frame, most often the hoop, high up, just where the crossing is. A thrown hoop
// is a projectile, so between its own frames it is carried on one from its last two valid
// poses; a crossing measured against a hoop pose older than kHoopTrust is reported as
// unscored, with the age, instead of being trusted (before, a hoop missing at the crossing
// gave "miss, 0 cm" while the world said clean). The same holds for a quad that never met the
// plane: that is a miss only if the hoop was still tracked at the trial's end; a hoop lost
// before it falls on the projectile, and "did not cross" a plane extrapolated for seconds is
// no more a measurement than a crossing is.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/scoring/crossing_scorer.hpp"

namespace hoop::scoring {

struct TrialScore {
  Score score;
  bool scored = true;     // false: the hoop was not tracked when the quad met its plane, or
                          // (no crossing) at the trial's last quad frame
  double hoop_age = 0.0;  // s: the age of the hoop pose the verdict was measured against
};

class MocapTrialScorer {
 public:
  // s: a crossing measured against an older hoop pose is not trusted (12 frames at 120 Hz;
  // a projectile from two poses 0.5 mm noisy drifts about a centimetre in that time)
  static constexpr double kHoopTrust = 0.1;

  MocapTrialScorer(double hoop_radius, double tube_radius, double quad_radius, double gravity);

  // A frame's bodies at capture time t; either may be missing.
  void quad(double t, const Eigen::Vector3d& position);
  void hoop(double t, const Eigen::Vector3d& position, const Eigen::Vector3d& normal);

  TrialScore score() const;

 private:
  CrossingScorer scorer_;
  double gravity_;
  bool has_hoop_ = false, has_velocity_ = false;
  double hoop_t_ = 0.0;
  Eigen::Vector3d hoop_p_ = Eigen::Vector3d::Zero(), hoop_v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hoop_n_ = Eigen::Vector3d::UnitX();
  bool crossed_ = false;
  double crossing_age_ = 0.0;
  bool stale_crossing_ = false;
  double last_age_ = 0.0;  // s: the hoop pose's age at the last quad frame
};

}  // namespace hoop::scoring
