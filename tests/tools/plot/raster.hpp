#pragma once
// A figure's pixels as the tests see them: the PNG that hoopsim writes, read back with cairo
// (cairo_image_surface_create_from_png), so that a test of what is drawn where also tests the
// file. A PNG that does not decode gives an empty raster with cairo's reason.

#include <cairo.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tools/hoopsim/plot/cairo_canvas.hpp"
#include "tools/hoopsim/plot/figure.hpp"

namespace hoop::plot::testing {

class Raster {
 public:
  explicit Raster(cairo_surface_t* image);  // takes the reference

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  int width() const { return width_; }
  int height() const { return height_; }
  Rgb at(int x, int y) const;
  // The pixel whose centre is nearest p (a canvas coordinate: integers at pixel centres).
  Rgb at(Point p) const;

 private:
  std::shared_ptr<cairo_surface_t> image_;
  std::string error_;
  int width_ = 0, height_ = 0;
};

Raster read_png(const std::filesystem::path& file);
Raster read_png(const std::vector<std::uint8_t>& bytes);
// The figure encoded as PNG and read back.
Raster pixels(const Figure& figure);

}  // namespace hoop::plot::testing
