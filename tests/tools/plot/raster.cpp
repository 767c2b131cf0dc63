#include "tests/tools/plot/raster.hpp"

#include <cmath>
#include <cstring>

#include "core/util/check.hpp"

namespace hoop::plot::testing {

namespace {

struct Reading {
  const std::vector<std::uint8_t>* bytes;
  std::size_t offset = 0;
};

cairo_status_t take(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<Reading*>(closure);
  if (r->offset + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes->data() + r->offset, length);
  r->offset += length;
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Raster::Raster(cairo_surface_t* image) : image_(image, cairo_surface_destroy) {
  const cairo_status_t status = cairo_surface_status(image);
  if (status != CAIRO_STATUS_SUCCESS) {
    error_ = cairo_status_to_string(status);
    return;
  }
  width_ = cairo_image_surface_get_width(image);
  height_ = cairo_image_surface_get_height(image);
  cairo_surface_flush(image);
}

Rgb Raster::at(int x, int y) const {
  HOOP_CHECK(ok() && x >= 0 && y >= 0 && x < width_ && y < height_,
             "pixel (" << x << ", " << y << ") of " << width_ << " x " << height_ << " " << error_);
  // RGB24 and ARGB32 alike: one native-endian 32-bit word per pixel, blue in the low byte
  // (ARGB32 premultiplied, and a figure is opaque).
  const unsigned char* row =
      cairo_image_surface_get_data(image_.get()) +
      static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(image_.get());
  std::uint32_t word;
  std::memcpy(&word, row + 4 * static_cast<std::ptrdiff_t>(x), 4);
  return {static_cast<std::uint8_t>(word >> 16), static_cast<std::uint8_t>(word >> 8),
          static_cast<std::uint8_t>(word)};
}

Rgb Raster::at(Point p) const {
  return at(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
}

Raster read_png(const std::filesystem::path& file) {
  return Raster(cairo_image_surface_create_from_png(file.c_str()));
}

Raster read_png(const std::vector<std::uint8_t>& bytes) {
  Reading reading{&bytes};
  return Raster(cairo_image_surface_create_from_png_stream(take, &reading));
}

Raster pixels(const Figure& figure) {
  const auto png = encode(figure, Format::kPng);
  HOOP_CHECK(png.ok(), png.error().message);
  return read_png(*png);
}

}  // namespace hoop::plot::testing
