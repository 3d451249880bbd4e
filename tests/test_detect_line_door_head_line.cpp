// SPDX-License-Identifier: BSD-3-Clause
// §3.4.2 and the basic part of §3.6 (detect/line_door/head_line.hpp): the head search rectangle,
// FR >= 0.6, the highest FR (paper) or FR * Delta (doorgeom), Delta, lambda and s_b.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <doorgeom/detect/line_door/head_line.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_head_line {

namespace dg = doorgeom;
namespace st = doorgeom::line_door_stages;
using seg = dg::segment<double>;

namespace {
constexpr int W = 640, H = 480;
void draw(dg::image<std::uint8_t>& e, const seg& s) {
  const int n = static_cast<int>(std::ceil(dg::length(s))) + 1;
  for (int k = 0; k <= n; ++k) {
    const auto p = s.a + (s.b - s.a) * (double(k) / n);
    e(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))) = 255;
  }
}
st::vertical_pair pair_of(const seg& lv, const seg& rv) {
  st::vertical_pair g;
  g.D = rv.a.x() - lv.a.x();
  g.theta = dg::angle_between(lv, rv);
  g.mean_len = (dg::length(lv) + dg::length(rv)) / 2;
  return g;
}
}  // namespace

TEST(detect_line_door_head_line, delta_is_one_at_the_corners_and_falls_with_the_shortfall) {
  const seg ext(100, 60, 200, 60);
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(100, 60, 200, 60), ext), 1.0);
  // 1 - max(d_l, d_r) / w: a head line 20 px short on the right scores 0.8, not 0.2.
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(100, 60, 180, 60), ext), 0.8);
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(190, 60, 110, 60), ext), 0.9);  // either direction
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(100, 60, 100, 60), seg(5, 5, 5, 5)), 0.0);
}

TEST(detect_line_door_head_line, highest_fill_ratio_in_the_rectangle_wins) {
  const seg lv(100, 60, 100, 420), rv(200, 60, 200, 420);
  const auto g = pair_of(lv, rv);
  dg::image<std::uint8_t> edges(W, H, 0);
  draw(edges, seg(100, 60, 200, 60));  // the full head edge
  draw(edges, seg(100, 80, 140, 80));  // a partial edge lower down: FR about 0.4
  // Candidates sorted by their left end, as the orchestrator leaves them. The rectangle: x from
  // 100 - 0.15 * 100 to 200 + 15, y from 60 - 0.15 * 360 = 6 to 114.
  std::vector<seg> O = {seg(100, 80, 140, 80), seg(120, 60, 190, 60), seg(100, 20, 200, 20),
                        seg(100, 150, 200, 150)};
  st::sort_by_left_end(O);
  EXPECT_EQ(O.front().a.x(), 100.0);
  EXPECT_EQ(O.back().a.x(), 120.0);
  const dg::image_view<const std::uint8_t> e(edges.view());
  auto p = dg::line_door_params::paper();
  st::head_line_match<double> m;
  ASSERT_TRUE(st::find_head_line(lv, rv, g, O, e, p, m));
  EXPECT_EQ(m.head->a, dg::vec2<double>(120, 60));  // fills its extension completely
  EXPECT_GT(m.fr.ratio, 0.95);
  // FR >= fill_ratio_min: the partial edge alone is no head line at 0.6, one at 0.3.
  const std::vector<seg> partial = {seg(100, 80, 140, 80)};
  EXPECT_FALSE(st::find_head_line(lv, rv, g, partial, e, p, m));
  p.fill_ratio_min = 0.3;
  ASSERT_TRUE(st::find_head_line(lv, rv, g, partial, e, p, m));
  EXPECT_NEAR(m.fr.ratio, 0.4, 0.05);
  // The rectangle: the full edge below it (head_margin_y 0.01: y 56.4 to 63.6) is found, a copy
  // of it 10 px lower is not.
  p = dg::line_door_params::paper();
  p.head_margin_y = 0.01;
  draw(edges, seg(100, 70, 200, 70));
  const std::vector<seg> lower = {seg(100, 70, 200, 70)};
  EXPECT_FALSE(st::find_head_line(lv, rv, g, lower, e, p, m));
  p.head_margin_y = 0.03;  // y up to 70.8
  EXPECT_TRUE(st::find_head_line(lv, rv, g, lower, e, p, m));
  // A head line whose endpoint leaves the rectangle in x is not a candidate.
  const std::vector<seg> wide = {seg(20, 60, 190, 60)};
  EXPECT_FALSE(st::find_head_line(lv, rv, g, wide, e, p, m));
}

TEST(detect_line_door_head_line, head_by_delta_prefers_the_segment_reaching_the_corners) {
  const seg lv(100, 60, 100, 420), rv(200, 60, 200, 420);
  const auto g = pair_of(lv, rv);
  dg::image<std::uint8_t> edges(W, H, 0);
  draw(edges, seg(95, 60, 205, 60));  // the leaf's head
  draw(edges, seg(95, 50, 205, 50));  // a casing's top, also fully edged
  // Both extensions are fully edged (FR 1); the casing piece reaches its corners worst.
  std::vector<seg> O = {seg(101, 60, 199, 60), seg(100, 50, 130, 50)};
  st::sort_by_left_end(O);
  const dg::image_view<const std::uint8_t> e(edges.view());
  auto p = dg::line_door_params::paper();
  st::head_line_match<double> m;
  ASSERT_TRUE(st::find_head_line(lv, rv, g, O, e, p, m));
  // The paper: the highest FR, the first one on a tie (the casing piece, leftmost).
  EXPECT_EQ(m.head->a, dg::vec2<double>(100, 50));
  p.head_by_delta = true;
  ASSERT_TRUE(st::find_head_line(lv, rv, g, O, e, p, m));
  EXPECT_EQ(m.head->a, dg::vec2<double>(101, 60));
  EXPECT_NEAR(m.q, m.fr.ratio * 0.99, 1e-9);
}

TEST(detect_line_door_head_line, basic_part_corners_delta_lambda_and_score) {
  const seg lv(100, 60, 100, 420), rv(200, 62, 200, 400);
  const auto g = pair_of(lv, rv);
  st::head_line_match<double> m;
  const seg head(110, 60, 200, 62);
  m.head = &head;
  m.fr.ratio = 0.9;
  m.fr.extended = seg(200, 62, 100, 60);  // right to left: the corners still go TL, TR
  auto p = dg::line_door_params::paper();
  p.basic_score = 2.0;
  dg::line_door<double> d;
  ASSERT_TRUE(st::basic_part(lv, rv, m, g, p, d));
  EXPECT_EQ(d.corners[0], dg::vec2<double>(100, 60));
  EXPECT_EQ(d.corners[1], dg::vec2<double>(200, 62));
  // Bottom corners: LV and RV cut by the line through their bottom ends (420 and 400).
  EXPECT_NEAR(d.corners[2].y(), 400.0, 1e-9);
  EXPECT_NEAR(d.corners[3].y(), 420.0, 1e-9);
  const double w = std::hypot(100.0, 2.0);
  EXPECT_NEAR(d.delta, 1.0 - 10.0 / w, 1e-12);
  EXPECT_DOUBLE_EQ(d.lambda, 1.0);
  EXPECT_NEAR(d.basic, 2.0 * d.delta, 1e-12);
  EXPECT_DOUBLE_EQ(d.fill_ratio, 0.9);
  p.min_delta = 0.95;  // doorgeom's min_delta drops it
  EXPECT_FALSE(st::basic_part(lv, rv, m, g, p, d));
}

// Fig. 3a's search rectangle at its bounds (lv, rv 100 px apart, 360 px long: head_margin_x 0.15
// gives x from 85 to 215, head_margin_y 0.15 gives y from 6 to 114): a fully edged head line
// whose left endpoint lies 1 px inside is the head line, 1 px outside it is none; the same above.
TEST(detect_line_door_head_line, head_line_just_inside_and_just_outside_the_rectangle) {
  const seg lv(100, 60, 100, 420), rv(200, 60, 200, 420);
  const auto g = pair_of(lv, rv);
  dg::image<std::uint8_t> edges(W, H, 0);
  draw(edges, seg(80, 60, 220, 60));
  draw(edges, seg(80, 5, 220, 5));
  draw(edges, seg(80, 7, 220, 7));
  const dg::image_view<const std::uint8_t> e(edges.view());
  const auto p = dg::line_door_params::paper();
  st::head_line_match<double> m;
  EXPECT_TRUE(st::find_head_line(lv, rv, g, std::vector<seg>{seg(86, 60, 190, 60)}, e, p, m));
  EXPECT_FALSE(st::find_head_line(lv, rv, g, std::vector<seg>{seg(84, 60, 190, 60)}, e, p, m));
  EXPECT_TRUE(st::find_head_line(lv, rv, g, std::vector<seg>{seg(110, 60, 214, 60)}, e, p, m));
  EXPECT_FALSE(st::find_head_line(lv, rv, g, std::vector<seg>{seg(110, 60, 216, 60)}, e, p, m));
  EXPECT_TRUE(st::find_head_line(lv, rv, g, std::vector<seg>{seg(110, 7, 190, 7)}, e, p, m));
  EXPECT_FALSE(st::find_head_line(lv, rv, g, std::vector<seg>{seg(110, 5, 190, 5)}, e, p, m));
  // One endpoint inside, the other above the rectangle: not a candidate (both must lie in it).
  EXPECT_FALSE(st::find_head_line(lv, rv, g, std::vector<seg>{seg(110, 5, 190, 7)}, e, p, m));
}

// delta_formula::printed: §3.6's Delta = max(d_l, d_r) / w as printed (0 for a head line that
// reaches both corners); the default complement 1 - max(d_l, d_r) / w; both feed s_b.
TEST(detect_line_door_head_line, printed_delta_formula_on_request) {
  const seg ext(100, 60, 200, 60);
  using f = dg::delta_formula;
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(100, 60, 180, 60), ext, f::printed), 0.2);
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(110, 60, 200, 60), ext, f::printed), 0.1);
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(100, 60, 200, 60), ext, f::printed), 0.0);
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(100, 60, 180, 60), ext, f::complement), 0.8);
  EXPECT_DOUBLE_EQ(dg::detail::head_delta(seg(100, 60, 180, 60), ext), 0.8);
  const seg lv(100, 60, 100, 420), rv(200, 60, 200, 420);
  const auto g = pair_of(lv, rv);
  st::head_line_match<double> m;
  const seg head(100, 60, 170, 60);
  m.head = &head;
  m.fr.ratio = 1.0;
  m.fr.extended = ext;
  auto p = dg::line_door_params::paper();
  EXPECT_EQ(p.delta, f::complement);  // the paper preset keeps doorgeom's reading (docs)
  dg::line_door<double> d;
  ASSERT_TRUE(st::basic_part(lv, rv, m, g, p, d));
  EXPECT_NEAR(d.delta, 0.7, 1e-12);
  p.delta = f::printed;
  ASSERT_TRUE(st::basic_part(lv, rv, m, g, p, d));
  EXPECT_NEAR(d.delta, 0.3, 1e-12);
  EXPECT_NEAR(d.basic, 0.3, 1e-12);
  p.delta = static_cast<f>(7);
  EXPECT_THROW(p.validate(), dg::invalid_argument);
}

// §3.4.2 takes the head line of the *highest* fill ratio, not the first one above 0.6: a lower
// edge filling 70 % of its extension comes first in the left-end order, the full head second.
TEST(detect_line_door_head_line, highest_fill_ratio_wins_over_an_earlier_passing_one) {
  const seg lv(100, 60, 100, 420), rv(200, 60, 200, 420);
  const auto g = pair_of(lv, rv);
  dg::image<std::uint8_t> edges(W, H, 0);
  draw(edges, seg(100, 60, 200, 60));
  draw(edges, seg(100, 70, 170, 70));
  std::vector<seg> O = {seg(110, 60, 190, 60), seg(100, 70, 170, 70)};
  st::sort_by_left_end(O);
  ASSERT_EQ(O.front().a.y(), 70.0);  // the partial edge is tried first
  const dg::image_view<const std::uint8_t> e(edges.view());
  st::head_line_match<double> m;
  ASSERT_TRUE(st::find_head_line(lv, rv, g, O, e, dg::line_door_params::paper(), m));
  EXPECT_EQ(m.head->a.y(), 60.0);
  EXPECT_GT(m.fr.ratio, 0.95);
}

// Algorithm 2, lines 8-9 (Fig. 4): an edge pixel just above or below pt_i counts, so a head line
// whose edge runs one row below its extension still fills it; without the neighbours it is none.
TEST(detect_line_door_head_line, edge_pixels_one_row_off_the_extension_count) {
  const seg lv(100, 60, 100, 420), rv(200, 60, 200, 420);
  const auto g = pair_of(lv, rv);
  dg::image<std::uint8_t> edges(W, H, 0);
  draw(edges, seg(100, 61, 200, 61));  // the edge, one row below the segment LSD returned
  const dg::image_view<const std::uint8_t> e(edges.view());
  auto p = dg::line_door_params::paper();
  EXPECT_EQ(p.fill.vertical_reach, 1);
  st::head_line_match<double> m;
  const std::vector<seg> O = {seg(105, 60, 195, 60)};
  ASSERT_TRUE(st::find_head_line(lv, rv, g, O, e, p, m));
  EXPECT_GT(m.fr.ratio, 0.95);
  p.fill.vertical_reach = 0;
  EXPECT_FALSE(st::find_head_line(lv, rv, g, O, e, p, m));
}

}  // namespace test_detect_line_door_head_line
