// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include <doorgeom/cloud/region_growing.hpp>
#include <doorgeom/cloud/voxel_grid.hpp>

#include "cloud_test_scene.hpp"
#include "support/allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_region_growing {

namespace {
using V = Eigen::Vector3f;

doorgeom::region_growing_result grow(const std::vector<V>& pts,
                                     const doorgeom::region_growing_params& p,
                                     float normal_radius = 0.05f) {
  const auto view = doorgeom::make_cloud_view(pts);
  doorgeom::grid_index idx(view, normal_radius);
  const auto normals = doorgeom::estimate_normals(view, doorgeom::normal_params{normal_radius});
  return doorgeom::region_growing(normals, idx, p);
}
}  // namespace

TEST(cloud_region_growing, two_perpendicular_planes_give_two_regions) {
  std::vector<V> pts;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) {
      pts.push_back(V(0.02f * i, 0.02f * j, 2.0f));               // wall facing the sensor
      pts.push_back(V(0.02f * i, 1.0f, 2.0f - 0.02f * (j + 1)));  // floor
    }
  doorgeom::region_growing_params p;
  p.min_region_size = 100;
  const auto r = grow(pts, p);
  ASSERT_EQ(r.regions(), 2u);
  // Each region is one plane (minus the crease, which has high curvature and differing normals).
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_GT(r.region_size(k), 2000u);
    const bool wall = pts[*r.region_begin(k)].y() != 1.0f;
    for (auto it = r.region_begin(k); it != r.region_end(k); ++it) {
      if (wall) {
        EXPECT_FLOAT_EQ(pts[*it].z(), 2.0f);
      } else {
        EXPECT_FLOAT_EQ(pts[*it].y(), 1.0f);
      }
    }
  }
  EXPECT_GE(r.region_size(0), r.region_size(1));  // largest first
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (r.labels[i] >= 0) {
      EXPECT_LT(static_cast<std::size_t>(r.labels[i]), r.regions());
    }
}

TEST(cloud_region_growing, parallel_planes_with_a_step_separate) {
  // A door leaf 4 cm behind a wall: same normal, disconnected at the step.
  std::vector<V> pts;
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 60; ++j) {
      const float x = 0.02f * i;
      pts.push_back(V(x, 0.02f * j, x < 0.8f ? 3.0f : 3.04f));
    }
  doorgeom::region_growing_params p;
  p.min_region_size = 50;
  const auto r = grow(pts, p);
  ASSERT_EQ(r.regions(), 2u);
  EXPECT_NE(r.labels[0], r.labels[pts.size() - 1]);
}

TEST(cloud_region_growing, thresholds_and_min_size) {
  const auto pts = doorgeom_test::plane_patch(40, 40, 0.02f, 2.0f, 9, 0.003f);
  doorgeom::region_growing_params p;
  p.min_region_size = 2000;  // larger than the cloud: nothing survives
  EXPECT_EQ(grow(pts, p).regions(), 0u);
  p.min_region_size = 10;
  p.angle_threshold_rad =
      0.0f;  // no neighbour is exactly parallel: only singleton regions, dropped
  EXPECT_EQ(grow(pts, p).regions(), 0u);
  p.angle_threshold_rad = 0.5f;
  p.curvature_threshold = 1.0f;
  const auto r = grow(pts, p);
  ASSERT_EQ(r.regions(), 1u);
  EXPECT_EQ(r.region_size(0), pts.size());
  p.max_region_size = 100;
  EXPECT_EQ(grow(pts, p).regions(), 0u);
  p.angle_threshold_rad = -1.0f;
  EXPECT_THROW((void)grow(pts, p), doorgeom::invalid_argument);
}

// §III-C grows from the point of lowest curvature first. A chain of 21 points with one normal:
// points 0-9 and 11-20 flat (curvature 0.01), point 10 a crease (0.5, above c_th). From the
// lowest seed, region 0-9 takes the crease without growing past it (a point above c_th joins a
// region but is not expanded), and 11-20 is a second region. Seeded from the crease first, the
// one region would take the whole chain.
TEST(cloud_region_growing, seeds_in_order_of_increasing_curvature) {
  const std::size_t n = 21;
  doorgeom::normals_result normals;
  normals.normals.assign(n, Eigen::Vector3f(0, 0, -1));
  normals.curvature.assign(n, 0.01f);
  normals.curvature[10] = 0.5f;
  normals.valid = n;
  doorgeom::neighbour_graph g;  // i - 1 and i + 1
  g.offsets.assign(1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) g.indices.push_back(static_cast<std::uint32_t>(i - 1));
    if (i + 1 < n) g.indices.push_back(static_cast<std::uint32_t>(i + 1));
    g.offsets.push_back(static_cast<std::uint32_t>(g.indices.size()));
  }
  doorgeom::region_growing_params p;
  p.min_region_size = 1;
  doorgeom::region_growing_workspace ws;
  doorgeom::region_growing_result r;
  doorgeom::region_growing(normals, g, p, ws, r);
  ASSERT_EQ(r.regions(), 2u);
  EXPECT_EQ(r.labels[0], r.labels[10]) << "the crease joins the region grown from point 0";
  EXPECT_NE(r.labels[10], r.labels[11]) << "and is not grown past";
  EXPECT_EQ(r.labels[11], r.labels[20]);
}

TEST(cloud_region_growing, degenerate_inputs) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<V> all_nan(50, V(nan, nan, nan)), single = {V(0, 0, 1)}, line;
  for (int i = 0; i < 100; ++i) line.push_back(V(0.01f * i, 0, 1));
  doorgeom::region_growing_params p;
  p.min_region_size = 1;
  for (const auto* pts : {&all_nan, &single, &line}) {
    const auto r = grow(*pts, p);
    EXPECT_EQ(r.regions(), 0u);
    EXPECT_EQ(r.labels.size(), pts->size());
  }
  // Determinism: the same cloud twice gives the same labels.
  const auto pts = doorgeom_test::plane_patch(30, 30, 0.02f, 1.0f, 2, 0.004f);
  EXPECT_EQ(grow(pts, {}).labels, grow(pts, {}).labels);
}

// Voxel grid, grid, normals with the graph and region growing on the noisy door scene with
// reused workspaces: the second pass allocates nothing and gives the same regions; seeds tie by
// index (the radix sort of the curvature keys is stable), regions tie by seed order.
TEST(cloud_region_growing, reused_workspaces_allocate_nothing) {
  doorgeom_test::door_scene s;
  s.distance = 2.6f;
  s.noise_scale = 0.5f;
  const auto cloud = s.render();
  doorgeom::voxel_grid_workspace vws;
  doorgeom::grid_index idx;
  doorgeom::normals_result normals;
  doorgeom::neighbour_graph g;
  doorgeom::normals_scratch sc;
  doorgeom::region_growing_workspace rws;
  std::vector<std::int32_t> labels;
  doorgeom::region_growing_result rg;
  doorgeom::voxel_grid_result vg;
  std::size_t allocations = 0;
  for (int pass = 0; pass < 2; ++pass) {
    doorgeom::test::count_allocations scope;
    doorgeom::voxel_grid(cloud.view(), doorgeom::voxel_grid_params{0.02f}, vws, vg);
    idx.build(vg.view(), 0.05f);
    doorgeom::estimate_normals(vg.view(), idx, doorgeom::normal_params{0.05f}, normals, &g, 0.03f,
                               sc);
    doorgeom::region_growing(normals, g, doorgeom::region_growing_params{}, rws, rg);
    allocations = scope.count();
    if (pass == 0) {
      labels = rg.labels;
      EXPECT_GE(rg.regions(), 2u);
    } else {
      EXPECT_EQ(rg.labels, labels);
    }
  }
#ifndef DOORGEOM_NO_ALLOCATION_COUNTER
  EXPECT_EQ(allocations, 0u);
#else
  (void)allocations;  // the counter never counts in sanitizer builds
#endif
  // Equal curvatures: seeds in index order, equal sizes: regions in seed order.
  doorgeom::normals_result flat;
  flat.normals = {V(0, 0, -1), V(1, 0, 0), V(0, 0, -1), V(1, 0, 0)};
  flat.curvature = {0.0f, -0.0f, 0.0f, 0.0f};
  doorgeom::neighbour_graph pairs;
  pairs.offsets = {0, 1, 2, 3, 4};
  pairs.indices = {2, 3, 0, 1};
  doorgeom::region_growing_params p;
  p.min_region_size = 1;
  doorgeom::region_growing_result r;
  doorgeom::region_growing(flat, pairs, p, rws, r);
  ASSERT_EQ(r.regions(), 2u);
  EXPECT_EQ(std::vector<std::uint32_t>(r.region_begin(0), r.region_end(0)),
            (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(std::vector<std::uint32_t>(r.region_begin(1), r.region_end(1)),
            (std::vector<std::uint32_t>{1, 3}));
}

}  // namespace test_cloud_region_growing
