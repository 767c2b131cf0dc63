#include "tools/hoopsim/plot/text.hpp"

#include <string>

#include "io/wire/json.hpp"

namespace hoop::plot {

namespace {

// A context on a 1 x 1 pixel surface, for measuring only; one per thread.
cairo_t* measuring_context() {
  struct Scratch {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
    cairo_t* cr = cairo_create(surface);
    ~Scratch() {
      cairo_destroy(cr);
      cairo_surface_destroy(surface);
    }
  };
  thread_local Scratch scratch;
  return scratch.cr;
}

}  // namespace

void select_font(cairo_t* cr, Font font) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         font.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font.size);
  // Unhinted metrics: a width does not depend on the surface it is measured or drawn on.
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_SLIGHT);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

double text_width(std::string_view text, Font font) {
  cairo_t* cr = measuring_context();
  select_font(cr, font);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, io::valid_utf8(text).c_str(), &extents);
  return extents.x_advance;
}

double cap_height(Font font) {
  cairo_t* cr = measuring_context();
  select_font(cr, font);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, "H", &extents);
  return -extents.y_bearing;
}

}  // namespace hoop::plot
