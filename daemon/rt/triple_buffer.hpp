#pragma once
// Hands whole values from one writer thread to one reader thread, wait-free on both sides:
// three preallocated slots, one the writer's, one the reader's, and one in the middle that
// changes hands by an atomic exchange of its index. This is how a value too large to copy
// under a seqlock moves (the planner's trajectory to the control task): the reader keeps
// using its slot, undisturbed, for as long as it likes.
//
// The slots are copies of a prototype, so a T holding containers sized at construction keeps
// their capacity: copy-assigning a value of the same sizes into write_slot() allocates
// nothing, and neither does anything else here.

#include <atomic>
#include <cstdint>

namespace hoop::daemon::rt {

template <class T>
class TripleBuffer {
 public:
  explicit TripleBuffer(const T& prototype = T{}) : slots_{prototype, prototype, prototype} {}
  TripleBuffer(const TripleBuffer&) = delete;
  TripleBuffer& operator=(const TripleBuffer&) = delete;

  // Writer side. The slot holds an older value (whatever the reader last gave back):
  // overwrite all of it before publish().
  T& write_slot() { return slots_[write_]; }
  // Makes the write slot the newest value and takes the middle one as the next write slot.
  void publish() {
    // Counted first, so a reader holding value number n finds published() >= n.
    published_.store(published_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    write_ = middle_.exchange(write_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }

  // Reader side. Takes the newest published value into the read slot; false (and the read
  // slot unchanged) when nothing was published since the last update.
  bool update() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    read_ = middle_.exchange(read_, std::memory_order_acq_rel) & kIndex;
    return true;
  }
  // The value taken by the last update() that returned true (the prototype before that).
  const T& read() const { return slots_[read_]; }

  // Any thread: how many times publish() has run (or is running).
  std::uint64_t published() const { return published_.load(std::memory_order_relaxed); }

 private:
  // The middle word: the index of the middle slot, and whether the writer has put a value
  // there that the reader has not taken yet.
  static constexpr unsigned kIndex = 3;
  static constexpr unsigned kFresh = 4;

  T slots_[3];
  unsigned write_ = 0;             // the writer's alone
  alignas(64) unsigned read_ = 1;  // the reader's alone
  alignas(64) std::atomic<unsigned> middle_{2};
  alignas(64) std::atomic<std::uint64_t> published_{0};
};

}  // namespace hoop::daemon::rt
