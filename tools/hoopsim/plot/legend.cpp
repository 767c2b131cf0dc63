#include "tools/hoopsim/plot/legend.hpp"

#include "tools/hoopsim/plot/font.hpp"

namespace hoop::plot {

namespace {
constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kNote{90, 90, 90};
// Text top such that capitals are centred on the row's middle.
constexpr int kTextDrop = (Legend::kRow - font::kCapHeight * Legend::kTextScale) / 2;
}  // namespace

void Legend::entry(std::string_view label, const std::function<void(Canvas&, Point)>& swatch) {
  swatch(canvas_, {x_ + kSwatch / 2.0, y_ + kRow / 2.0});
  canvas_.text(x_ + kSwatch + 8, y_ + kTextDrop, label, kInk, kTextScale);
  y_ += kRow;
}

void Legend::note(std::string_view text) {
  canvas_.text(x_ + kSwatch + 8, y_ + kTextDrop - 6, text, kNote, kTextScale);
  y_ += kRow - 6;
}

void Legend::heading(std::string_view text) {
  canvas_.text(x_, y_ + kTextDrop, text, kInk, kTextScale);
  y_ += kRow;
}

}  // namespace hoop::plot
