#pragma once
// The figures' typeface and the measuring of text, apart from any drawing: the axes choose
// their tick steps from how wide the numbers are, before there is a canvas. One sans-serif
// family (DejaVu Sans, Debian's fonts-dejavu-core, found through fontconfig by cairo's toy
// text API) with fixed font options, so that a measured width is the drawn one.

#include <cairo.h>

#include <string_view>

namespace hoop::plot {

struct Font {
  double size = 16;  // pixels, cairo's font size (about 1.4 x the height of a capital)
  bool bold = false;
};

inline constexpr const char* kFontFamily = "DejaVu Sans";
inline constexpr Font kBodyFont{16, false};       // tick numbers, axis labels, legends, subtitles
inline constexpr Font kTitleFont{24, true};       // a figure's title
inline constexpr Font kSmallTitleFont{19, true};  // a title too long for kTitleFont

// Makes `font` cr's current font, with the figures' font options.
void select_font(cairo_t* cr, Font font);

// The advance of `text` in pixels: where the next character would start.
double text_width(std::string_view text, Font font);
// The height of a capital above the baseline, in pixels.
double cap_height(Font font);

}  // namespace hoop::plot
