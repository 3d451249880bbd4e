// SPDX-License-Identifier: BSD-3-Clause
// LSD step 4, region growing (IPOL 2012 §4.4; detail/lsd/region.hpp): 8-connected unused pixels
// whose level-line angle is within τ of the region angle join, the region angle being that of
// the sum of the members' unit vectors; used pixels are marked and never join twice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>

#include <doorgeom/core/constants.hpp>
#include <doorgeom/detail/lsd/region.hpp>

#include "lsd_grid_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_region {

using namespace doorgeom;

namespace {

const double deg = constants<double>::deg_to_rad();

std::set<std::pair<int, int>> members(const detail::lsd_region& r) {
  std::set<std::pair<int, int>> s;
  for (const auto& p : r) s.insert({p.x, p.y});
  return s;
}

detail::lsd_region region_for(const detail::lsd_grid& g) {
  detail::lsd_region r;
  r.points.resize(static_cast<std::size_t>(g.w) * static_cast<std::size_t>(g.h));
  return r;
}

}  // namespace

TEST(image_lsd_region, a_bar_is_one_region) {
  // A horizontal bar (rows 4-5, x = 3..12) of level-line angle 0 in pixels of angle 90°.
  auto g = test_lsd::empty_grid(16, 10);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 15; ++x) test_lsd::set_pixel(g, x, y, 90 * deg);
  std::set<std::pair<int, int>> bar;
  for (int y = 4; y <= 5; ++y)
    for (int x = 3; x <= 12; ++x) {
      test_lsd::set_pixel(g, x, y, 0.0);
      bar.insert({x, y});
    }
  auto r = region_for(g);
  const float c = static_cast<float>(std::cos(22.5 * deg));
  detail::grow_region(g, r, test_lsd::at(g, 7, 4), 7, 4, c);
  EXPECT_EQ(members(r), bar);
  EXPECT_EQ(r[0].x, 7);  // the seed first
  EXPECT_EQ(r[0].y, 4);
  for (const auto& p : r) EXPECT_EQ(g.status[static_cast<std::size_t>(p.index)], detail::lsd_used);
  EXPECT_EQ(g.status[g.index(2, 4)], detail::lsd_unused);
  // Grown from the background next to it, the region is the background: the bar's pixels are
  // used (and at 90°), so none joins twice.
  auto r2 = region_for(g);
  detail::grow_region(g, r2, test_lsd::at(g, 2, 4), 2, 4, c);
  EXPECT_EQ(r2.size, 15u * 9u - 20u);
  for (const auto& p : r2) EXPECT_EQ(bar.count({p.x, p.y}), 0u);
}

TEST(image_lsd_region, eight_connected_within_tolerance) {
  // A diagonal chain of angle 45° joins through corners; a pixel at 45 + 20° joins, one at
  // 45 + 25° does not (τ = 22.5°); a no-angle pixel never does.
  auto g = test_lsd::empty_grid(12, 12);
  for (int i = 1; i <= 8; ++i) test_lsd::set_pixel(g, i, i, 45 * deg);
  test_lsd::set_pixel(g, 9, 9, 65 * deg);
  test_lsd::set_pixel(g, 1, 2, 70 * deg);
  auto r = region_for(g);
  detail::grow_region(g, r, test_lsd::at(g, 1, 1), 1, 1, static_cast<float>(std::cos(22.5 * deg)));
  std::set<std::pair<int, int>> expect;
  for (int i = 1; i <= 9; ++i) expect.insert({i, i});
  EXPECT_EQ(members(r), expect);
  EXPECT_EQ(g.status[g.index(1, 2)], detail::lsd_unused);
  // With τ = 30° the 70° pixel joins too.
  auto h = test_lsd::empty_grid(12, 12);
  for (int i = 1; i <= 8; ++i) test_lsd::set_pixel(h, i, i, 45 * deg);
  test_lsd::set_pixel(h, 1, 2, 70 * deg);
  auto r2 = region_for(h);
  detail::grow_region(h, r2, test_lsd::at(h, 1, 1), 1, 1, static_cast<float>(std::cos(30 * deg)));
  EXPECT_EQ(r2.size, 9u);
}

TEST(image_lsd_region, region_angle_is_the_running_sum) {
  // Seed at 0°, then ten pixels at 20° each: the first joins (20 < 22.5 from the seed); with the
  // sum turned to 18.2°, a pixel at 38° joins last although it is 38° from the seed.
  auto g = test_lsd::empty_grid(15, 3);
  test_lsd::set_pixel(g, 1, 1, 0.0);
  for (int x = 2; x <= 11; ++x) test_lsd::set_pixel(g, x, 1, 20 * deg);
  test_lsd::set_pixel(g, 12, 1, 38 * deg);
  auto r = region_for(g);
  detail::grow_region(g, r, test_lsd::at(g, 1, 1), 1, 1, static_cast<float>(std::cos(22.5 * deg)));
  EXPECT_EQ(r.size, 12u);
  // The 38° pixel next to the seed alone does not join.
  auto h = test_lsd::empty_grid(5, 3);
  test_lsd::set_pixel(h, 1, 1, 0.0);
  test_lsd::set_pixel(h, 2, 1, 38 * deg);
  auto r2 = region_for(h);
  detail::grow_region(h, r2, test_lsd::at(h, 1, 1), 1, 1, static_cast<float>(std::cos(22.5 * deg)));
  EXPECT_EQ(r2.size, 1u);
}

TEST(image_lsd_region, obtuse_tolerance_and_alignment_test) {
  // τ > 90° (c < 0, the scalar path): a pixel at 120° from the seed joins with τ = 130°, not
  // with τ = 110°.
  for (const double tol : {130.0, 110.0}) {
    auto g = test_lsd::empty_grid(5, 3);
    test_lsd::set_pixel(g, 1, 1, 0.0);
    test_lsd::set_pixel(g, 2, 1, 120 * deg);
    auto r = region_for(g);
    detail::grow_region(g, r, test_lsd::at(g, 1, 1), 1, 1, static_cast<float>(std::cos(tol * deg)));
    EXPECT_EQ(r.size, tol > 120 ? 2u : 1u) << tol;
  }
  // (u . s)^2 >= c^2 |u|^2 |s|^2 with the sign of u . s: angle 20° passes c = cos 22.5°, 25° not.
  const float c = static_cast<float>(std::cos(22.5 * deg)), c2 = c * c;
  EXPECT_TRUE(detail::lsd_aligned_sum(static_cast<float>(std::cos(20 * deg)), 1.0f, c, c2));
  EXPECT_FALSE(detail::lsd_aligned_sum(static_cast<float>(std::cos(25 * deg)), 1.0f, c, c2));
  EXPECT_FALSE(detail::lsd_aligned_sum(-1.0f, 1.0f, c, c2));  // opposite: 180°
}

}  // namespace test_image_lsd_region
