// SPDX-License-Identifier: BSD-3-Clause
// LSD step 7, refinement (IPOL 2012 §4.7; detail/lsd/refine.hpp): a dense region is kept as it
// is; a sparse one is regrown with τ' = 2 x the standard deviation of the angles near the seed,
// then cut around the seed while still sparse; the rectangle gets narrower and denser.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <doorgeom/core/constants.hpp>
#include <doorgeom/detail/lsd/refine.hpp>

#include "lsd_grid_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_refine {

using namespace doorgeom;

namespace {

const double deg = constants<double>::deg_to_rad();

detail::lsd_region region_for(const detail::lsd_grid& g) {
  detail::lsd_region r;
  r.points.resize(static_cast<std::size_t>(g.w) * static_cast<std::size_t>(g.h));
  return r;
}

}  // namespace

TEST(image_lsd_refine, tolerance_is_twice_the_angle_deviation_near_the_seed) {
  // Near the seed (closer than 3.5): relative angles 0, 0.1, -0.1, 0.2 rad; far: 1.0 rad (not
  // counted). Mean 0.05, variance 0.015 - 0.0025 = 0.0125: τ' = 2 sqrt(0.0125).
  auto g = test_lsd::empty_grid(20, 5);
  auto r = region_for(g);
  const double angles[] = {0.0, 0.1, -0.1, 0.2};
  for (int i = 0; i < 4; ++i) {
    test_lsd::set_pixel(g, 2 + i, 2, 0.3 + angles[i]);
    r.points[r.size++] = {test_lsd::at(g, 2 + i, 2), 2 + i, 2};
  }
  test_lsd::set_pixel(g, 15, 2, 1.3);
  r.points[r.size++] = {test_lsd::at(g, 15, 2), 15, 2};
  for (const auto& p : r) g.status[static_cast<std::size_t>(p.index)] = detail::lsd_used;
  EXPECT_NEAR(detail::refine_tolerance(g, r, 3.5), 2 * std::sqrt(0.0125), 2e-4);
  // Closer than 3 (strictly): the pixel at distance 3 is out; angles 0, 0.1, -0.1.
  EXPECT_NEAR(detail::refine_tolerance(g, r, 3.0), 2 * std::sqrt(0.02 / 3), 2e-4);
  for (const auto& p : r)
    EXPECT_EQ(g.status[static_cast<std::size_t>(p.index)], detail::lsd_unused);
  // Radius 0.5: the seed alone, zero deviation.
  EXPECT_DOUBLE_EQ(detail::refine_tolerance(g, r, 0.5), 0.0);
}

TEST(image_lsd_refine, dense_region_is_accepted_unchanged) {
  auto g = test_lsd::empty_grid(20, 5);
  for (int x = 2; x <= 15; ++x) test_lsd::set_pixel(g, x, 2, 0.0);
  auto r = region_for(g);
  detail::grow_region(g, r, test_lsd::at(g, 2, 2), 2, 2, static_cast<float>(std::cos(22.5 * deg)));
  auto rec = detail::region_to_rect(g, r, 0.125, true);
  const auto before = rec;
  EXPECT_TRUE(detail::refine_region(g, r, rec, 0.7, true));
  EXPECT_EQ(r.size, 14u);
  EXPECT_DOUBLE_EQ(rec.cx, before.cx);
  EXPECT_DOUBLE_EQ(rec.width(), before.width());
}

TEST(image_lsd_refine, regrowing_drops_the_branch_off_the_line) {
  // A line y = 10, x = 5..34, at 0°, and a 5 x 4 blob below its far end at 20° (within τ =
  // 22.5° of the region, so it joins): 50 pixels in a 29 x ~4.5 rectangle, density < 0.7. Near
  // the seed every angle is 0, τ' = 0: the regrown region is the line alone, density 30 / 29.
  auto g = test_lsd::empty_grid(40, 20);
  for (int x = 5; x <= 34; ++x) test_lsd::set_pixel(g, x, 10, 0.0);
  for (int y = 11; y <= 14; ++y)
    for (int x = 30; x <= 34; ++x) test_lsd::set_pixel(g, x, y, 20 * deg);
  auto r = region_for(g);
  detail::grow_region(g, r, test_lsd::at(g, 5, 10), 5, 10,
                      static_cast<float>(std::cos(22.5 * deg)));
  ASSERT_EQ(r.size, 50u);
  auto rec = detail::region_to_rect(g, r, 0.125, false);
  ASSERT_LT(detail::rect_density(rec, r.size), 0.7);
  const double width_before = rec.width();
  EXPECT_TRUE(detail::refine_region(g, r, rec, 0.7, false));
  EXPECT_EQ(r.size, 30u);
  for (const auto& p : r) EXPECT_EQ(p.y, 10);
  EXPECT_DOUBLE_EQ(rec.width(), 1.0);
  EXPECT_LT(rec.width(), width_before);
  EXPECT_DOUBLE_EQ(rec.cy, 10.0);
  EXPECT_GE(detail::rect_density(rec, r.size), 0.7);
  // The blob is free again for later seeds.
  EXPECT_EQ(g.status[g.index(32, 12)], detail::lsd_unused);
}

TEST(image_lsd_refine, shrinking_cuts_the_region_around_the_seed) {
  // Seed at the left end of a line y = 5, x = 2..21, plus a far cluster at y = 12, x = 19..21:
  // the radius shrinks by 0.75 from the farther end until the cluster is cut; the kept pixels
  // lie within the final radius and the dropped ones are unused again.
  auto g = test_lsd::empty_grid(30, 20);
  auto r = region_for(g);
  auto add = [&](int x, int y) {
    test_lsd::set_pixel(g, x, y, 0.0);
    g.status[g.index(x, y)] = detail::lsd_used;
    r.points[r.size++] = {test_lsd::at(g, x, y), x, y};
  };
  for (int x = 2; x <= 21; ++x) add(x, 5);
  for (int x = 19; x <= 21; ++x) add(x, 12);
  auto rec = detail::region_to_rect(g, r, 0.125, false);
  ASSERT_LT(detail::rect_density(rec, r.size), 0.7);
  const double width_before = rec.width();
  const double rad0 =
      std::max(std::hypot(rec.cx + rec.lmin * rec.dx - 2, rec.cy + rec.lmin * rec.dy - 5),
               std::hypot(rec.cx + rec.lmax * rec.dx - 2, rec.cy + rec.lmax * rec.dy - 5));
  ASSERT_LT(0.75 * rad0, 18.0);
  EXPECT_TRUE(detail::shrink_region(g, r, rec, 0.7, false));
  EXPECT_GE(detail::rect_density(rec, r.size), 0.7);
  EXPECT_LT(rec.width(), width_before);
  for (const auto& p : r) EXPECT_EQ(p.y, 5);
  EXPECT_EQ(r[0].x, 2);  // the seed stays first
  EXPECT_EQ(g.status[g.index(20, 12)], detail::lsd_unused);
  // The first radius is the farther rectangle end's distance from the seed; one cut at 0.75 of
  // it removes the cluster (distance >= 18.4) and keeps the line up to x = 2 + floor(0.75 r0).
  EXPECT_EQ(r.size, static_cast<std::size_t>(1 + std::floor(0.75 * rad0)));
  const int last = 2 + static_cast<int>(std::floor(0.75 * rad0));
  EXPECT_EQ(g.status[g.index(last + 1, 5)], detail::lsd_unused);
  EXPECT_EQ(g.status[g.index(last, 5)], detail::lsd_used);
}

}  // namespace test_image_lsd_refine
