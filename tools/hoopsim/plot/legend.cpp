#include "tools/hoopsim/plot/legend.hpp"

namespace hoop::plot {

namespace {
constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kNote{90, 90, 90};
constexpr int kNoteRow = Legend::kRow - 6;  // notes sit closer to what they annotate
}  // namespace

void Legend::entry(std::string_view label, const std::function<void(Canvas&, Point)>& swatch) {
  swatch(canvas_, {x_ + kSwatch / 2.0, y_ + kRow / 2.0});
  canvas_.text(x_ + kSwatch + 8, y_ + kRow / 2.0, label, kInk, kFont, Align::kLeft,
               VAlign::kMiddle);
  y_ += kRow;
}

void Legend::note(std::string_view text) {
  canvas_.text(x_ + kSwatch + 8, y_ + kNoteRow / 2.0 - 3, text, kNote, kFont, Align::kLeft,
               VAlign::kMiddle);
  y_ += kNoteRow;
}

void Legend::heading(std::string_view text) {
  canvas_.text(x_, y_ + kRow / 2.0, text, kInk, kFont, Align::kLeft, VAlign::kMiddle);
  y_ += kRow;
}

}  // namespace hoop::plot
