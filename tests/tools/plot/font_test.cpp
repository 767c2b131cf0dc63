#include "tools/hoopsim/plot/font.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace hoop::plot {
namespace {

TEST(Font, HasEveryCharacterTheFiguresUse) {
  const std::string needed =
      "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ -.()/:%,;'_+=<>[]!?";
  for (const char c : needed) EXPECT_TRUE(font::has_glyph(c)) << "'" << c << "'";
}

TEST(Font, GlyphsAreDistinctAndInsideTheirCells) {
  std::set<font::Glyph> seen;
  for (int c = 33; c < 127; ++c) {
    const char ch = static_cast<char>(c);
    if (!font::has_glyph(ch)) continue;
    const font::Glyph& g = font::glyph(ch);
    EXPECT_TRUE(seen.insert(g).second) << "'" << ch << "' looks like another glyph";
    int ink = 0;
    for (const std::uint8_t row : g) {
      EXPECT_EQ(row >> font::kWidth, 0) << "'" << ch << "'";
      ink += row != 0;
    }
    EXPECT_GT(ink, 0) << "'" << ch << "' is blank";
  }
  for (const std::uint8_t row : font::glyph(' ')) EXPECT_EQ(row, 0);
}

TEST(Font, OnlyDescendersUseTheRowsBelowTheBaseline) {
  const std::string descenders = "gjpqy,;_";
  for (int c = 32; c < 127; ++c) {
    const char ch = static_cast<char>(c);
    if (!font::has_glyph(ch)) continue;
    const font::Glyph& g = font::glyph(ch);
    const bool below = g[7] != 0 || g[8] != 0;
    EXPECT_EQ(below, descenders.find(ch) != std::string::npos) << "'" << ch << "'";
  }
}

TEST(Font, UnknownCharactersDrawAsAQuestionMark) {
  EXPECT_FALSE(font::has_glyph('\x01'));
  EXPECT_FALSE(font::has_glyph('\xC3'));
  EXPECT_EQ(font::glyph('\x01'), font::glyph('?'));
  EXPECT_EQ(font::glyph('\xC3'), font::glyph('?'));
}

TEST(Font, TextWidthCountsAdvancesWithoutTheLastGap) {
  EXPECT_EQ(font::text_width("", 2), 0);
  EXPECT_EQ(font::text_width("a", 1), 5);
  EXPECT_EQ(font::text_width("abc", 2), (3 * 6 - 1) * 2);
}

}  // namespace
}  // namespace hoop::plot
