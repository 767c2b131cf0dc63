// The sweep's figure: the clean rate and the mean crossing error against the swept value,
// one above the other on the same horizontal axis.

#include <fmt/format.h>

#include <vector>

#include "tools/hoopsim/plot/figures.hpp"
#include "tools/hoopsim/plot/titles.hpp"

namespace hoop::plot {

namespace {

constexpr Rgb kClean{44, 160, 44};
constexpr Rgb kError{31, 119, 180};
constexpr double kMarker = 4.5;  // px
constexpr int kLeft = 110, kWidth = 720, kHeight = 300, kGap = 90;

Range swept(const tools::SweepSpec& spec) {
  Extent x;
  x.include(spec.from);
  x.include(spec.to);
  return x.padded(0.05);
}

// Points joined in order; a row without a value (no crossing: no error) breaks the line.
void series(Canvas& canvas, const Axes& axes, const std::vector<tools::SweepRow>& rows, Rgb c,
            bool errors) {
  canvas.clip(axes.area());
  std::vector<Point> run;
  auto flush = [&] {
    if (run.size() > 1) canvas.polyline(run, c, 2.0);
    run.clear();
  };
  for (const auto& r : rows) {
    if (errors && r.stats.crossed == 0) {
      flush();
      continue;
    }
    const double y = errors ? r.stats.error_mean_cm : 100 * r.stats.clean_rate;
    run.push_back(axes.pixel(r.value, y));
    canvas.disk(run.back(), kMarker, c);
  }
  flush();
  canvas.unclip();
}

}  // namespace

std::array<Axes, 2> sweep_axes(const tools::SweepSpec& spec,
                               const std::vector<tools::SweepRow>& rows) {
  Extent error;
  error.include(0.0);
  for (const auto& r : rows) {
    if (r.stats.crossed > 0) error.include(r.stats.error_mean_cm);
  }
  Range e = error.padded(0.08);
  e.lo = 0.0;
  const Rect top{kLeft, kFirstAxesY, kWidth, kHeight};
  const Rect bottom{kLeft, kFirstAxesY + kHeight + kGap, kWidth, kHeight};
  // A little beyond 0 and 100 %, so that a rate of 100 % (the usual one) is not cut in half
  // by the frame.
  return {Axes(top, swept(spec), Range{-4.0, 104.0}), Axes(bottom, swept(spec), e)};
}

Figure sweep_figure(const std::string& scenario, const tools::SweepSpec& spec,
                    const std::vector<tools::SweepRow>& rows) {
  Canvas canvas(kLeft + kWidth + 40, kFirstAxesY + 2 * kHeight + kGap + 80);
  const auto [clean, error] = sweep_axes(spec, rows);
  clean.grid(canvas);
  series(canvas, clean, rows, kClean, false);
  clean.frame(canvas, spec.key, "clean (%)");
  error.grid(canvas);
  series(canvas, error, rows, kError, true);
  error.frame(canvas, spec.key, "mean error (cm)");
  const int trials = rows.empty() ? 0 : rows.front().stats.count;
  title(canvas, kLeft, "Sweep of ", scenario, fmt::format(": {}", spec.key));
  subtitle(canvas, kLeft,
           fmt::format("{} values from {:g} to {:g}, the same {} trials at each", spec.steps,
                       spec.from, spec.to, trials));
  return canvas.finish();
}

}  // namespace hoop::plot
