// SPDX-License-Identifier: BSD-3-Clause
// §3.5 and the extra part of §3.6 (detect/line_door/bottom_evidence.hpp): SL and SR in their
// rectangles, s_e for collinear ones, doorgeom's pair search, border and foot-line evidence and
// the bottom corners on the skirting line.
#include <gtest/gtest.h>

#include <vector>

#include <doorgeom/detect/line_door/bottom_evidence.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_bottom_evidence {

namespace dg = doorgeom;
namespace st = doorgeom::line_door_stages;
using seg = dg::segment<double>;

namespace {
constexpr double H = 480;
const seg lv(100, 60, 100, 420), rv(200, 60, 200, 420);
st::vertical_pair pair_of() {
  st::vertical_pair g;
  g.D = 100;
  g.mean_len = 360;
  return g;
}
// A door whose basic part the head line gave: corners TL, TR, BR, BL.
dg::line_door<double> basic(double fill = 1.0, double delta = 1.0) {
  dg::line_door<double> d;
  d.left = lv;
  d.right = rv;
  d.corners = {dg::vec2<double>(100, 60), dg::vec2<double>(200, 60), dg::vec2<double>(200, 420),
               dg::vec2<double>(100, 420)};
  d.fill_ratio = fill;
  d.delta = delta;
  return d;
}
}  // namespace

TEST(detect_line_door_bottom_evidence, collinear_skirting_lines_earn_the_extra_score) {
  auto p = dg::line_door_params::paper();
  p.extra_score = 0.5;
  // Rectangles (paper preset): x from 100 - 25 to 100 + 5 at LV, 195 to 225 at RV; y 420 +- 21.6.
  const std::vector<seg> O = {seg(0, 420, 98, 420), seg(203, 420, 400, 420)};
  auto d = basic();
  st::bottom_evidence(O, lv, rv, pair_of(), p, H, d);
  ASSERT_TRUE(d.skirting_left && d.skirting_right);
  EXPECT_DOUBLE_EQ(d.extra, 0.5);
  // Not collinear (SR 30 px lower, beyond 0.02 H, but still in its rectangle): no s_e.
  const std::vector<seg> offset = {seg(0, 420, 98, 420), seg(203, 439, 400, 439)};
  d = basic();
  st::bottom_evidence(offset, lv, rv, pair_of(), p, H, d);
  ASSERT_TRUE(d.skirting_left && d.skirting_right);
  EXPECT_DOUBLE_EQ(d.extra, 0.0);
  // A skirting end outside its rectangle (on the door's inner side, 10 px in) is not found.
  const std::vector<seg> inside = {seg(0, 420, 110, 420), seg(203, 420, 400, 420)};
  d = basic();
  st::bottom_evidence(inside, lv, rv, pair_of(), p, H, d);
  EXPECT_FALSE(d.skirting_left);
  EXPECT_DOUBLE_EQ(d.extra, 0.0);
}

TEST(detect_line_door_bottom_evidence, nearest_each_versus_the_collinear_pair) {
  auto p = dg::line_door_params::paper();
  // At LV: a short casing foot nearest to the bottom end, and the skirting a little further.
  const std::vector<seg> O = {seg(80, 425, 99, 421), seg(0, 420, 95, 420), seg(203, 420, 400, 420)};
  auto d = basic();
  st::bottom_evidence(O, lv, rv, pair_of(), p, H, d);
  ASSERT_TRUE(d.skirting_left);
  EXPECT_EQ(d.skirting_left->b, dg::vec2<double>(99, 421));  // the paper: nearest each
  EXPECT_DOUBLE_EQ(d.extra, 0.0);
  p.skirting_pair_search = true;
  d = basic();
  st::bottom_evidence(O, lv, rv, pair_of(), p, H, d);
  EXPECT_EQ(d.skirting_left->b, dg::vec2<double>(95, 420));  // the collinear pair
  EXPECT_DOUBLE_EQ(d.extra, 1.0);
}

TEST(detect_line_door_bottom_evidence, border_and_foot_line_evidence_and_their_limits) {
  auto p = dg::line_door_params::paper();
  const seg lb(100, 60, 100, 475), rb(200, 60, 200, 475);  // bottoms at the border (H - 1 - 9.6)
  st::vertical_pair g = pair_of();
  auto at_border = [&](const dg::line_door_params& q, double fill, double delta) {
    auto d = basic(fill, delta);
    d.corners[2] = dg::vec2<double>(200, 475);
    d.corners[3] = dg::vec2<double>(100, 475);  // 415 tall, 100 wide: aspect 4.15
    st::bottom_evidence(std::vector<seg>{}, lb, rb, g, q, H, d);
    return d.extra;
  };
  EXPECT_DOUBLE_EQ(at_border(p, 1, 1), 0.0);  // off in the paper
  p.bottom_evidence = true;
  EXPECT_DOUBLE_EQ(at_border(p, 1, 1), 1.0);
  EXPECT_DOUBLE_EQ(at_border(p, 0.79, 1), 0.0);  // FR below bottom_min_fill 0.8
  EXPECT_DOUBLE_EQ(at_border(p, 1, 0.59), 0.0);  // Delta below bottom_min_delta 0.6
  auto q = p;
  q.bottom_max_aspect = 3.0;  // the recommended limit: 4.15 is too tall for a door cut by it
  EXPECT_DOUBLE_EQ(at_border(q, 1, 1), 0.0);
  q = p;
  q.bottom_min_aspect = 4.2;
  EXPECT_DOUBLE_EQ(at_border(q, 1, 1), 0.0);
  // Not at the border: the foot line counts only with foot_line_evidence.
  const std::vector<seg> foot = {seg(90, 421, 210, 419)};
  auto d = basic();
  st::bottom_evidence(foot, lv, rv, g, p, H, d);
  EXPECT_DOUBLE_EQ(d.extra, 0.0);
  p.foot_line_evidence = true;
  d = basic();
  st::bottom_evidence(foot, lv, rv, g, p, H, d);
  EXPECT_DOUBLE_EQ(d.extra, 1.0);
  // The head line's slant: 30 deg off horizontal fails bottom_max_head_deg 20.
  p.bottom_max_head_deg = 20;
  d = basic();
  d.corners[1] = dg::vec2<double>(200, 60 + 100 * std::tan(0.5236));
  st::bottom_evidence(foot, lv, rv, g, p, H, d);
  EXPECT_DOUBLE_EQ(d.extra, 0.0);
}

TEST(detect_line_door_bottom_evidence, bottom_corners_move_onto_the_skirting_line) {
  auto p = dg::line_door_params::paper();
  const seg short_lv(100, 60, 100, 400), short_rv(200, 60, 200, 400);  // LSD stopped short
  const std::vector<seg> O = {seg(0, 420, 98, 420), seg(203, 420, 400, 420)};
  p.skirting_margin_y = 0.1;  // 36 px: the skirting is 20 px below the bottom ends
  auto d = basic();
  st::bottom_evidence(O, short_lv, short_rv, pair_of(), p, H, d);
  EXPECT_DOUBLE_EQ(d.extra, 1.0);
  EXPECT_DOUBLE_EQ(d.corners[3].y(), 420.0);  // unchanged (basic() set them at 420)
  d = basic();
  d.corners[2].y() = d.corners[3].y() = 400;
  st::bottom_evidence(O, short_lv, short_rv, pair_of(), p, H, d);
  EXPECT_DOUBLE_EQ(d.corners[3].y(), 400.0);  // the paper keeps the verticals' ends
  p.bottom_from_skirting = true;
  st::bottom_evidence(O, short_lv, short_rv, pair_of(), p, H, d);
  EXPECT_NEAR(d.corners[3].y(), 420.0, 1e-9);
  EXPECT_NEAR(d.corners[2].y(), 420.0, 1e-9);
  EXPECT_NEAR(d.corners[2].x(), 200.0, 1e-9);
}

}  // namespace test_detect_line_door_bottom_evidence
