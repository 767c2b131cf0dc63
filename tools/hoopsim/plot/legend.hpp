#pragma once
// A legend as a column of rows, each a swatch (drawn by the caller, so that it looks exactly
// like the data it names) and a label; the figures put it beside the axes.

#include <functional>
#include <string_view>

#include "tools/hoopsim/plot/cairo_canvas.hpp"

namespace hoop::plot {

class Legend {
 public:
  static constexpr int kRow = 30;     // pixels from one row to the next
  static constexpr int kSwatch = 36;  // width of the swatch column
  static constexpr Font kFont = kBodyFont;

  Legend(Canvas& canvas, int x, int y) : canvas_(canvas), x_(x), y_(y) {}

  // A row: swatch(canvas, centre of the swatch cell), then the label.
  void entry(std::string_view label, const std::function<void(Canvas&, Point)>& swatch);
  // A row of text only, indented like the labels (for notes under an entry).
  void note(std::string_view text);
  // A heading, flush left.
  void heading(std::string_view text);
  void space(int pixels) { y_ += pixels; }
  int y() const { return y_; }

 private:
  Canvas& canvas_;
  int x_, y_;
};

}  // namespace hoop::plot
