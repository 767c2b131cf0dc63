#include "daemon/control/line_framer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hoop::control_socket {
namespace {

// Feeds `chunks` one after another and returns what came out: lines, and "<long>" markers.
std::vector<std::string> frame(std::size_t max_line, const std::vector<std::string>& chunks,
                               LineFramer* keep = nullptr) {
  LineFramer local(max_line);
  LineFramer& framer = keep ? *keep : local;
  std::vector<std::string> out;
  for (const auto& chunk : chunks) {
    framer.feed(
        chunk,
        [&](std::string_view line) {
          out.emplace_back(line);
          return true;
        },
        [&] {
          out.emplace_back("<long>");
          return true;
        });
  }
  return out;
}

using Lines = std::vector<std::string>;

TEST(ControlLineFramer, SplitsLinesWhereverTheChunksBreak) {
  EXPECT_EQ(frame(100, {"a\nbb\n", "c", "cc\n\n"}), (Lines{"a", "bb", "ccc", ""}));
  EXPECT_EQ(frame(100, {"x\r\n", "y\r", "\n"}), (Lines{"x", "y"}));
}

TEST(ControlLineFramer, ALineOfExactlyTheLimitPasses) {
  EXPECT_EQ(frame(4, {"abcd\n"}), (Lines{"abcd"}));
  EXPECT_EQ(frame(4, {"ab", "cd", "\n"}), (Lines{"abcd"}));
  EXPECT_EQ(frame(4, {"abcde\n"}), (Lines{"<long>"}));
}

TEST(ControlLineFramer, AnOverlongLineIsReportedOnceAtOnceAndSkipped) {
  LineFramer framer(4);
  EXPECT_EQ(frame(4, {"abcdef"}, &framer), (Lines{"<long>"}));  // before its newline arrives
  EXPECT_TRUE(framer.mid_line());
  EXPECT_EQ(frame(4, {"ghijklmnop", "qrstuvwxyz"}, &framer), Lines{});
  EXPECT_EQ(frame(4, {"xyz\nok\n"}, &framer), (Lines{"ok"}));
  EXPECT_FALSE(framer.mid_line());
  EXPECT_EQ(frame(4, {"toolong\nok\n", "alsotoolong\n"}), (Lines{"<long>", "ok", "<long>"}));
}

TEST(ControlLineFramer, KnowsWhenALineIsHalfWay) {
  LineFramer framer(100);
  EXPECT_FALSE(framer.mid_line());
  frame(100, {"{\"v\":1"}, &framer);
  EXPECT_TRUE(framer.mid_line());
  EXPECT_EQ(frame(100, {"}\n"}, &framer), (Lines{"{\"v\":1}"}));
  EXPECT_FALSE(framer.mid_line());
}

TEST(ControlLineFramer, StopsWhenTheCallbackSaysSo) {
  LineFramer framer(100);
  Lines out;
  framer.feed(
      "a\nb\nc\n",
      [&](std::string_view line) {
        out.emplace_back(line);
        return out.size() < 2;
      },
      [] { return true; });
  EXPECT_EQ(out, (Lines{"a", "b"}));
}

}  // namespace
}  // namespace hoop::control_socket
