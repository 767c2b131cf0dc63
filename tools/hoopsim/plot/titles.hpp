#pragma once
// The two lines of text above each figure: a title, and a subtitle with the numbers.

#include <string>
#include <string_view>

#include "tools/hoopsim/plot/cairo_canvas.hpp"

namespace hoop::plot {

constexpr int kTitleY = 40;      // the title's baseline
constexpr int kSubtitleY = 70;   // the subtitle's
constexpr int kFirstAxesY = 92;  // where the axes can start below them

// The title `before + name + after` from x: large when it fits before the right margin, else
// smaller, else with the middle of `name` (a scenario name, of any length) cut to "...", so that
// the numbers around it stay whole.
void title(Canvas& canvas, int x, std::string_view before, std::string_view name,
           std::string_view after);
void subtitle(Canvas& canvas, int x, std::string_view text);

// `name` cut to at most `max_chars` characters, its middle replaced by "...".
std::string shortened(std::string_view name, int max_chars);

}  // namespace hoop::plot
