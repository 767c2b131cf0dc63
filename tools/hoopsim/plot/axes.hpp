#pragma once
// Axes for the figures: a plot rectangle in pixels, a data range on each axis, the mapping
// between them, and the furniture (grid, frame, ticks at 1-2-5 steps, tick numbers and axis
// labels) drawn around the data.

#include <string>
#include <string_view>
#include <vector>

#include "tools/hoopsim/plot/cairo_canvas.hpp"

namespace hoop::plot {

struct Range {
  double lo = 0.0, hi = 1.0;
  double span() const { return hi - lo; }
};

// The smallest range holding every value passed to include(); empty until then.
struct Extent {
  double lo = 1e300, hi = -1e300;
  void include(double v);
  bool empty() const { return lo > hi; }
  // The extent grown by `fraction` of its span at each end (and to a unit span if a point).
  Range padded(double fraction) const;
};

// The smallest 1-2-5 step (1, 2, 5, 10, 20, ...) that puts ticks at least `min_pixels` apart
// when r spans `pixels`.
double tick_step(Range r, int pixels, int min_pixels);
// The 1-2-5 step after `step`.
double next_step(double step);
std::vector<double> ticks(Range r, double step);
// A tick number with the decimals the step needs ("0.5", "-10", never "-0").
std::string tick_label(double value, double step);

// Grows x or y about its centre so that one data unit is as many pixels along both axes.
void equal_aspect(const Rect& area, Range& x, Range& y);

class Axes {
 public:
  Axes(Rect area, Range x, Range y);

  const Rect& area() const { return area_; }
  const Range& x() const { return x_; }
  const Range& y() const { return y_; }
  Point pixel(double x, double y) const;
  // Pixels per data unit along x (for sizes in data units, such as a ring's thickness).
  double x_scale() const;

  // Light grid lines at the ticks, drawn before the data.
  void grid(Canvas& canvas) const;
  // Frame, ticks, tick numbers and the axis labels, drawn after the data (outside the area).
  void frame(Canvas& canvas, std::string_view x_label, std::string_view y_label) const;

  static constexpr Font kTickFont = kBodyFont;  // tick numbers and axis labels
  static constexpr int kMinTickSpacing = 45;    // pixels between ticks, at least
  static constexpr int kLabelGap = 24;          // pixels between x tick numbers, at least

 private:
  Rect area_;
  Range x_, y_;
  double x_step_, y_step_;
};

}  // namespace hoop::plot
