// Fig. 9: where each crossed trial passed through the hoop's plane.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tools/hoopsim/plot/figures.hpp"
#include "tools/hoopsim/plot/legend.hpp"
#include "tools/hoopsim/plot/titles.hpp"

namespace hoop::plot {

namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kHoop{70, 70, 70};
constexpr Rgb kCleanLimit{130, 130, 130};
constexpr double kMarkerRadius = 3.5;  // px
constexpr double kMarkerAlpha = 0.6;   // overlapping markers show where crossings crowd

// The rare outcomes are drawn last so that the crowd of clean passes does not hide them.
constexpr sim::Outcome kDrawOrder[] = {sim::Outcome::kClean, sim::Outcome::kMiss,
                                       sim::Outcome::kClippedMiss, sim::Outcome::kClippedThrough};
constexpr sim::Outcome kLegendOrder[] = {sim::Outcome::kClean, sim::Outcome::kClippedThrough,
                                         sim::Outcome::kClippedMiss, sim::Outcome::kMiss};

}  // namespace

Rgb outcome_colour(sim::Outcome o) {
  switch (o) {
    case sim::Outcome::kClean:
      return {44, 160, 44};
    case sim::Outcome::kClippedThrough:
      return {255, 127, 14};
    case sim::Outcome::kClippedMiss:
      return {214, 39, 40};
    case sim::Outcome::kMiss:
      return {31, 119, 180};
  }
  return kInk;
}

std::string outcome_label(sim::Outcome o) {
  std::string s = sim::to_string(o);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

Axes crossings_axes(const sim::Scenario& sc, const std::vector<sim::TrialResult>& trials) {
  // Square, centred on the hoop, showing the whole ring and the crossings near it; a miss far
  // outside would shrink the hoop to a dot, so the view stops at 2.5 hoop radii.
  const double radius_cm = 100 * sc.hoop.radius;
  double reach = 1.2 * (radius_cm + 100 * sc.hoop.tube_radius);
  for (const auto& t : trials) {
    if (!t.score.crossed) continue;
    reach = std::max(reach,
                     1.05 * 100 * std::max(std::abs(t.score.point[0]), std::abs(t.score.point[1])));
  }
  reach = std::min(reach, 2.5 * radius_cm);
  const Rect area{130, kFirstAxesY, 640, 640};
  Range x{-reach, reach}, y{-reach, reach};
  equal_aspect(area, x, y);
  return Axes(area, x, y);
}

Figure crossings_figure(const sim::Scenario& sc, const std::vector<sim::TrialResult>& trials,
                        const tools::RunStatistics& stats) {
  Canvas canvas(1160, 810);
  const double radius_cm = 100 * sc.hoop.radius, tube_cm = 100 * sc.hoop.tube_radius;
  // The quad's centre must stay this far inside the ring's centre line not to touch the tube
  // (the scorer's contact distance is tube radius + quad radius).
  const double clean_cm = radius_cm - tube_cm - 100 * sc.quad.radius;

  const Axes axes = crossings_axes(sc, trials);
  const Rect& area = axes.area();
  const Range& x = axes.x();
  const Range& y = axes.y();
  const double px_per_cm = axes.x_scale();

  axes.grid(canvas);
  canvas.clip(area);
  const Point centre = axes.pixel(0, 0);
  canvas.ring(centre, radius_cm * px_per_cm, std::max(2 * tube_cm * px_per_cm, 2.0), kHoop);
  if (clean_cm > 0) {
    canvas.dashed_ring(centre, clean_cm * px_per_cm, 1.5, kCleanLimit, 10, 7);
  }
  int outside = 0, never = 0;
  for (const sim::Outcome o : kDrawOrder) {
    for (const auto& t : trials) {
      if (t.score.outcome != o) continue;
      if (!t.score.crossed) {
        ++never;
        continue;
      }
      const double ux = 100 * t.score.point[0], uy = 100 * t.score.point[1];
      if (std::abs(ux) > x.hi || std::abs(uy) > y.hi) ++outside;
      canvas.disk(axes.pixel(ux, uy), kMarkerRadius, outcome_colour(o), kMarkerAlpha);
    }
  }
  canvas.unclip();
  axes.frame(canvas, "across (cm)", "up (cm)");

  title(canvas, area.x, "Fig. 9  crossings of ", sc.name,
        fmt::format(": {} trials, {:.1f} % clean", stats.count, 100 * stats.clean_rate));
  subtitle(canvas, area.x,
           fmt::format("mean crossing error {:.1f} cm (std {:.1f}, p95 {:.1f}) over {} crossings",
                       stats.error_mean_cm, stats.error_std_cm, stats.error_p95_cm, stats.crossed));

  Legend legend(canvas, area.right() + 30, area.y);
  legend.heading("outcome (trials)");
  for (const sim::Outcome o : kLegendOrder) {
    legend.entry(
        fmt::format("{} ({})", outcome_label(o), stats.outcomes[static_cast<std::size_t>(o)]),
        [&](Canvas& c, Point p) { c.disk(p, kMarkerRadius + 1, outcome_colour(o)); });
  }
  if (never > 0) {
    legend.note(fmt::format("{} never crossed,", never));
    legend.note("not shown");
  }
  if (outside > 0) legend.note(fmt::format("{} beyond the frame", outside));
  legend.space(16);
  legend.entry(fmt::format("hoop, r {:.0f} cm", radius_cm), [&](Canvas& c, Point p) {
    c.line({p.x - 14, p.y}, {p.x + 14, p.y}, kHoop, 5);
  });
  if (clean_cm > 0) {
    legend.entry("clean only inside", [&](Canvas& c, Point p) {
      c.dashed_line({p.x - 14, p.y}, {p.x + 14, p.y}, kCleanLimit, 1.5, 10, 7);
    });
    legend.note(fmt::format("r {:.1f} cm: ring", clean_cm));
    legend.note("- tube - quad");
  }
  return canvas.finish();
}

}  // namespace hoop::plot
