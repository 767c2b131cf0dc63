#pragma once
// An RGB8 raster: what the canvas draws into and the PNG encoder writes out. Row-major from the
// top-left, three bytes per pixel, so that the bytes are a PNG scanline body as they stand.

#include <cstdint>
#include <vector>

#include "core/util/check.hpp"

namespace hoop::plot {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

class Image {
 public:
  Image(int width, int height, Rgb fill) : width_(width), height_(height) {
    HOOP_CHECK(width > 0 && height > 0, width << " x " << height);
    rgb_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
    for (std::size_t i = 0; i < rgb_.size(); i += 3) {
      rgb_[i] = fill.r;
      rgb_[i + 1] = fill.g;
      rgb_[i + 2] = fill.b;
    }
  }

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  const std::vector<std::uint8_t>& bytes() const { return rgb_; }

  Rgb at(int x, int y) const {
    const std::size_t i = offset(x, y);
    return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
  }
  void set(int x, int y, Rgb c) {
    const std::size_t i = offset(x, y);
    rgb_[i] = c.r;
    rgb_[i + 1] = c.g;
    rgb_[i + 2] = c.b;
  }

 private:
  std::size_t offset(int x, int y) const {
    HOOP_CHECK(contains(x, y),
               "pixel (" << x << ", " << y << ") of " << width_ << " x " << height_);
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
            static_cast<std::size_t>(x)) *
           3;
  }

  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace hoop::plot
