// SPDX-License-Identifier: BSD-3-Clause
// RGB + depth door detector, §4.3.2 model construction (detect/rgbd_door/model_construction.hpp)
// on hand-built line sets: search bounds, the four configurations, the doorway edges with the
// uniqueness check, the mirrored bottom and one or two models.
#include <gtest/gtest.h>

#include <doorgeom/detect/rgbd_door/model_construction.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_rgbd_model {

using namespace doorgeom;

namespace {
const segment2f L(100, 50, 100, 300);  // left edge, x = 100, top at y = 50
const segment2f R(200, 60, 200, 300);  // right edge, x = 200, top at y = 60
rgbd_model_params params() {
  rgbd_model_params p;
  p.alpha_px = 15;
  p.beta_px = 80;
  return p;
}
}  // namespace

TEST(detect_rgbd_model, search_bounds_follow_section_4_3_2) {
  const upper_edge_bounds b = upper_edge_search_bounds(L, R, 15, 80);
  EXPECT_FLOAT_EQ(b.x_alpha_left, 85);
  EXPECT_FLOAT_EQ(b.x_beta_left, 20);
  EXPECT_FLOAT_EQ(b.y_alpha_left, 65);  // top of the left edge + alpha
  EXPECT_FLOAT_EQ(b.x_alpha_right, 215);
  EXPECT_FLOAT_EQ(b.x_beta_right, 280);
  EXPECT_FLOAT_EQ(b.y_alpha_right, 75);
}

TEST(detect_rgbd_model, four_configurations_of_fig_4_15) {
  const upper_edge_bounds b = upper_edge_search_bounds(L, R, 15, 80);
  EXPECT_EQ(classify_upper_edge(segment2f(95, 48, 205, 50), b),
            rgbd_door_config::door_equals_doorway);
  EXPECT_EQ(classify_upper_edge(segment2f(40, 48, 205, 50), b),
            rgbd_door_config::door_right_of_doorway);
  EXPECT_EQ(classify_upper_edge(segment2f(95, 48, 260, 50), b),
            rgbd_door_config::door_left_of_doorway);
  EXPECT_EQ(classify_upper_edge(segment2f(40, 48, 260, 50), b), rgbd_door_config::too_wide);
  // past x_beta: unsuitable; endpoint order does not matter
  EXPECT_EQ(classify_upper_edge(segment2f(205, 50, 10, 48), b), rgbd_door_config::unsuitable);
  // below y_alpha on either side: unsuitable (the upper edge must be in the upper part)
  EXPECT_EQ(classify_upper_edge(segment2f(95, 66, 205, 50), b), rgbd_door_config::unsuitable);
  EXPECT_EQ(classify_upper_edge(segment2f(95, 48, 205, 76), b), rgbd_door_config::unsuitable);
  // the boundaries themselves: exactly at x_alpha does not protrude
  EXPECT_EQ(classify_upper_edge(segment2f(85, 48, 215, 50), b),
            rgbd_door_config::door_equals_doorway);
}

TEST(detect_rgbd_model, one_model_with_the_mirrored_bottom_through_the_lowest_end) {
  rgbd_lines depth, colour;
  std::vector<rgbd_door> out;
  const segment2f top(95, 40, 205, 50);   // slanted: dy / dx = 10 / 110
  const segment2f r2(200, 60, 200, 305);  // bottoms 300 and 305: within bottom_diff 10
  assemble_models(L, r2, top, rgbd_door_config::door_equals_doorway, colour, depth, params(), 1.0,
                  out);
  ASSERT_EQ(out.size(), 1u);
  const quad<float>& q = out[0].polygon;
  EXPECT_NEAR(q[0].x(), 100, 1e-3);
  EXPECT_NEAR(q[0].y(), 40 + 5.0 / 110 * 10, 1e-3);
  EXPECT_NEAR(q[1].x(), 200, 1e-3);
  // the bottom passes through (200, 305) with direction (110, -10): mirrored
  EXPECT_NEAR(q[2].y(), 305, 1e-3);
  EXPECT_NEAR(q[3].y(), 305 + 100.0 * 10 / 110, 1e-3);
}

TEST(detect_rgbd_model, two_models_when_the_bottoms_differ) {
  rgbd_lines depth, colour;
  std::vector<rgbd_door> out;
  const segment2f top(95, 50, 205, 50);
  const segment2f r2(200, 60, 200, 250);  // 50 px above the left bottom
  assemble_models(L, r2, top, rgbd_door_config::door_equals_doorway, colour, depth, params(), 1.0,
                  out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].polygon[3].y(), 300, 1e-3);
  EXPECT_NEAR(out[1].polygon[3].y(), 250, 1e-3);
  rgbd_model_params p = params();
  p.bottom_diff_px = 60;
  out.clear();
  assemble_models(L, r2, top, rgbd_door_config::door_equals_doorway, colour, depth, p, 1.0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].polygon[3].y(), 300, 1e-3);  // the lowest of the two
}

TEST(detect_rgbd_model, doorway_top_is_the_nearest_colour_line_close_to_the_door_top) {
  rgbd_lines colour;
  const segment2f top(95, 50, 205, 50);
  colour.horizontal = {segment2f(30, 47, 205, 47), segment2f(30, 44, 205, 44),
                       segment2f(30, 20, 205, 20), segment2f(300, 50, 400, 50)};
  const segment2f d = find_doorway_top(top, colour, 12);
  EXPECT_FLOAT_EQ(d.a.y(), 47);  // nearest of the two close ones
  // none close enough: the door's own upper edge
  EXPECT_FLOAT_EQ(find_doorway_top(top, colour, 2).a.y(), 50);
}

TEST(detect_rgbd_model, doorway_side_needs_a_unique_colour_line) {
  rgbd_lines colour, depth;
  const segment2f dtop(30, 50, 205, 50);  // doorway top reaching left of L (configuration 2)
  colour.vertical = {segment2f(31, 52, 31, 300), segment2f(100, 52, 100, 300)};
  const auto side = find_doorway_side(dtop, L, true, colour, depth, params(), 1.0);
  ASSERT_TRUE(side.has_value());
  EXPECT_FLOAT_EQ(side->a.x(), 31);
  // a depth line along it: the colour line is not unique, no doorway edge
  depth.vertical = {segment2f(33, 100, 33, 250)};
  EXPECT_FALSE(find_doorway_side(dtop, L, true, colour, depth, params(), 1.0).has_value());
  // configuration 3 looks on the other side
  depth.vertical.clear();
  const segment2f dtop3(95, 50, 270, 50);
  colour.vertical.push_back(segment2f(268, 55, 268, 300));
  const auto side3 = find_doorway_side(dtop3, R, false, colour, depth, params(), 1.0);
  ASSERT_TRUE(side3.has_value());
  EXPECT_FLOAT_EQ(side3->a.x(), 268);
}

TEST(detect_rgbd_model, configurations_2_and_3_carry_their_doorway_edges) {
  rgbd_lines colour, depth;
  colour.vertical = {segment2f(31, 52, 31, 300)};
  std::vector<rgbd_door> out;
  assemble_models(L, R, segment2f(30, 50, 205, 50), rgbd_door_config::door_right_of_doorway, colour,
                  depth, params(), 1.0, out);
  ASSERT_FALSE(out.empty());
  EXPECT_TRUE(out[0].has_doorway_edges);
  EXPECT_FLOAT_EQ(out[0].doorway_side.a.x(), 31);
  EXPECT_EQ(out[0].config, rgbd_door_config::door_right_of_doorway);
}

TEST(detect_rgbd_model, colour_top_turns_configuration_1_into_2_when_enabled) {
  rgbd_lines colour, depth;
  colour.horizontal = {segment2f(30, 48, 205, 48)};
  colour.vertical = {segment2f(31, 52, 31, 300)};
  const segment2f top(98, 50, 202, 50);
  std::vector<rgbd_door> out;
  rgbd_model_params p = params();
  assemble_models(L, R, top, rgbd_door_config::door_equals_doorway, colour, depth, p, 1.0, out);
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].config, rgbd_door_config::door_right_of_doorway);
  EXPECT_TRUE(out[0].has_doorway_edges);
  p.doorway_from_colour_top = false;  // the thesis: configuration 1 stays
  out.clear();
  assemble_models(L, R, top, rgbd_door_config::door_equals_doorway, colour, depth, p, 1.0, out);
  EXPECT_EQ(out[0].config, rgbd_door_config::door_equals_doorway);
}

TEST(detect_rgbd_model, sides_extend_down_collinear_colour_lines) {
  rgbd_lines colour;
  colour.vertical = {segment2f(101, 280, 101, 380), segment2f(140, 280, 140, 390),
                     segment2f(100, 340, 100, 395)};  // the last starts 40 px below: a gap
  const segment2f e = extend_side(L, colour, params(), 1.0);
  EXPECT_FLOAT_EQ(e.b.y(), 380);
  EXPECT_FLOAT_EQ(e.a.y(), 50);
  rgbd_model_params p = params();
  p.extend_gap_px = 50;  // now the third one joins too
  EXPECT_FLOAT_EQ(extend_side(L, colour, p, 1.0).b.y(), 395);
}

TEST(detect_rgbd_model, construct_models_pairs_left_with_right_edges_to_its_right) {
  rgbd_lines depth, colour;
  depth.vertical = {L, R, segment2f(105, 50, 105, 300)};
  depth.horizontal = {segment2f(95, 48, 205, 50), segment2f(300, 48, 400, 50)};
  std::vector<rgbd_door> out;
  rgbd_model_params p = params();
  p.extend_sides_with_colour = false;
  // lefts {0, 2}, rights {1, 2}: pairs (0,1), (2,1); (0,2) is too close (gap 5 < 20), (2,2) same
  construct_models(depth, colour, {0, 1}, {0, 2}, {1, 2}, p, 1.0, 100, out);
  EXPECT_EQ(out.size(), 2u);
  for (const rgbd_door& m : out) EXPECT_FLOAT_EQ(m.right.a.x(), 200);
  // the cap bounds the work
  construct_models(depth, colour, {0, 1}, {0, 2}, {1, 2}, p, 1.0, 2, out);
  EXPECT_LE(out.size(), 2u);
}

TEST(detect_rgbd_model, search_bounds_use_the_outer_x_of_slanted_sides) {
  // x_alpha-left from the left edge's minimum x, x_alpha-right from the right edge's maximum x.
  const upper_edge_bounds b =
      upper_edge_search_bounds(segment2f(96, 50, 100, 300), segment2f(200, 60, 204, 300), 15, 80);
  EXPECT_FLOAT_EQ(b.x_alpha_left, 81);
  EXPECT_FLOAT_EQ(b.x_beta_left, 16);
  EXPECT_FLOAT_EQ(b.x_alpha_right, 219);
  EXPECT_FLOAT_EQ(b.x_beta_right, 284);
}

TEST(detect_rgbd_model, upper_edge_bounds_at_their_limits) {
  const upper_edge_bounds b = upper_edge_search_bounds(L, R, 15, 80);
  // y_alpha-left = 65: strictly above it only
  EXPECT_EQ(classify_upper_edge(segment2f(95, 65, 205, 50), b), rgbd_door_config::unsuitable);
  EXPECT_EQ(classify_upper_edge(segment2f(95, 64.9f, 205, 50), b),
            rgbd_door_config::door_equals_doorway);
  // x_beta-left = 20 is inside the beta interval, 19.9 is past it
  EXPECT_EQ(classify_upper_edge(segment2f(20, 48, 205, 50), b),
            rgbd_door_config::door_right_of_doorway);
  EXPECT_EQ(classify_upper_edge(segment2f(19.9f, 48, 205, 50), b), rgbd_door_config::unsuitable);
  // x_beta-right = 280: 279 is configuration 3, 282 past it
  EXPECT_EQ(classify_upper_edge(segment2f(95, 48, 279, 50), b),
            rgbd_door_config::door_left_of_doorway);
  EXPECT_EQ(classify_upper_edge(segment2f(95, 48, 282, 50), b), rgbd_door_config::unsuitable);
}

TEST(detect_rgbd_model, configuration_4_builds_no_model) {
  rgbd_lines depth, colour;
  depth.vertical = {L, R};
  depth.horizontal = {segment2f(40, 48, 260, 50)};  // covers both x_alpha
  std::vector<rgbd_door> out;
  rgbd_model_params p = params();
  p.extend_sides_with_colour = false;
  construct_models(depth, colour, {0}, {0}, {1}, p, 1.0, 100, out);
  EXPECT_TRUE(out.empty());
  depth.horizontal = {segment2f(40, 48, 205, 50)};  // configuration 2 does
  construct_models(depth, colour, {0}, {0}, {1}, p, 1.0, 100, out);
  EXPECT_FALSE(out.empty());
}

TEST(detect_rgbd_model, doorway_top_needs_both_ends_close_and_a_similar_angle) {
  const segment2f top(95, 50, 205, 50);
  rgbd_lines colour;
  // one end 1 px from the door's top, the other 20 px: not in close proximity
  colour.horizontal = {segment2f(30, 49, 205, 30)};
  EXPECT_FLOAT_EQ(find_doorway_top(top, colour, 2).a.y(), 50);
  // a short line 2 - 2.25 px away but 12 degrees off loses to a parallel one 3 px away
  colour.horizontal = {segment2f(100, 48, 120, 52.25f), segment2f(30, 47, 205, 47)};
  EXPECT_FLOAT_EQ(find_doorway_top(top, colour, 12).a.y(), 47);
  colour.horizontal = {segment2f(100, 48, 120, 49.5f), segment2f(30, 47, 205, 47)};  // 4 degrees
  EXPECT_FLOAT_EQ(find_doorway_top(top, colour, 12).a.y(), 48);
}

TEST(detect_rgbd_model, doorway_side_search_radius_and_alpha_margin) {
  rgbd_lines colour, depth;
  const segment2f dtop(30, 50, 205, 50);         // anchor (30, 50)
  colour.vertical = {segment2f(4, 52, 4, 300)};  // 26 px from the anchor: beyond the 25 px radius
  EXPECT_FALSE(find_doorway_side(dtop, L, true, colour, depth, params(), 1.0).has_value());
  colour.vertical = {segment2f(6, 52, 6, 300)};  // 24 px
  EXPECT_TRUE(find_doorway_side(dtop, L, true, colour, depth, params(), 1.0).has_value());
  // near the anchor but within alpha (15 px) of the door's left edge at x = 100: not the doorway's
  const segment2f dtop2(90, 50, 205, 50);
  colour.vertical = {segment2f(92, 52, 92, 300)};
  EXPECT_FALSE(find_doorway_side(dtop2, L, true, colour, depth, params(), 1.0).has_value());
  colour.vertical = {segment2f(84, 52, 84, 300)};  // 16 px left of it
  EXPECT_TRUE(find_doorway_side(dtop2, L, true, colour, depth, params(), 1.0).has_value());
}

TEST(detect_rgbd_model, uniqueness_check_bounds) {
  rgbd_lines colour, depth;
  const segment2f dtop(30, 50, 205, 50);
  colour.vertical = {segment2f(31, 52, 31, 300)};
  depth.vertical = {segment2f(37, 100, 37, 250)};  // 6 px = unique_px: similar
  EXPECT_FALSE(find_doorway_side(dtop, L, true, colour, depth, params(), 1.0).has_value());
  depth.vertical = {segment2f(37.5f, 100, 37.5f, 250)};  // 6.5 px: the colour line is unique
  EXPECT_TRUE(find_doorway_side(dtop, L, true, colour, depth, params(), 1.0).has_value());
  depth.vertical = {segment2f(33, 310, 33, 400)};  // close but no common rows: unique
  EXPECT_TRUE(find_doorway_side(dtop, L, true, colour, depth, params(), 1.0).has_value());
}

TEST(detect_rgbd_model, bottoms_up_to_bottom_diff_apart_give_one_model) {
  rgbd_lines depth, colour;
  std::vector<rgbd_door> out;
  const segment2f top(95, 50, 205, 50);
  assemble_models(L, segment2f(200, 60, 200, 310), top, rgbd_door_config::door_equals_doorway,
                  colour, depth, params(), 1.0, out);
  EXPECT_EQ(out.size(), 1u);  // 10 px: one model
  out.clear();
  assemble_models(L, segment2f(200, 60, 200, 311), top, rgbd_door_config::door_equals_doorway,
                  colour, depth, params(), 1.0, out);
  EXPECT_EQ(out.size(), 2u);  // 11 px: two
}

TEST(detect_rgbd_model, right_edge_at_least_min_pair_gap_right_of_the_left_edge) {
  rgbd_lines depth, colour;
  depth.vertical = {L, segment2f(115, 50, 115, 300), segment2f(121, 50, 121, 300)};
  depth.horizontal = {segment2f(98, 48, 118, 50), segment2f(98, 48, 124, 50)};
  std::vector<rgbd_door> out;
  rgbd_model_params p = params();
  p.extend_sides_with_colour = false;
  construct_models(depth, colour, {0}, {0}, {1}, p, 1.0, 100, out);  // 15 px < 20: no pair
  EXPECT_TRUE(out.empty());
  construct_models(depth, colour, {1}, {0}, {2}, p, 1.0, 100, out);  // 21 px: a pair
  EXPECT_FALSE(out.empty());
}

}  // namespace test_detect_rgbd_model
