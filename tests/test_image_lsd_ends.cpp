// SPDX-License-Identifier: BSD-3-Clause
// Half-maximum segment ends (doorgeom's extension of IPOL 2012 §4.5; detail/lsd/ends.hpp): the
// along-axis profile of |g| (u · d), its half median, the interpolated crossings, the outer pixel
// edge when an end step is above half, never past the middle.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <doorgeom/detail/lsd/ends.hpp>

#include "lsd_grid_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_ends {

using namespace doorgeom;

namespace {

detail::lsd_rect row_rect(double lmin, double lmax) {  // horizontal, centre (10, 5)
  detail::lsd_rect r;
  r.cx = 10;
  r.cy = 5;
  r.lmin = lmin;
  r.lmax = lmax;
  r.wmin = -0.5;
  r.wmax = 0.5;
  r.p = 0.125;
  return r;
}

}  // namespace

TEST(image_lsd_ends, crossings_of_half_the_median) {
  // S = 0 2 10 10 10 10 10 4 0: median 10, h = 5. Start: between bins 1 (2) and 2 (10), at
  // 1 + 3 / 8; end: between bins 6 (10) and 7 (4), at 7 - 1 / 6 (from lmin).
  const std::vector<double> S{0, 2, 10, 10, 10, 10, 10, 4, 0};
  std::vector<double> sorted(S.size());
  const auto r = row_rect(-4, 4);
  double lo = r.lmin, hi = r.lmax;
  detail::lsd_half_maximum_crossings(r, S.data(), sorted.data(), 9, lo, hi);
  EXPECT_DOUBLE_EQ(lo, -4 + 1 + 3.0 / 8);
  EXPECT_DOUBLE_EQ(hi, -4 + 7 - 1.0 / 6);
}

TEST(image_lsd_ends, end_steps_above_half_reach_the_outer_pixel_edge) {
  const std::vector<double> S{8, 10, 10, 10, 9};
  std::vector<double> sorted(S.size());
  const auto r = row_rect(-2, 2);
  double lo = 0, hi = 0;
  detail::lsd_half_maximum_crossings(r, S.data(), sorted.data(), 5, lo, hi);
  EXPECT_DOUBLE_EQ(lo, -2.5);
  EXPECT_DOUBLE_EQ(hi, 2.5);
}

TEST(image_lsd_ends, never_past_the_middle_and_no_profile_keeps_the_ends) {
  // The clamp, on 9 bins given for a rectangle of length 6 (middle 0): the start crossing at
  // lmin + 3.5 = 0.5 would pass the middle and stops there.
  const std::vector<double> S{0, 0, 0, 0, 10, 10, 10, 10, 10};
  std::vector<double> sorted(S.size());
  const auto r = row_rect(-3, 3);
  double lo = r.lmin, hi = r.lmax;
  detail::lsd_half_maximum_crossings(r, S.data(), sorted.data(), 9, lo, hi);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 3.5);
  // A zero median (h = 0): the ends stay where they were.
  const std::vector<double> Z{0, 0, 0, 5, 0};
  lo = -2;
  hi = 2;
  detail::lsd_half_maximum_crossings(row_rect(-2, 2), Z.data(), sorted.data(), 5, lo, hi);
  EXPECT_DOUBLE_EQ(lo, -2.0);
  EXPECT_DOUBLE_EQ(hi, 2.0);
}

TEST(image_lsd_ends, profile_sums_the_normal_gradient_per_axis_step) {
  // A row y = 5 of level-line angle 0 (aligned with the axis), |g| = 1 + x / 10, x = 6..14, plus
  // pixels across the axis (angle 90°, u · d = 0) and one anti-aligned (u · d < 0, counts 0).
  auto g = test_lsd::empty_grid(20, 10);
  for (int x = 6; x <= 14; ++x) test_lsd::set_pixel(g, x, 5, 0.0, 1.0f + x / 10.0f);
  test_lsd::set_pixel(g, 8, 5, 3.14159265358979, 5.0f);
  test_lsd::set_pixel(g, 9, 4, 1.5707963267949, 7.0f);  // outside the band anyway
  const auto r = row_rect(-4, 4);
  std::vector<double> S(9);
  detail::lsd_edge_profile(g, r, 9, S.data());
  const double unit2 = 16384.0 * 16384.0;
  for (int j = 0; j < 9; ++j) {
    const int x = 6 + j;
    const double want =
        x == 8 ? 0.0 : static_cast<double>((1.0f + x / 10.0f) * static_cast<float>(unit2));
    EXPECT_DOUBLE_EQ(S[static_cast<std::size_t>(j)], want) << j;
  }
  // A rectangle shorter than 3 bins keeps its ends.
  detail::lsd_profile pr;
  detail::prepare_profile(pr, 20, 10);
  double lo = -0.5, hi = 0.5;
  detail::half_maximum_ends(g, row_rect(-0.5, 0.5), pr, lo, hi);
  EXPECT_DOUBLE_EQ(lo, -0.5);
  EXPECT_DOUBLE_EQ(hi, 0.5);
  // The whole row: profile rising from 1.6 to 2.4 (x 2^28) with a hole at bin 2; median bin
  // 2.0 (x = 10), h = 1.0: bins 0 and 8 are above h, so the ends are the outer pixel edges.
  lo = r.lmin;
  hi = r.lmax;
  detail::half_maximum_ends(g, r, pr, lo, hi);
  EXPECT_DOUBLE_EQ(lo, -4.5);
  EXPECT_DOUBLE_EQ(hi, 4.5);
}

}  // namespace test_image_lsd_ends
