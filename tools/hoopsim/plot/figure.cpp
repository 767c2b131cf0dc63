#include "tools/hoopsim/plot/figure.hpp"

#include <cairo-svg.h>

#include <string>
#include <utility>

#include "core/util/check.hpp"

namespace hoop::plot {

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  auto* bytes = static_cast<std::vector<std::uint8_t>*>(closure);
  bytes->insert(bytes->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

Error cairo_error(std::string_view what, cairo_status_t status) {
  return Error{"cannot encode the figure as " + std::string(what) + ": " +
               cairo_status_to_string(status)};
}

// Paints the recorded drawing onto `target` at its origin, as vectors where the target is
// vector and as pixels where it is an image.
cairo_status_t replay(const Figure& figure, cairo_surface_t* target) {
  cairo_t* cr = cairo_create(target);
  cairo_set_source_surface(cr, figure.drawing(), 0, 0);
  cairo_paint(cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  return status;
}

}  // namespace

std::string_view format_name(Format format) {
  return format == Format::kSvg ? "svg" : "png";
}

std::optional<Format> parse_format(std::string_view name) {
  if (name == "png") return Format::kPng;
  if (name == "svg") return Format::kSvg;
  return std::nullopt;
}

Figure::Figure(int width, int height, std::shared_ptr<cairo_surface_t> drawing)
    : width_(width), height_(height), drawing_(std::move(drawing)) {
  HOOP_CHECK(width > 0 && height > 0 && drawing_, width << " x " << height);
}

std::shared_ptr<cairo_surface_t> render(const Figure& figure) {
  std::shared_ptr<cairo_surface_t> image(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, figure.width(), figure.height()),
      cairo_surface_destroy);
  const cairo_status_t status = replay(figure, image.get());
  HOOP_CHECK(status == CAIRO_STATUS_SUCCESS, cairo_status_to_string(status));
  cairo_surface_flush(image.get());
  return image;
}

Result<std::vector<std::uint8_t>> encode(const Figure& figure, Format format) {
  std::vector<std::uint8_t> bytes;
  if (format == Format::kPng) {
    const auto image = render(figure);
    const cairo_status_t status = cairo_surface_write_to_png_stream(image.get(), append, &bytes);
    if (status != CAIRO_STATUS_SUCCESS) return cairo_error("PNG", status);
    return bytes;
  }
  cairo_surface_t* svg =
      cairo_svg_surface_create_for_stream(append, &bytes, figure.width(), figure.height());
  // Pixels, as the PNG's: without a unit a viewer takes the numbers for points.
  cairo_svg_surface_set_document_unit(svg, CAIRO_SVG_UNIT_PX);
  cairo_status_t status = replay(figure, svg);
  cairo_surface_finish(svg);  // writes the document's end
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(svg);
  cairo_surface_destroy(svg);
  if (status != CAIRO_STATUS_SUCCESS) return cairo_error("SVG", status);
  return bytes;
}

}  // namespace hoop::plot
