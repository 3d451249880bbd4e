// SPDX-License-Identifier: BSD-3-Clause
// Steps 4-9 of one region (detect/door_leaf/candidate.hpp): unit_candidates turns the leaf's
// region of a rendered door scene into one rated candidate with the leaf's measures, and a
// region that fails the early pruning into none.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <doorgeom/detect/door_leaf/candidate.hpp>

#include "cloud_test_scene.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_candidate {

namespace dg = doorgeom;
namespace st = doorgeom::door_leaf_stages;

TEST(detect_door_leaf_candidate, the_leaf_region_becomes_one_rated_candidate) {
  doorgeom_test::door_scene s;
  s.distance = 1.4f;
  s.camera_height = 0.74f;
  s.door_x = -0.43f;
  const auto cloud = s.render();
  const auto p = dg::door_leaf_params::paper();
  const Eigen::Vector3f up = p.up.normalized();
  dg::door_leaf_workspace ws;
  ASSERT_TRUE(st::grow_regions(cloud.view(), p, ws));
  st::floor_candidates(ws.voxels, ws.regions, up, p, ws);
  ws.strip_pairs.clear();
  std::vector<dg::door_leaf> out;
  std::size_t leaf_units = 0;
  for (std::size_t r = 0; r < ws.regions.regions(); ++r) {
    const std::size_t before = out.size();
    st::unit_candidates(cloud.view(), p, up, r, ws, out);
    leaf_units += out.size() > before;
  }
  ASSERT_GE(out.size(), 1u);
  // The best candidate is the leaf: its plane at the recessed leaf, its width and handle.
  const dg::door_leaf* best = &out[0];
  for (const auto& d : out)
    if (d.confidence > best->confidence) best = &d;
  EXPECT_NEAR(best->plane.d, s.distance + s.recess, 0.02);
  EXPECT_NEAR(best->width, s.door_width, 0.04);
  EXPECT_TRUE(best->has_handle);
  EXPECT_GT(best->confidence, p.confidence_threshold);
  EXPECT_GT(best->leaf_points, 1000u);
  EXPECT_GT(best->region_points, 100u);
  EXPECT_GE(leaf_units, 1u);
  // Candidates always carry the rating of their measures: confidence in [0, 1].
  for (const auto& d : out) {
    EXPECT_GE(d.confidence, 0.0);
    EXPECT_LE(d.confidence, 1.0);
  }
}

TEST(detect_door_leaf_candidate, a_region_failing_the_early_pruning_gives_nothing) {
  // A floor patch only: horizontal, pruned at step 4.
  std::vector<Eigen::Vector3f> pts;
  for (float x = -1; x <= 1; x += 0.01f)
    for (float z = 1; z <= 3; z += 0.01f) pts.emplace_back(x, 0.74f, z);
  const auto p = dg::door_leaf_params::paper();
  dg::door_leaf_workspace ws;
  ASSERT_TRUE(st::grow_regions(dg::make_cloud_view(pts), p, ws));
  ASSERT_GE(ws.regions.regions(), 1u);
  ws.strip_pairs.clear();
  std::vector<dg::door_leaf> out;
  for (std::size_t r = 0; r < ws.regions.regions(); ++r)
    st::unit_candidates(dg::make_cloud_view(pts), p, p.up.normalized(), r, ws, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace test_detect_door_leaf_candidate
