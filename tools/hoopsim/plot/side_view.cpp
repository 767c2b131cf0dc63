#include "tools/hoopsim/plot/side_view.hpp"

#include <algorithm>
#include <cmath>

namespace hoop::plot {

Rgb plan_ramp(double f) {
  // Distinct from the black and grey true paths, and readable on white at either end.
  constexpr Rgb stops[] = {{40, 90, 210}, {160, 60, 170}, {240, 130, 20}};
  f = std::clamp(f, 0.0, 1.0) * 2;
  const int i = std::min(static_cast<int>(f), 1);
  const double w = f - i;
  auto mix = [w](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + w * (b - a)));
  };
  const Rgb a = stops[i], b = stops[i + 1];
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

std::optional<Eigen::Vector3d> position_at(const std::vector<sim::TimedPoint>& path, double t) {
  if (path.empty() || t < path.front().t || t > path.back().t) return std::nullopt;
  const auto after = std::lower_bound(path.begin(), path.end(), t,
                                      [](const sim::TimedPoint& p, double v) { return p.t < v; });
  if (after == path.begin()) return after->p;
  const auto before = after - 1;
  const double dt = after->t - before->t;
  const double f = dt > 0 ? (t - before->t) / dt : 0.0;
  return Eigen::Vector3d(before->p + f * (after->p - before->p));
}

SideView::SideView(const sim::Scenario& sc, const sim::TrialRecording& recording)
    : rec(recording), along(Eigen::Vector3d::UnitX()), passage_height(sc.task.passage_height) {
  Eigen::Vector3d d = sc.quad.goal - sc.quad.start;
  d.z() = 0;
  if (d.norm() > 1e-9) along = d.normalized();
}

std::string SideView::horizontal_label() const {
  if ((along - Eigen::Vector3d::UnitX()).norm() < 1e-9) return "x (m)";
  if ((along - Eigen::Vector3d::UnitY()).norm() < 1e-9) return "y (m)";
  return "along start -> goal (m)";
}

Rgb SideView::plan_colour(std::size_t i) const {
  const std::size_t n = rec.replans.size();
  return plan_ramp(n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 1.0);
}

void SideView::draw(Canvas& canvas, const Axes& axes) const {
  auto pixel = [&](const Eigen::Vector3d& p) { return axes.pixel(horizontal(p), p.z()); };
  auto path = [&](const std::vector<sim::TimedPoint>& points, Rgb c, double width) {
    std::vector<Point> px;
    px.reserve(points.size());
    for (const auto& k : points) px.push_back(pixel(k.p));
    canvas.polyline(px, c, width);
  };
  axes.grid(canvas);
  canvas.clip(axes.area());
  const Rect& a = axes.area();
  const double y = axes.pixel(0, passage_height).y;
  canvas.dashed_line({static_cast<double>(a.x), y}, {a.right() - 1.0, y}, kPassage, 1.5, 12, 8);
  path(rec.hoop, kHoop, 2.5);
  for (std::size_t i = 0; i < rec.replans.size(); ++i) {
    path(rec.replans[i].path, plan_colour(i), 1.5);
  }
  path(rec.quad, kInk, 2.5);
  if (hoop_at_crossing) canvas.ring(pixel(*hoop_at_crossing), kCrossing, 2.5, kHoop);
  if (quad_at_crossing) canvas.ring(pixel(*quad_at_crossing), kCrossing - 3, 2, kInk);
  for (std::size_t i = 0; i < rec.replans.size(); ++i) {
    const Point p = pixel(rec.replans[i].predicted_hoop);
    canvas.disk(p, kMarker + 1, kInk);
    canvas.disk(p, kMarker, plan_colour(i));
  }
  canvas.unclip();
}

}  // namespace hoop::plot
