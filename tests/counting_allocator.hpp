#pragma once
// Counts heap allocations, to prove that a real-time path makes none. Link
// tests/counting_allocator.cpp into a test executable of its own: it replaces the global
// operator new for the whole binary.

#include <cstddef>

namespace hoop::testing {

// Allocations made since the program started (all threads).
std::size_t allocation_count();
// Allocations made by the calling thread since it started.
std::size_t thread_allocation_count();

// Counts the allocations made while it lives.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocation_count()) {}
  std::size_t count() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace hoop::testing
