#pragma once
// A small raster canvas over an Image: anti-aliased lines, rings and disks (coverage from the
// distance of each pixel centre to the shape, which is simple and good enough at figure
// sizes), rectangles, and text in the built-in font. Coordinates are pixels with integer
// values at pixel centres, y down; a clip rectangle keeps data inside the axes.

#include <span>
#include <string_view>

#include "tools/hoopsim/plot/image.hpp"

namespace hoop::plot {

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

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = {255, 255, 255});

  const Image& image() const { return image_; }
  int width() const { return image_.width(); }
  int height() const { return image_.height(); }

  // Drawing outside `r` is dropped until unclip().
  void clip(Rect r);
  void unclip();

  // Mixes c into pixel (x, y) with opacity alpha (0..1); nothing outside the image or clip.
  void blend(int x, int y, Rgb c, double alpha);

  void line(Point a, Point b, Rgb c, double width = 1.0, double alpha = 1.0);
  void polyline(std::span<const Point> points, Rgb c, double width = 1.0);
  // Dashes of `dash` pixels with `gap` pixels between them, starting with a dash at a.
  void dashed_line(Point a, Point b, Rgb c, double width, double dash, double gap);
  // A circle's outline of the given stroke width, centred on the radius.
  void ring(Point centre, double radius, double width, Rgb c, double alpha = 1.0);
  void dashed_ring(Point centre, double radius, double width, Rgb c, double dash, double gap);
  void disk(Point centre, double radius, Rgb c, double alpha = 1.0);
  void fill_rect(Rect r, Rgb c);
  void stroke_rect(Rect r, Rgb c, int width = 1);

  // Text in the built-in font, each font pixel a scale x scale block. y is the top of the
  // glyph cells; x is the left edge, the centre or the right edge as `align` says.
  void text(int x, int y, std::string_view s, Rgb c, int scale = 2, Align align = Align::kLeft);
  // Text reading upwards (turned 90 degrees anticlockwise), for a y-axis label: centred on y
  // along its length, the tops of the glyphs at x.
  void text_up(int x, int y, std::string_view s, Rgb c, int scale = 2);

 private:
  // Calls coverage(px, py) for every pixel of the box and blends with what it returns.
  template <class Coverage>
  void shade(double x0, double y0, double x1, double y1, Rgb c, double alpha, Coverage coverage);

  Image image_;
  Rect clip_;
};

}  // namespace hoop::plot
