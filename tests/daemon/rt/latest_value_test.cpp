#include "daemon/rt/latest_value.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>

#include "tests/daemon/rt/hammer.hpp"

namespace hoop::daemon::rt {
namespace {

// Many words, so that a read overlapping a store would mix two of them.
struct Payload {
  std::array<std::uint64_t, 24> word{};
};

struct Odd {  // not a multiple of the word size
  char text[13] = {};
};

TEST(LatestValue, HoldsTheDefaultUntilTheFirstStore) {
  LatestValue<Payload> board;
  EXPECT_EQ(board.version(), 0u);
  std::uint64_t version = 99;
  EXPECT_EQ(board.load(version).word, Payload{}.word);
  EXPECT_EQ(version, 0u);
}

TEST(LatestValue, ReturnsTheLatestStore) {
  LatestValue<Odd> board;
  board.store(Odd{"first"});
  board.store(Odd{"second value"});
  std::uint64_t version = 0;
  EXPECT_STREQ(board.load(version).text, "second value");
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(board.version(), 2u);
}

struct ReaderTally {
  std::uint64_t loads = 0;
  std::uint64_t torn = 0;                 // words of one value that differ
  std::uint64_t mislabeled = 0;           // value is not that of the version it came with
  std::uint64_t backwards = 0;            // an older value after a newer one
  std::atomic<std::uint64_t> changes{0};  // values seen: proof the reads raced the writes
};

constexpr std::uint64_t kEnoughChanges = 300;

TEST(LatestValue, ReadersNeverSeeATornOrOlderValueWhileTheWriterStores) {
  LatestValue<Payload> board;
  std::uint64_t stores = 0;
  std::array<ReaderTally, 2> tally{};
  testing::hammer(
      [&](const std::atomic<bool>& stop) {
        Payload p;
        while (!stop.load(std::memory_order_relaxed)) {
          ++stores;
          p.word.fill(stores);
          board.store(p);
        }
      },
      [&](const std::atomic<bool>& stop, int reader) {
        ReaderTally& t = tally[static_cast<std::size_t>(reader)];
        std::uint64_t last = 0;
        while (!stop.load(std::memory_order_relaxed)) {
          std::uint64_t version = 0;
          const Payload p = board.load(version);
          ++t.loads;
          for (std::uint64_t w : p.word) t.torn += w != p.word[0] ? 1 : 0;
          if (p.word[0] != version) ++t.mislabeled;
          if (version < last) ++t.backwards;
          if (version != last) t.changes.store(t.changes.load() + 1, std::memory_order_relaxed);
          last = version;
        }
      },
      2,
      [&] {
        return tally[0].changes.load() >= kEnoughChanges &&
               tally[1].changes.load() >= kEnoughChanges;
      });
  for (const ReaderTally& t : tally) {
    EXPECT_EQ(t.torn, 0u);
    EXPECT_EQ(t.mislabeled, 0u);
    EXPECT_EQ(t.backwards, 0u);
    EXPECT_GE(t.changes.load(), kEnoughChanges)
        << "of " << t.loads << " loads, " << stores << " stores";
  }
  EXPECT_EQ(board.version(), stores);
  EXPECT_EQ(board.load().word[5], stores);
}

}  // namespace
}  // namespace hoop::daemon::rt
