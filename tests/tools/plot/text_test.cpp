// The figures' text is set in a real font: fontconfig finds DejaVu Sans (fonts-dejavu-core, in
// tools/debian-packages.txt), and measuring agrees with how text is drawn.

#include "tools/hoopsim/plot/text.hpp"

#include <cairo-ft.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace hoop::plot {
namespace {

TEST(Text, TheFiguresFontIsInstalledDejaVuSans) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  select_font(cr.get(), kBodyFont);
  cairo_scaled_font_t* scaled = cairo_get_scaled_font(cr.get());
  ASSERT_EQ(cairo_scaled_font_get_type(scaled), CAIRO_FONT_TYPE_FT);
  FT_Face face = cairo_ft_scaled_font_lock_face(scaled);
  ASSERT_NE(face, nullptr);
  const std::string family = face->family_name ? face->family_name : "";
  cairo_ft_scaled_font_unlock_face(scaled);
  EXPECT_EQ(family, "DejaVu Sans") << "fontconfig chose another font: is fonts-dejavu-core in?";
}

TEST(Text, WidthsGrowWithTheTextTheSizeAndBold) {
  const double one = text_width("0", kBodyFont);
  EXPECT_GT(one, 0.4 * kBodyFont.size);
  EXPECT_LT(one, 0.8 * kBodyFont.size);
  EXPECT_NEAR(text_width("0000", kBodyFont), 4 * one, 1e-9) << "digits have one width";
  EXPECT_DOUBLE_EQ(text_width("", kBodyFont), 0.0);
  EXPECT_GT(text_width("title", {24, false}), text_width("title", {16, false}));
  EXPECT_GT(text_width("title", {24, true}), text_width("title", {24, false}));
}

TEST(Text, CapitalsAreAboutSevenTenthsOfTheSize) {
  EXPECT_NEAR(cap_height(kBodyFont) / kBodyFont.size, 0.73, 0.05);
  EXPECT_NEAR(cap_height(kTitleFont) / kTitleFont.size, 0.73, 0.05);
}

}  // namespace
}  // namespace hoop::plot
