// Fig. 10: one trial from the side, every plan it flew and the hoop each plan aimed for, as a
// whole view and a zoom on the crossing (the predictions differ by centimetres there).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tools/hoopsim/plot/figures.hpp"
#include "tools/hoopsim/plot/legend.hpp"
#include "tools/hoopsim/plot/side_view.hpp"
#include "tools/hoopsim/plot/titles.hpp"

namespace hoop::plot {

namespace {

using V = SideView;
constexpr Rect kWholeView{110, kFirstAxesY, 640, 580};

void legend_entries(Legend& legend, const SideView& view) {
  legend.entry(fmt::format("plans 1 to {}", view.rec.replans.size()), [](Canvas& c, Point p) {
    for (int k = -14; k <= 14; ++k) {
      c.line({p.x + k, p.y - 6}, {p.x + k, p.y + 6}, plan_ramp((k + 14) / 28.0));
    }
  });
  legend.note("early -> late");
  legend.entry("predicted hoop", [](Canvas& c, Point p) {
    c.disk(p, V::kMarker + 1, V::kInk);
    c.disk(p, V::kMarker, plan_ramp(0.5));
  });
  legend.note("centre at t_wp");
  legend.entry("quad (true)", [](Canvas& c, Point p) {
    c.line({p.x - 14, p.y}, {p.x + 14, p.y}, V::kInk, 2.5);
  });
  legend.entry("hoop centre (true)", [](Canvas& c, Point p) {
    c.line({p.x - 14, p.y}, {p.x + 14, p.y}, V::kHoop, 2.5);
  });
  if (view.quad_at_crossing) {
    legend.entry("both at crossing", [](Canvas& c, Point p) {
      c.ring({p.x - 7, p.y}, V::kCrossing, 2.5, V::kHoop);
      c.ring({p.x + 9, p.y}, V::kCrossing - 3, 2, V::kInk);
    });
  }
  legend.entry(fmt::format("passage {:.2f} m", view.passage_height), [](Canvas& c, Point p) {
    c.dashed_line({p.x - 16, p.y}, {p.x + 16, p.y}, V::kPassage, 1.5, 12, 8);
  });
}

// The whole view holds the plans, the quad and the hoop up to the crossing: the hoop goes on
// falling afterwards, which would only squash the part that matters (it leaves the frame).
Axes whole_view(const SideView& view, const sim::TrialResult& trial, const Rect& area) {
  Extent ex, ez;
  auto include = [&](const Eigen::Vector3d& p) {
    ex.include(view.horizontal(p));
    ez.include(p.z());
  };
  for (const auto& r : view.rec.replans) {
    for (const auto& k : r.path) include(k.p);
    include(r.predicted_hoop);
  }
  for (const auto& q : view.rec.quad) include(q.p);
  for (const auto& h : view.rec.hoop) {
    if (trial.score.crossed ? h.t <= trial.score.time : h.p.z() >= 0) include(h.p);
  }
  ez.include(view.passage_height);
  return Axes(area, ex.padded(0.05), ez.padded(0.08));
}

// The zoom: square, so that distances read true, around the predictions and where the quad
// crossed, with the hoop at that moment when it is near (a wide miss would empty the zoom).
std::optional<Axes> zoom_view(const SideView& view, const Rect& area) {
  Extent ex, ez;
  auto include = [&](const Eigen::Vector3d& p) {
    ex.include(view.horizontal(p));
    ez.include(p.z());
  };
  for (const auto& r : view.rec.replans) include(r.predicted_hoop);
  if (view.quad_at_crossing) include(*view.quad_at_crossing);
  if (view.quad_at_crossing && view.hoop_at_crossing &&
      (*view.hoop_at_crossing - *view.quad_at_crossing).norm() < 0.3) {
    include(*view.hoop_at_crossing);
  }
  if (ex.empty()) return std::nullopt;
  const double half = std::clamp(0.6 * std::max(ex.hi - ex.lo, ez.hi - ez.lo), 0.15, 0.6);
  const double cx = (ex.lo + ex.hi) / 2, cz = (ez.lo + ez.hi) / 2;
  return Axes(area, {cx - half, cx + half}, {cz - half, cz + half});
}

}  // namespace

Axes replans_axes(const sim::Scenario& sc, const sim::TrialResult& trial,
                  const sim::TrialRecording& rec) {
  return whole_view(SideView(sc, rec), trial, kWholeView);
}

Figure replans_figure(const sim::Scenario& sc, const sim::TrialResult& trial,
                      const sim::TrialRecording& rec) {
  Canvas canvas(1240, 780);
  SideView view(sc, rec);
  if (trial.score.crossed) {
    view.quad_at_crossing = position_at(rec.quad, trial.score.time);
    view.hoop_at_crossing = position_at(rec.hoop, trial.score.time);
  }

  const Axes axes = whole_view(view, trial, kWholeView);
  view.draw(canvas, axes);
  axes.frame(canvas, view.horizontal_label(), "z (m)");

  const Rect zoom_area{axes.area().right() + 130, kFirstAxesY + 36, 300, 300};
  if (const auto zoom = zoom_view(view, zoom_area)) {
    view.draw(canvas, *zoom);
    zoom->frame(canvas, view.horizontal_label(), "z (m)");
    canvas.text(zoom_area.x, kFirstAxesY,
                view.quad_at_crossing ? "near the crossing" : "near the predictions", V::kInk,
                kBodyFont, Align::kLeft, VAlign::kTop);
    // Where the zoom sits in the whole view.
    const Point a = axes.pixel(zoom->x().lo, zoom->y().hi);
    const Point b = axes.pixel(zoom->x().hi, zoom->y().lo);
    canvas.clip(axes.area());
    canvas.stroke_rect(
        {static_cast<int>(a.x), static_cast<int>(a.y), std::max(static_cast<int>(b.x - a.x), 2),
         std::max(static_cast<int>(b.y - a.y), 2)},
        V::kPassage, 1);
    canvas.unclip();
  }

  const std::string error = trial.score.crossed
                                ? fmt::format("crossing error {:.1f} cm", 100 * trial.score.error)
                                : std::string(sim::to_string(trial.score.reason));
  title(canvas, axes.area().x, fmt::format("Fig. 10  replans of trial {} (", trial.index), sc.name,
        ")");
  subtitle(canvas, axes.area().x,
           fmt::format("{}, {}; {} plans flown", outcome_label(trial.score.outcome), error,
                       rec.replans.size()));

  Legend legend(canvas, zoom_area.x - 60, zoom_area.bottom() + 80);
  legend_entries(legend, view);
  return canvas.finish();
}

}  // namespace hoop::plot
