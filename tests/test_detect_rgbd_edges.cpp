// SPDX-License-Identifier: BSD-3-Clause
// RGB + depth door detector, §4.3.1 edge grouping (detect/rgbd_door/edge_grouping.hpp): the
// depth-edge tests on hand-built depth images whose flags are known, and the three edge groups.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <doorgeom/detect/rgbd_door/edge_grouping.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_rgbd_edges {

using namespace doorgeom;

namespace {

// Normalised depth 0.2 above row `row` (exclusive) and 0.8 from it down, or left / right of a
// column.
image<float> step(bool horizontal, int at, float before = 0.2f, float after = 0.8f) {
  image<float> d(100, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) d(x, y) = (horizontal ? y : x) < at ? before : after;
  return d;
}

const rgbd_edge_test_params ep{};  // spacing 4, distance 9, threshold 0.04, majority 0.6

}  // namespace

TEST(detect_rgbd_edges, horizontal_test_flags_top_and_bottom_edges) {
  const image<float> down = step(true, 50);  // farther below: a door's upper edge
  const segment2f line(10, 49.5f, 90, 49.5f);
  edge_votes v;
  EXPECT_EQ(is_horizontal_edge(down.view(), line, ep, 1.0, 0.04, 0.6, &v), horizontal_edge::top);
  EXPECT_EQ(v.samples, 21u);  // 80 px at 4 px: 20 intervals, 21 points
  EXPECT_EQ(v.positive, 21u);
  const image<float> up = step(true, 50, 0.8f, 0.2f);
  EXPECT_EQ(is_horizontal_edge(up.view(), line, ep, 1.0, 0.04, 0.6), horizontal_edge::bottom);
  // The step is 0.6: a threshold above it makes every point "no edge".
  EXPECT_EQ(is_horizontal_edge(down.view(), line, ep, 1.0, 0.61, 0.6), horizontal_edge::none);
}

TEST(detect_rgbd_edges, vertical_test_flags_left_and_right_edges) {
  const segment2f line(49.5f, 10, 49.5f, 90);
  EXPECT_EQ(is_vertical_edge(step(false, 50).view(), line, ep, 1.0, 0.04, 0.6),
            vertical_edge::left);  // farther on the right: a door's left edge
  EXPECT_EQ(is_vertical_edge(step(false, 50, 0.8f, 0.2f).view(), line, ep, 1.0, 0.04, 0.6),
            vertical_edge::right);
  // The horizontal test on a vertical step sees no difference above / below.
  EXPECT_EQ(is_horizontal_edge(step(false, 50).view(), segment2f(49.5f, 10, 49.5f, 90), ep, 1.0,
                               0.04, 0.6),
            horizontal_edge::none);
}

TEST(detect_rgbd_edges, majority_is_a_strict_share_of_the_control_array) {
  // The step covers x < 50 only: a line from 10 to 90 has 11 of its 21 points on it... the
  // points at x = 10, 14, ..., 50 (11 points) see the step, so the share is 11 / 21 = 0.524.
  image<float> d(100, 100, 0.2f);
  for (int y = 50; y < 100; ++y)
    for (int x = 0; x <= 50; ++x) d(x, y) = 0.8f;
  const segment2f line(10, 49.5f, 90, 49.5f);
  edge_votes v;
  is_horizontal_edge(d.view(), line, ep, 1.0, 0.04, 0.5, &v);
  EXPECT_EQ(v.positive, 11u);
  EXPECT_EQ(is_horizontal_edge(d.view(), line, ep, 1.0, 0.04, 0.5), horizontal_edge::top);
  EXPECT_EQ(is_horizontal_edge(d.view(), line, ep, 1.0, 0.04, 11.0 / 21.0), horizontal_edge::none);
}

TEST(detect_rgbd_edges, sampling_distance_decides_what_is_compared) {
  // A 4 px wide ridge of far depth: at distance 9 both sides read the near wall.
  image<float> d(100, 100, 0.2f);
  for (int y = 48; y < 52; ++y)
    for (int x = 0; x < 100; ++x) d(x, y) = 0.9f;
  const segment2f line(10, 47.5f, 90, 47.5f);
  EXPECT_EQ(is_horizontal_edge(d.view(), line, ep, 1.0, 0.04, 0.6), horizontal_edge::none);
  rgbd_edge_test_params near = ep;
  near.distance_px = 2;  // now below reads the ridge
  EXPECT_EQ(is_horizontal_edge(d.view(), line, near, 1.0, 0.04, 0.6), horizontal_edge::top);
  // px_scale multiplies spacing and distance: 2 px at scale 4.5 is 9 px again
  EXPECT_EQ(is_horizontal_edge(d.view(), line, near, 4.5, 0.04, 0.6), horizontal_edge::none);
}

TEST(detect_rgbd_edges, missing_depth_and_the_border_do_not_vote) {
  image<float> d = step(true, 50);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 60; ++x)
      if (y < 50) d(x, y) = std::numeric_limits<float>::quiet_NaN();
  edge_votes v;
  is_horizontal_edge(d.view(), segment2f(10, 49.5f, 90, 49.5f), ep, 1.0, 0.04, 0.6, &v);
  EXPECT_EQ(v.samples, 21u);
  EXPECT_EQ(v.positive, 8u);  // x = 62 ... 90
  EXPECT_EQ(v.negative, 0u);
  // A line on the top row reads above the image: no vote at all.
  is_horizontal_edge(d.view(), segment2f(10, 2, 90, 2), ep, 1.0, 0.04, 0.6, &v);
  EXPECT_EQ(v.positive + v.negative, 0u);
  // Non-finite lines give an empty control array.
  is_horizontal_edge(d.view(), segment2f(std::nanf(""), 2, 90, 2), ep, 1.0, 0.04, 0.6, &v);
  EXPECT_EQ(v.samples, 0u);
}

TEST(detect_rgbd_edges, group_edges_sorts_depth_lines_into_top_left_right) {
  // A far opening [30, 70] x [30, 100): top edge at 29.5, left at 29.5, right at 70.5.
  image<float> d(100, 100, 0.1f);
  for (int y = 30; y < 100; ++y)
    for (int x = 30; x <= 70; ++x) d(x, y) = 0.9f;
  rgbd_lines lines;
  lines.horizontal = {segment2f(32, 29.5f, 68, 29.5f), segment2f(10, 10, 90, 10)};
  lines.vertical = {segment2f(29.5f, 32, 29.5f, 95), segment2f(70.5f, 32, 70.5f, 95),
                    segment2f(10, 10, 10, 90)};
  std::vector<std::uint32_t> top, left, right;
  group_edges(d.view(), lines, ep, 1.0, top, left, right);
  EXPECT_EQ(top, (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(left, (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(right, (std::vector<std::uint32_t>{1}));
}

TEST(detect_rgbd_edges, control_array_has_ceil_length_over_spacing_intervals) {
  // 82 px at 4 px: ceil(20.5) = 21 intervals, 22 points with both ends.
  edge_votes v;
  is_horizontal_edge(step(true, 50).view(), segment2f(10, 49.5f, 92, 49.5f), ep, 1.0, 0.04, 0.6,
                     &v);
  EXPECT_EQ(v.samples, 22u);
  EXPECT_EQ(v.positive, 22u);
}

TEST(detect_rgbd_edges, depth_is_read_nine_pixels_either_side) {
  // Step at row 50. From y = 40.6 the point 9 px below is 49.6, nearest pixel row 50 (far); from
  // y = 40.4 it is 49.4, row 49 (still the near wall).
  const image<float> d = step(true, 50);
  EXPECT_EQ(is_horizontal_edge(d.view(), segment2f(10, 40.6f, 90, 40.6f), ep, 1.0, ep.threshold,
                               ep.majority),
            horizontal_edge::top);
  EXPECT_EQ(is_horizontal_edge(d.view(), segment2f(10, 40.4f, 90, 40.4f), ep, 1.0, ep.threshold,
                               ep.majority),
            horizontal_edge::none);
  // the same 9 px on the left / right for the vertical test (step at column 50)
  const image<float> v = step(false, 50);
  EXPECT_EQ(is_vertical_edge(v.view(), segment2f(40.6f, 10, 40.6f, 90), ep, 1.0, ep.threshold,
                             ep.majority),
            vertical_edge::left);
  EXPECT_EQ(is_vertical_edge(v.view(), segment2f(40.4f, 10, 40.4f, 90), ep, 1.0, ep.threshold,
                             ep.majority),
            vertical_edge::none);
}

TEST(detect_rgbd_edges, threshold_is_strict_on_both_signs) {
  // 0.25 and 0.75 are exact in float: the difference is exactly 0.5.
  const segment2f line(10, 49.5f, 90, 49.5f);
  EXPECT_EQ(is_horizontal_edge(step(true, 50, 0.25f, 0.75f).view(), line, ep, 1.0, 0.5, 0.6),
            horizontal_edge::none);
  EXPECT_EQ(is_horizontal_edge(step(true, 50, 0.75f, 0.25f).view(), line, ep, 1.0, 0.5, 0.6),
            horizontal_edge::none);
  EXPECT_EQ(is_horizontal_edge(step(true, 50, 0.25f, 0.75f).view(), line, ep, 1.0, 0.499, 0.6),
            horizontal_edge::top);
  EXPECT_EQ(is_horizontal_edge(step(true, 50, 0.75f, 0.25f).view(), line, ep, 1.0, 0.499, 0.6),
            horizontal_edge::bottom);
}

TEST(detect_rgbd_edges, default_threshold_is_four_hundredths) {
  // A 0.045 step is an edge under the default 0.04, a 0.035 step is not.
  const segment2f line(10, 49.5f, 90, 49.5f);
  EXPECT_EQ(is_horizontal_edge(step(true, 50, 0.2f, 0.245f).view(), line, ep, 1.0, ep.threshold,
                               ep.majority),
            horizontal_edge::top);
  EXPECT_EQ(is_horizontal_edge(step(true, 50, 0.2f, 0.235f).view(), line, ep, 1.0, ep.threshold,
                               ep.majority),
            horizontal_edge::none);
}

TEST(detect_rgbd_edges, default_majority_is_six_tenths_for_both_flags) {
  // The step under x <= at: 12 of 21 points (0.571) is no edge under 0.6, 13 (0.619) is one.
  auto partial = [](int at, bool down) {
    image<float> d(100, 100, down ? 0.2f : 0.8f);
    for (int y = 50; y < 100; ++y)
      for (int x = 0; x <= at; ++x) d(x, y) = down ? 0.8f : 0.2f;
    return d;
  };
  const segment2f line(10, 49.5f, 90, 49.5f);
  EXPECT_EQ(is_horizontal_edge(partial(54, true).view(), line, ep, 1.0, ep.threshold, ep.majority),
            horizontal_edge::none);
  EXPECT_EQ(is_horizontal_edge(partial(58, true).view(), line, ep, 1.0, ep.threshold, ep.majority),
            horizontal_edge::top);
  EXPECT_EQ(is_horizontal_edge(partial(54, false).view(), line, ep, 1.0, ep.threshold, ep.majority),
            horizontal_edge::none);
  EXPECT_EQ(is_horizontal_edge(partial(58, false).view(), line, ep, 1.0, ep.threshold, ep.majority),
            horizontal_edge::bottom);
  // the bottom share is strict too: 11 of 21 at a majority of 11 / 21 is no edge
  EXPECT_EQ(is_horizontal_edge(partial(50, false).view(), line, ep, 1.0, 0.04, 11.0 / 21.0),
            horizontal_edge::none);
  EXPECT_EQ(is_horizontal_edge(partial(50, false).view(), line, ep, 1.0, 0.04, 0.5),
            horizontal_edge::bottom);
}

}  // namespace test_detect_rgbd_edges
