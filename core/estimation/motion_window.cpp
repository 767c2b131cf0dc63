#include "core/estimation/motion_window.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::estimation {

MotionWindow::MotionWindow(double window, double max_gap, int min_samples,
                           const Eigen::Vector3d& acceleration)
    : window_(window), max_gap_(max_gap), min_samples_(min_samples), acceleration_(acceleration) {
  HOOP_CHECK(std::isfinite(window) && window > 0.0, "window = " << window);
  HOOP_CHECK(std::isfinite(max_gap) && max_gap > 0.0, "max_gap = " << max_gap);
  HOOP_CHECK(min_samples >= 3 && min_samples <= kCapacity, "min_samples = " << min_samples);
  HOOP_CHECK(acceleration.allFinite(), "acceleration = " << acceleration.transpose());
}

void MotionWindow::restart_on_departure(double residual, int count) {
  HOOP_CHECK(std::isfinite(residual) && residual > 0.0, "residual = " << residual << " m");
  HOOP_CHECK(count >= 1 && count <= min_samples_,
             "count = " << count << " (min_samples = " << min_samples_ << ")");
  restart_residual_ = residual;
  restart_count_ = count;
}

double MotionWindow::last_time() const {
  return count_ > 0 ? ring_[head_].t : 0.0;
}

void MotionWindow::update(double t, const Eigen::Vector3d& p) {
  if (!std::isfinite(t) || !p.allFinite()) return;
  if (count_ > 0) {
    const double dt = t - ring_[head_].t;
    if (dt <= 0.0) return;
    if (dt > max_gap_) {
      count_ = 0;
      departures_ = 0;
    }
    if (restart_residual_ > 0.0 && valid()) {
      // Each against the fit from before the run of departures began: refitted through a
      // glitch, the line leans towards it and the next good sample seems to leave it too.
      if (departures_ == 0) {
        anchor_position_ = position_;
        anchor_velocity_ = velocity_;
        anchor_time_ = ring_[head_].t;
      }
      const double since = t - anchor_time_;
      const Eigen::Vector3d expected =
          anchor_position_ + anchor_velocity_ * since + 0.5 * since * since * acceleration_;
      const bool departs = (p - expected).norm() > restart_residual_;
      if (!departs && departures_ > 0) {
        // A run shorter than `count` that came back to the line: a glitch the caller's gate
        // let through, not a change of motion. It leaves the fit, which would lean towards it.
        head_ = (head_ - departures_ + kCapacity) % kCapacity;
        count_ -= departures_;
      }
      departures_ = departs ? departures_ + 1 : 0;
    }
  }
  head_ = (head_ + 1) % kCapacity;
  ring_[head_] = {t, p};
  if (count_ < kCapacity) ++count_;
  if (restart_count_ > 0 && departures_ >= restart_count_) {
    count_ = restart_count_;
    departures_ = 0;
  }
  // Keep what is inside the window, but never fewer than the fit needs.
  while (count_ > min_samples_) {
    const int oldest = (head_ - count_ + 1 + kCapacity) % kCapacity;
    if (t - ring_[oldest].t <= window_) break;
    --count_;
  }
  if (valid()) fit();
}

void MotionWindow::fit() {
  // Times relative to the newest sample keep the sums well conditioned.
  const double t0 = ring_[head_].t;
  double su = 0.0, suu = 0.0;
  Eigen::Vector3d sy = Eigen::Vector3d::Zero(), suy = Eigen::Vector3d::Zero();
  for (int k = 0; k < count_; ++k) {
    const Sample& s = ring_[(head_ - k + kCapacity) % kCapacity];
    const double u = s.t - t0;
    const Eigen::Vector3d y = s.p - 0.5 * u * u * acceleration_;
    su += u;
    suu += u * u;
    sy += y;
    suy += u * y;
  }
  const double n = count_;
  const double denominator = n * suu - su * su;
  if (!(denominator > 0.0)) return;  // all at one time: cannot happen, times are increasing
  velocity_ = (n * suy - su * sy) / denominator;
  position_ = (sy - velocity_ * su) / n;
}

}  // namespace hoop::estimation
