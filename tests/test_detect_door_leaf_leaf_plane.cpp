// SPDX-License-Identifier: BSD-3-Clause
// Steps 5-6 of the door-leaf detector (detect/door_leaf/leaf_plane.hpp, §III-C): the region's
// hull, the refill from the input cloud within the slab and the grown hull, and the RANSAC plane
// of the refill; the border raster's cell grows with the point spacing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <vector>

#include <doorgeom/detect/door_leaf/leaf_plane.hpp>
#include <doorgeom/detect/door_leaf/regions.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_leaf_plane {

namespace dg = doorgeom;
namespace st = doorgeom::door_leaf_stages;
using V = Eigen::Vector3f;

namespace {
std::vector<V> grid(float x0, float x1, float y0, float y1, float z, float step) {
  std::vector<V> pts;
  for (float x = x0; x <= x1 + 1e-4f; x += step)
    for (float y = y0; y <= y1 + 1e-4f; y += step) pts.emplace_back(x, y, z);
  return pts;
}
const V up(0, -1, 0);

// The whole of `region` as unit 0 (ws.unit_idx = 0 .. n-1) and its plane frame after the early
// pruning; false when the pruning rejects it.
bool unit_of(const std::vector<V>& region, const dg::door_leaf_params& p,
             dg::door_leaf_workspace& ws, dg::plane_frame& f0) {
  ws.unit_idx.resize(region.size());
  std::iota(ws.unit_idx.begin(), ws.unit_idx.end(), 0u);
  std::optional<dg::plane_fit<float>> fit;
  if (!st::early_pruning(p, up, region, fit)) return false;
  f0 = dg::plane_frame::make(fit->model, up, fit->centroid);
  return true;
}
}  // namespace

TEST(detect_door_leaf_leaf_plane, refill_takes_the_slab_inside_the_grown_hull_and_fits_its_plane) {
  const auto p = dg::door_leaf_params::paper();  // slab +-1.5 cm, hull grown by 2 cm, c = 0
  // The region: a 0.8 x 1.8 m leaf at z = 2 (2 cm voxels). The input cloud: the same leaf at
  // 1 cm plus a 0.3 m margin of wall around it, and a second surface 5 cm behind.
  const std::vector<V> region = grid(-0.4f, 0.4f, -0.9f, 0.9f, 2.0f, 0.02f);
  std::vector<V> cloud = grid(-0.7f, 0.7f, -1.2f, 1.2f, 2.0f, 0.01f);
  const std::size_t front = cloud.size();
  const auto behind = grid(-0.4f, 0.4f, -0.9f, 0.9f, 2.05f, 0.01f);
  cloud.insert(cloud.end(), behind.begin(), behind.end());
  dg::door_leaf_workspace ws;
  dg::plane_frame f0;
  ASSERT_TRUE(unit_of(region, p, ws, f0));
  float cell = p.boundary.cell_size;
  const dg::ransac_plane_result* rr = st::refill_and_fit(
      dg::make_cloud_view(cloud), dg::make_cloud_view(region), p, up, f0, 0, 0.0f, ws, cell);
  ASSERT_NE(rr, nullptr);
  // Refilled: the front points within the hull grown by 2 cm (0.84 x 1.84 m at 1 cm: 85 x 185),
  // none of the surface behind.
  std::size_t from_behind = 0;
  for (const auto i : ws.refill) {
    from_behind += i >= front;
    const V& q = cloud[i];
    EXPECT_LE(std::abs(q.x()), 0.42f + 1e-4f);
    EXPECT_LE(std::abs(q.y()), 0.92f + 1e-4f);
  }
  EXPECT_EQ(from_behind, 0u);
  EXPECT_GE(ws.refill.size(), 83u * 183u);  // the grid's edge rows sit on the grown hull
  EXPECT_LE(ws.refill.size(), 85u * 185u);
  const std::size_t front_refill = ws.refill.size();
  EXPECT_NEAR(std::abs(rr->model.normal.z()), 1.0f, 1e-4f);
  EXPECT_NEAR(std::abs(rr->model.d), 2.0f, 1e-3f);
  EXPECT_EQ(rr->inliers.size(), ws.refill.size());
  // Mean spacing sqrt(hull area / inliers) = about 1 cm; the cell is at least 2 x that.
  EXPECT_GE(cell, 0.019f);
  EXPECT_LE(cell, 0.021f);
  // A wider slab takes the surface behind too.
  auto wide = p;
  wide.refill_depth_margin = 0.06f;
  ASSERT_NE(st::refill_and_fit(dg::make_cloud_view(cloud), dg::make_cloud_view(region), wide, up,
                               f0, 0, 0.0f, ws, cell),
            nullptr);
  EXPECT_EQ(ws.refill.size(), front_refill + behind.size());
}

TEST(detect_door_leaf_leaf_plane, no_plane_from_too_few_points_or_a_non_vertical_refill) {
  const auto p = dg::door_leaf_params::paper();
  const std::vector<V> region = grid(-0.4f, 0.4f, -0.9f, 0.9f, 2.0f, 0.02f);
  dg::door_leaf_workspace ws;
  dg::plane_frame f0;
  ASSERT_TRUE(unit_of(region, p, ws, f0));
  float cell = p.boundary.cell_size;
  // An input cloud with nothing in the slab: nothing refilled.
  const auto far = grid(-0.4f, 0.4f, -0.9f, 0.9f, 3.0f, 0.01f);
  EXPECT_EQ(st::refill_and_fit(dg::make_cloud_view(far), dg::make_cloud_view(region), p, up, f0, 0,
                               0.0f, ws, cell),
            nullptr);
  EXPECT_TRUE(ws.refill.empty());
  // With `up` along z the same vertical leaf is a floor: the plane is rejected.
  EXPECT_EQ(st::refill_and_fit(dg::make_cloud_view(region), dg::make_cloud_view(region), p,
                               V(0, 0, 1), f0, 0, 0.0f, ws, cell),
            nullptr);
}

// §III-C, "projecting all the points into a perfect plane model": every refilled point
// (project_all_points, the paper) or the plane's inliers only (the recommended default).
TEST(detect_door_leaf_leaf_plane, projection_of_every_refilled_point_or_the_inliers) {
  // The leaf plane z = 2 seen from the origin; three points on it, one 1.2 cm in front of it
  // (refilled by the 1.5 cm slab, outside the 1 cm RANSAC threshold) and one beyond the edges.
  const std::vector<Eigen::Vector3f> pts = {{0.1f, 0.2f, 2.0f},
                                            {0.3f, -0.4f, 2.0f},
                                            {-0.2f, 0.0f, 2.0f},
                                            {0.25f, 0.1f, 1.988f},
                                            {5.0f, 0.0f, 2.0f}};
  const auto cloud = dg::make_cloud_view(pts);
  const dg::plane3f leaf(Eigen::Vector3f(0, 0, -1), 2.0f);
  const auto frame = dg::plane_frame::make(leaf, Eigen::Vector3f(0, -1, 0), pts[0]);
  dg::ransac_plane_result rr;
  rr.found = true;
  rr.model = leaf;
  rr.inliers = {0, 1, 2, 4};
  const std::vector<std::uint32_t> refill = {0, 1, 2, 3, 4};
  const float inf = std::numeric_limits<float>::infinity();
  const Eigen::Vector2f lo(-1.0f, -inf), hi(1.0f, inf);  // the leaf's edges: |s| <= 1 m
  std::vector<Eigen::Vector2f> out;
  auto p = dg::door_leaf_params::paper();
  EXPECT_TRUE(p.project_all_points);
  st::project_onto_plane(cloud, p, rr, refill, frame, lo, hi, out);
  ASSERT_EQ(out.size(), 4u);  // the point 1.2 cm off the plane is projected onto it
  EXPECT_EQ(out[3], frame.to_2d(pts[3]));
  EXPECT_NEAR((frame.to_3d(out[3]) - Eigen::Vector3f(0.25f, 0.1f, 2.0f)).norm(), 0.0f, 1e-5f);
  p.project_all_points = false;
  EXPECT_FALSE(dg::door_leaf_params{}.project_all_points);
  st::project_onto_plane(cloud, p, rr, refill, frame, lo, hi, out);
  ASSERT_EQ(out.size(), 3u);  // inliers only; the point beyond the edges is dropped either way
  for (const auto& q : out) EXPECT_LE(std::abs(q.x()), 1.0f);
}

}  // namespace test_detect_door_leaf_leaf_plane
