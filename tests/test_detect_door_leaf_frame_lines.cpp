// SPDX-License-Identifier: BSD-3-Clause
// §III-C frame lines and Table I's measures along them (detect/door_leaf/frame_lines.hpp): each
// side's longest run of leaf points, the leaf's widths, heights and corners, the visible extent
// ("cloud-height") and heightDis where the view does not cut the sides.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include <doorgeom/detect/door_leaf/frame_lines.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_frame_lines {

namespace dg = doorgeom;
namespace st = doorgeom::door_leaf_stages;

TEST(detect_door_leaf_frame_lines, side_extent_is_the_longest_run_along_each_line) {
  const auto p = dg::door_leaf_params::paper();  // lines.max_gap_m 0.1, edge_band 0.1
  dg::door_leaf_workspace ws;
  for (int k = 0; k <= 100; ++k) ws.leaf_2d.emplace_back(0.05f, 0.01f * k);        // L: 0 .. 1
  for (int k = 0; k <= 50; ++k) ws.leaf_2d.emplace_back(0.05f, 1.5f + 0.01f * k);  // L: 1.5 .. 2
  for (int k = 0; k <= 200; ++k) ws.leaf_2d.emplace_back(0.95f, 0.01f * k);        // R: 0 .. 2
  ws.leaf_2d.emplace_back(0.5f, 3.0f);  // the middle of the leaf: neither side's band
  dg::vertical_line L, R;
  L.a = 0;
  R.a = 1;
  st::side_heights(p, ws, L, R);
  EXPECT_FLOAT_EQ(L.t_min, 0.0f);
  EXPECT_NEAR(L.t_max, 1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(R.t_min, 0.0f);
  EXPECT_NEAR(R.t_max, 2.0f, 1e-6f);
  auto q = p;
  q.lines.max_gap_m = 0.6f;  // the 0.5 gap is bridged
  st::side_heights(q, ws, L, R);
  EXPECT_NEAR(L.t_max, 2.0f, 1e-6f);
}

TEST(detect_door_leaf_frame_lines, measures_corners_visible_height_and_discrepancy) {
  const auto p = dg::door_leaf_params::paper();
  dg::vertical_line L, R;
  L.a = 0;
  L.t_max = 2.0f;
  R.a = 1;
  R.b = 0.05f;  // leaning: 0.1 wider at the top
  R.t_max = 1.8f;
  dg::door_leaf d;  // default frame: (s, t) = (x, y), the plane z = 0
  st::leaf_measures(L, R, d);
  EXPECT_NEAR(d.width_bottom, 1.0, 1e-6);
  EXPECT_NEAR(d.width_top, 1.09, 1e-6);  // at the shorter side's top, t = 1.8
  EXPECT_NEAR(d.width, 1.045, 1e-6);
  EXPECT_NEAR(d.height_left, 2.0, 1e-6);
  EXPECT_NEAR(d.height_right, 1.8 * std::sqrt(1 + 0.05 * 0.05), 1e-5);
  EXPECT_NEAR(d.height, 0.5 * (2.0 + 1.8 * std::sqrt(1 + 0.05 * 0.05)), 1e-5);
  EXPECT_NEAR(d.corners[2].x(), 1.09f, 1e-6f);
  EXPECT_NEAR(d.corners[3].y(), 2.0f, 1e-6f);
  // Visible points run past both ends of both sides: no side is cut by the view, so heightDis
  // compares the side lengths.
  std::vector<Eigen::Vector3f> pts;
  for (int k = 0; k <= 30; ++k) {
    const float t = -0.5f + 0.1f * k;  // -0.5 .. 2.5
    pts.emplace_back(0.05f, t, 0.0f);
    pts.emplace_back(R.s_at(t) - 0.05f, t, 0.0f);
    pts.emplace_back(0.5f, t, 1.0f);  // off the plane by more than visible_band: ignored
  }
  st::visible_extent(p, pts, L, R, d);
  EXPECT_NEAR(d.visible_height, 3.0, 1e-5);
  EXPECT_NEAR(d.height_discrepancy, std::abs(d.height_left - d.height_right), 1e-12);
  // The view ends at t = 1.8 on the right and 2.0 on the left: both tops cut, so heightDis
  // compares the bottoms (equal).
  std::vector<Eigen::Vector3f> cut;
  for (const auto& x : pts)
    if (x.z() == 0.0f && x.y() <= (x.x() < 0.5f ? 2.0f : 1.8f) + 1e-4f) cut.push_back(x);
  st::visible_extent(p, cut, L, R, d);
  EXPECT_NEAR(d.height_discrepancy, 0.0, 1e-6);
}

// "If the camera cannot see the whole height of the door because of the low vertical aperture
// angle" (§III-E): the leaf is cut when a top corner reaches the highest elevation in view
// (view_cut_tolerance at the corner's range); a bottom at the view's lower edge does not count.
// A leaf 2 m ahead, its top 0.6 m above the lens and its bottom 0.5 m below it (y down, up = -y).
TEST(detect_door_leaf_frame_lines, height_cut_by_the_view_limits) {
  const auto p = dg::door_leaf_params::paper();  // view_cut_tolerance 0.05 m
  const Eigen::Vector3f up(0, -1, 0);
  dg::door_leaf d;
  d.corners = {Eigen::Vector3f(-0.4f, 0.5f, 2), Eigen::Vector3f(0.4f, 0.5f, 2),
               Eigen::Vector3f(0.4f, -0.6f, 2), Eigen::Vector3f(-0.4f, -0.6f, 2)};
  EXPECT_NEAR(st::elevation(d.corners[2], up), std::atan2(0.6f, std::hypot(0.4f, 2.0f)), 1e-6);
  const auto limits = [&](float top_y, float bottom_y) {
    std::vector<Eigen::Vector3f> pts = {Eigen::Vector3f(0, top_y, 2), Eigen::Vector3f(0, 0, 2),
                                        Eigen::Vector3f(0, bottom_y, 2)};
    float lo = 0, hi = 0;
    st::view_limits(pts, up, lo, hi);
    return std::make_pair(lo, hi);
  };
  // The wall above and the floor below are in view: the leaf is wholly seen.
  auto [lo, hi] = limits(-1.0f, 0.9f);
  EXPECT_NEAR(hi, std::atan2(1.0f, 2.0f), 1e-6);
  EXPECT_NEAR(lo, std::atan2(-0.9f, 2.0f), 1e-6);
  st::height_cut_by_view(p, up, hi, d);
  EXPECT_FALSE(d.height_cut);
  // The view ends 3 cm above the leaf's top (within the tolerance): cut at the top.
  std::tie(lo, hi) = limits(-0.63f, 0.9f);
  st::height_cut_by_view(p, up, hi, d);
  EXPECT_TRUE(d.height_cut);
  // ... 10 cm above it: not cut; the view ending at the leaf's bottom does not cut it either.
  std::tie(lo, hi) = limits(-0.7f, 0.9f);
  st::height_cut_by_view(p, up, hi, d);
  EXPECT_FALSE(d.height_cut);
  std::tie(lo, hi) = limits(-1.0f, 0.5f);
  st::height_cut_by_view(p, up, hi, d);
  EXPECT_FALSE(d.height_cut);
  // No points: both limits 0, and a leaf reaching above the horizon counts as cut.
  std::vector<Eigen::Vector3f> none;
  st::view_limits(none, up, lo, hi);
  EXPECT_EQ(lo, 0.0f);
  EXPECT_EQ(hi, 0.0f);
  st::height_cut_by_view(p, up, hi, d);
  EXPECT_TRUE(d.height_cut);
}

}  // namespace test_detect_door_leaf_frame_lines
