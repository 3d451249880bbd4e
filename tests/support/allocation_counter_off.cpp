// SPDX-License-Identifier: BSD-3-Clause
// Sanitizer builds keep the sanitizer's allocator: the counters exist but never count, and tests
// that need them skip (see DOORGEOM_NO_ALLOCATION_COUNTER).
#include "allocation_counter.hpp"

namespace doorgeom::test {
std::size_t& thread_allocation_counter() noexcept {
  thread_local std::size_t n = 0;
  return n;
}
bool& thread_allocation_counting() noexcept {
  thread_local bool on = false;
  return on;
}
}  // namespace doorgeom::test
