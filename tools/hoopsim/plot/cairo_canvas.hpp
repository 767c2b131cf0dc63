#pragma once
// What the figures draw with: a white canvas whose every stroke, disk and string is recorded
// by cairo (anti-aliased, text in the figures' font: text.hpp) and that ends as a Figure, to be
// encoded as PNG or SVG. Coordinates are pixels, y down, with integer values at pixel centres
// (so that a one-pixel line on an integer row is crisp); a clip keeps data inside the axes.

#include <cairo.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string_view>

#include "tools/hoopsim/plot/figure.hpp"
#include "tools/hoopsim/plot/text.hpp"

namespace hoop::plot {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

struct Point {
  double x = 0.0, y = 0.0;
};

// Pixels [x, x + w) x [y, y + h).
struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
  int right() const { return x + w; }
  int bottom() const { return y + h; }
};

enum class Align { kLeft, kCentre, kRight };
// Which height of the text `y` gives: its baseline, the middle or the top of its capitals.
enum class VAlign { kBaseline, kMiddle, kTop };

class Canvas {
 public:
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Drawing outside `r` is dropped until unclip().
  void clip(Rect r);
  void unclip();

  void line(Point a, Point b, Rgb c, double width = 1.0, double alpha = 1.0);
  void polyline(std::span<const Point> points, Rgb c, double width = 1.0);
  // Dashes of `dash` pixels with `gap` pixels between them, starting with a dash at a.
  void dashed_line(Point a, Point b, Rgb c, double width, double dash, double gap);
  // A circle's outline of the given stroke width, centred on the radius.
  void ring(Point centre, double radius, double width, Rgb c, double alpha = 1.0);
  void dashed_ring(Point centre, double radius, double width, Rgb c, double dash, double gap);
  void disk(Point centre, double radius, Rgb c, double alpha = 1.0);
  void fill_rect(Rect r, Rgb c);
  // The outline of r, `width` pixels inside its edges.
  void stroke_rect(Rect r, Rgb c, int width = 1);

  // Text at (x, y): x its left edge, centre or right edge as `align` says, y as `valign` says.
  void text(double x, double y, std::string_view s, Rgb c, Font font = kBodyFont,
            Align align = Align::kLeft, VAlign valign = VAlign::kBaseline);
  // Text reading upwards (turned 90 degrees anticlockwise), for a y-axis label: centred on y
  // along its length, the tops of its capitals at x.
  void text_up(double x, double y, std::string_view s, Rgb c, Font font = kBodyFont);

  // The drawing, finished: the canvas draws nothing after this.
  Figure finish();

 private:
  cairo_t* cr() const;
  // Strokes what `stroke` draws with the dash pattern (butt caps), then restores the context.
  void dashed(double dash, double gap, const std::function<void()>& stroke);
  void source(Rgb c, double alpha = 1.0) const;

  int width_, height_;
  std::shared_ptr<cairo_surface_t> surface_;
  cairo_t* cr_;
};

}  // namespace hoop::plot
