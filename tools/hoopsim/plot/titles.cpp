#include "tools/hoopsim/plot/titles.hpp"

#include <algorithm>

#include "tools/hoopsim/plot/font.hpp"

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
  const int room = canvas.width() - x - kRightMargin;
  const std::string whole = std::string(before) + std::string(name) + std::string(after);
  for (const int scale : {3, 2}) {
    if (font::text_width(whole, scale) <= room) {
      canvas.text(x, kTitleY + (3 - scale) * 4, whole, kInk, scale);
      return;
    }
  }
  const int fixed = static_cast<int>(before.size() + after.size());
  const int chars = (room / 2 + 1) / font::kAdvance;  // the most that fit at scale 2
  canvas.text(x, kTitleY + 4,
              std::string(before) + shortened(name, chars - fixed) + std::string(after), kInk, 2);
}

void subtitle(Canvas& canvas, int x, std::string_view text) {
  canvas.text(x, kSubtitleY, text, kInk, 2);
}

}  // namespace hoop::plot
