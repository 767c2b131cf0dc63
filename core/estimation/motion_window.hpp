#pragma once
// Position and velocity from the last stretch of mocap samples by least squares: the straight
// line (after taking out a known acceleration, gravity for a thrown hoop) through the samples
// of the last `window` seconds, evaluated at the newest. Unlike a low-passed finite difference,
// whose speed noise grows with the frame rate (1 mm at 120 Hz reads about 0.15 m/s), the
// slope's noise falls with the window: 3 mm over 0.25 s (30 frames) is under 0.01 m/s per
// axis. Uneven spacing is fitted as it is. State changes that ask "is it still" or "is it
// rising" ask this, never the raw observer (docs/design.md, "Thresholds under mocap noise").
// Fixed storage: no allocation.

#include <Eigen/Core>
#include <array>

namespace hoop::estimation {

class MotionWindow {
 public:
  static constexpr int kCapacity = 64;

  // Throws std::invalid_argument for a window or gap that is not positive and finite, or
  // fewer than 3 samples asked for.
  MotionWindow(double window, double max_gap, int min_samples,
               const Eigen::Vector3d& acceleration = Eigen::Vector3d::Zero());

  // Start the window again when the motion changes: once `count` samples in a row land more
  // than `residual` (m) from where the fit said they would be (the fit from before the first
  // of them), only those are kept. A shorter run followed by a sample back on that line is
  // dropped from the window (a glitch, not a motion). Off until
  // set. Throws std::invalid_argument for a residual that is not positive and finite, or a
  // count outside 1..min_samples.
  void restart_on_departure(double residual, int count);

  // A sample at t (s). Older or equal ones are ignored; after a gap longer than max_gap the
  // window starts again from this sample.
  void update(double t, const Eigen::Vector3d& p);
  void reset() {
    count_ = 0;
    departures_ = 0;
  }

  // At least min_samples in the window.
  bool valid() const { return count_ >= min_samples_; }
  int samples() const { return count_; }
  double last_time() const;
  // The fit at the newest sample's time (meaningful when valid).
  const Eigen::Vector3d& position() const { return position_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }

 private:
  void fit();

  struct Sample {
    double t = 0.0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
  };
  double window_;
  double max_gap_;
  int min_samples_;
  Eigen::Vector3d acceleration_;
  std::array<Sample, kCapacity> ring_{};
  int head_ = 0;  // index of the newest
  int count_ = 0;
  double restart_residual_ = 0.0;  // 0: never
  int restart_count_ = 0;
  int departures_ = 0;  // samples in a row off the fit
  // The fit when the run of departures began, which each of them is measured against.
  Eigen::Vector3d anchor_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d anchor_velocity_ = Eigen::Vector3d::Zero();
  double anchor_time_ = 0.0;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace hoop::estimation
