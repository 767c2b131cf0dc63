#pragma once
// What a trial leaves behind for plotting and diagnosis (the paper's Fig. 10): every plan the
// quad flew with the hoop prediction it was made for, and the true paths of the quad and the
// hoop. Recording allocates, so a trial records only when asked (daemon::TrialOptions::recording);
// the Monte Carlo statistics never do.

#include <Eigen/Core>
#include <vector>

namespace hoop::sim {

struct TimedPoint {
  double t = 0.0;  // s, trial time
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

struct ReplanRecord {
  double t = 0.0;     // when the plan started being flown (s)
  double t_wp = 0.0;  // the crossing time it was made for (s)
  Eigen::Vector3d predicted_hoop = Eigen::Vector3d::Zero();  // the hoop centre predicted at t_wp
  std::vector<TimedPoint> path;                              // the plan's positions, every knot
};

struct TrialRecording {
  std::vector<ReplanRecord> replans;
  // Sampled at every control tick.
  std::vector<TimedPoint> quad;  // true centre of the quad
  std::vector<TimedPoint> hoop;  // true centre of the hoop, once thrown
};

}  // namespace hoop::sim
