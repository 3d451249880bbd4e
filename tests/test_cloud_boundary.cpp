// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include <doorgeom/cloud/boundary.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_boundary {

namespace {
using P = Eigen::Vector2f;
// A 0.9 x 2.0 leaf sampled at 5 mm with a rectangular hole.
std::vector<P> leaf_with_hole(float hx0, float hx1, float hy0, float hy1) {
  std::vector<P> pts;
  for (int i = 0; i <= 180; ++i)
    for (int j = 0; j <= 400; ++j) {
      const P p(0.005f * i, 0.005f * j);
      if (p.x() > hx0 && p.x() < hx1 && p.y() > hy0 && p.y() < hy1) continue;
      pts.push_back(p);
    }
  return pts;
}
}  // namespace

TEST(cloud_boundary, outer_and_inner_borders) {
  const auto pts = leaf_with_hole(0.7f, 0.82f, 1.0f, 1.08f);
  doorgeom::boundary_workspace ws;
  const auto b = doorgeom::find_borders(pts, doorgeom::boundary_params{0.01f, 3});
  EXPECT_EQ(b.hole_count, 1u);
  ASSERT_FALSE(b.outer.empty());
  ASSERT_FALSE(b.inner.empty());
  for (auto i : b.outer) {
    const P& p = pts[i];
    const bool near_edge = p.x() < 0.025f || p.x() > 0.875f || p.y() < 0.025f || p.y() > 1.975f;
    EXPECT_TRUE(near_edge) << p.transpose();
  }
  for (auto i : b.inner) {
    const P& p = pts[i];
    EXPECT_TRUE(p.x() > 0.67f && p.x() < 0.85f && p.y() > 0.97f && p.y() < 1.11f) << p.transpose();
  }
  // No hole: no inner border. Tiny holes (dropouts) are ignored.
  EXPECT_TRUE(doorgeom::find_borders(leaf_with_hole(2, 2, 2, 2)).inner.empty());
  EXPECT_TRUE(doorgeom::find_borders(leaf_with_hole(0.4f, 0.412f, 1.0f, 1.012f),
                                     doorgeom::boundary_params{0.01f, 3})
                  .inner.empty());
}

TEST(cloud_boundary, notch_at_the_edge_is_a_hole_only_within_the_hull) {
  const auto pts = leaf_with_hole(0.8f, 1.0f, 1.0f, 1.1f);  // a notch open to the right
  doorgeom::boundary_workspace ws;
  doorgeom::boundary_params enclosed_only;
  enclosed_only.holes_within_hull = false;
  const auto b = doorgeom::find_borders(pts, enclosed_only);
  EXPECT_EQ(b.hole_count, 0u);
  EXPECT_TRUE(b.inner.empty());
  const auto h = doorgeom::find_borders(pts, doorgeom::boundary_params{});  // the default
  EXPECT_EQ(h.hole_count, 1u);  // the notch lies inside the convex hull: a handle at the edge
  ASSERT_FALSE(h.inner.empty());
  for (auto i : h.inner) EXPECT_GT(pts[i].x(), 0.77f);
}

TEST(cloud_boundary, degenerate_inputs) {
  doorgeom::boundary_workspace ws;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(doorgeom::find_borders({}).outer.empty());
  EXPECT_TRUE(doorgeom::find_borders({P(nan, nan)}).outer.empty());
  EXPECT_EQ(doorgeom::find_borders({P(1, 1)}).outer.size(), 1u);
  EXPECT_EQ(doorgeom::find_borders(std::vector<P>(10, P(1, 1))).outer.size(), 10u);
  EXPECT_THROW((void)doorgeom::find_borders({P(1, 1)}, doorgeom::boundary_params{0.0f}),
               doorgeom::invalid_argument);
  EXPECT_THROW(
      (void)doorgeom::find_borders({P(0, 0), P(1e6f, 1e6f)}, doorgeom::boundary_params{0.001f}),
      doorgeom::invalid_argument);
}

TEST(cloud_boundary, two_vertical_lines_give_width_and_height) {
  const auto pts = leaf_with_hole(2, 2, 2, 2);
  doorgeom::boundary_workspace bws;
  doorgeom::boundary_result b;
  doorgeom::find_borders(pts, doorgeom::boundary_params{0.01f}, bws, b);
  doorgeom::vertical_lines_workspace ws;
  doorgeom::vertical_lines_result l;
  doorgeom::fit_vertical_lines(pts, b.outer, {}, ws, l);
  ASSERT_TRUE(l.found);
  EXPECT_NEAR(l.left.s_at(1.0f), 0.0f, 0.012f);
  EXPECT_NEAR(l.right.s_at(1.0f), 0.9f, 0.012f);
  EXPECT_NEAR(l.left.b, 0.0f, 1e-3f);
  EXPECT_NEAR(l.left.length(), 2.0f, 0.02f);
  EXPECT_NEAR(l.right.length(), 2.0f, 0.02f);
  // Same seed, same lines.
  const auto first = l.left.a;
  EXPECT_EQ(doorgeom::fit_vertical_lines(pts, b.outer).left.a, first);
  // Only horizontal edges: no vertical lines.
  std::vector<P> h;
  std::vector<std::uint32_t> all;
  for (int i = 0; i < 200; ++i) {
    h.push_back(P(0.005f * i, 0.0f));
    h.push_back(P(0.005f * i, 1.0f));
  }
  for (std::uint32_t i = 0; i < h.size(); ++i) all.push_back(i);
  EXPECT_FALSE(doorgeom::fit_vertical_lines(h, all).found);
  // A single vertical line: the second is missing.
  std::vector<P> one;
  for (int j = 0; j < 100; ++j) one.push_back(P(0.3f, 0.01f * j));
  std::vector<std::uint32_t> idx(one.size());
  for (std::uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
  EXPECT_FALSE(doorgeom::fit_vertical_lines(one, idx).found);
}

TEST(cloud_boundary, vertical_lines_params_are_validated_by_name) {
  const std::vector<P> pts{P(0, 0), P(0, 1)};
  const std::vector<std::uint32_t> idx{0, 1};
  auto message = [&](doorgeom::vertical_lines_params p) -> std::string {
    try {
      (void)doorgeom::fit_vertical_lines(pts, idx, p);
    } catch (const doorgeom::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  doorgeom::vertical_lines_params p;
  p.inlier_threshold_m = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(message(p).find("vertical_lines_params.inlier_threshold_m"), std::string::npos);
  p = {};
  p.max_tilt_rad = 2.0f;
  EXPECT_NE(message(p).find("vertical_lines_params.max_tilt_rad"), std::string::npos);
  p = {};
  p.iterations = 0;
  EXPECT_NE(message(p).find("vertical_lines_params.iterations"), std::string::npos);
  p = {};
  p.max_gap_m = -1.0f;
  EXPECT_NE(message(p).find("vertical_lines_params.max_gap_m"), std::string::npos);
  p = {};
  p.min_separation_m = std::numeric_limits<float>::infinity();
  EXPECT_NE(message(p).find("vertical_lines_params.min_separation_m"), std::string::npos);
}

TEST(cloud_boundary, second_line_keeps_the_separation) {
  // Two lines 0.2 m apart and a third 0.9 m away: with min_separation_m 0.3 the second line is the
  // far one; with 0.1 it may be the near one.
  std::vector<P> pts;
  for (int j = 0; j < 200; ++j) {
    pts.push_back(P(0.0f, 0.01f * j));
    pts.push_back(P(0.2f, 0.01f * j));
    if (j % 2 == 0) pts.push_back(P(0.9f, 0.01f * j));
  }
  std::vector<std::uint32_t> idx(pts.size());
  for (std::uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
  const auto l = doorgeom::fit_vertical_lines(pts, idx);
  ASSERT_TRUE(l.found);
  const float gap = l.right.s_at(1.0f) - l.left.s_at(1.0f);
  EXPECT_GE(gap, 0.3f - 0.02f);
  EXPECT_GT(l.right.s_at(1.0f), 0.85f);
}

}  // namespace test_cloud_boundary
