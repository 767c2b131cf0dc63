#include "daemon/rt/triple_buffer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "tests/daemon/rt/hammer.hpp"

namespace hoop::daemon::rt {
namespace {

// Like a trajectory: a container sized once, then overwritten in place.
struct Trajectory {
  std::vector<std::uint64_t> knots;
};

Trajectory sized(std::uint64_t value) {
  return {std::vector<std::uint64_t>(64, value)};
}

TEST(TripleBuffer, UpdateTakesOnlyTheNewestPublishedValue) {
  TripleBuffer<Trajectory> buffer(sized(0));
  EXPECT_FALSE(buffer.update());
  EXPECT_EQ(buffer.read().knots, sized(0).knots);
  buffer.write_slot() = sized(1);
  buffer.publish();
  buffer.write_slot() = sized(2);
  buffer.publish();
  EXPECT_EQ(buffer.published(), 2u);
  ASSERT_TRUE(buffer.update());
  EXPECT_EQ(buffer.read().knots, sized(2).knots);
  EXPECT_FALSE(buffer.update());
  EXPECT_EQ(buffer.read().knots, sized(2).knots);
}

// The addresses of the knot storage seen through either side; more than the three made at
// construction would mean a slot was reallocated.
struct Addresses {
  std::array<const std::uint64_t*, 8> seen{};
  std::size_t count = 0;
  void note(const std::uint64_t* p) {
    if (std::find(seen.begin(), seen.begin() + count, p) != seen.begin() + count) return;
    if (count < seen.size()) seen[count] = p;
    ++count;
  }
};

TEST(TripleBuffer, ReaderTakesWholeValuesInOrderWithoutReallocation) {
  TripleBuffer<Trajectory> buffer(sized(0));
  Addresses writer_saw;
  Addresses reader_saw;
  std::uint64_t publishes = 0;
  std::atomic<std::uint64_t> updates{0};
  std::uint64_t torn = 0, not_newer = 0, ahead_of_count = 0;
  constexpr std::uint64_t kEnoughUpdates = 300;
  testing::hammer(
      [&](const std::atomic<bool>& stop) {
        Trajectory source = sized(0);
        while (!stop.load(std::memory_order_relaxed)) {
          ++publishes;
          std::fill(source.knots.begin(), source.knots.end(), publishes);
          Trajectory& slot = buffer.write_slot();
          slot = source;
          writer_saw.note(slot.knots.data());
          buffer.publish();
        }
      },
      [&](const std::atomic<bool>& stop, int) {
        std::uint64_t last = 0;
        while (!stop.load(std::memory_order_relaxed)) {
          if (!buffer.update()) continue;
          const Trajectory& t = buffer.read();
          reader_saw.note(t.knots.data());
          updates.store(updates.load() + 1, std::memory_order_relaxed);
          const std::uint64_t value = t.knots.front();
          for (std::uint64_t k : t.knots) torn += k != value ? 1 : 0;
          if (value <= last) ++not_newer;
          if (value > buffer.published()) ++ahead_of_count;
          last = value;
        }
      },
      1, [&] { return updates.load() >= kEnoughUpdates; });
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(not_newer, 0u);
  EXPECT_EQ(ahead_of_count, 0u);
  EXPECT_GE(updates.load(), kEnoughUpdates) << "of " << publishes << " publishes";
  EXPECT_EQ(buffer.published(), publishes);

  Addresses all = writer_saw;
  for (std::size_t i = 0; i < std::min(reader_saw.count, reader_saw.seen.size()); ++i) {
    all.note(reader_saw.seen[i]);
  }
  EXPECT_EQ(all.count, 3u);
  // Whatever the reader last took, the newest value is one update() away.
  buffer.update();
  EXPECT_EQ(buffer.read().knots.back(), publishes);
}

}  // namespace
}  // namespace hoop::daemon::rt
