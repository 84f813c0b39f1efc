#pragma once
// Counting heap allocations in a test, for "no allocation per frame" checks.
// Linking tests/support/allocation_counter.cpp into a test binary replaces the
// global operator new (every form) and, on glibc without a sanitizer (which
// owns malloc itself), malloc, calloc and realloc too, since Eigen allocates
// with malloc. Each allocation counts once, and only while a counter is alive.

namespace handloco::test {

class AllocationCounter {
 public:
  AllocationCounter();   // starts counting from zero
  ~AllocationCounter();  // stops counting
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long count() const;  // allocations since construction
};

// Whether malloc is counted in this build (else operator new only).
bool counts_malloc();

}  // namespace handloco::test
