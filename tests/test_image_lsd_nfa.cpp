// SPDX-License-Identifier: BSD-3-Clause
// LSD step 6, the NFA of a rectangle (IPOL 2012 §4.6; detail/lsd/nfa.hpp, nfa_batch.hpp):
// -log10 NFA = -(log10 N_T + log10 B(n, k, p)), N_T = 11 (N M)^{5/2}, against the formula summed
// directly; n counts the pixel centres inside the rectangle, k those aligned within p π; the
// batched count of §4.8's variants equals the single count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <doorgeom/core/constants.hpp>
#include <doorgeom/detail/lsd/nfa.hpp>
#include <doorgeom/detail/lsd/nfa_batch.hpp>

#include "lsd_grid_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_nfa {

using namespace doorgeom;

namespace {

const double deg = constants<double>::deg_to_rad();

// log10 sum_{i=k}^{n} C(n, i) p^i (1 - p)^(n - i), summed term by term in long double.
double direct_log10_tail(int n, int k, double p) {
  long double sum = 0;
  for (int i = k; i <= n; ++i) {
    const long double lc =
        std::lgamma(n + 1.0L) - std::lgamma(i + 1.0L) - std::lgamma(n - i + 1.0L);
    sum += std::exp(lc + i * std::log(static_cast<long double>(p)) +
                    (n - i) * std::log1p(-static_cast<long double>(p)));
  }
  return static_cast<double>(std::log10(sum));
}

// A 20 x 10 grid, every pixel at 90° (not aligned with a horizontal rectangle); `aligned` pixels
// at 0°.
detail::lsd_grid grid_with(const std::vector<std::pair<int, int>>& aligned) {
  auto g = test_lsd::empty_grid(20, 10);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 19; ++x) test_lsd::set_pixel(g, x, y, 90 * deg);
  for (const auto& a : aligned) test_lsd::set_pixel(g, a.first, a.second, 0.0);
  return g;
}

// Horizontal rectangle with pixel centres x = 6..14, y = 4..6 inside: n = 27.
detail::lsd_rect known_rect(double p) {
  detail::lsd_rect r;
  r.cx = 10;
  r.cy = 5;
  r.dx = 1;
  r.dy = 0;
  r.lmin = -4;
  r.lmax = 4;
  r.wmin = -1;
  r.wmax = 1;
  r.p = p;
  return r;
}

double expected(int n, int k, double p) {
  const double log_nt = std::log10(11.0) + 2.5 * std::log10(20.0 * 10.0);
  return -(log_nt + direct_log10_tail(n, k, p));
}

}  // namespace

TEST(image_lsd_nfa, binomial_tail_matches_the_sum) {
  for (int n : {1, 5, 27, 200})
    for (int k : {1, n / 3 + 1, n})
      for (double p : {0.125, 0.0625, 0.4}) {
        EXPECT_NEAR(detail::log10_binomial_tail(n, k, p), direct_log10_tail(n, k, p), 1e-6)
            << n << " " << k << " " << p;
      }
  EXPECT_EQ(detail::log10_binomial_tail(10, 0, 0.125), 0.0);  // B(n, 0, p) = 1
  EXPECT_EQ(detail::log10_binomial_tail(10, 11, 0.125), -std::numeric_limits<double>::infinity());
  // With a ln(i!) table: the same value.
  std::vector<double> lf{0.0};
  for (int i = 1; i <= 30; ++i) lf.push_back(lf.back() + std::log(static_cast<double>(i)));
  EXPECT_NEAR(detail::log10_binomial_tail(27, 10, 0.125, lf.data()),
              detail::log10_binomial_tail(27, 10, 0.125), 1e-12);
}

TEST(image_lsd_nfa, known_rectangle_against_the_formula) {
  // 10 of the 27 pixels aligned, and aligned pixels outside the rectangle that must not count.
  std::vector<std::pair<int, int>> a;
  for (int x = 6; x <= 14; ++x) a.push_back({x, 5});
  a.push_back({6, 4});
  a.push_back({5, 5});   // left of lmin
  a.push_back({15, 5});  // right of lmax
  a.push_back({10, 3});  // above wmin
  a.push_back({10, 7});  // below wmax
  const auto g = grid_with(a);
  detail::lsd_nfa_tables t;
  t.log_factorial.reserve(1024);
  detail::prepare_nfa(t, 20, 10, 0.125);
  EXPECT_DOUBLE_EQ(t.log_nt, std::log10(11.0) + 2.5 * std::log10(200.0));
  EXPECT_NEAR(detail::rect_log_nfa(g, t, known_rect(0.125)), expected(27, 10, 0.125), 1e-6);
  // A finer precision: the same pixels are aligned within p π / 2 too.
  EXPECT_NEAR(detail::rect_log_nfa(g, t, known_rect(0.0625)), expected(27, 10, 0.0625), 1e-6);
}

TEST(image_lsd_nfa, alignment_is_within_p_pi) {
  // Pixels at 20° are aligned with p = 1/8 (22.5°), not with p = 1/16 (11.25°).
  std::vector<std::pair<int, int>> none;
  auto g = grid_with(none);
  for (int x = 6; x <= 14; ++x) test_lsd::set_pixel(g, x, 5, 20 * deg);
  detail::lsd_nfa_tables t;
  detail::prepare_nfa(t, 20, 10, 0.125);
  EXPECT_NEAR(detail::rect_log_nfa(g, t, known_rect(0.125)), expected(27, 9, 0.125), 1e-6);
  EXPECT_NEAR(detail::rect_log_nfa(g, t, known_rect(0.0625)), -t.log_nt, 1e-12);  // k = 0
}

TEST(image_lsd_nfa, no_angle_pixels_never_count_as_aligned) {
  // p = 0.6: cos(p π) < 0, so a zero vector would pass the dot-product test; no-angle pixels are
  // excluded by their status.
  auto g = test_lsd::empty_grid(20, 10);  // all "no angle"
  for (int x = 6; x <= 10; ++x) test_lsd::set_pixel(g, x, 5, 0.0);
  detail::lsd_nfa_tables t;
  detail::prepare_nfa(t, 20, 10, 0.6);
  EXPECT_NEAR(detail::rect_log_nfa(g, t, known_rect(0.6)), expected(27, 5, 0.6), 1e-6);
}

TEST(image_lsd_nfa, batch_equals_single_rectangles) {
  std::vector<std::pair<int, int>> a;
  for (int x = 6; x <= 14; ++x) a.push_back({x, 4});
  for (int x = 8; x <= 12; ++x) a.push_back({x, 5});
  const auto g = grid_with(a);
  detail::lsd_nfa_tables t;
  t.log_factorial.reserve(1024);
  detail::prepare_nfa(t, 20, 10, 0.125);
  const auto base = known_rect(0.125);
  // Finer precisions (one band), thinner bands (one precision), and mixed.
  std::vector<std::vector<detail::lsd_rect>> stages(3);
  for (int j = 0; j < 5; ++j) {
    auto r = base;
    r.p = 0.125 / (2 << j);
    stages[0].push_back(r);
    auto s = base;
    s.wmin += 0.25 * (j + 1) * 0.5;
    s.wmax -= 0.25 * (j + 1);
    stages[1].push_back(s);
    auto m = s;
    m.p = 0.125 / (1 << j);
    stages[2].push_back(m);
  }
  for (const auto& cand : stages)
    for (int m = 1; m <= 5; ++m) {
      double out[5];
      detail::rect_log_nfa_batch(g, t, base, m, cand.data(), out);
      for (int j = 0; j < m; ++j)
        EXPECT_NEAR(out[j], detail::rect_log_nfa(g, t, cand[static_cast<std::size_t>(j)]), 1e-12)
            << m << " " << j;
    }
}

}  // namespace test_image_lsd_nfa
