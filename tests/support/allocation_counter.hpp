// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Counts heap allocations made by this thread while a `count_allocations` scope is alive. The
// global operator new/delete replacements live in allocation_counter.cpp, linked into every test
// binary except sanitizer builds (where the counter never counts); outside a scope they only
// forward to malloc/free.
//
//   doorgeom::test::count_allocations scope;
//   detector.detect(frame, ws);                 // warm-up happened before the scope
//   EXPECT_EQ(scope.count(), 0u);

#include <cstddef>

namespace doorgeom::test {

inline std::size_t& thread_allocation_counter() noexcept {
  thread_local std::size_t n = 0;
  return n;
}
inline bool& thread_allocation_counting() noexcept {
  thread_local bool on = false;
  return on;
}

class count_allocations {
 public:
  count_allocations() noexcept : start_(thread_allocation_counter()) {
    thread_allocation_counting() = true;
  }
  ~count_allocations() { thread_allocation_counting() = false; }
  count_allocations(const count_allocations&) = delete;
  count_allocations& operator=(const count_allocations&) = delete;
  std::size_t count() const noexcept { return thread_allocation_counter() - start_; }

 private:
  std::size_t start_;
};

}  // namespace doorgeom::test
