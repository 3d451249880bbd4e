// SPDX-License-Identifier: BSD-3-Clause
// doorgeom's shape and frame rules (detect/line_door/shape_rules.hpp): the perspective-corrected
// aspect bounds and the frameless-glazed rule (no casing step beside the head AND a window).
#include <gtest/gtest.h>

#include <vector>

#include <doorgeom/detect/line_door/shape_rules.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_shape_rules {

namespace dg = doorgeom;
namespace st = doorgeom::line_door_stages;
using seg = dg::segment<double>;
using v2 = dg::vec2<double>;

namespace {
constexpr int W = 640, H = 480;
dg::line_door<double> door(double x0, double x1, double y0, double y1) {
  dg::line_door<double> d;
  d.corners = {v2(x0, y0), v2(x1, y0), v2(x1, y1), v2(x0, y1)};
  return d;
}
}  // namespace

TEST(detect_line_door_shape_rules, aspect_bounds_drop_wide_and_narrow_quads) {
  auto p = dg::line_door_params::paper();
  dg::line_door_result<double> out;
  out.doors = {door(100, 200, 60, 420), door(100, 600, 200, 420), door(300, 310, 40, 440)};
  st::apply_shape_rules(p, W, H, {}, std::vector<seg>{}, out);
  EXPECT_EQ(out.doors.size(), 3u);  // off in the paper
  EXPECT_EQ(out.doors[0].aspect, 0.0);
  p.min_aspect = 0.75;
  p.max_aspect = 4.0;
  st::apply_shape_rules(p, W, H, {}, std::vector<seg>{}, out);
  ASSERT_EQ(out.doors.size(), 1u);
  EXPECT_NEAR(out.doors[0].aspect, 3.6, 0.2);
  ASSERT_EQ(out.rejected.size(), 2u);
  EXPECT_EQ(out.rejected_by[0], dg::rejection::aspect);  // 0.44: a wall panel
  EXPECT_EQ(out.rejected_by[1], dg::rejection::aspect);  // 40: a sidelight
  EXPECT_LT(out.rejected[0].aspect, 0.75);
  EXPECT_GT(out.rejected[1].aspect, 4.0);
}

TEST(detect_line_door_shape_rules, frameless_glazed_needs_both_no_casing_and_a_window) {
  auto p = dg::line_door_params::paper();
  p.frameless_max_step = 6.5;
  dg::image<std::uint8_t> plain(W, H, 128), cased(W, H, 128);
  for (int y = 0; y <= 50; ++y)
    for (int x = 0; x < W; ++x) cased(x, y) = 50;  // a casing edge 10 px above the head
  // A window: verticals 15 px inside LV and RV over most of their length.
  const std::vector<seg> window = {seg(115, 80, 115, 400), seg(185, 80, 185, 400)};
  const std::vector<seg> none;
  auto run = [&](const dg::image<std::uint8_t>& img, const std::vector<seg>& v,
                 const dg::line_door_params& q) {
    dg::line_door_result<double> out;
    out.doors = {door(100, 200, 60, 420)};
    st::apply_shape_rules(q, W, H, dg::image_view<const std::uint8_t>(img.view()), v, out);
    return out;
  };
  auto r = run(plain, window, p);
  ASSERT_EQ(r.rejected.size(), 1u);
  EXPECT_EQ(r.rejected_by[0], dg::rejection::frameless);
  EXPECT_DOUBLE_EQ(r.rejected[0].casing_step, 0.0);
  EXPECT_DOUBLE_EQ(r.rejected[0].glazing, 1.0);
  r = run(cased, window, p);  // a frame: kept
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].casing_step, 78.0, 1e-9);
  r = run(plain, none, p);  // no window: kept
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_DOUBLE_EQ(r.doors[0].glazing, 0.0);
  auto capped = p;
  capped.glazing_max_cover = 0.9;  // a fully glazed leaf is spared
  EXPECT_EQ(run(plain, window, capped).doors.size(), 1u);
  // Without the intensity image the rule is skipped.
  dg::line_door_result<double> out;
  out.doors = {door(100, 200, 60, 420)};
  st::apply_shape_rules(p, W, H, {}, window, out);
  EXPECT_EQ(out.doors.size(), 1u);
}

TEST(detect_line_door_shape_rules, parallel_cover_and_casing_step_measure_what_they_say) {
  const v2 a(100, 60), b(100, 420);
  // Inside LV (side -1 of a top-to-bottom side): a segment over half the middle 80 %.
  const std::vector<seg> half = {seg(110, 96, 110, 240)};
  EXPECT_NEAR(dg::detail::parallel_cover(a, b, 5, 30, half, 0.07, -1), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(dg::detail::parallel_cover(a, b, 5, 30, half, 0.07, 1), 0.0);
  EXPECT_DOUBLE_EQ(dg::detail::parallel_cover(a, b, 12, 30, half, 0.07, -1), 0.0);  // too near
  const std::vector<seg> slanted = {seg(110, 96, 130, 240)};  // 7.9 deg off parallel
  EXPECT_DOUBLE_EQ(dg::detail::parallel_cover(a, b, 5, 40, slanted, 0.07, -1), 0.0);
  dg::image<std::uint8_t> img(W, H, 128);
  EXPECT_DOUBLE_EQ(dg::detail::casing_step(v2(100, 60), v2(200, 60), 4, 22,
                                           dg::image_view<const std::uint8_t>(img.view())),
                   0.0);
  EXPECT_DOUBLE_EQ(dg::detail::casing_step(v2(100, 60), v2(200, 60), 4, 22,
                                           dg::image_view<const std::uint8_t>()),
                   0.0);
}

}  // namespace test_detect_line_door_shape_rules
