// SPDX-License-Identifier: BSD-3-Clause
// §3.3 and §3.4.1 stages of the line-door detector: split and merge, the per-segment
// requirements, and the pair test of Algorithm 1 (detect/line_door/vertical_pairs.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <doorgeom/detect/line_door/vertical_pairs.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_vertical_pairs {

namespace dg = doorgeom;
namespace st = doorgeom::line_door_stages;
using seg = dg::segment<double>;

TEST(detect_line_door_vertical_pairs, split_orients_verticals_top_down_and_merges_pieces) {
  auto p = dg::line_door_params::paper();
  dg::line_door_workspace<double> ws;
  const std::vector<seg> in = {
      seg(100, 300, 100, 50),   // vertical, given bottom to top
      seg(100, 305, 100, 400),  // its collinear continuation (gap 5 px): merged
      seg(200, 100, 300, 100),  // head line piece
      seg(304, 100, 380, 100),  // its continuation: merged only with merge_others
      seg(50, 50, 50, 50),      // degenerate: dropped
      seg(120, 60, 150, 400),   // 5.0 deg off vertical: vertical at the 10 deg tolerance
  };
  st::split_and_merge(in, p, ws);
  ASSERT_EQ(ws.verticals_raw.size(), 3u);
  EXPECT_EQ(ws.verticals_raw[0].a.y(), 50.0);  // oriented top -> bottom
  EXPECT_EQ(ws.others_raw.size(), 2u);
  ASSERT_EQ(ws.verticals.size(), 2u);
  for (const auto& v : ws.verticals) EXPECT_LE(v.a.y(), v.b.y());
  EXPECT_EQ(ws.others.size(), 2u);  // the paper merges the verticals only
  p.merge_others = true;
  st::split_and_merge(in, p, ws);
  EXPECT_EQ(ws.others.size(), 1u);
  p.vertical_tolerance_deg = 4.0;  // the 5 deg segment is no longer vertical
  st::split_and_merge(in, p, ws);
  EXPECT_EQ(ws.verticals_raw.size(), 2u);
  EXPECT_EQ(ws.others_raw.size(), 3u);
}

TEST(detect_line_door_vertical_pairs, edge_verticals_and_chains_join_the_candidates) {
  auto p = dg::line_door_params::paper();
  dg::line_door_workspace<double> ws;
  st::split_and_merge(std::vector<seg>{seg(100, 50, 100, 200), seg(100, 220, 100, 400)}, p, ws);
  ASSERT_EQ(ws.verticals.size(), 2u);  // the 20 px gap exceeds merge.max_gap (12)
  const std::vector<seg> extra = {seg(300, 400, 300, 60), seg(10, 10, 200, 20)};
  st::add_edge_verticals(&extra, p, ws);
  ASSERT_EQ(ws.verticals.size(), 3u);  // the non-vertical of the second source is ignored
  EXPECT_EQ(ws.verticals.back().a.y(), 60.0);
  EXPECT_EQ(ws.verticals_raw.size(), 2u);  // the glazing rule sees the first source only
  st::add_vertical_chains(p, 480, ws);     // off in the paper
  EXPECT_EQ(ws.verticals.size(), 3u);
  p.chain_verticals = true;  // gap 20 <= chain_max_gap 0.05 * 480
  st::add_vertical_chains(p, 480, ws);
  ASSERT_EQ(ws.verticals.size(), 4u);
  EXPECT_EQ(ws.verticals.back().a, dg::vec2<double>(100, 50));
  EXPECT_EQ(ws.verticals.back().b, dg::vec2<double>(100, 400));
}

TEST(detect_line_door_vertical_pairs, per_segment_requirements_and_order) {
  const auto p = dg::line_door_params::paper();  // LengthThres 0.2 H = 96 px at H = 480
  std::vector<seg> v = {
      seg(300, 50, 300, 400),   // kept
      seg(100, 60, 100, 420),   // kept, sorts first
      seg(200, 250, 200, 470),  // top in the lower half: dropped
      seg(250, 10, 250, 230),   // bottom in the upper half: dropped
      seg(400, 200, 400, 290),  // 90 px <= 96: dropped
      seg(100, 40, 100, 300),   // same top x, higher top: sorts before (100, 60)
  };
  st::keep_door_edge_candidates(p, 480, v);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].a.y(), 40.0);
  EXPECT_EQ(v[1].a.y(), 60.0);
  EXPECT_EQ(v[2].a.x(), 300.0);
}

TEST(detect_line_door_vertical_pairs, algorithm_1_pair_test) {
  const double W = 640, H = 480;
  auto p = dg::line_door_params::paper();
  st::vertical_pair g;
  const seg lv(100, 60, 100, 420);
  EXPECT_EQ(st::test_vertical_pair(lv, seg(200, 60, 200, 420), p, W, H, g), st::pair_test::pass);
  EXPECT_DOUBLE_EQ(g.D, 100.0);
  EXPECT_DOUBLE_EQ(g.theta, 0.0);
  EXPECT_DOUBLE_EQ(g.mean_len, 360.0);
  // D_ij > 0.8 W stops the inner loop; D_ij < 0.05 W skips.
  EXPECT_EQ(st::test_vertical_pair(lv, seg(613, 60, 613, 420), p, W, H, g), st::pair_test::stop);
  EXPECT_EQ(st::test_vertical_pair(lv, seg(131, 60, 131, 420), p, W, H, g), st::pair_test::skip);
  EXPECT_EQ(st::test_vertical_pair(lv, seg(133, 60, 133, 420), p, W, H, g), st::pair_test::pass);
  // Length similarity 0.5: 170 / 360 fails, 190 / 360 passes.
  EXPECT_EQ(st::test_vertical_pair(lv, seg(200, 60, 200, 230), p, W, H, g), st::pair_test::skip);
  EXPECT_EQ(st::test_vertical_pair(lv, seg(200, 60, 200, 250), p, W, H, g), st::pair_test::pass);
  // theta_lr 5 deg > ParallelThres 4: skipped by the paper ...
  const double t5 = std::tan(5.0 * dg::constants<double>::deg_to_rad());
  const seg tilted(200 + 360 * t5, 60, 200, 420);  // converges with lv far below the image
  EXPECT_EQ(st::test_vertical_pair(lv, tilted, p, W, H, g), st::pair_test::skip);
  // ... passes with converging verticals when they meet at a vertical vanishing point ...
  p.converging_thres_deg = 10.0;
  EXPECT_EQ(st::test_vertical_pair(lv, tilted, p, W, H, g), st::pair_test::pass);
  // ... but not when that point lies near the middle row (an X, not a door).
  const double t = std::tan(2.5 * dg::constants<double>::deg_to_rad());
  const seg lv2(250 - 180 * t, 60, 250 + 180 * t, 420);
  const seg crossing(300 + 180 * t, 60, 300 - 180 * t, 420);  // theta 5 deg, meet at y 812
  EXPECT_EQ(st::test_vertical_pair(lv2, crossing, p, W, H, g), st::pair_test::skip);
}

// §3.4.1 at each bound, in a 1000 x 1000 frame: D_ij in [0.05 W, 0.8 W], LengthThres 0.2 H, the
// tops in the upper half, the bottoms in the lower half, and the lengths similar (ratio 0.5).
TEST(detect_line_door_vertical_pairs, requirements_at_their_bounds) {
  const double W = 1000, H = 1000;
  const auto p = dg::line_door_params::paper();
  st::vertical_pair g;
  const seg lv(100, 100, 100, 900);
  // D_ij 0.049 W is too narrow, 0.051 W passes; 0.799 W passes, 0.801 W ends the inner loop.
  EXPECT_EQ(st::test_vertical_pair(lv, seg(149, 100, 149, 900), p, W, H, g), st::pair_test::skip);
  EXPECT_EQ(st::test_vertical_pair(lv, seg(151, 100, 151, 900), p, W, H, g), st::pair_test::pass);
  EXPECT_EQ(st::test_vertical_pair(lv, seg(899, 100, 899, 900), p, W, H, g), st::pair_test::pass);
  EXPECT_EQ(st::test_vertical_pair(lv, seg(901, 100, 901, 900), p, W, H, g), st::pair_test::stop);
  // Length ratio 0.49 fails, 0.51 passes (either side the shorter one).
  EXPECT_EQ(st::test_vertical_pair(lv, seg(500, 100, 500, 492), p, W, H, g), st::pair_test::skip);
  EXPECT_EQ(st::test_vertical_pair(lv, seg(500, 100, 500, 508), p, W, H, g), st::pair_test::pass);
  EXPECT_EQ(st::test_vertical_pair(seg(100, 100, 100, 492), seg(500, 100, 500, 900), p, W, H, g),
            st::pair_test::skip);
  // LengthThres 0.2 H: 190 px goes, 210 px stays; a top just below the middle row (501) goes,
  // one just above it (499) stays; a bottom just above it (499) goes, just below (501) stays.
  std::vector<seg> v = {seg(10, 400, 10, 590), seg(20, 395, 20, 605), seg(30, 501, 30, 800),
                        seg(40, 499, 40, 800), seg(50, 200, 50, 499), seg(60, 200, 60, 501)};
  st::keep_door_edge_candidates(p, H, v);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].a.x(), 20.0);
  EXPECT_EQ(v[1].a.x(), 40.0);
  EXPECT_EQ(v[2].a.x(), 60.0);
}

// Algorithm 1, line 1: the verticals are sorted by the x of their *top* endpoint. Two slanted
// verticals whose tops and bottoms are in opposite order: the pair is only found with LV first.
TEST(detect_line_door_vertical_pairs, sort_key_is_the_top_endpoint) {
  const double W = 640, H = 480;
  const auto p = dg::line_door_params::paper();
  // a leans right (bottom at 160), b leans left (bottom at 140): bottoms in the other order.
  const seg a(100, 60, 160, 420), b(200, 60, 140, 420);
  std::vector<seg> v = {b, a};
  st::keep_door_edge_candidates(p, H, v);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].a.x(), 100.0);  // a first: its top is further left
  st::vertical_pair g;
  // The pair test measures D_ij from the tops: in this order 100 px.
  const auto t = st::test_vertical_pair(v[0], v[1], p, W, H, g);
  EXPECT_NE(t, st::pair_test::stop);
  EXPECT_DOUBLE_EQ(g.D, 100.0);
}

}  // namespace test_detect_line_door_vertical_pairs
