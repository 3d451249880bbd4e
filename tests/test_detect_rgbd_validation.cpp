// SPDX-License-Identifier: BSD-3-Clause
// RGB + depth door detector, §4.4 validation and assembly (detect/rgbd_door/validation.hpp,
// assembly.hpp): geometry, side re-validation, the bottom-edge (window) checks with the thesis'
// Fig. 5.2 failure, rectangle validation, doorway assembly and the final filter.
#include <gtest/gtest.h>

#include <doorgeom/detect/rgbd_door/assembly.hpp>
#include <doorgeom/detect/rgbd_door/validation.hpp>

#include "rgbd_door_scene.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_rgbd_validation {

using namespace doorgeom;

namespace {

quad<float> box(float x0, float y0, float x1, float y1) {
  return {vec2<float>(x0, y0), vec2<float>(x1, y0), vec2<float>(x1, y1), vec2<float>(x0, y1)};
}

// Normalised depth: wall 0.2; opening [x0, x1] x [y0, y1] at 0.9; below y1 a floor that recedes
// upwards by `floor_slope` per row (0.027 over the 18 px of a test) inside and outside the opening,
// or a flat wall (window).
image<float> opening(int x0, int x1, int y0, int y1, bool floor, bool step_at_foot = false,
                     float floor_slope = 0.0015f) {
  image<float> d(400, 400, 0.2f);
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x) {
      const bool inside = x >= x0 && x <= x1 && y >= y0 && y <= y1;
      if (floor && y > y1 - 40) {
        // floor: 0.2 at row y1, nearer below, farther above (inside the opening only)
        d(x, y) = 0.2f - floor_slope * float(y - y1);
        if (inside && step_at_foot) d(x, y) = 0.9f;
        if (!inside && y <= y1) d(x, y) = 0.2f;
      } else if (inside) {
        d(x, y) = 0.9f;
      }
    }
  return d;
}

rgbd_door model_of(const quad<float>& q) {
  rgbd_door m;
  m.polygon = q;
  m.left = m.left_side = segment2f(q[0], q[3]);
  m.right = m.right_side = segment2f(q[1], q[2]);
  m.top = segment2f(q[0], q[1]);
  return m;
}

const rgbd_edge_test_params ep{};

}  // namespace

TEST(detect_rgbd_validation, geometry_order_convexity_and_minimum_size) {
  const rgbd_validation_params vp{};  // min width 40, height 100
  EXPECT_TRUE(geometric_validation(box(100, 50, 200, 300), vp, 1.0));
  EXPECT_FALSE(geometric_validation(box(100, 50, 130, 300), vp, 1.0));  // 30 px wide
  EXPECT_FALSE(geometric_validation(box(100, 50, 200, 120), vp, 1.0));  // 70 px high
  EXPECT_TRUE(geometric_validation(box(100, 50, 130, 300), vp, 0.5));   // px scale halves it
  quad<float> flipped = box(100, 50, 200, 300);
  std::swap(flipped[0], flipped[3]);  // upper corner below the lower one
  EXPECT_FALSE(geometric_validation(flipped, vp, 1.0));
  quad<float> bow = box(100, 50, 200, 300);
  std::swap(bow[2], bow[3]);  // a bow-tie: not convex
  EXPECT_FALSE(geometric_validation(bow, vp, 1.0));
  quad<float> dent = box(100, 50, 200, 300);
  dent[2] = vec2<float>(120, 80);  // inward corner: not convex
  EXPECT_FALSE(geometric_validation(dent, vp, 1.0));
}

TEST(detect_rgbd_validation, sides_must_still_be_edges_and_not_protrude) {
  const image<float> d = opening(100, 200, 100, 300, false);
  const rgbd_validation_params vp{};
  EXPECT_TRUE(side_validation(d.view(), segment2f(99.5f, 100, 99.5f, 300), true, ep, vp, 1.0));
  EXPECT_TRUE(side_validation(d.view(), segment2f(200.5f, 100, 200.5f, 300), false, ep, vp, 1.0));
  EXPECT_FALSE(side_validation(d.view(), segment2f(99.5f, 100, 99.5f, 300), false, ep, vp, 1.0));
  // protruding below: the lower half 250..390 has 50 of 140 px on the edge -> fails at 0.6
  EXPECT_FALSE(side_validation(d.view(), segment2f(99.5f, 110, 99.5f, 390), true, ep, vp, 1.0));
  // protruding above: the whole side 0..300 has 2/3 on the edge, passes the reduced 0.4;
  // 0..380 has less than half of the lower half on it
  EXPECT_TRUE(side_validation(d.view(), segment2f(99.5f, 0, 99.5f, 300), true, ep, vp, 1.0));
  rgbd_validation_params strict = vp;
  strict.reduced_majority = 0.7;  // then the whole-side test rejects the long side
  EXPECT_FALSE(side_validation(d.view(), segment2f(99.5f, 0, 99.5f, 300), true, ep, strict, 1.0));
}

TEST(detect_rgbd_validation, door_on_a_floor_passes_the_bottom_checks_a_window_does_not) {
  const rgbd_validation_params vp = rgbd_door_params{}.validation;
  const rgbd_validation_params paper = rgbd_door_params::paper().validation;
  const image<float> door = opening(100, 200, 100, 300, true);
  const image<float> window = opening(100, 200, 100, 200, false);
  for (const rgbd_validation_params* p : {&vp, &paper}) {
    EXPECT_TRUE(bottom_validation(door.view(), box(100, 100, 200, 300.5f), ep, *p, 1.0));
    EXPECT_FALSE(bottom_validation(window.view(), box(100, 100, 200, 200.5f), ep, *p, 1.0));
  }
  // check 1 alone: a bottom side on a flat wall (no floor slope) is no door's bottom
  const image<float> flat(400, 400, 0.2f);
  EXPECT_FALSE(bottom_validation(flat.view(), box(100, 100, 200, 300), ep, vp, 1.0));
}

TEST(detect_rgbd_validation, thesis_fig_5_2_failure_depth_step_at_the_foot) {
  // The opening's depth reaches the floor row: a large step at the door's bottom edge, as in the
  // thesis' Fig. 5.2. The thesis' window test takes it for a window; doorgeom's floor check sees
  // the floor recede below it and keeps it.
  const image<float> d = opening(100, 200, 100, 300, true, true);
  const quad<float> q = box(100, 100, 200, 300.5f);
  EXPECT_FALSE(bottom_validation(d.view(), q, ep, rgbd_door_params::paper().validation, 1.0));
  EXPECT_TRUE(bottom_validation(d.view(), q, ep, rgbd_door_params{}.validation, 1.0));
  // ... and a window keeps failing with the floor check: the wall below it does not recede
  const image<float> w = opening(100, 200, 100, 200, false);
  EXPECT_FALSE(bottom_validation(w.view(), box(100, 100, 200, 200.5f), ep,
                                 rgbd_door_params{}.validation, 1.0));
}

TEST(detect_rgbd_validation, bottom_out_of_view_skips_the_bottom_checks_when_enabled) {
  const image<float> d = opening(100, 200, 100, 399, false);
  const quad<float> q = box(100, 100, 200, 398);
  EXPECT_TRUE(bottom_validation(d.view(), q, ep, rgbd_door_params{}.validation, 1.0));
  EXPECT_FALSE(bottom_validation(d.view(), q, ep, rgbd_door_params::paper().validation, 1.0));
}

TEST(detect_rgbd_validation, edge_validation_combines_sides_and_bottom) {
  const image<float> d = opening(100, 200, 100, 300, true);
  const rgbd_door m = model_of(box(99.5f, 99.5f, 200.5f, 300.5f));
  bool sides_failed = true;
  EXPECT_TRUE(
      edge_validation(d.view(), m, ep, rgbd_door_params{}.validation, 1.0, false, &sides_failed));
  EXPECT_FALSE(sides_failed);
  // a side extended below its depth line (colour extension): tested only down to the depth line
  rgbd_door ext = model_of(box(99.5f, 99.5f, 200.5f, 395));
  ext.left.b = vec2<float>(99.5f, 300);
  ext.right.b = vec2<float>(200.5f, 300);
  EXPECT_FALSE(
      edge_validation(d.view(), ext, ep, rgbd_door_params{}.validation, 1.0, false, &sides_failed));
  EXPECT_TRUE(sides_failed);
  edge_validation(d.view(), ext, ep, rgbd_door_params{}.validation, 1.0, true, &sides_failed);
  EXPECT_FALSE(sides_failed);
}

TEST(detect_rgbd_validation, rectangle_rejects_comparable_inner_edges_and_crossing_edges) {
  const quad<float> q = box(100, 100, 200, 300);
  const rgbd_validation_params vp{};  // comparable 0.5, near 8
  rgbd_lines depth;
  depth.horizontal = {segment2f(101, 101, 199, 101),   // the model's own top: near, ignored
                      segment2f(120, 200, 180, 200),   // inside, 60 >= 0.5 * 100: comparable
                      segment2f(140, 150, 160, 150),   // inside, short
                      segment2f(150, 250, 260, 250)};  // starts inside, crosses out
  depth.vertical = {segment2f(150, 120, 150, 250),     // inside, 130 >= 0.5 * 200
                    segment2f(300, 50, 300, 350)};     // outside
  EXPECT_TRUE(rectangle_validation(q, depth, {0, 2}, {1}, {}, vp, 1.0));
  EXPECT_FALSE(rectangle_validation(q, depth, {1}, {}, {}, vp, 1.0));
  EXPECT_FALSE(rectangle_validation(q, depth, {3}, {}, {}, vp, 1.0));
  EXPECT_FALSE(rectangle_validation(q, depth, {}, {}, {0}, vp, 1.0));
  rgbd_validation_params loose = vp;
  loose.comparable_ratio = 0.7;  // 60 < 70 and 130 < 140: no longer comparable
  EXPECT_TRUE(rectangle_validation(q, depth, {1}, {0}, {}, loose, 1.0));
}

TEST(detect_rgbd_validation, doorway_assembly_of_configuration_3) {
  rgbd_door m = model_of(box(100, 50, 200, 300));
  m.config = rgbd_door_config::door_left_of_doorway;
  m.has_doorway_edges = true;
  m.doorway_top = segment2f(95, 45, 285, 45);
  m.doorway_side = segment2f(280, 47, 280, 310);  // the doorway's right edge, lower than the door
  ASSERT_TRUE(assemble_doorway(m));
  EXPECT_NEAR(m.doorway[0].x(), 100, 1e-3);  // on the door's left line
  EXPECT_NEAR(m.doorway[0].y(), 45, 1e-3);
  EXPECT_NEAR(m.doorway[1].x(), 280, 1e-3);
  EXPECT_NEAR(m.doorway[2].y(), 310, 1e-3);  // the lowest of the three points
  EXPECT_NEAR(m.doorway[3].x(), 100, 1e-3);
  // configuration 2 mirrors it onto the door's right line
  rgbd_door n = model_of(box(100, 50, 200, 300));
  n.config = rgbd_door_config::door_right_of_doorway;
  n.has_doorway_edges = true;
  n.doorway_top = segment2f(15, 45, 205, 45);
  n.doorway_side = segment2f(20, 47, 20, 290);
  ASSERT_TRUE(assemble_doorway(n));
  EXPECT_NEAR(n.doorway[0].x(), 20, 1e-3);
  EXPECT_NEAR(n.doorway[1].x(), 200, 1e-3);
  EXPECT_NEAR(n.doorway[2].y(), 300, 1e-3);  // the door's bottom-right corner is lowest
  // configuration 1 or no doorway edge: no doorway
  rgbd_door o = model_of(box(100, 50, 200, 300));
  o.config = rgbd_door_config::door_equals_doorway;
  o.has_doorway_edges = true;
  EXPECT_FALSE(assemble_doorway(o));
}

TEST(detect_rgbd_validation, final_filter_keeps_the_largest_of_overlapping_doors) {
  std::vector<rgbd_door> doors = {model_of(box(100, 100, 190, 300)),
                                  model_of(box(100, 100, 200, 300)),   // contains the first
                                  model_of(box(120, 100, 220, 300)),   // 80 % of it overlaps
                                  model_of(box(400, 100, 500, 300))};  // apart
  std::vector<double> scratch;
  EXPECT_EQ(filter_overlapping(doors, 0.9, scratch), 1u);
  ASSERT_EQ(doors.size(), 3u);
  EXPECT_FLOAT_EQ(doors[0].polygon[1].x(), 200);            // the largest first
  EXPECT_EQ(filter_overlapping(doors, 0.75, scratch), 1u);  // now 80 % is too much
  EXPECT_EQ(doors.size(), 2u);
}

TEST(detect_rgbd_validation, geometry_at_the_minimum_size_and_the_corner_order) {
  const rgbd_validation_params vp{};
  // width and height must exceed the minimum (§4.4.1 "exceed"): exactly 40 x 100 px fails
  EXPECT_FALSE(geometric_validation(box(100, 50, 140, 300), vp, 1.0));
  EXPECT_TRUE(geometric_validation(box(100, 50, 141, 300), vp, 1.0));
  EXPECT_FALSE(geometric_validation(box(100, 50, 200, 150), vp, 1.0));
  EXPECT_TRUE(geometric_validation(box(100, 50, 200, 151), vp, 1.0));
  // width = the shorter of top and bottom: a trapezoid 100 px on top, 30 px at the bottom
  const quad<float> trap = {vec2<float>(100, 50), vec2<float>(200, 50), vec2<float>(165, 300),
                            vec2<float>(135, 300)};
  EXPECT_FALSE(geometric_validation(trap, vp, 1.0));
  // a convex box listed right to left: the left corners must be left of the right ones
  const quad<float> mirrored = {vec2<float>(200, 50), vec2<float>(100, 50), vec2<float>(100, 300),
                                vec2<float>(200, 300)};
  EXPECT_FALSE(geometric_validation(mirrored, vp, 1.0));
  // a reflex corner at the bottom left, every size above the minimum: not convex
  const quad<float> reflex = {vec2<float>(100, 50), vec2<float>(200, 50), vec2<float>(200, 300),
                              vec2<float>(170, 200)};
  EXPECT_FALSE(geometric_validation(reflex, vp, 1.0));
}

TEST(detect_rgbd_validation, reduced_majority_of_the_whole_side_is_four_tenths) {
  // The opening right of x = 99.5 starts at row 231: 43 of the side's 101 points (0.426) see it.
  image<float> d(400, 400, 0.2f);
  for (int y = 231; y < 400; ++y)
    for (int x = 100; x < 400; ++x) d(x, y) = 0.9f;
  const segment2f side(99.5f, 0, 99.5f, 399);
  edge_votes v;
  is_vertical_edge(d.view(), side, ep, 1.0, ep.threshold, 0.4, &v);
  EXPECT_EQ(v.samples, 101u);
  EXPECT_EQ(v.positive, 43u);
  const rgbd_validation_params vp{};
  EXPECT_TRUE(side_validation(d.view(), side, true, ep, vp, 1.0));
  rgbd_validation_params strict = vp;
  strict.reduced_majority = 0.43;
  EXPECT_FALSE(side_validation(d.view(), side, true, ep, strict, 1.0));
}

TEST(detect_rgbd_validation, lower_half_is_tested_with_the_lowered_threshold) {
  // Right of x = 99.5: a strong step (0.7) on rows 100-199, a weak one (0.025) on rows 200-300.
  // The whole side passes the reduced majority on the strong half; the lower half passes only
  // under the lowered threshold 0.02, not under the default 0.04 (nor 0.03).
  image<float> d(400, 400, 0.2f);
  for (int y = 100; y <= 300; ++y)
    for (int x = 100; x < 400; ++x) d(x, y) = y < 200 ? 0.9f : 0.225f;
  const segment2f side(99.5f, 100, 99.5f, 300);
  const rgbd_validation_params vp{};
  EXPECT_TRUE(side_validation(d.view(), side, true, ep, vp, 1.0));
  rgbd_validation_params higher = vp;
  higher.half_threshold = 0.03;
  EXPECT_FALSE(side_validation(d.view(), side, true, ep, higher, 1.0));
}

TEST(detect_rgbd_validation, bottom_check_threshold_is_one_hundredth) {
  // A shallow floor: 0.0007 per row, 0.0126 over the 18 px of the test: above 0.01, below 0.015.
  const image<float> d = opening(100, 200, 100, 300, true, false, 0.0007f);
  const quad<float> q = box(100, 100, 200, 300.5f);
  const rgbd_validation_params paper = rgbd_door_params::paper().validation;
  EXPECT_TRUE(bottom_validation(d.view(), q, ep, paper, 1.0));
  rgbd_validation_params higher = paper;
  higher.bottom_threshold = 0.013;
  EXPECT_FALSE(bottom_validation(d.view(), q, ep, higher, 1.0));
}

TEST(detect_rgbd_validation, window_test_majority_is_three_tenths) {
  // A door on a floor whose bottom side has a strong step under 8 of its 26 points (x = 100 ...
  // 128): 0.308 > 0.3, so the thesis' window test rejects it; 7 points (0.269) pass.
  auto scene = [](int last_x) {
    image<float> d = opening(100, 200, 100, 300, true);
    for (int y = 280; y <= 300; ++y)
      for (int x = 98; x <= last_x; ++x) d(x, y) = 0.9f;
    return d;
  };
  const quad<float> q = box(100, 100, 200, 300.5f);
  const rgbd_validation_params paper = rgbd_door_params::paper().validation;
  EXPECT_FALSE(bottom_validation(scene(130).view(), q, ep, paper, 1.0));
  EXPECT_TRUE(bottom_validation(scene(126).view(), q, ep, paper, 1.0));
  rgbd_validation_params higher = paper;
  higher.window_majority = 0.31;
  EXPECT_TRUE(bottom_validation(scene(130).view(), q, ep, higher, 1.0));
}

TEST(detect_rgbd_validation, rectangle_bounds_of_comparable_crossing_and_near) {
  const quad<float> q = box(100, 100, 200, 300);
  const rgbd_validation_params vp{};  // comparable 0.5, near 8
  rgbd_lines depth;
  depth.horizontal = {segment2f(125, 200, 175, 200),   // 50 = 0.5 x width: comparable
                      segment2f(126, 200, 174, 200),   // 48: not
                      segment2f(101, 200, 180, 200),   // one end near the left side only
                      segment2f(110, 107, 190, 107)};  // 7 px below the top: the top's own
  depth.vertical = {segment2f(150, 40, 150, 140)};     // starts outside, ends inside
  EXPECT_FALSE(rectangle_validation(q, depth, {0}, {}, {}, vp, 1.0));
  EXPECT_TRUE(rectangle_validation(q, depth, {1}, {}, {}, vp, 1.0));
  EXPECT_FALSE(rectangle_validation(q, depth, {2}, {}, {}, vp, 1.0));
  EXPECT_TRUE(rectangle_validation(q, depth, {3}, {}, {}, vp, 1.0));
  EXPECT_FALSE(rectangle_validation(q, depth, {}, {0}, {}, vp, 1.0));
  rgbd_validation_params nearer = vp;
  nearer.near_px = 6.5;  // then the line 7 px below the top is an inner, comparable edge
  EXPECT_FALSE(rectangle_validation(q, depth, {3}, {}, {}, nearer, 1.0));
}

TEST(detect_rgbd_validation, doorway_needs_its_side_edge_and_takes_the_lowest_point) {
  rgbd_door m = model_of(box(100, 50, 200, 300));
  m.config = rgbd_door_config::door_left_of_doorway;
  m.has_doorway_edges = false;  // configuration 3 without its doorway side edge: a door only
  m.doorway_top = segment2f(95, 45, 285, 45);
  m.doorway_side = segment2f(280, 47, 280, 310);
  EXPECT_FALSE(assemble_doorway(m));
  EXPECT_FALSE(m.has_doorway);
  // the door's side line reaching below its corner and the doorway edge: its bottom is lowest
  m.has_doorway_edges = true;
  m.left_side = segment2f(100, 50, 100, 320);
  ASSERT_TRUE(assemble_doorway(m));
  EXPECT_NEAR(m.doorway[2].y(), 320, 1e-3);
  EXPECT_NEAR(m.doorway[3].y(), 320, 1e-3);
  // a slanted doorway top: the doorway's bottom mirrors it through the lowest point (280, 310)
  m.left_side = m.left;
  m.doorway_top = segment2f(95, 45, 285, 55);
  ASSERT_TRUE(assemble_doorway(m));
  EXPECT_NEAR(m.doorway[2].y(), 310, 1e-3);
  EXPECT_NEAR(m.doorway[3].y(), 310 + 180.0 * 10 / 190, 1e-3);
}

TEST(detect_rgbd_validation, final_filter_removes_a_door_overlapping_by_92_percent) {
  std::vector<rgbd_door> doors = {model_of(box(100, 100, 200, 300)),
                                  model_of(box(108, 100, 208, 300))};  // 92 % of either
  std::vector<double> scratch;
  EXPECT_EQ(filter_overlapping(doors, 0.9, scratch), 1u);
  std::vector<rgbd_door> apart = {model_of(box(100, 100, 200, 300)),
                                  model_of(box(112, 100, 212, 300))};  // 88 %
  EXPECT_EQ(filter_overlapping(apart, 0.9, scratch), 0u);
}

}  // namespace test_detect_rgbd_validation
