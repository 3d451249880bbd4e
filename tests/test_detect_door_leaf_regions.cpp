// SPDX-License-Identifier: BSD-3-Clause
// Steps 1-4 of the door-leaf detector (detect/door_leaf/regions.hpp): grow_regions (§III-B/C),
// floor_candidates (dfloor's floor), gather_unit and the §V-A early pruning, on hand-made point
// sets whose answer follows from the rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <doorgeom/detect/door_leaf/regions.hpp>

#include "cloud_test_scene.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_regions {

namespace dg = doorgeom;
namespace st = doorgeom::door_leaf_stages;
using V = Eigen::Vector3f;

namespace {
// A planar grid of points: origin o, spanned by u (w metres) and v (h metres), 1 cm spacing
// (half the voxel edge, so that the voxel centroids form a regular 2 cm grid).
std::vector<V> patch(const V& o, const V& u, const V& v, float w, float h) {
  std::vector<V> pts;
  for (float a = 0; a <= w + 1e-4f; a += 0.01f)
    for (float b = 0; b <= h + 1e-4f; b += 0.01f) pts.push_back(o + a * u + b * v);
  return pts;
}
const V up(0, -1, 0);    // a level camera, y down
const V right(1, 0, 0);  // along the wall
const V down(0, 1, 0);
}  // namespace

TEST(detect_door_leaf_regions, early_pruning_keeps_a_vertical_door_sized_region_only) {
  const auto p = dg::door_leaf_params::paper();
  std::optional<dg::plane_fit<float>> fit;
  // A 0.9 x 2.0 m wall patch 2 m ahead (normal along z): door-sized and vertical.
  EXPECT_TRUE(st::early_pruning(p, up, patch(V(-0.45f, -1, 2), right, down, 0.9f, 2.0f), fit));
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(std::abs(fit->model.normal.z()), 1.0f, 1e-4f);
  // Tilted 20 degrees back from vertical (max_leaf_tilt_rad is 15 degrees): pruned.
  const float a = 20.0f * 3.14159265f / 180.0f;
  const V tilted(0, std::cos(a), std::sin(a));
  EXPECT_FALSE(st::early_pruning(p, up, patch(V(-0.45f, -1, 2), right, tilted, 0.9f, 2.0f), fit));
  // Tilted 10 degrees: kept.
  const float b = 10.0f * 3.14159265f / 180.0f;
  const V slight(0, std::cos(b), std::sin(b));
  EXPECT_TRUE(st::early_pruning(p, up, patch(V(-0.45f, -1, 2), right, slight, 0.9f, 2.0f), fit));
  // Too narrow (0.2 < min_region_width 0.3), too wide (2.4 > 2.0), too short (0.3 < 0.4).
  EXPECT_FALSE(st::early_pruning(p, up, patch(V(0, -1, 2), right, down, 0.2f, 2.0f), fit));
  EXPECT_FALSE(st::early_pruning(p, up, patch(V(0, -1, 2), right, down, 2.4f, 2.0f), fit));
  EXPECT_FALSE(st::early_pruning(p, up, patch(V(0, -1, 2), right, down, 0.9f, 0.3f), fit));
  // The bounds themselves: 0.32 wide passes, 0.28 does not.
  EXPECT_TRUE(st::early_pruning(p, up, patch(V(0, -1, 2), right, down, 0.32f, 2.0f), fit));
  EXPECT_FALSE(st::early_pruning(p, up, patch(V(0, -1, 2), right, down, 0.28f, 2.0f), fit));
  // Collinear points fit no plane.
  EXPECT_FALSE(st::early_pruning(p, up, {V(0, 0, 2), V(0, 1, 2), V(0, 2, 2)}, fit));
}

TEST(detect_door_leaf_regions,
     grow_regions_separates_wall_and_floor_and_floor_candidates_find_the_floor) {
  auto p = dg::door_leaf_params::paper();
  // A wall 3 m ahead (2 x 2 m) and a floor 1 m below the sensor (2 x 2 m, in front of the wall).
  std::vector<V> pts = patch(V(-1, -1, 3), right, down, 2.0f, 1.98f);
  const auto floor = patch(V(-1, 1, 1), right, V(0, 0, 1), 2.0f, 1.9f);
  pts.insert(pts.end(), floor.begin(), floor.end());
  dg::door_leaf_workspace ws;
  ASSERT_TRUE(st::grow_regions(dg::make_cloud_view(pts), p, ws));
  ASSERT_GE(ws.regions.regions(), 2u);
  st::floor_candidates(ws.voxels, ws.regions, up, p, ws);
  ASSERT_EQ(ws.floor_heights.size(), 1u) << "the floor only, not the wall";
  EXPECT_NEAR(ws.floor_heights[0], -1.0, 0.01) << "height along up = -y";
  // A floor tilted 20 degrees is beyond floor_max_tilt_rad (10 degrees): no floor.
  p.floor_max_tilt_rad = 0.05f;
  std::vector<V> tilted = patch(V(-1, 1, 1), right, V(0, -0.34202f, 0.93969f), 2.0f, 1.5f);
  ASSERT_TRUE(st::grow_regions(dg::make_cloud_view(tilted), p, ws));
  st::floor_candidates(ws.voxels, ws.regions, up, p, ws);
  EXPECT_TRUE(ws.floor_heights.empty());
  // Fewer than three voxels: no regions.
  const std::vector<V> two = {V(0, 0, 1), V(1, 0, 1)};
  EXPECT_FALSE(st::grow_regions(dg::make_cloud_view(two), p, ws));
  EXPECT_EQ(ws.voxels.points.size(), 2u);
}

TEST(detect_door_leaf_regions, gather_unit_concatenates_a_strip_pair_and_reports_the_split) {
  auto p = dg::door_leaf_params::paper();
  // Two wall patches with a 0.3 m gap between them: two regions.
  std::vector<V> pts = patch(V(-0.6f, -1, 2), right, down, 0.3f, 1.9f);
  const auto second = patch(V(0.0f, -1, 2), right, down, 0.3f, 1.9f);
  pts.insert(pts.end(), second.begin(), second.end());
  dg::door_leaf_workspace ws;
  ASSERT_TRUE(st::grow_regions(dg::make_cloud_view(pts), p, ws));
  ASSERT_EQ(ws.regions.regions(), 2u);
  const std::size_t n0 = ws.regions.region_size(0), n1 = ws.regions.region_size(1);
  EXPECT_EQ(st::gather_unit(1, ws.regions, ws.voxels.points, ws), 0u) << "a region: no split";
  EXPECT_EQ(ws.region_pts.size(), n1);
  ws.strip_pairs.assign(1, {1u, 0u});
  EXPECT_EQ(st::gather_unit(2, ws.regions, ws.voxels.points, ws), n1) << "first strip's size";
  ASSERT_EQ(ws.unit_idx.size(), n0 + n1);
  EXPECT_EQ(ws.unit_idx[0], *ws.regions.region_begin(1));
  EXPECT_EQ(ws.unit_idx[n1], *ws.regions.region_begin(0));
  for (std::size_t k = 0; k < ws.unit_idx.size(); ++k)
    EXPECT_EQ(ws.region_pts[k], ws.voxels.points[ws.unit_idx[k]]);
}

TEST(detect_door_leaf_regions, strip_pairs_join_coplanar_stiles_beside_a_hole_only) {
  // The stiles of a leaf whose glass pane returns nothing: 0.24 m wide each (too narrow alone),
  // 0.42 m apart, coplanar. One pair with the default preset, none with paper() (off).
  std::vector<V> pts = patch(V(-0.45f, -1, 2), right, down, 0.24f, 1.9f);
  const auto right_stile = patch(V(0.21f, -1, 2), right, down, 0.24f, 1.9f);
  pts.insert(pts.end(), right_stile.begin(), right_stile.end());
  const dg::door_leaf_params p{};
  dg::door_leaf_workspace ws;
  ASSERT_TRUE(st::grow_regions(dg::make_cloud_view(pts), p, ws));
  ASSERT_EQ(ws.regions.regions(), 2u);
  st::find_strip_pairs(ws.voxels.points, ws.regions, p, up, ws);
  ASSERT_EQ(ws.strip_pairs.size(), 1u);
  // The right stile 0.3 m further away: parallel but not in one plane, no pair.
  std::vector<V> apart = patch(V(-0.45f, -1, 2), right, down, 0.24f, 1.9f);
  const auto far_stile = patch(V(0.21f, -1, 2.3f), right, down, 0.24f, 1.9f);
  apart.insert(apart.end(), far_stile.begin(), far_stile.end());
  ASSERT_TRUE(st::grow_regions(dg::make_cloud_view(apart), p, ws));
  ASSERT_EQ(ws.regions.regions(), 2u);
  st::find_strip_pairs(ws.voxels.points, ws.regions, p, up, ws);
  EXPECT_TRUE(ws.strip_pairs.empty());
}

}  // namespace test_detect_door_leaf_regions
