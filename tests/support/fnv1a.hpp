// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// FNV-1a (64 bit), for tests that pin an output by its hash, and whether this platform's
// floating-point results are the ones such hashes were taken on.
#include <cstddef>
#include <cstdint>

namespace doorgeom::test {

/// FNV-1a (64 bit): feed bytes, read `h`.
struct fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add_bytes(const void* data, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
};

/// Pinned floating-point outputs are x86-64 SSE2 ones: where the compiler may fuse multiply-adds
/// (FMA targets, other architectures) their last bits may differ.
#if defined(__x86_64__) && !defined(__FMA__)
inline constexpr bool pinned_float_platform = true;
#else
inline constexpr bool pinned_float_platform = false;
#endif

}  // namespace doorgeom::test
