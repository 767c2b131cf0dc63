#pragma once
// A drawn figure and its two encodings. A figure is what cairo recorded while it was drawn (a
// recording surface: the drawing as vectors and glyphs) and its size in pixels; it becomes a
// PNG (rendered to pixels on white, zlib-compressed) or an SVG (the vectors themselves, text as
// glyph outlines) only when encoded. Pure: a figure in, bytes out; files are figure_files.hpp.

#include <cairo.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "core/util/result.hpp"

namespace hoop::plot {

enum class Format { kPng, kSvg };

// "png" or "svg", the file extension without its dot.
std::string_view format_name(Format format);
// The format named "png" or "svg"; none for any other name.
std::optional<Format> parse_format(std::string_view name);

class Figure {
 public:
  // `drawing` is a recording surface (cairo_recording_surface_create) of width x height.
  Figure(int width, int height, std::shared_ptr<cairo_surface_t> drawing);

  int width() const { return width_; }
  int height() const { return height_; }
  cairo_surface_t* drawing() const { return drawing_.get(); }

 private:
  int width_, height_;
  std::shared_ptr<cairo_surface_t> drawing_;
};

// The figure as pixels: an RGB24 image surface of its size.
std::shared_ptr<cairo_surface_t> render(const Figure& figure);

// The whole file of the figure in `format`, or cairo's error.
Result<std::vector<std::uint8_t>> encode(const Figure& figure, Format format);

}  // namespace hoop::plot
