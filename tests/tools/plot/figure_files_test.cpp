// Writing figures to a directory: the names and bytes written, and clear errors for a
// directory or file that cannot be written.

#include "tools/hoopsim/plot/figure_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "tests/tools/plot/raster.hpp"
#include "tools/hoopsim/plot/cairo_canvas.hpp"

namespace hoop::plot {
namespace {

namespace fs = std::filesystem;

class FigureFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() /
           ("hoop_figure_files_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(root); }
  fs::path root;
};

std::vector<std::uint8_t> read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Figure square(int side, Rgb c) {
  Canvas canvas(side, side);
  canvas.fill_rect({0, 0, side, side}, c);
  return canvas.finish();
}

TEST_F(FigureFiles, CreatesTheMissingDirectoryAndWritesEachFigureAsPng) {
  const Figure a = square(4, {1, 2, 3}), b = square(2, {9, 9, 9});
  const fs::path dir = root / "new" / "plots";
  const auto written = write_figures(dir, {{"a", a}, {"b", b}}, Format::kPng);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(*written, (std::vector<fs::path>{dir / "a.png", dir / "b.png"}));
  EXPECT_EQ(read(dir / "a.png"), *encode(a, Format::kPng));
  const testing::Raster img = testing::read_png(dir / "b.png");
  ASSERT_TRUE(img.ok()) << img.error();
  EXPECT_EQ(img.width(), 2);
  EXPECT_EQ(img.at(1, 1), (Rgb{9, 9, 9}));
}

TEST_F(FigureFiles, WritesSvgWithTheSvgExtension) {
  const Figure a = square(4, {1, 2, 3});
  const auto written = write_figures(root, {{"a", a}}, Format::kSvg);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(*written, (std::vector<fs::path>{root / "a.svg"}));
  // Not byte for byte encode()'s: cairo numbers each document's surfaces anew.
  const auto svg = read(root / "a.svg");
  EXPECT_NE(std::string(svg.begin(), svg.end()).find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(root / "a.png"));
}

TEST_F(FigureFiles, ADirectoryThatCannotBeCreatedIsAnErrorNamingIt) {
  std::ofstream(root / "file") << "x";
  const Figure a = square(1, {});
  const auto under_file = write_figures(root / "file" / "plots", {{"a", a}}, Format::kPng);
  ASSERT_FALSE(under_file);
  EXPECT_NE(under_file.error().message.find("cannot create directory " +
                                            (root / "file" / "plots").string()),
            std::string::npos)
      << under_file.error().message;
  const auto is_file = write_figures(root / "file", {{"a", a}}, Format::kSvg);
  ASSERT_FALSE(is_file);
  EXPECT_NE(is_file.error().message.find("cannot create directory " + (root / "file").string()),
            std::string::npos)
      << is_file.error().message;
}

TEST_F(FigureFiles, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
  fs::create_directories(root / "a.png");  // a directory where the file should go
  const auto written = write_figures(root, {{"a", square(1, {})}}, Format::kPng);
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("cannot write " + (root / "a.png").string()),
            std::string::npos)
      << written.error().message;
}

}  // namespace
}  // namespace hoop::plot
