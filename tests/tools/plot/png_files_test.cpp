#include "tools/hoopsim/plot/png_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "tools/hoopsim/plot/png.hpp"

namespace hoop::plot {
namespace {

namespace fs = std::filesystem;

class PngFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() /
           ("hoop_png_files_" + std::to_string(getpid()) + "_" +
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

TEST_F(PngFiles, CreatesTheMissingDirectoryAndWritesEachImage) {
  const Image a(4, 3, {1, 2, 3}), b(2, 2, {9, 9, 9});
  const fs::path dir = root / "new" / "plots";
  const auto written = write_pngs(dir, {{"a.png", a}, {"b.png", b}});
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(*written, (std::vector<fs::path>{dir / "a.png", dir / "b.png"}));
  EXPECT_EQ(read(dir / "a.png"), encode_png(a));
  EXPECT_EQ(read(dir / "b.png"), encode_png(b));
}

TEST_F(PngFiles, ADirectoryThatCannotBeCreatedIsAnErrorNamingIt) {
  std::ofstream(root / "file") << "x";
  const auto under_file = write_pngs(root / "file" / "plots", {{"a.png", Image(1, 1, {})}});
  ASSERT_FALSE(under_file);
  EXPECT_NE(under_file.error().message.find("cannot create directory " +
                                            (root / "file" / "plots").string()),
            std::string::npos)
      << under_file.error().message;
  const auto is_file = write_pngs(root / "file", {{"a.png", Image(1, 1, {})}});
  ASSERT_FALSE(is_file);
  EXPECT_NE(is_file.error().message.find((root / "file").string()), std::string::npos);
}

TEST_F(PngFiles, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
  fs::create_directories(root / "a.png");  // a directory where the file should go
  const auto written = write_pngs(root, {{"a.png", Image(1, 1, {})}});
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("cannot write " + (root / "a.png").string()),
            std::string::npos)
      << written.error().message;
}

}  // namespace
}  // namespace hoop::plot
