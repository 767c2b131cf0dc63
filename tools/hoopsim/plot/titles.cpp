#include "tools/hoopsim/plot/titles.hpp"

#include <algorithm>

namespace hoop::plot {

namespace {
constexpr Rgb kInk{0, 0, 0};
constexpr int kRightMargin = 24;
}  // namespace

std::string shortened(std::string_view name, int max_chars) {
  if (static_cast<int>(name.size()) <= max_chars) return std::string(name);
  if (max_chars <= 3)
    return std::string("...").substr(0, static_cast<std::size_t>(std::max(max_chars, 0)));
  const auto keep = static_cast<std::size_t>(max_chars - 3);
  const std::size_t head = (keep + 1) / 2, tail = keep - head;
  return std::string(name.substr(0, head)) + "..." + std::string(name.substr(name.size() - tail));
}

void title(Canvas& canvas, int x, std::string_view before, std::string_view name,
           std::string_view after) {
  const double room = canvas.width() - x - kRightMargin;
  const std::string whole = std::string(before) + std::string(name) + std::string(after);
  for (const Font font : {kTitleFont, kSmallTitleFont}) {
    if (text_width(whole, font) <= room) {
      canvas.text(x, kTitleY, whole, kInk, font);
      return;
    }
  }
  // The longest cut of the name that fits, in the smaller size (no more characters than a
  // figure's width could hold in any case).
  std::string cut;
  for (int chars = std::min(static_cast<int>(name.size()) - 1, 300); chars >= 0; --chars) {
    cut = std::string(before) + shortened(name, chars) + std::string(after);
    if (text_width(cut, kSmallTitleFont) <= room) break;
  }
  canvas.text(x, kTitleY, cut, kInk, kSmallTitleFont);
}

void subtitle(Canvas& canvas, int x, std::string_view text) {
  canvas.text(x, kSubtitleY, text, kInk, kBodyFont);
}

}  // namespace hoop::plot
