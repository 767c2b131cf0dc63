#include "tools/hoopsim/plot/titles.hpp"

#include <algorithm>
#include <vector>

#include "io/wire/json.hpp"

namespace hoop::plot {

namespace {
constexpr Rgb kInk{0, 0, 0};
constexpr int kRightMargin = 24;
}  // namespace

std::string shortened(std::string_view name, int max_chars) {
  // Characters, not bytes: a cut inside a multi-byte character would not be text.
  const std::string text = io::valid_utf8(name);
  std::vector<std::size_t> starts;  // the byte where each character starts
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) starts.push_back(i);
  }
  const int chars = static_cast<int>(starts.size());
  if (chars <= max_chars) return text;
  if (max_chars <= 3)
    return std::string("...").substr(0, static_cast<std::size_t>(std::max(max_chars, 0)));
  const auto keep = static_cast<std::size_t>(max_chars - 3);
  const std::size_t head = (keep + 1) / 2, tail = keep - head;
  return text.substr(0, starts[head]) + "..." + text.substr(starts[starts.size() - tail]);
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
  const int length = static_cast<int>(io::valid_utf8(name).size());  // chars at most this
  for (int chars = std::min(length - 1, 300); chars >= 0; --chars) {
    cut = std::string(before) + shortened(name, chars) + std::string(after);
    if (text_width(cut, kSmallTitleFont) <= room) break;
  }
  canvas.text(x, kTitleY, cut, kInk, kSmallTitleFont);
}

void subtitle(Canvas& canvas, int x, std::string_view text) {
  canvas.text(x, kSubtitleY, text, kInk, kBodyFont);
}

}  // namespace hoop::plot
