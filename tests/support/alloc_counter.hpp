#pragma once
// Heap-allocation counter for tests: the test binary that links alloc_counter.cpp replaces
// the global operator new/delete family and counts every allocation made while a
// ScopedAllocationCount is alive on any thread.

#include <cstddef>

namespace mcc::test {

// Number of allocations since the counter was last armed.
std::size_t allocation_count() noexcept;

class ScopedAllocationCount {
 public:
  ScopedAllocationCount() noexcept;
  ~ScopedAllocationCount();
  ScopedAllocationCount(const ScopedAllocationCount&) = delete;
  ScopedAllocationCount& operator=(const ScopedAllocationCount&) = delete;
  std::size_t count() const noexcept { return allocation_count(); }
};

}  // namespace mcc::test
