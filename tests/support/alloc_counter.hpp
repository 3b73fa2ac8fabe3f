#pragma once
// Counts heap allocations made by the current thread while a guard is alive. The counting
// interposes malloc/calloc/realloc/memalign/posix_memalign/aligned_alloc and operator new
// (alloc_counter.cpp is linked into every test executable as an object file); under
// AddressSanitizer it counts through the sanitizer's allocation hook instead.
//
//   mcid::test::AllocationCounter count;
//   for (int i = 0; i < 1000; ++i) tick();
//   EXPECT_EQ(count.allocations(), 0);

#include <cstddef>

namespace mcid::test {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Allocations by this thread since construction.
  std::size_t allocations() const;

 private:
  std::size_t start_;
  bool was_counting_;
};

}  // namespace mcid::test
