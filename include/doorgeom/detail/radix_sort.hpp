// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Internal: the stable LSD radix sort of (64-bit key, 32-bit value) pairs that voxel_grid,
/// grid_index and region_growing use to order cells and seeds deterministically.

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace doorgeom {
namespace detail {

/// Number of bits needed to hold values < n (n >= 1).
inline int bits_for(std::uint64_t n) noexcept {
  int b = 0;
  while (b < 64 && (n - 1) >> b) ++b;
  return b;
}

/// LSD radix sort of (key, value) pairs on the low `bits` bits of the key, 11 bits per pass.
/// `tmp` is scratch of the same size. Stable; the result is in `a`.
inline void radix_sort_pairs(std::vector<std::pair<std::uint64_t, std::uint32_t>>& a,
                             std::vector<std::pair<std::uint64_t, std::uint32_t>>& tmp, int bits) {
  const std::size_t n = a.size();
  if (n < 2 || bits <= 0) return;
  if (n < 256) {  // insertion sort: stable, in place (no temporary buffer)
    for (std::size_t i = 1; i < n; ++i) {
      const auto v = a[i];
      std::size_t j = i;
      for (; j > 0 && v.first < a[j - 1].first; --j) a[j] = a[j - 1];
      a[j] = v;
    }
    return;
  }
  tmp.resize(n);
  constexpr int digit = 11;
  constexpr std::size_t buckets = std::size_t(1) << digit;
  std::array<std::uint32_t, buckets> count;
  for (int shift = 0; shift < bits; shift += digit) {
    count.fill(0);
    for (std::size_t i = 0; i < n; ++i) ++count[(a[i].first >> shift) & (buckets - 1)];
    std::uint32_t sum = 0;
    for (auto& c : count) {
      const std::uint32_t t = c;
      c = sum;
      sum += t;
    }
    for (std::size_t i = 0; i < n; ++i) tmp[count[(a[i].first >> shift) & (buckets - 1)]++] = a[i];
    a.swap(tmp);
  }
}

}  // namespace detail
}  // namespace doorgeom
