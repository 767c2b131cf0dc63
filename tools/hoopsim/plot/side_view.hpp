#pragma once
// A recorded trial seen from the side (Fig. 10): the horizontal axis along start -> goal on
// the floor, z up. It draws the same picture into any axes, so that the whole view and the
// zoom on the crossing agree.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/sim/scenario.hpp"
#include "core/sim/trial_recording.hpp"
#include "tools/hoopsim/plot/axes.hpp"

namespace hoop::plot {

// Early plans blue, late ones orange, through purple (f from 0 to 1).
Rgb plan_ramp(double f);

// The position on `path` at time t, between samples; none outside the samples.
std::optional<Eigen::Vector3d> position_at(const std::vector<sim::TimedPoint>& path, double t);

struct SideView {
  SideView(const sim::Scenario& scenario, const sim::TrialRecording& recording);

  const sim::TrialRecording& rec;
  Eigen::Vector3d along;  // unit, horizontal
  double passage_height;
  // Where the quad and the hoop were when the quad crossed the hoop's plane, if it did.
  std::optional<Eigen::Vector3d> quad_at_crossing, hoop_at_crossing;

  double horizontal(const Eigen::Vector3d& p) const { return p.dot(along); }
  std::string horizontal_label() const;
  Rgb plan_colour(std::size_t i) const;
  // Grid, passage height, hoop, plans (later over earlier), quad, crossing and predictions.
  void draw(Canvas& canvas, const Axes& axes) const;

  static constexpr Rgb kInk{0, 0, 0};
  static constexpr Rgb kHoop{150, 150, 150};
  static constexpr Rgb kPassage{110, 110, 110};
  static constexpr double kMarker = 4.5;  // px, prediction markers (plus a 1 px outline)
  static constexpr double kCrossing = 8;  // px, radius of the crossing rings
};

}  // namespace hoop::plot
