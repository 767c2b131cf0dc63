#pragma once
// A tiny built-in bitmap font for the figures, so that hoopsim needs no font files or font
// library: printable ASCII letters, digits and the punctuation of axis labels, titles and
// legends. Glyphs are 5 x 9 cells: capitals and digits in rows 0-6 (row 6 sits on the
// baseline), lower case with a 5-row x-height, descenders in rows 7-8.

#include <array>
#include <cstdint>
#include <string_view>

namespace hoop::plot::font {

constexpr int kWidth = 5;      // columns of a glyph
constexpr int kHeight = 9;     // rows of a glyph, descenders included
constexpr int kCapHeight = 7;  // rows above and on the baseline
constexpr int kAdvance = 6;    // columns from one glyph to the next (one blank column)

// One bit per pixel, bit 4 the leftmost column.
using Glyph = std::array<std::uint8_t, kHeight>;

bool has_glyph(char c);
// The glyph of c; the '?' glyph for a character the font lacks.
const Glyph& glyph(char c);
// Width in pixels of `text` drawn at `scale` (no trailing blank column).
int text_width(std::string_view text, int scale);

}  // namespace hoop::plot::font
