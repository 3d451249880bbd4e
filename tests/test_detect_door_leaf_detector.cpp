// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <thread>
#include <vector>

#include <doorgeom/detect/door_leaf_detector.hpp>
#include <doorgeom/io/pcd_read.hpp>

#include "cloud_test_scene.hpp"
#include "support/allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_detector {

namespace {
using V = Eigen::Vector3f;
using doorgeom::door_leaf_params;

doorgeom_test::door_scene near_scene() {
  doorgeom_test::door_scene s;
  s.distance = 1.4f;
  s.camera_height = 0.74f;  // §IV-A: the leaf's top is out of view
  s.door_x = -0.43f;
  return s;
}
}  // namespace

TEST(detect_door_leaf, finds_a_framed_leaf_with_its_handle_paper_preset) {
  const auto s = near_scene();
  const auto cloud = s.render();
  const auto res = doorgeom::detect_door_leaves(cloud.view(), door_leaf_params::paper());
  ASSERT_EQ(res.doors.size(), 1u);
  const auto& d = res.doors[0];
  EXPECT_GE(d.confidence, 0.9);
  EXPECT_NEAR(d.width, s.door_width, 0.04);
  EXPECT_NEAR(d.plane.d, s.distance + s.recess, 0.02);
  EXPECT_NEAR(d.plane.normal.z(), -1.0f, 0.01f);
  ASSERT_TRUE(d.has_handle);
  EXPECT_NEAR(d.handle_floor, s.handle_floor, 0.02);  // floor from the sensor height 0.74 m
  EXPECT_NEAR(d.handle_width, s.handle_width, 0.03);
  EXPECT_NEAR(d.handle_height, s.handle_height, 0.03);
  // Corners: left edge at door_x, right edge at door_x + width, in the leaf plane.
  EXPECT_NEAR(d.corners[0].x(), s.door_x, 0.03f);
  EXPECT_NEAR(d.corners[1].x(), s.door_x + s.door_width, 0.03f);
  for (const auto& c : d.corners) EXPECT_NEAR(c.z(), s.distance + s.recess, 0.02f);
  for (double r : d.ratings) EXPECT_TRUE(std::isfinite(r));
  // Visible height: the leaf is cut by the field of view, so dheight rates against it.
  EXPECT_NEAR(d.height, d.visible_height, 0.05);
  EXPECT_GT(d.ratings[1], 0.8);
}

TEST(detect_door_leaf, full_leaf_with_floor_improved_preset) {
  doorgeom_test::door_scene s;  // camera 1.0 m high: the whole leaf and the floor in view
  s.distance = 2.6f;            // the 4 cm recess exceeds the improved slab (1.5 cm + 2.9e-3 z^2)
  s.noise_scale = 0.5f;
  const auto cloud = s.render();
  const auto res = doorgeom::detect_door_leaves(cloud.view(), door_leaf_params{});
  ASSERT_FALSE(res.doors.empty());
  const auto& d = res.doors[0];
  EXPECT_NEAR(d.width, s.door_width, 0.05);
  EXPECT_NEAR(d.height, s.door_height, 0.05);
  ASSERT_TRUE(d.has_handle);
  EXPECT_NEAR(d.handle_floor, s.handle_floor, 0.03);  // floor from the floor region
}

// A leaf flush with its wall (no recess), framed by a casing 12 mm proud of the wall: the
// refill's hull margin takes the casing and the wall beyond it into the leaf's plane; the frame's
// depth step (leaf_edge_step) ends the leaf at the casing.
TEST(detect_door_leaf, flush_leaf_ends_at_the_casing_step) {
  doorgeom_test::door_scene s = near_scene();
  s.distance = 0.9f;
  s.recess = 0.0f;
  s.casing_width = 0.06f;
  s.door_x = -0.45f;
  s.door_width = 0.985f;
  const auto cloud = s.render();
  auto p = door_leaf_params{};
  const auto with = doorgeom::detect_door_leaves(cloud.view(), p);
  p.leaf_edge_step = 0.0f;
  const auto without = doorgeom::detect_door_leaves(cloud.view(), p);
  ASSERT_FALSE(with.candidates.empty());
  ASSERT_FALSE(without.candidates.empty());
  const auto& d = with.candidates[0];
  EXPECT_NEAR(d.width, s.door_width, 0.03);
  EXPECT_NEAR(d.corners[0].x(), s.door_x, 0.03f);
  EXPECT_NEAR(d.corners[1].x(), s.door_x + s.door_width, 0.03f);
  EXPECT_FALSE(with.doors.empty());
  EXPECT_GT(without.candidates[0].width, s.door_width + 0.05)
      << "the casing is taken into the leaf";
}

// A glass inlay (no depth) whose hole joins the handle's shadow: the joined hole is far too large
// for a handle; handle_split_deviations finds the handle's part of it.
TEST(detect_door_leaf, handle_shadow_joined_to_a_glass_inlay) {
  doorgeom_test::door_scene s = near_scene();
  s.glass_x0 = 0.2f;
  s.glass_x1 = 0.7f;  // the handle box spans 0.68-0.80 m from the leaf's left edge
  s.glass_y0 = 0.95f;
  s.glass_y1 = 1.9f;
  const auto cloud = s.render();
  auto p = door_leaf_params{};
  const auto with = doorgeom::detect_door_leaves(cloud.view(), p);
  p.handle_split_deviations = 0.0f;
  const auto without = doorgeom::detect_door_leaves(cloud.view(), p);
  ASSERT_FALSE(with.candidates.empty());
  ASSERT_FALSE(without.candidates.empty());
  const auto& d = with.candidates[0];
  ASSERT_TRUE(d.has_handle);
  EXPECT_NEAR(d.handle_height, s.handle_height, 0.04);
  EXPECT_LT(d.handle_width, 0.2);
  EXPECT_NEAR(d.handle_floor, s.handle_floor, 0.05);
  EXPECT_FALSE(with.doors.empty());
  EXPECT_GT(without.candidates[0].handle_width, 0.4) << "the whole joined hole";
}

// Fig. 9(b): a glass pane (no depth) through the leaf's whole visible height at 0.9 m splits the
// leaf into two strips, each narrower than min_region_width; strip_merge_angle_rad rates the pair
// as one leaf, whose edges are the outer edges of the strips.
TEST(detect_door_leaf, glass_pane_splitting_the_leaf_into_strips) {
  doorgeom_test::door_scene s = near_scene();
  s.distance = 0.9f;  // view from 0.33 to 1.15 m above the floor: all of it beside the pane
  s.glass_x0 = 0.3f * s.door_width;
  s.glass_x1 = 0.7f * s.door_width;
  s.glass_y0 = 0.3f;
  s.glass_y1 = 1.8f;
  const auto cloud = s.render();
  auto p = door_leaf_params{};
  doorgeom::door_leaf_workspace ws;
  doorgeom::door_leaf_result with, without;
  doorgeom::detect_door_leaves(cloud.view(), p, ws, with);
  EXPECT_EQ(ws.strip_pairs.size(), 1u) << "the two strips of the leaf, and no wall pair";
  ASSERT_FALSE(with.doors.empty());
  const auto& d = with.doors[0];
  EXPECT_NEAR(d.width, s.door_width, 0.04);
  EXPECT_NEAR(d.corners[0].x(), s.door_x, 0.03f);
  EXPECT_NEAR(d.corners[1].x(), s.door_x + s.door_width, 0.03f);
  EXPECT_NEAR(d.plane.d, s.distance + s.recess, 0.02);
  ASSERT_TRUE(d.has_handle);
  EXPECT_NEAR(d.handle_floor, s.handle_floor, 0.05);
  EXPECT_LT(d.handle_width, 0.2) << "the pane is a hole of the leaf, not its handle";
  p.strip_merge_angle_rad = 0.0f;  // the paper: each strip is pruned as too narrow
  doorgeom::detect_door_leaves(cloud.view(), p, ws, without);
  EXPECT_TRUE(without.candidates.empty());
  EXPECT_TRUE(ws.strip_pairs.empty());
  EXPECT_TRUE(doorgeom::detect_door_leaves(cloud.view(), door_leaf_params::paper()).doors.empty());
}

// The wall beside a recessed panel (a bricked-up doorway's niche, 3 cm behind the wall) is two
// coplanar strips too, but the gap between them is a surface, not a hole: not merged.
TEST(detect_door_leaf, strips_beside_a_niche_are_not_merged) {
  doorgeom_test::door_scene s = near_scene();
  s.distance = 0.9f;
  s.recess = 0.03f;
  s.handle = false;
  const auto cloud = s.render();
  auto p = door_leaf_params{};
  doorgeom::door_leaf_workspace ws;
  doorgeom::door_leaf_result res;
  doorgeom::detect_door_leaves(cloud.view(), p, ws, res);
  EXPECT_TRUE(ws.strip_pairs.empty());
  p.strip_gap_band = 0.0f;  // without the gap test the two wall strips would be merged
  doorgeom::detect_door_leaves(cloud.view(), p, ws, res);
  EXPECT_EQ(ws.strip_pairs.size(), 1u);
}

// min_handle_cells: a hole box narrower or shorter than that many raster cells is no handle. The
// scene's 12 x 6 cm hole passes the improved preset's 1.5 cells (1 cm cells at 1.4 m) and is
// dropped when the minimum exceeds its height.
TEST(detect_door_leaf, handle_holes_below_the_raster_resolution_are_dropouts) {
  const auto cloud = near_scene().render();
  auto p = door_leaf_params{};
  const auto kept = doorgeom::detect_door_leaves(cloud.view(), p);
  ASSERT_FALSE(kept.doors.empty());
  ASSERT_TRUE(kept.doors[0].has_handle);
  EXPECT_GE(kept.doors[0].handle_height, 1.5 * 0.01);
  p.min_handle_cells = 10.0f;  // 10 cm: more than the hole's height
  const auto dropped = doorgeom::detect_door_leaves(cloud.view(), p);
  ASSERT_FALSE(dropped.candidates.empty());
  EXPECT_FALSE(dropped.candidates[0].has_handle);
  EXPECT_TRUE(dropped.doors.empty());
}

TEST(detect_door_leaf, no_handle_no_door_and_plain_wall) {
  auto s = near_scene();
  s.handle = false;
  const auto r1 = doorgeom::detect_door_leaves(s.render().view(), door_leaf_params::paper());
  EXPECT_TRUE(r1.doors.empty());  // four of eight measures rate 0
  ASSERT_FALSE(r1.candidates.empty());
  EXPECT_FALSE(r1.candidates[0].has_handle);
  EXPECT_LE(r1.candidates[0].confidence, 0.5 + 1e-9);
  s.door = false;
  EXPECT_TRUE(
      doorgeom::detect_door_leaves(s.render().view(), door_leaf_params::paper()).doors.empty());
}

TEST(detect_door_leaf, threshold_and_ignored_measures) {
  const auto cloud = near_scene().render();
  auto p = door_leaf_params::paper();
  p.confidence_threshold = 1.0;
  const auto r = doorgeom::detect_door_leaves(cloud.view(), p);
  EXPECT_TRUE(r.doors.empty());
  ASSERT_FALSE(r.candidates.empty());
  // Ignoring every handle measure (variance 0): the confidence is the mean of the other four.
  p = door_leaf_params::paper();
  p.measures.handle_width.deviation = p.measures.handle_height.deviation = 0;
  p.measures.handle_floor.deviation = p.measures.handle_frame.deviation = 0;
  const auto q = doorgeom::detect_door_leaves(cloud.view(), p);
  ASSERT_FALSE(q.candidates.empty());
  const auto& d = q.candidates[0];
  EXPECT_TRUE(std::isnan(d.ratings[2]));
  EXPECT_NEAR(d.confidence, (d.ratings[0] + d.ratings[1] + d.ratings[6] + d.ratings[7]) / 4.0,
              1e-12);
}

TEST(detect_door_leaf, bad_input_is_well_defined) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<V> all_nan(640 * 480, V(nan, nan, nan)), single = {V(0, 0, 2)}, line,
                                                       dup(5000, V(0.1f, 0.2f, 2.0f));
  for (int i = 0; i < 5000; ++i) line.push_back(V(0.001f * i, 0, 2));
  auto no_planes = [] {  // a sphere of radius 0.5: curved everywhere
    std::vector<V> p;
    for (int i = 0; i < 100; ++i)
      for (int j = 0; j < 100; ++j) {
        const float th = 3.14159f * (i + 0.5f) / 100, ph = 6.28318f * j / 100;
        p.push_back(V(0.5f * std::sin(th) * std::cos(ph), 0.5f * std::cos(th),
                      3.0f + 0.5f * std::sin(th) * std::sin(ph)));
      }
    return p;
  }();
  for (const auto* pts : {&all_nan, &single, &line, &dup, &no_planes}) {
    const auto r = doorgeom::detect_door_leaves(
        doorgeom::make_cloud_view(*pts, pts == &all_nan ? 640 : 0, pts == &all_nan ? 480 : 0));
    EXPECT_TRUE(r.doors.empty());
  }
  EXPECT_TRUE(doorgeom::detect_door_leaves(doorgeom::cloud_view()).doors.empty());
  auto p = door_leaf_params::paper();
  p.voxel.leaf_size = 0.0f;
  EXPECT_THROW((void)doorgeom::detect_door_leaves(doorgeom::make_cloud_view(dup), p),
               doorgeom::invalid_argument);
  p = door_leaf_params::paper();
  p.growing.radius = 1.0f;  // larger than the normals' radius
  EXPECT_THROW((void)doorgeom::detect_door_leaves(doorgeom::make_cloud_view(dup), p),
               doorgeom::invalid_argument);
  p = door_leaf_params::paper();
  p.up = V::Zero();
  EXPECT_THROW((void)doorgeom::detect_door_leaves(doorgeom::make_cloud_view(dup), p),
               doorgeom::invalid_argument);
}

TEST(detect_door_leaf, workspace_reuse_gives_identical_results_without_growth) {
  const auto cloud = near_scene().render();
  doorgeom::door_leaf_workspace ws;
  const auto p = door_leaf_params::paper();
  doorgeom::door_leaf_result again;
  doorgeom::detect_door_leaves(cloud.view(), p, ws, again);
  const auto first = again.candidates;
  const auto* vox = ws.voxels.points.data();
  const auto cap = ws.refill.capacity();
  doorgeom::detect_door_leaves(cloud.view(), p, ws, again);
  ASSERT_EQ(again.candidates.size(), first.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(again.candidates[k].confidence, first[k].confidence);
    EXPECT_EQ(again.candidates[k].corners[0], first[k].corners[0]);
  }
  EXPECT_EQ(ws.voxels.points.data(), vox);
  EXPECT_EQ(ws.refill.capacity(), cap);
  // A third call on the warmed workspace allocates nothing, with either preset.
  for (const auto& q : {p, door_leaf_params{}}) {
    doorgeom::detect_door_leaves(cloud.view(), q, ws, again);
    doorgeom::test::count_allocations scope;
    doorgeom::detect_door_leaves(cloud.view(), q, ws, again);
    const std::size_t n = scope.count();
#ifndef DOORGEOM_NO_ALLOCATION_COUNTER
    EXPECT_EQ(n, 0u);
#else
    (void)n;
#endif
  }
}

// Two detectors with their own workspaces on one shared cloud, concurrently (std::thread), give
// exactly the sequential results (run under TSan: see docs/door_leaf.md).
TEST(detect_door_leaf, two_detectors_run_concurrently_on_one_cloud) {
  const auto cloud = near_scene().render();
  const auto view = cloud.view();
  const door_leaf_params prm[2] = {door_leaf_params::paper(), door_leaf_params{}};
  doorgeom::door_leaf_result ref[2];
  for (int k = 0; k < 2; ++k) ref[k] = doorgeom::detect_door_leaves(view, prm[k]);
  doorgeom::door_leaf_result out[2][2];  // [thread][preset]
  const auto run = [&](int t) {
    doorgeom::door_leaf_workspace ws;
    for (int k = 0; k < 2; ++k) doorgeom::detect_door_leaves(view, prm[k], ws, out[t][k]);
  };
  std::thread t0(run, 0), t1(run, 1);
  t0.join();
  t1.join();
  for (int k = 0; k < 2; ++k) {
    ASSERT_FALSE(ref[k].doors.empty());
    for (int t = 0; t < 2; ++t) {
      const auto& o = out[t][k];
      ASSERT_EQ(o.candidates.size(), ref[k].candidates.size());
      ASSERT_EQ(o.doors.size(), ref[k].doors.size());
      for (std::size_t c = 0; c < o.candidates.size(); ++c) {
        EXPECT_EQ(o.candidates[c].confidence, ref[k].candidates[c].confidence);
        EXPECT_EQ(o.candidates[c].width, ref[k].candidates[c].width);
        EXPECT_EQ(o.candidates[c].height, ref[k].candidates[c].height);
        for (std::size_t j = 0; j < 4; ++j)
          EXPECT_EQ(o.candidates[c].corners[j], ref[k].candidates[c].corners[j]);
        EXPECT_EQ(o.candidates[c].ratings, ref[k].candidates[c].ratings);
      }
    }
  }
}

TEST(detect_door_leaf, unorganized_view_of_the_same_points) {
  const auto cloud = near_scene().render();
  const auto org = doorgeom::detect_door_leaves(cloud.view(), door_leaf_params::paper());
  const auto flat = doorgeom::detect_door_leaves(doorgeom::make_cloud_view(cloud.points),
                                                 door_leaf_params::paper());
  ASSERT_EQ(org.doors.size(), flat.doors.size());
  if (!org.doors.empty()) {
    EXPECT_EQ(org.doors[0].confidence, flat.doors[0].confidence);
  }
}

TEST(detect_door_leaf, office1_real_cloud) {
  const std::string path = std::string(DOORGEOM_SHARED_DATA_DIR) + "/pcl-office1/office1.pcd";
  if (!std::ifstream(path)) GTEST_SKIP() << "shared data absent: " << path;
  const auto cloud = doorgeom::read_pcd(path);
  const auto res = doorgeom::detect_door_leaves(cloud.view(), door_leaf_params{});
  ASSERT_EQ(res.doors.size(), 1u) << "the framed door, once";
  const auto& d = res.doors[0];
  // The closed door straight ahead, recessed behind the wall (the cloud's own metric puts it at
  // about 5.1 m; see docs/door_leaf.md).
  const V c = 0.25f * (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]);
  EXPECT_NEAR(c.x(), -0.1f, 0.15f);
  EXPECT_NEAR(c.z(), 5.12f, 0.1f);
  EXPECT_GE(d.confidence, 0.8);
  EXPECT_GE(d.width, 0.8);
  EXPECT_LE(d.width,
            1.0);  // the frame's depth step ends the leaf (leaf_edge_step); 1.047 m without
  EXPECT_GE(d.height, 1.9);
  EXPECT_LE(d.height, 2.15);
}

}  // namespace test_detect_door_leaf_detector
