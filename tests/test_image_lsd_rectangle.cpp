// SPDX-License-Identifier: BSD-3-Clause
// LSD step 5, rectangle approximation (IPOL 2012 §4.5; detail/lsd/rectangle.hpp): the weighted
// centroid (|g| as the paper, |g|^2 as doorgeom's option), the principal axis oriented along the
// level-line sum, the extent along and across it (at least 1 px wide), and §4.7's density.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <doorgeom/core/constants.hpp>
#include <doorgeom/detail/lsd/rectangle.hpp>

#include "lsd_grid_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_rectangle {

using namespace doorgeom;

namespace {

const double deg = constants<double>::deg_to_rad();

struct fixture {
  detail::lsd_grid g = test_lsd::empty_grid(24, 24);
  detail::lsd_region r;
  fixture() { r.points.resize(24 * 24); }
  void add(int x, int y, double angle_rad, float mag = 1.0f) {
    test_lsd::set_pixel(g, x, y, angle_rad, mag);
    r.points[r.size++] = {test_lsd::at(g, x, y), x, y};
  }
};

}  // namespace

TEST(image_lsd_rectangle, horizontal_bar) {
  fixture f;
  for (int x = 3; x <= 12; ++x) f.add(x, 5, 0.0);
  const auto rec = detail::region_to_rect(f.g, f.r, 0.125, false);
  EXPECT_DOUBLE_EQ(rec.cx, 7.5);
  EXPECT_DOUBLE_EQ(rec.cy, 5.0);
  EXPECT_DOUBLE_EQ(rec.dx, 1.0);
  EXPECT_NEAR(rec.dy, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(rec.lmin, -4.5);  // the extreme pixels' centres
  EXPECT_DOUBLE_EQ(rec.lmax, 4.5);
  EXPECT_DOUBLE_EQ(rec.wmin, -0.5);  // zero width widened to 1 px around the middle
  EXPECT_DOUBLE_EQ(rec.wmax, 0.5);
  EXPECT_DOUBLE_EQ(rec.p, 0.125);
  EXPECT_DOUBLE_EQ(detail::rect_density(rec, f.r.size), 10.0 / 9.0);
}

TEST(image_lsd_rectangle, direction_follows_the_level_lines) {
  // The same bar with level-line angle 180°: the axis points the other way.
  fixture f;
  for (int x = 3; x <= 12; ++x) f.add(x, 5, 180 * deg);
  const auto rec = detail::region_to_rect(f.g, f.r, 0.125, false);
  EXPECT_DOUBLE_EQ(rec.dx, -1.0);
  EXPECT_DOUBLE_EQ(rec.lmin, -4.5);
  EXPECT_DOUBLE_EQ(rec.lmax, 4.5);
}

TEST(image_lsd_rectangle, diagonal_band) {
  // Pixels (i, i), (i + 1, i) and (i, i + 1), i = 2..11, symmetric about the diagonal: axis at
  // exactly 45°, centroid (3 * 65 + 10) / 30 = 6.833 on the diagonal, band ±1 / sqrt 2.
  fixture f;
  for (int i = 2; i <= 11; ++i) {
    f.add(i, i, 45 * deg);
    f.add(i + 1, i, 45 * deg);
    f.add(i, i + 1, 45 * deg);
  }
  const auto rec = detail::region_to_rect(f.g, f.r, 0.125, true);
  const double s = std::sqrt(0.5), c = 205.0 / 30.0;
  EXPECT_NEAR(rec.dx, s, 1e-12);
  EXPECT_NEAR(rec.dy, s, 1e-12);
  EXPECT_NEAR(rec.cx, c, 1e-12);
  EXPECT_NEAR(rec.cy, c, 1e-12);
  EXPECT_NEAR(rec.wmin, -s, 1e-12);  // (i + 1, i): w = -(x - cx) dy + (y - cy) dx = -s
  EXPECT_NEAR(rec.wmax, s, 1e-12);
  EXPECT_NEAR(rec.lmin, (4 - 2 * c) * s, 1e-12);   // (2, 2)
  EXPECT_NEAR(rec.lmax, (23 - 2 * c) * s, 1e-12);  // (12, 11) and (11, 12)
}

TEST(image_lsd_rectangle, centroid_weights_are_g_or_g_squared) {
  // x = 3..11 with |g| = 1 and x = 12 with |g| = 3: centroid 99 / 12 = 8.25 with |g| weights
  // (paper), 171 / 18 = 9.5 with |g|^2 (doorgeom).
  fixture f;
  for (int x = 3; x <= 11; ++x) f.add(x, 5, 0.0, 1.0f);
  f.add(12, 5, 0.0, 3.0f);
  EXPECT_DOUBLE_EQ(detail::region_to_rect(f.g, f.r, 0.125, false).cx, 8.25);
  EXPECT_DOUBLE_EQ(detail::region_to_rect(f.g, f.r, 0.125, true).cx, 9.5);
  const auto rec = detail::region_to_rect(f.g, f.r, 0.125, false);
  EXPECT_DOUBLE_EQ(rec.lmin, -5.25);
  EXPECT_DOUBLE_EQ(rec.lmax, 3.75);
}

TEST(image_lsd_rectangle, axis_is_the_principal_moment_not_the_level_line) {
  // A vertical bar whose pixels have level-line angle 80°: the axis is vertical (the moments),
  // oriented downwards (the level lines point down).
  fixture f;
  for (int y = 2; y <= 15; ++y) f.add(6, y, 80 * deg);
  f.add(7, 8, 80 * deg);  // one extra pixel: width exactly the spread across
  const auto rec = detail::region_to_rect(f.g, f.r, 0.125, false);
  EXPECT_GT(rec.dy, 0.99);
  EXPECT_GE(rec.width(), 1.0);
  EXPECT_LT(rec.width(), 1.05);
  EXPECT_GT(rec.length(), 12.99);
  EXPECT_LT(rec.length(), 13.05);
}

TEST(image_lsd_rectangle, narrow_band_is_widened_to_one_pixel_around_its_middle) {
  // Two touching diagonals (i, i) and (i + 1, i): a band about 0.75 px wide, widened to 1 px
  // around its middle.
  fixture f;
  for (int i = 2; i <= 11; ++i) {
    f.add(i, i, 45 * deg);
    f.add(i + 1, i, 45 * deg);
  }
  auto raw = detail::region_to_rect(f.g, f.r, 0.125, false);
  EXPECT_DOUBLE_EQ(raw.width(), 1.0);
  // The band's middle is the extent's middle: recompute the extent by hand.
  double wmin = 0, wmax = 0;
  for (const auto& p : f.r) {
    const double w = -(p.x - raw.cx) * raw.dy + (p.y - raw.cy) * raw.dx;
    wmin = std::min(wmin, w);
    wmax = std::max(wmax, w);
  }
  EXPECT_GT(wmax - wmin, 0.6);
  EXPECT_LT(wmax - wmin, 1.0);
  EXPECT_NEAR(0.5 * (raw.wmin + raw.wmax), 0.5 * (wmin + wmax), 1e-12);
}

}  // namespace test_image_lsd_rectangle
