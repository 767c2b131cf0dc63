#include "tools/hoopsim/plot/canvas.hpp"

#include <algorithm>
#include <cmath>

#include "tools/hoopsim/plot/font.hpp"

namespace hoop::plot {

namespace {

std::uint8_t mix(std::uint8_t under, std::uint8_t over, double alpha) {
  return static_cast<std::uint8_t>(std::lround(under + alpha * (over - under)));
}

// A stroke of width w covers a pixel whose centre is d from its centre line by about
// w / 2 + 0.5 - d (a one-pixel box filter), clamped to 0..1.
double stroke_coverage(double d, double width) {
  return std::clamp(width / 2 + 0.5 - d, 0.0, 1.0);
}

double segment_distance(double px, double py, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double f = len2 > 0 ? std::clamp(((px - a.x) * dx + (py - a.y) * dy) / len2, 0.0, 1.0) : 0;
  return std::hypot(px - (a.x + f * dx), py - (a.y + f * dy));
}

}  // namespace

Canvas::Canvas(int width, int height, Rgb background)
    : image_(width, height, background), clip_{0, 0, width, height} {}

void Canvas::clip(Rect r) {
  const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
  const int x1 = std::min(r.right(), width()), y1 = std::min(r.bottom(), height());
  clip_ = {x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
}

void Canvas::unclip() {
  clip_ = {0, 0, width(), height()};
}

void Canvas::blend(int x, int y, Rgb c, double alpha) {
  if (x < clip_.x || y < clip_.y || x >= clip_.right() || y >= clip_.bottom()) return;
  if (alpha >= 1.0) {
    image_.set(x, y, c);
  } else if (alpha > 0.0) {
    const Rgb u = image_.at(x, y);
    image_.set(x, y, {mix(u.r, c.r, alpha), mix(u.g, c.g, alpha), mix(u.b, c.b, alpha)});
  }
}

template <class Coverage>
void Canvas::shade(double x0, double y0, double x1, double y1, Rgb c, double alpha,
                   Coverage coverage) {
  const int ix0 = std::max(static_cast<int>(std::floor(x0)), clip_.x);
  const int iy0 = std::max(static_cast<int>(std::floor(y0)), clip_.y);
  const int ix1 = std::min(static_cast<int>(std::ceil(x1)), clip_.right() - 1);
  const int iy1 = std::min(static_cast<int>(std::ceil(y1)), clip_.bottom() - 1);
  for (int y = iy0; y <= iy1; ++y) {
    for (int x = ix0; x <= ix1; ++x) blend(x, y, c, alpha * coverage(x, y));
  }
}

void Canvas::line(Point a, Point b, Rgb c, double width, double alpha) {
  const double r = width / 2 + 1;
  shade(std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::max(a.x, b.x) + r,
        std::max(a.y, b.y) + r, c, alpha,
        [&](int x, int y) { return stroke_coverage(segment_distance(x, y, a, b), width); });
}

void Canvas::polyline(std::span<const Point> points, Rgb c, double width) {
  if (points.size() == 1) line(points[0], points[0], c, width);
  for (std::size_t i = 1; i < points.size(); ++i) line(points[i - 1], points[i], c, width);
}

void Canvas::dashed_line(Point a, Point b, Rgb c, double width, double dash, double gap) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (length <= 0 || dash <= 0) return;
  const double ux = (b.x - a.x) / length, uy = (b.y - a.y) / length;
  for (double s = 0; s < length; s += dash + gap) {
    const double e = std::min(s + dash, length);
    line({a.x + s * ux, a.y + s * uy}, {a.x + e * ux, a.y + e * uy}, c, width);
  }
}

void Canvas::ring(Point o, double radius, double width, Rgb c, double alpha) {
  const double r = radius + width / 2 + 1;
  shade(o.x - r, o.y - r, o.x + r, o.y + r, c, alpha, [&](int x, int y) {
    return stroke_coverage(std::abs(std::hypot(x - o.x, y - o.y) - radius), width);
  });
}

void Canvas::dashed_ring(Point o, double radius, double width, Rgb c, double dash, double gap) {
  const double r = radius + width / 2 + 1;
  shade(o.x - r, o.y - r, o.x + r, o.y + r, c, 1.0, [&](int x, int y) {
    // Dashes measured along the circle, from the angle of the pixel.
    const double arc = (std::atan2(y - o.y, x - o.x) + M_PI) * radius;
    if (std::fmod(arc, dash + gap) >= dash) return 0.0;
    return stroke_coverage(std::abs(std::hypot(x - o.x, y - o.y) - radius), width);
  });
}

void Canvas::disk(Point o, double radius, Rgb c, double alpha) {
  const double r = radius + 1;
  shade(o.x - r, o.y - r, o.x + r, o.y + r, c, alpha, [&](int x, int y) {
    return std::clamp(radius + 0.5 - std::hypot(x - o.x, y - o.y), 0.0, 1.0);
  });
}

void Canvas::fill_rect(Rect r, Rgb c) {
  for (int y = r.y; y < r.bottom(); ++y) {
    for (int x = r.x; x < r.right(); ++x) blend(x, y, c, 1.0);
  }
}

void Canvas::stroke_rect(Rect r, Rgb c, int width) {
  fill_rect({r.x, r.y, r.w, width}, c);
  fill_rect({r.x, r.bottom() - width, r.w, width}, c);
  fill_rect({r.x, r.y, width, r.h}, c);
  fill_rect({r.right() - width, r.y, width, r.h}, c);
}

void Canvas::text(int x, int y, std::string_view s, Rgb c, int scale, Align align) {
  const int w = font::text_width(s, scale);
  int left = align == Align::kLeft ? x : align == Align::kCentre ? x - w / 2 : x - w;
  for (const char ch : s) {
    const font::Glyph& g = font::glyph(ch);
    for (int row = 0; row < font::kHeight; ++row) {
      for (int col = 0; col < font::kWidth; ++col) {
        if (!(g[static_cast<std::size_t>(row)] & (1U << (font::kWidth - 1 - col)))) continue;
        fill_rect({left + col * scale, y + row * scale, scale, scale}, c);
      }
    }
    left += font::kAdvance * scale;
  }
}

void Canvas::text_up(int x, int y, std::string_view s, Rgb c, int scale) {
  // Font column u (along the text) goes up the canvas; font row v goes to the right.
  const int bottom = y + font::text_width(s, scale) / 2;
  int along = 0;
  for (const char ch : s) {
    const font::Glyph& g = font::glyph(ch);
    for (int row = 0; row < font::kHeight; ++row) {
      for (int col = 0; col < font::kWidth; ++col) {
        if (!(g[static_cast<std::size_t>(row)] & (1U << (font::kWidth - 1 - col)))) continue;
        fill_rect({x + row * scale, bottom - along - (col + 1) * scale, scale, scale}, c);
      }
    }
    along += font::kAdvance * scale;
  }
}

}  // namespace hoop::plot
