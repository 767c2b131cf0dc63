// A figure's encodings: a PNG that cairo reads back, of the figure's size, compressed (the
// paper's figures well under 300 KB), and an SVG of vectors with the text as glyphs.

#include "tools/hoopsim/plot/figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/tools/plot/paper_sized.hpp"
#include "tests/tools/plot/raster.hpp"
#include "tools/hoopsim/plot/cairo_canvas.hpp"
#include "tools/hoopsim/plot/figures.hpp"

namespace hoop::plot {
namespace {

using testing::paper_sized;

constexpr std::size_t kMaxPngBytes = 300 * 1024;

Figure small() {
  Canvas c(120, 80);
  c.disk({30, 40}, 10, {31, 119, 180});
  c.text(60, 40, "Hoop", {0, 0, 0});
  return c.finish();
}

std::string text_of(const std::vector<std::uint8_t>& bytes) {
  return {bytes.begin(), bytes.end()};
}

// 1000 crossings spread over the hoop (a golden-angle spiral), every outcome: as many markers
// as a `hoopsim trials --count 1000` run draws.
std::vector<sim::TrialResult> thousand_crossings() {
  std::vector<sim::TrialResult> trials;
  for (int i = 0; i < 1000; ++i) {
    sim::TrialResult t;
    t.index = i;
    t.score.crossed = true;
    const double r = 0.5 * std::sqrt(i / 1000.0), a = 2.39996 * i;
    t.score.point = {r * std::cos(a), r * std::sin(a)};
    t.score.error = r;
    t.score.outcome = static_cast<sim::Outcome>(i % 4);
    trials.push_back(t);
  }
  return trials;
}

TEST(Figure, FormatsAreNamedByTheirExtension) {
  EXPECT_EQ(format_name(Format::kPng), "png");
  EXPECT_EQ(format_name(Format::kSvg), "svg");
  EXPECT_EQ(parse_format("svg"), Format::kSvg);
  EXPECT_EQ(parse_format("png"), Format::kPng);
  EXPECT_FALSE(parse_format("pdf").has_value());
  EXPECT_FALSE(parse_format("PNG").has_value());
}

TEST(Figure, APngIsAPngOfTheFiguresSizeWithWhatWasDrawn) {
  const auto png = encode(small(), Format::kPng);
  ASSERT_TRUE(png) << png.error().message;
  ASSERT_GT(png->size(), 8U);
  EXPECT_EQ(std::string(png->begin(), png->begin() + 8), "\x89PNG\r\n\x1a\n");
  const testing::Raster img = testing::read_png(*png);
  ASSERT_TRUE(img.ok()) << img.error();
  EXPECT_EQ(img.width(), 120);
  EXPECT_EQ(img.height(), 80);
  EXPECT_EQ(img.at(30, 40), (Rgb{31, 119, 180}));
  EXPECT_EQ(img.at(5, 5), (Rgb{255, 255, 255}));
}

TEST(Figure, APngIsCompressed) {
  // 120 x 80 RGB is 28.8 kB raw; a few shapes on white compress to a small part of that.
  const auto png = encode(small(), Format::kPng);
  ASSERT_TRUE(png);
  EXPECT_LT(png->size(), 120U * 80 * 3 / 4);
}

TEST(Figure, AnSvgIsAVectorDocumentOfTheFiguresSizeWithGlyphs) {
  const auto svg = encode(small(), Format::kSvg);
  ASSERT_TRUE(svg) << svg.error().message;
  const std::string doc = text_of(*svg);
  EXPECT_NE(doc.find("<svg"), std::string::npos);
  EXPECT_NE(doc.find("width=\"120px\""), std::string::npos) << doc.substr(0, 400);
  EXPECT_NE(doc.find("height=\"80px\""), std::string::npos);
  EXPECT_NE(doc.find("id=\"glyph"), std::string::npos) << "the text's glyphs as outlines";
  EXPECT_NE(doc.find("<use xlink:href=\"#glyph"), std::string::npos) << "placed as text";
  EXPECT_EQ(doc.find("<image"), std::string::npos) << "vectors, not an embedded raster";
  EXPECT_NE(doc.find("</svg>"), std::string::npos) << "the document is finished";
}

TEST(Figure, TheCrossingsFigureOfAThousandTrialsIsUnder300Kilobytes) {
  sim::Scenario sc = paper_sized();
  sc.name = "paper";
  const auto trials = thousand_crossings();
  const auto stats = tools::statistics(trials, {});
  const Figure fig = crossings_figure(sc, trials, stats);
  const auto png = encode(fig, Format::kPng);
  ASSERT_TRUE(png);
  EXPECT_LT(png->size(), kMaxPngBytes);
  const auto svg = encode(fig, Format::kSvg);
  ASSERT_TRUE(svg);
  EXPECT_NE(text_of(*svg).find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace hoop::plot
