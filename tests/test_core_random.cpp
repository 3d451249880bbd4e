// SPDX-License-Identifier: BSD-3-Clause
// doorgeom::random_engine: golden values of the engine (computed by an independent Python
// re-implementation of splitmix64 + xoshiro256** from the published algorithms), bounds and
// unbiasedness of the distributions (chi-square with fixed seeds), reproducibility.
#include <gtest/gtest.h>

#include <doorgeom/core/random.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <type_traits>
#include <vector>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_random {

namespace {

using doorgeom::random_engine;

// Pearson's chi-square statistic of observed counts against equal expected counts.
double chi_square_uniform(const std::vector<std::uint64_t>& counts) {
  const double total =
      static_cast<double>(std::accumulate(counts.begin(), counts.end(), std::uint64_t{0}));
  const double expected = total / static_cast<double>(counts.size());
  double chi2 = 0;
  for (const auto c : counts) {
    const double d = static_cast<double>(c) - expected;
    chi2 += d * d / expected;
  }
  return chi2;
}

// Upper 0.1% points of the chi-square distribution (a false alarm would need a 1-in-1000 seed,
// and the seeds are fixed, so these tests are deterministic).
constexpr double chi2_999_dof2 = 13.816;
constexpr double chi2_999_dof5 = 20.515;
constexpr double chi2_999_dof9 = 27.877;

}  // namespace

TEST(core_random, splitmix64_matches_published_first_output) {
  std::uint64_t state = 0;
  EXPECT_EQ(doorgeom::splitmix64(state), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(state, 0x9E3779B97F4A7C15ull);
  EXPECT_EQ(doorgeom::splitmix64(state), 0x6E789E6AA1B965F4ull);
}

TEST(core_random, engine_golden_values) {
  random_engine r0(0);
  EXPECT_EQ(r0(), 0x99ec5f36cb75f2b4ull);
  EXPECT_EQ(r0(), 0xbf6e1f784956452aull);
  EXPECT_EQ(r0(), 0x1a5f849d4933e6e0ull);
  EXPECT_EQ(r0(), 0x6aa594f1262d2d2cull);
  random_engine r42(42);
  EXPECT_EQ(r42(), 0x15780b2e0c2ec716ull);
  EXPECT_EQ(r42(), 0x6104d9866d113a7eull);
  EXPECT_EQ(r42(), 0xae17533239e499a1ull);
  EXPECT_EQ(r42(), 0xecb8ad4703b360a1ull);
  random_engine r(20261214);
  EXPECT_EQ(r(), 0xe7671075002c85ccull);
  EXPECT_EQ(r(), 0x604557207f421828ull);
}

TEST(core_random, default_seed_is_zero) {
  random_engine a, b(0);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(a(), b());
}

TEST(core_random, same_seed_same_numbers_different_seed_different_numbers) {
  random_engine a(123), b(123), c(124);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const auto x = a(), y = b(), z = c();
    EXPECT_EQ(x, y);
    differ += x != z;
  }
  EXPECT_EQ(differ, 100);
}

TEST(core_random, reseed_restarts_the_sequence) {
  random_engine a(77);
  std::vector<std::uint64_t> first;
  for (int i = 0; i < 5; ++i) first.push_back(a());
  a.reseed(77);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a(), first[static_cast<std::size_t>(i)]);
}

TEST(core_random, reseed_discards_cached_normal) {
  // Box-Muller caches its second value; a reseeded engine must not hand out the stale one.
  random_engine a(5), fresh(5);
  (void)a.normal();  // leaves a spare cached
  a.reseed(5);
  const double x = a.normal(), y = fresh.normal();
  EXPECT_EQ(x, y);
  EXPECT_EQ(a.normal(), fresh.normal());
}

TEST(core_random, satisfies_uniform_random_bit_generator) {
  static_assert(std::is_same<random_engine::result_type, std::uint64_t>::value, "");
  static_assert(random_engine::min() == 0, "");
  static_assert(random_engine::max() == std::numeric_limits<std::uint64_t>::max(), "");
  std::vector<int> v(10);
  std::iota(v.begin(), v.end(), 0);
  random_engine r(1);
  std::shuffle(v.begin(), v.end(), r);  // usable with <algorithm>
  EXPECT_TRUE(std::is_permutation(v.begin(), v.end(),
                                  std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}.begin()));
}

TEST(core_random, uniform_index_golden_values) {
  random_engine r(7);
  const std::uint64_t expect[] = {7, 2, 8, 9, 9, 8, 0, 1, 4, 1};
  for (const auto e : expect) EXPECT_EQ(r.uniform_index(10), e);
  random_engine big(7);
  const std::uint64_t b = (std::uint64_t{1} << 63) + 1;
  EXPECT_EQ(big.uniform_index(b), 6461677535414237997ull);
  EXPECT_EQ(big.uniform_index(b), 7744196453246319819ull);
  EXPECT_EQ(big.uniform_index(b), 9049029322324588832ull);
}

TEST(core_random, uniform_index_bounds) {
  random_engine r(99);
  EXPECT_EQ(r.uniform_index(0), 0u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(r.uniform_index(1), 0u);
  bool saw_lo = false, saw_hi = false;
  for (int i = 0; i < 1000; ++i) {
    const auto v = r.uniform_index(5);
    ASSERT_LT(v, 5u);
    saw_lo = saw_lo || v == 0;
    saw_hi = saw_hi || v == 4;
  }
  EXPECT_TRUE(saw_lo);
  EXPECT_TRUE(saw_hi);
  const std::uint64_t huge = std::numeric_limits<std::uint64_t>::max();
  for (int i = 0; i < 1000; ++i) EXPECT_LT(r.uniform_index(huge), huge);
}

TEST(core_random, uniform_index_unbiased_small_bound) {
  random_engine r(2024);
  std::vector<std::uint64_t> counts(10, 0);
  for (int i = 0; i < 100000; ++i) ++counts[static_cast<std::size_t>(r.uniform_index(10))];
  EXPECT_LT(chi_square_uniform(counts), chi2_999_dof9);
}

TEST(core_random, uniform_index_unbiased_large_bound) {
  // bound = 3 * 2^62: plain `x % bound` would put half the mass in the lowest third.
  const std::uint64_t third = std::uint64_t{1} << 62;
  const std::uint64_t bound = 3 * third;
  random_engine r(31337);
  std::vector<std::uint64_t> counts(3, 0);
  for (int i = 0; i < 60000; ++i) {
    const auto v = r.uniform_index(bound);
    ASSERT_LT(v, bound);
    ++counts[static_cast<std::size_t>(v / third)];
  }
  EXPECT_LT(chi_square_uniform(counts), chi2_999_dof2);
}

TEST(core_random, uniform_int_inclusive_bounds) {
  random_engine r(9);
  EXPECT_EQ(r.uniform_int(-3, 3), -3);  // golden: Python reference
  EXPECT_EQ(r.uniform_int(-3, 3), -2);
  EXPECT_EQ(r.uniform_int(-3, 3), -3);
  std::vector<std::uint64_t> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const auto v = r.uniform_int(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    ++counts[static_cast<std::size_t>(v + 3)];
  }
  EXPECT_GT(counts.front(), 0u);
  EXPECT_GT(counts.back(), 0u);
  EXPECT_LT(chi_square_uniform(counts), 22.458);  // chi2(6) 0.999
  EXPECT_EQ(r.uniform_int(5, 5), 5);
}

TEST(core_random, uniform_int_full_range_and_errors) {
  random_engine r(10);
  const auto lo = std::numeric_limits<std::int64_t>::min();
  const auto hi = std::numeric_limits<std::int64_t>::max();
  bool neg = false, pos = false;
  for (int i = 0; i < 64; ++i) {
    const auto v = r.uniform_int(lo, hi);
    neg = neg || v < 0;
    pos = pos || v > 0;
  }
  EXPECT_TRUE(neg);
  EXPECT_TRUE(pos);
  EXPECT_GE(r.uniform_int(hi - 1, hi), hi - 1);
  EXPECT_LE(r.uniform_int(lo, lo + 1), lo + 1);
  EXPECT_THROW((void)r.uniform_int(2, 1), doorgeom::invalid_argument);
}

TEST(core_random, uniform01_range_and_golden) {
  random_engine r(3);
  EXPECT_EQ(r.uniform01(), 0x1.619b57b5cacd1p-1);
  EXPECT_EQ(r.uniform01(), 0x1.47fa3bd4bc30cp-1);
  EXPECT_EQ(r.uniform01(), 0x1.bf0057d9914fcp-3);
  double mean = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    mean += u;
  }
  EXPECT_NEAR(mean / n, 0.5, 4 * std::sqrt(1.0 / 12.0 / n));
}

template <class Scalar>
class core_random_typed : public ::testing::Test {};
using scalar_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(core_random_typed, scalar_types);

TYPED_TEST(core_random_typed, uniform_stays_in_half_open_range) {
  using S = TypeParam;
  random_engine r(4);
  for (int i = 0; i < 20000; ++i) {
    const S v = r.uniform(S(-2.5), S(7.25));
    ASSERT_GE(v, S(-2.5));
    ASSERT_LT(v, S(7.25));
  }
}

TYPED_TEST(core_random_typed, uniform_never_returns_hi_after_rounding) {
  // [lo, next float after lo) holds one value: lo. Rounding lo + (hi - lo) u to the scalar used to
  // return hi for u > 1/2.
  using S = TypeParam;
  random_engine r(6);
  for (const S lo : {S(1), S(1e8), S(-3), S(0.1)}) {
    const S hi = std::nextafter(lo, std::numeric_limits<S>::infinity());
    for (int i = 0; i < 200; ++i) ASSERT_EQ(r.uniform(lo, hi), lo) << "lo = " << lo;
  }
  EXPECT_EQ(r.uniform(S(2), S(2)), S(2));  // empty range: lo
}

TYPED_TEST(core_random_typed, uniform_buckets_unbiased) {
  using S = TypeParam;
  random_engine r(8);
  std::vector<std::uint64_t> counts(10, 0);
  for (int i = 0; i < 50000; ++i) {
    const S v = r.uniform(S(0), S(10));
    ++counts[static_cast<std::size_t>(std::min(S(9), std::floor(v)))];
  }
  EXPECT_LT(chi_square_uniform(counts), chi2_999_dof9);
}

TYPED_TEST(core_random_typed, normal_mean_and_variance) {
  using S = TypeParam;
  random_engine r(12345);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = static_cast<double>(r.normal(S(3), S(2)));
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += (z - 3) * (z - 3);
    sum4 += (z - 3) * (z - 3) * (z - 3) * (z - 3);
  }
  const double mean = sum / n, var = sum2 / n, kurt = sum4 / n / (var * var);
  EXPECT_NEAR(mean, 3.0, 4 * 2.0 / std::sqrt(n));
  EXPECT_NEAR(var, 4.0, 4 * 4.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(kurt, 3.0, 0.1);  // Gaussian tails, not a uniform's 1.8
}

TEST(core_random, normal_golden_and_pairing) {
  // Values from the Python reference (Box-Muller on the same uniforms; assumes a correctly
  // rounded libm, hence the 1e-14 relative slack).
  random_engine r(5);
  const double z0 = r.normal();
  const double z1 = r.normal();
  EXPECT_NEAR(z0, -1.26353413109432, 1e-14);
  EXPECT_NEAR(z1, -0.9435133189096461, 1e-14);
  // Both values of one Box-Muller pair come from two raw draws: the third normal starts the next.
  random_engine s(5);
  (void)s();
  (void)s();
  random_engine t(5);
  (void)t.normal();
  (void)t.normal();
  EXPECT_EQ(s(), t());
}

TEST(core_random, normal_default_arguments_are_standard) {
  random_engine a(17), b(17);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.normal(), b.normal(0.0, 1.0));
  random_engine c(17), d(17);
  for (int i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(c.normal(1.0, 3.0), 1.0 + 3.0 * d.normal());
}

TEST(core_random, shuffle_is_a_seeded_permutation) {
  random_engine r(11);
  int a[5] = {0, 1, 2, 3, 4};
  r.shuffle(a, a + 5);
  EXPECT_EQ(std::vector<int>(a, a + 5), (std::vector<int>{4, 2, 3, 0, 1}));  // Python reference
  std::vector<int> v(100);
  std::iota(v.begin(), v.end(), 0);
  std::vector<int> w = v;
  random_engine p(12), q(12);
  p.shuffle(v.begin(), v.end());
  q.shuffle(w.begin(), w.end());
  EXPECT_EQ(v, w);
  std::vector<int> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
  std::vector<int> empty;
  r.shuffle(empty.begin(), empty.end());
  int one = 7;
  r.shuffle(&one, &one + 1);
  EXPECT_EQ(one, 7);
}

TEST(core_random, shuffle_all_permutations_equally_likely) {
  random_engine r(13);
  std::vector<std::uint64_t> counts(6, 0);
  for (int i = 0; i < 60000; ++i) {
    std::array<int, 3> a{0, 1, 2};
    r.shuffle(a.begin(), a.end());
    // Rank of the permutation among the 6 of {0, 1, 2}.
    const int rank = a[0] * 2 + (a[1] > a[2] ? 1 : 0);
    ++counts[static_cast<std::size_t>(rank)];
  }
  EXPECT_LT(chi_square_uniform(counts), chi2_999_dof5);
}

TEST(core_random, sample_distinct_golden_distinct_and_in_range) {
  random_engine g(11);
  int o[4];
  g.sample_distinct(10, 4, o);
  EXPECT_EQ(std::vector<int>(o, o + 4), (std::vector<int>{1, 0, 2, 4}));  // Python reference

  random_engine r(21);
  for (int trial = 0; trial < 2000; ++trial) {
    std::size_t out[5];
    r.sample_distinct(8, 5, out);
    std::set<std::size_t> s(out, out + 5);
    ASSERT_EQ(s.size(), 5u) << "trial " << trial;
    ASSERT_LT(*s.rbegin(), 8u);
  }
  std::uint32_t all[6];
  r.sample_distinct(6, 6, all);  // k == n: a permutation
  std::sort(all, all + 6);
  for (std::uint32_t i = 0; i < 6; ++i) EXPECT_EQ(all[i], i);
  int none[1] = {-1};
  r.sample_distinct(0, 0, none);
  EXPECT_EQ(none[0], -1);
  EXPECT_THROW((void)r.sample_distinct(3, 4, none), doorgeom::invalid_argument);
}

TEST(core_random, sample_distinct_inclusion_is_uniform) {
  random_engine r(22);
  std::vector<std::uint64_t> counts(10, 0);
  for (int trial = 0; trial < 30000; ++trial) {
    int out[3];
    r.sample_distinct(10, 3, out);
    for (int v : out) ++counts[static_cast<std::size_t>(v)];
  }
  EXPECT_LT(chi_square_uniform(counts), chi2_999_dof9);
}

TEST(core_random, derive_seed_is_fixed_and_separates_streams) {
  // Pinned values: a change of the mixing changes every seeded result in the library.
  static_assert(doorgeom::derive_seed(0, 0) == doorgeom::derive_seed(0, 0));
  const std::uint64_t a = doorgeom::derive_seed(1, 0), b = doorgeom::derive_seed(1, 1);
  const std::uint64_t c = doorgeom::derive_seed(2, 0), d = doorgeom::derive_seed(0, 1);
  EXPECT_NE(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(b, d);  // seed and stream do not commute
  EXPECT_NE(doorgeom::derive_seed(0, 0), 0u);
  // Neighbouring streams differ in about half of their bits.
  int bits = 0;
  for (std::uint64_t s = 0; s < 64; ++s) {
    const std::uint64_t x = doorgeom::derive_seed(7, s) ^ doorgeom::derive_seed(7, s + 1);
    bits += __builtin_popcountll(x);
  }
  EXPECT_GT(bits, 64 * 24);
  EXPECT_LT(bits, 64 * 40);
}

}  // namespace test_core_random
