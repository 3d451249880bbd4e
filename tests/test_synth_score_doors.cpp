// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <doorgeom/synth/score_doors.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_synth_score_doors {

namespace dg = doorgeom;
using poly = dg::polygon<double>;

namespace {
constexpr int W = 640, H = 480;  // 0.05 W = 32 px

dg::synth::door_truth closed_door(const poly& leaf) {
  dg::synth::door_truth d;
  d.doorway_camera.fill(dg::synth::vec3d::Zero());
  d.leaf_px = leaf;
  d.frame_px = leaf;
  return d;
}
}  // namespace

TEST(synth_score_doors, in_scope_width_is_the_mid_height_chord_not_the_x_extent) {
  // Frontal leaf 40 px wide: in scope. A leaf 20 px wide whose edges lean 20 px spans 40 px in
  // x but is 20 px wide: out of scope (the pair range D_ij >= 0.05 W of §3.4.1).
  EXPECT_TRUE(
      dg::synth::in_scope(closed_door({{100, 50}, {140, 50}, {140, 400}, {100, 400}}), W, H));
  EXPECT_FALSE(
      dg::synth::in_scope(closed_door({{100, 50}, {120, 50}, {140, 400}, {120, 400}}), W, H));
  // A perspective leaf with slanted top and bottom edges, 34 px between its vertical edges.
  EXPECT_TRUE(
      dg::synth::in_scope(closed_door({{585, 28}, {619, 60}, {619, 290}, {585, 302}}), W, H));
  EXPECT_NEAR(dg::synth::detail::mid_height_chord(
                  dg::convex_hull(poly{{585, 28}, {619, 60}, {619, 290}, {585, 302}})),
              34.0, 1e-9);
  // Open, leafless, cut by the border, degenerate: out of scope.
  auto open = closed_door({{100, 50}, {140, 50}, {140, 400}, {100, 400}});
  open.open = true;
  EXPECT_FALSE(dg::synth::in_scope(open, W, H));
  EXPECT_FALSE(dg::synth::in_scope(closed_door({{-5, 50}, {40, 50}, {40, 400}, {-5, 400}}), W, H));
  EXPECT_FALSE(dg::synth::in_scope(closed_door({{100, 50}, {140, 50}}), W, H));
  EXPECT_FALSE(dg::synth::in_scope(closed_door({{100, 50}, {140, 50}, {180, 50}}), W, H));
}

TEST(synth_score_doors, matches_one_to_one_and_counts_distractors_and_dont_cares) {
  dg::synth::frame_truth t;
  t.doors.push_back(closed_door({{100, 50}, {200, 50}, {200, 400}, {100, 400}}));
  t.doors.push_back(closed_door({{400, 50}, {420, 50}, {420, 400}, {400, 400}}));  // too narrow
  dg::synth::distractor_truth cab;
  cab.outline_px = {{500, 100}, {600, 100}, {600, 400}, {500, 400}};
  t.distractors.push_back(cab);
  using q = dg::quad<double>;
  const std::vector<q> det = {
      q{{{102, 52}, {198, 52}, {198, 398}, {102, 398}}},    // TP
      q{{{104, 55}, {196, 55}, {196, 395}, {104, 395}}},    // duplicate: FP (one to one)
      q{{{400, 50}, {420, 50}, {420, 400}, {400, 400}}},    // on the narrow door: ignored
      q{{{500, 100}, {600, 100}, {600, 400}, {500, 400}}},  // on the cabinet: distractor FP
  };
  const auto s = dg::synth::score_doors(det, t, W, H);
  EXPECT_EQ(s.counts.true_positives, 1u);
  EXPECT_EQ(s.counts.false_positives, 2u);
  EXPECT_EQ(s.counts.false_negatives, 0u);
  EXPECT_EQ(s.ignored, 1u);
  EXPECT_EQ(s.distractor_fp, 1u);
  EXPECT_EQ(s.detections, 4u);
  const auto none = dg::synth::score_doors(std::vector<q>{}, t, W, H);
  EXPECT_EQ(none.counts.false_negatives, 1u);
  EXPECT_EQ(none.detections, 0u);
}

TEST(synth_score_doors, reports_which_in_scope_doors_were_matched) {
  dg::synth::frame_truth t;
  t.doors.push_back(closed_door({{400, 50}, {420, 50}, {420, 400}, {400, 400}}));  // too narrow
  t.doors.push_back(closed_door({{100, 50}, {200, 50}, {200, 400}, {100, 400}}));
  t.doors.push_back(closed_door({{250, 50}, {350, 50}, {350, 400}, {250, 400}}));
  using q = dg::quad<double>;
  const std::vector<q> det = {
      q{{{252, 52}, {348, 52}, {348, 398}, {252, 398}}},  // the third door
      q{{{400, 50}, {420, 50}, {420, 400}, {400, 400}}},  // the out-of-scope one: not listed
  };
  std::vector<std::size_t> matched = {7, 8, 9};  // replaced, not appended to
  const auto s = dg::synth::score_doors(det, t, W, H, {}, &matched);
  EXPECT_EQ(s.counts.true_positives, 1u);
  EXPECT_EQ(matched, std::vector<std::size_t>{2});
  (void)dg::synth::score_doors(std::vector<q>{}, t, W, H, {}, &matched);
  EXPECT_TRUE(matched.empty());
}

}  // namespace test_synth_score_doors
