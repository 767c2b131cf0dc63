#include "tools/hoopsim/plot/axes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/util/check.hpp"
#include "tools/hoopsim/plot/text.hpp"

namespace hoop::plot {

namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kGrid{225, 225, 225};
constexpr int kTickLength = 6;

}  // namespace

void Extent::include(double v) {
  if (!std::isfinite(v)) return;
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

Range Extent::padded(double fraction) const {
  if (empty()) return {0.0, 1.0};
  const double span = hi - lo;
  if (span <= 0) return {lo - 0.5, hi + 0.5};
  return {lo - fraction * span, hi + fraction * span};
}

double tick_step(Range r, int pixels, int min_pixels) {
  const double raw = std::abs(r.span()) * std::max(min_pixels, 1) / std::max(pixels, 1);
  if (!(raw > 0) || !std::isfinite(raw)) return 1.0;
  double step = std::pow(10.0, std::floor(std::log10(raw)));
  while (step < raw * (1 - 1e-9)) step = next_step(step);
  return step;
}

double next_step(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double mantissa = step / decade;
  return (mantissa < 1.5 ? 2.0 : mantissa < 3.5 ? 5.0 : 10.0) * decade;
}

std::vector<double> ticks(Range r, double step) {
  std::vector<double> out;
  const double slack = 1e-9 * step;
  for (double k = std::ceil((r.lo - slack) / step); k * step <= r.hi + slack; k += 1.0) {
    out.push_back(k * step);
  }
  return out;
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::string s = fmt::format("{:.{}f}", value, decimals);
  // "-0" and "-0.0" come from values a rounding error below zero.
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

void equal_aspect(const Rect& area, Range& x, Range& y) {
  const double per_x = x.span() / area.w, per_y = y.span() / area.h;  // data units per pixel
  if (per_x < per_y) {
    const double half = per_y * area.w / 2, mid = (x.lo + x.hi) / 2;
    x = {mid - half, mid + half};
  } else {
    const double half = per_x * area.h / 2, mid = (y.lo + y.hi) / 2;
    y = {mid - half, mid + half};
  }
}

Axes::Axes(Rect area, Range x, Range y)
    : area_(area),
      x_(x),
      y_(y),
      x_step_(tick_step(x, area.w, kMinTickSpacing)),
      y_step_(tick_step(y, area.h, kMinTickSpacing)) {
  HOOP_CHECK(area.w > 0 && area.h > 0 && x.span() > 0 && y.span() > 0,
             "area " << area.w << " x " << area.h << ", x [" << x.lo << ", " << x.hi << "], y ["
                     << y.lo << ", " << y.hi << "]");
  // Numbers side by side along x need their width apart, which depends on the step.
  for (;;) {
    double widest = 0;
    for (const double t : ticks(x_, x_step_)) {
      widest = std::max(widest, text_width(tick_label(t, x_step_), kTickFont));
    }
    if (x_step_ * x_scale() >= widest + kLabelGap) break;
    x_step_ = next_step(x_step_);
  }
}

Point Axes::pixel(double x, double y) const {
  // The area's edges are the range's ends; y grows upwards.
  return {area_.x + (x - x_.lo) / x_.span() * (area_.w - 1),
          area_.y + (y_.hi - y) / y_.span() * (area_.h - 1)};
}

double Axes::x_scale() const {
  return (area_.w - 1) / x_.span();
}

void Axes::grid(Canvas& canvas) const {
  for (const double t : ticks(x_, x_step_)) {
    const double px = pixel(t, 0).x;
    canvas.line({px, static_cast<double>(area_.y)}, {px, area_.bottom() - 1.0}, kGrid);
  }
  for (const double t : ticks(y_, y_step_)) {
    const double py = pixel(0, t).y;
    canvas.line({static_cast<double>(area_.x), py}, {area_.right() - 1.0, py}, kGrid);
  }
}

void Axes::frame(Canvas& canvas, std::string_view x_label, std::string_view y_label) const {
  constexpr Font f = kTickFont;
  const double cap = cap_height(f);
  canvas.stroke_rect({area_.x - 1, area_.y - 1, area_.w + 2, area_.h + 2}, kInk, 1);
  const double bottom = area_.bottom();
  const double numbers_top = bottom + kTickLength + 6;
  for (const double t : ticks(x_, x_step_)) {
    const double px = std::round(pixel(t, 0).x);
    canvas.line({px, bottom}, {px, bottom + kTickLength}, kInk);
    canvas.text(px, numbers_top, tick_label(t, x_step_), kInk, f, Align::kCentre, VAlign::kTop);
  }
  double widest = 0;
  const double left = area_.x - 1;
  for (const double t : ticks(y_, y_step_)) {
    const double py = std::round(pixel(0, t).y);
    canvas.line({left - kTickLength, py}, {left, py}, kInk);
    const std::string label = tick_label(t, y_step_);
    widest = std::max(widest, text_width(label, f));
    canvas.text(left - kTickLength - 5, py, label, kInk, f, Align::kRight, VAlign::kMiddle);
  }
  canvas.text(area_.x + area_.w / 2.0, numbers_top + cap + 12, x_label, kInk, f, Align::kCentre,
              VAlign::kTop);
  canvas.text_up(left - kTickLength - 5 - widest - 12 - cap, area_.y + area_.h / 2.0, y_label, kInk,
                 f);
}

}  // namespace hoop::plot
