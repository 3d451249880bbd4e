// SPDX-License-Identifier: BSD-3-Clause
// §3.6 score and filters (detect/line_door/filters.hpp): s_b + s_e and the confidence, the
// overlap filter (greedy by score), the height filter relative to the best door, min_confidence.
#include <gtest/gtest.h>

#include <doorgeom/detect/line_door/filters.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_filters {

namespace dg = doorgeom;
namespace st = doorgeom::line_door_stages;
using v2 = dg::vec2<double>;

namespace {
dg::line_door<double> door(double x0, double x1, double y0, double y1, double basic, double extra) {
  dg::line_door<double> d;
  d.corners = {v2(x0, y0), v2(x1, y0), v2(x1, y1), v2(x0, y1)};
  d.basic = basic;
  d.extra = extra;
  st::score_door(dg::line_door_params::paper(), d);
  return d;
}
}  // namespace

TEST(detect_line_door_filters, score_is_basic_plus_extra_over_the_maximum) {
  auto p = dg::line_door_params::paper();
  p.basic_score = 1.0;
  p.extra_score = 3.0;
  dg::line_door<double> d;
  d.basic = 0.8;
  d.extra = 3.0;
  st::score_door(p, d);
  EXPECT_DOUBLE_EQ(d.score, 3.8);
  EXPECT_DOUBLE_EQ(d.confidence, 0.95);
}

TEST(detect_line_door_filters, overlap_keeps_the_higher_score_then_height_and_confidence) {
  auto p = dg::line_door_params::paper();
  dg::line_door_workspace<double> ws;
  dg::line_door_result<double> out;
  ws.candidates = {
      door(100, 200, 60, 420, 0.7, 0),   // overlaps the next, lower score: dropped
      door(110, 210, 60, 420, 0.9, 0),   // kept, the best
      door(300, 400, 60, 420, 0.9, 0),   // same score, later: second
      door(500, 560, 200, 400, 0.8, 0),  // 200 tall < 0.6 * 360: dropped by height
  };
  st::overlap_filter(p, ws, out);
  ASSERT_EQ(out.doors.size(), 3u);
  EXPECT_EQ(out.doors[0].corners[0].x(), 110.0);
  EXPECT_EQ(out.doors[1].corners[0].x(), 300.0);
  ASSERT_EQ(out.rejected.size(), 1u);
  EXPECT_EQ(out.rejected_by[0], dg::rejection::overlap);
  EXPECT_EQ(out.rejected[0].corners[0].x(), 100.0);
  p.min_confidence = 0.85;  // door 300..400: confidence 0.45 with S_e = 1
  st::height_and_confidence_filter(p, out);
  ASSERT_EQ(out.doors.size(), 0u);  // 0.9 / 2 = 0.45 < 0.85 for the two tall ones as well
  ASSERT_EQ(out.rejected.size(), 4u);
  EXPECT_EQ(out.rejected_by[1], dg::rejection::confidence);
  EXPECT_EQ(out.rejected_by[2], dg::rejection::confidence);
  EXPECT_EQ(out.rejected_by[3], dg::rejection::height);
  // The paper (no confidence threshold) keeps the two tall ones.
  dg::line_door_result<double> again;
  st::overlap_filter(dg::line_door_params::paper(), ws, again);
  st::height_and_confidence_filter(dg::line_door_params::paper(), again);
  EXPECT_EQ(again.doors.size(), 2u);
  EXPECT_EQ(again.rejected_by.back(), dg::rejection::height);
  // overlap_iou: with 0.9 the two overlapping ones (IoU 0.82) are both kept.
  auto loose = dg::line_door_params::paper();
  loose.overlap_iou = 0.9;
  dg::line_door_result<double> both;
  st::overlap_filter(loose, ws, both);
  EXPECT_EQ(both.doors.size(), 4u);
}

// "If two doors overlap, the door with lower score will be eliminated" (§3.6): any intersection
// of positive area (IoU 0.026 here) is an overlap; doors that only touch are not. The height
// filter r = 0.6 at its bound: 0.59 of the best door's height goes, 0.61 stays.
TEST(detect_line_door_filters, a_small_overlap_counts_and_r_decides_at_its_bound) {
  const auto p = dg::line_door_params::paper();
  dg::line_door_workspace<double> ws;
  dg::line_door_result<double> out;
  ws.candidates = {door(100, 200, 60, 420, 0.9, 0), door(195, 295, 60, 420, 0.8, 0),
                   door(295, 395, 60, 420, 0.7, 0)};
  st::overlap_filter(p, ws, out);
  ASSERT_EQ(out.doors.size(), 2u);
  EXPECT_EQ(out.doors[0].corners[0].x(), 100.0);
  EXPECT_EQ(out.doors[1].corners[0].x(), 295.0);  // touches the dropped one only
  ASSERT_EQ(out.rejected.size(), 1u);
  EXPECT_EQ(out.rejected[0].corners[0].x(), 195.0);
  for (const double share : {0.59, 0.61}) {
    dg::line_door_result<double> r;
    r.doors = {door(100, 200, 60, 420, 0.9, 0), door(300, 400, 420 - share * 360, 420, 0.8, 0)};
    st::height_and_confidence_filter(p, r);
    EXPECT_EQ(r.doors.size(), share < 0.6 ? 1u : 2u) << share;
  }
}

}  // namespace test_detect_line_door_filters
