// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// A portable, seeded random engine with its own distributions.
///
/// The engine is xoshiro256** (Blackman and Vigna, 2018) seeded through splitmix64; the
/// distributions are written here rather than taken from <random>, whose
/// `uniform_int_distribution` and `normal_distribution` differ between standard libraries. The same
/// seed therefore gives the same numbers with libstdc++, libc++ and MSVC (floating-point results
/// assume IEEE-754 and a correctly rounded `std::log`/`std::sqrt`/`std::cos`, as on glibc).
/// Every randomized algorithm in doorgeom takes a seed and builds one of these.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "doorgeom/core/check.hpp"

namespace doorgeom {

/// One step of splitmix64 (Steele, Lea, Flood 2014): advances `state` and returns a mixed value.
constexpr std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// xoshiro256** engine; satisfies UniformRandomBitGenerator, so it also plugs into <random>
/// and <algorithm> (though doorgeom never relies on their distributions).
class random_engine {
 public:
  using result_type = std::uint64_t;

  explicit random_engine(std::uint64_t seed = 0) noexcept { reseed(seed); }

  /// Restart the sequence from `seed` (also drops a cached normal deviate, so a reseeded engine
  /// behaves exactly like a new one).
  void reseed(std::uint64_t seed) noexcept {
    std::uint64_t sm = seed;
    for (auto& word : s_) word = splitmix64(sm);
    has_spare_ = false;
  }

  static constexpr result_type min() noexcept { return 0; }
  static constexpr result_type max() noexcept { return std::numeric_limits<result_type>::max(); }

  result_type operator()() noexcept {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform integer in [0, bound) without modulo bias (Lemire's multiply-shift with rejection).
  /// `bound == 0` returns 0.
  std::uint64_t uniform_index(std::uint64_t bound) noexcept {
    if (bound == 0) return 0;
    // 128-bit product via two 64-bit halves keeps this portable (no __int128 on MSVC).
    std::uint64_t x = (*this)();
    std::uint64_t hi, lo;
    mul128(x, bound, hi, lo);
    if (lo < bound) {
      const std::uint64_t threshold = (0 - bound) % bound;
      while (lo < threshold) {
        x = (*this)();
        mul128(x, bound, hi, lo);
      }
    }
    return hi;
  }

  /// Uniform integer in [lo, hi] (inclusive). Throws if lo > hi.
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) {
    DOORGEOM_CHECK(lo <= hi, "uniform_int: lo must be <= hi");
    const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
    if (span == std::numeric_limits<std::uint64_t>::max())
      return static_cast<std::int64_t>((*this)());
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + uniform_index(span + 1));
  }

  /// Uniform double in [0, 1) with 53 random bits.
  double uniform01() noexcept { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  /// Uniform real in [lo, hi) (lo when lo == hi). Rounding lo + (hi - lo) u to `Scalar` can give
  /// hi itself; such a draw is mapped to the largest Scalar below hi, so hi is never returned.
  template <class Scalar = double>
  Scalar uniform(Scalar lo, Scalar hi) noexcept {
    const Scalar r =
        static_cast<Scalar>(static_cast<double>(lo) +
                            (static_cast<double>(hi) - static_cast<double>(lo)) * uniform01());
    return (r < hi || !(lo < hi)) ? r : std::nextafter(hi, lo);
  }

  /// Normal deviate N(mean, stddev^2) by the Box-Muller transform (one value per call; the
  /// partner value is cached, so sequences stay reproducible as long as calls are identical).
  template <class Scalar = double>
  Scalar normal(Scalar mean = Scalar(0), Scalar stddev = Scalar(1)) noexcept {
    double z;
    if (has_spare_) {
      z = spare_;
      has_spare_ = false;
    } else {
      double u1 = uniform01();
      while (u1 <= 0.0) u1 = uniform01();
      const double u2 = uniform01();
      const double r = std::sqrt(-2.0 * std::log(u1));
      const double theta = 6.283185307179586476925286766559 * u2;
      z = r * std::cos(theta);
      spare_ = r * std::sin(theta);
      has_spare_ = true;
    }
    return static_cast<Scalar>(static_cast<double>(mean) + static_cast<double>(stddev) * z);
  }

  /// Fisher-Yates shuffle of [first, last) using uniform_index.
  template <class RandomIt>
  void shuffle(RandomIt first, RandomIt last) noexcept {
    const auto n = static_cast<std::uint64_t>(last - first);
    for (std::uint64_t i = n; i > 1; --i) {
      const std::uint64_t j = uniform_index(i);
      auto tmp = first[static_cast<std::ptrdiff_t>(i - 1)];
      first[static_cast<std::ptrdiff_t>(i - 1)] = first[static_cast<std::ptrdiff_t>(j)];
      first[static_cast<std::ptrdiff_t>(j)] = tmp;
    }
  }

  /// Draw `k` distinct indices from [0, n) into out[0..k) (Floyd's algorithm for small k, no
  /// allocation; O(k^2), meant for RANSAC minimal samples). Throws if k > n.
  template <class Index>
  void sample_distinct(std::uint64_t n, std::size_t k, Index* out) {
    DOORGEOM_CHECK(k <= n, "sample_distinct: k must be <= n");
    std::size_t filled = 0;
    for (std::uint64_t j = n - k; j < n; ++j) {
      const auto t = static_cast<Index>(uniform_index(j + 1));
      bool seen = false;
      for (std::size_t i = 0; i < filled; ++i) seen = seen || (out[i] == t);
      out[filled++] = seen ? static_cast<Index>(j) : t;
    }
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept {
    return (x << k) | (x >> (64 - k));
  }
  static void mul128(std::uint64_t a, std::uint64_t b, std::uint64_t& hi,
                     std::uint64_t& lo) noexcept {
    const std::uint64_t a_lo = a & 0xFFFFFFFFull, a_hi = a >> 32;
    const std::uint64_t b_lo = b & 0xFFFFFFFFull, b_hi = b >> 32;
    const std::uint64_t p0 = a_lo * b_lo, p1 = a_lo * b_hi, p2 = a_hi * b_lo, p3 = a_hi * b_hi;
    const std::uint64_t mid = (p0 >> 32) + (p1 & 0xFFFFFFFFull) + (p2 & 0xFFFFFFFFull);
    lo = (mid << 32) | (p0 & 0xFFFFFFFFull);
    hi = p3 + (p1 >> 32) + (p2 >> 32) + (mid >> 32);
  }

  std::uint64_t s_[4]{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// The seed of an independent stream number `stream` derived from a user's `seed` (one per
/// cluster, per frame, per hypothesis...): two splitmix64 rounds over seed and stream, so that
/// nearby seeds and nearby streams give unrelated sequences. The one way doorgeom mixes seeds.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) noexcept {
  std::uint64_t s = seed ^ (stream * 0xD1B54A32D192ED03ull);
  const std::uint64_t a = splitmix64(s);
  s ^= a;
  return splitmix64(s);
}

}  // namespace doorgeom
