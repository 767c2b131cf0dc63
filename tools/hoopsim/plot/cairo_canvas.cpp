#include "tools/hoopsim/plot/cairo_canvas.hpp"

#include <cmath>
#include <functional>
#include <string>

#include "core/util/check.hpp"
#include "io/wire/json.hpp"

namespace hoop::plot {

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  HOOP_CHECK(width > 0 && height > 0, width << " x " << height);
  const cairo_rectangle_t extents{0, 0, static_cast<double>(width), static_cast<double>(height)};
  surface_.reset(cairo_recording_surface_create(CAIRO_CONTENT_COLOR, &extents),
                 cairo_surface_destroy);
  cr_ = cairo_create(surface_.get());
  source({255, 255, 255});
  cairo_paint(cr_);
  // Integer coordinates at pixel centres.
  cairo_translate(cr_, 0.5, 0.5);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
}

cairo_t* Canvas::cr() const {
  HOOP_CHECK(cr_ != nullptr, "drawing on a finished canvas");
  return cr_;
}

void Canvas::source(Rgb c, double alpha) const {
  cairo_set_source_rgba(cr_, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha);
}

void Canvas::clip(Rect r) {
  cairo_reset_clip(cr());
  cairo_rectangle(cr_, r.x - 0.5, r.y - 0.5, r.w, r.h);
  cairo_clip(cr_);
}

void Canvas::unclip() {
  cairo_reset_clip(cr());
}

void Canvas::line(Point a, Point b, Rgb c, double width, double alpha) {
  cairo_move_to(cr(), a.x, a.y);
  cairo_line_to(cr_, b.x, b.y);
  source(c, alpha);
  cairo_set_line_width(cr_, width);
  cairo_stroke(cr_);
}

void Canvas::polyline(std::span<const Point> points, Rgb c, double width) {
  if (points.empty()) return;
  cairo_move_to(cr(), points[0].x, points[0].y);
  // A single point is a dot: a zero-length segment with round caps.
  if (points.size() == 1) cairo_line_to(cr_, points[0].x, points[0].y);
  for (const Point& p : points.subspan(1)) cairo_line_to(cr_, p.x, p.y);
  source(c);
  cairo_set_line_width(cr_, width);
  cairo_stroke(cr_);
}

void Canvas::dashed(double dash, double gap, const std::function<void()>& stroke) {
  const double pattern[] = {dash, gap};
  cairo_save(cr());
  cairo_set_dash(cr_, pattern, 2, 0);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
  stroke();
  cairo_restore(cr_);
}

void Canvas::dashed_line(Point a, Point b, Rgb c, double width, double dash, double gap) {
  dashed(dash, gap, [&] { line(a, b, c, width); });
}

void Canvas::ring(Point o, double radius, double width, Rgb c, double alpha) {
  cairo_new_sub_path(cr());
  cairo_arc(cr_, o.x, o.y, radius, 0, 2 * M_PI);
  source(c, alpha);
  cairo_set_line_width(cr_, width);
  cairo_stroke(cr_);
}

void Canvas::dashed_ring(Point o, double radius, double width, Rgb c, double dash, double gap) {
  dashed(dash, gap, [&] { ring(o, radius, width, c); });
}

void Canvas::disk(Point o, double radius, Rgb c, double alpha) {
  cairo_new_sub_path(cr());
  cairo_arc(cr_, o.x, o.y, radius, 0, 2 * M_PI);
  source(c, alpha);
  cairo_fill(cr_);
}

void Canvas::fill_rect(Rect r, Rgb c) {
  cairo_rectangle(cr(), r.x - 0.5, r.y - 0.5, r.w, r.h);
  source(c);
  cairo_fill(cr_);
}

void Canvas::stroke_rect(Rect r, Rgb c, int width) {
  fill_rect({r.x, r.y, r.w, width}, c);
  fill_rect({r.x, r.bottom() - width, r.w, width}, c);
  fill_rect({r.x, r.y, width, r.h}, c);
  fill_rect({r.right() - width, r.y, width, r.h}, c);
}

namespace {

double baseline(double y, Font font, VAlign valign) {
  switch (valign) {
    case VAlign::kBaseline:
      return y;
    case VAlign::kMiddle:
      return y + cap_height(font) / 2;
    case VAlign::kTop:
      return y + cap_height(font);
  }
  return y;
}

double left_edge(double x, double width, Align align) {
  return align == Align::kLeft ? x : align == Align::kCentre ? x - width / 2 : x - width;
}

}  // namespace

void Canvas::text(double x, double y, std::string_view s, Rgb c, Font font, Align align,
                  VAlign valign) {
  // cairo takes UTF-8 only: other bytes would put the context in an error state for good.
  const std::string str = io::valid_utf8(s);
  select_font(cr(), font);
  cairo_move_to(cr_, left_edge(x, text_width(s, font), align), baseline(y, font, valign));
  source(c);
  cairo_show_text(cr_, str.c_str());
  cairo_new_path(cr_);
}

void Canvas::text_up(double x, double y, std::string_view s, Rgb c, Font font) {
  const std::string str = io::valid_utf8(s);
  cairo_save(cr());
  // Turned anticlockwise about the baseline's middle, which lies a capital's height right of x.
  cairo_translate(cr_, x + cap_height(font), y);
  cairo_rotate(cr_, -M_PI / 2);
  select_font(cr_, font);
  cairo_move_to(cr_, -text_width(s, font) / 2, 0);
  source(c);
  cairo_show_text(cr_, str.c_str());
  cairo_new_path(cr_);
  cairo_restore(cr_);
}

Figure Canvas::finish() {
  // Drawing stops at cairo's first error and says nothing: a figure with parts missing must not
  // be written as if whole.
  const cairo_status_t status = cairo_status(cr());
  HOOP_CHECK(status == CAIRO_STATUS_SUCCESS,
             "drawing the figure failed: " << cairo_status_to_string(status));
  cairo_destroy(cr());
  cr_ = nullptr;
  cairo_surface_flush(surface_.get());
  return Figure(width_, height_, surface_);
}

}  // namespace hoop::plot
