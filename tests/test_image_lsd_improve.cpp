// SPDX-License-Identifier: BSD-3-Clause
// LSD step 8, rectangle improvement (IPOL 2012 §4.8; detail/lsd/improve.hpp): finer precisions,
// thinner rectangles and moved sides are tried while -log10 NFA <= log_eps, and the best variant
// is kept.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <doorgeom/core/constants.hpp>
#include <doorgeom/detail/lsd/improve.hpp>

#include "lsd_grid_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_improve {

using namespace doorgeom;

namespace {

const double deg = constants<double>::deg_to_rad();

// 20 x 10 grid at 90°, the rows in `rows` aligned (0°) for x = 6..14.
detail::lsd_grid grid_rows(const std::vector<int>& rows) {
  auto g = test_lsd::empty_grid(20, 10);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 19; ++x) test_lsd::set_pixel(g, x, y, 90 * deg);
  for (int y : rows)
    for (int x = 6; x <= 14; ++x) test_lsd::set_pixel(g, x, y, 0.0);
  return g;
}

detail::lsd_rect band_rect() {  // pixel centres x = 6..14, y = 4..6
  detail::lsd_rect r;
  r.cx = 10;
  r.cy = 5;
  r.lmin = -4;
  r.lmax = 4;
  r.wmin = -1;
  r.wmax = 1;
  r.p = 0.125;
  return r;
}

detail::lsd_nfa_tables tables() {
  detail::lsd_nfa_tables t;
  t.log_factorial.reserve(1024);
  detail::prepare_nfa(t, 20, 10, 0.125);
  return t;
}

}  // namespace

TEST(image_lsd_improve, meaningful_rectangle_is_left_alone) {
  const auto g = grid_rows({4, 5, 6});
  auto t = tables();
  auto rec = band_rect();
  const double first = detail::rect_log_nfa(g, t, rec);
  EXPECT_DOUBLE_EQ(detail::improve_rect(g, t, rec, first - 1), first);
  EXPECT_DOUBLE_EQ(rec.p, 0.125);
  EXPECT_DOUBLE_EQ(rec.width(), 2.0);
}

TEST(image_lsd_improve, all_aligned_takes_the_finest_precision) {
  // k = n = 27: -log10 NFA = -log10 N_T - 27 log10 p grows as p falls; with an unreachable
  // log_eps every stage runs: p / 32 in the first, the widths lose pixels, then p / 1024.
  const auto g = grid_rows({4, 5, 6});
  auto t = tables();
  auto rec = band_rect();
  const double v = detail::improve_rect(g, t, rec, 1e9);
  EXPECT_DOUBLE_EQ(rec.p, 0.125 / 1024);
  EXPECT_DOUBLE_EQ(rec.width(), 2.0);
  EXPECT_NEAR(v, -t.log_nt - 27 * std::log10(0.125 / 1024), 1e-9);
  // Stopped after the first stage when that is enough.
  auto early = band_rect();
  const double target = -t.log_nt - 27 * std::log10(0.125 / 4) - 1e-6;
  detail::improve_rect(g, t, early, target);
  EXPECT_DOUBLE_EQ(early.p, 0.125 / 32);
}

TEST(image_lsd_improve, a_side_moves_in_towards_the_aligned_row) {
  // Only the top row (y = 4, w = -1) is aligned: moving the lower side up three times leaves the
  // band [-1, -0.5] (that row only) and shifts the output line by -0.75 px.
  const auto g = grid_rows({4});
  auto t = tables();
  auto rec = band_rect();
  const double before = detail::rect_log_nfa(g, t, rec);
  const double v = detail::improve_rect(g, t, rec, 1e9);
  EXPECT_GT(v, before);
  EXPECT_DOUBLE_EQ(rec.wmin, -1.0);
  EXPECT_DOUBLE_EQ(rec.wmax, -0.5);
  EXPECT_DOUBLE_EQ(rec.offset, -0.75);
  EXPECT_NEAR(v, detail::rect_log_nfa(g, t, rec), 1e-12);
  // The bottom row: the upper side moves down.
  const auto h = grid_rows({6});
  auto r2 = band_rect();
  detail::improve_rect(h, t, r2, 1e9);
  EXPECT_DOUBLE_EQ(r2.wmin, 0.5);
  EXPECT_DOUBLE_EQ(r2.wmax, 1.0);
  EXPECT_DOUBLE_EQ(r2.offset, 0.75);
}

TEST(image_lsd_improve, the_middle_row_thins_the_rectangle) {
  // Only the middle row aligned: the first symmetric thinning (0.25 px per side) to [-0.75, 0.75]
  // keeps row 5 only (rows 4 and 6 are at w = ±1); thinner variants have the same NFA and only a
  // strictly better one replaces it.
  const auto g = grid_rows({5});
  auto t = tables();
  auto rec = band_rect();
  detail::improve_rect(g, t, rec, 1e9);
  EXPECT_DOUBLE_EQ(rec.wmin, -0.75);
  EXPECT_DOUBLE_EQ(rec.wmax, 0.75);
  EXPECT_DOUBLE_EQ(rec.offset, 0.0);
}

}  // namespace test_image_lsd_improve
