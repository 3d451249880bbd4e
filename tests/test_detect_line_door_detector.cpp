// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <doorgeom/detect/line_door_detector.hpp>

namespace dg = doorgeom;
using seg = dg::segment<double>;

namespace {
constexpr int W = 640, H = 480;

// A hand-made frame: segments as a detector would return them, and the edge image they came from.
struct frame {
  std::vector<seg> segments;
  dg::image<std::uint8_t> edges{W, H, 0};

  void add(const seg& s, bool draw = true) {
    segments.push_back(s);
    if (!draw) return;
    const int n = static_cast<int>(std::ceil(dg::length(s))) + 1;
    for (int k = 0; k <= n; ++k) {
      const auto p = s.a + (s.b - s.a) * (double(k) / n);
      const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
      if (x >= 0 && y >= 0 && x < W && y < H) edges(x, y) = 255;
    }
  }
  // A door: verticals at x0, x1 from y_top to y_bottom, head line, skirting either side.
  void door(double x0, double x1, double y_top, double y_bot, bool skirting = true) {
    add(seg(x0, y_top, x0, y_bot));
    add(seg(x1, y_top, x1, y_bot));
    add(seg(x0, y_top, x1, y_top));
    if (skirting) {
      add(seg(std::max(0.0, x0 - 150), y_bot, x0 - 2, y_bot));
      add(seg(x1 + 2, y_bot, std::min(W - 1.0, x1 + 150), y_bot));
    }
  }
  dg::line_door_result<double> detect(
      const dg::line_door_params& p = dg::line_door_params::paper()) const {
    return dg::detect_line_doors(segments, dg::image_view<const std::uint8_t>(edges.view()), p);
  }
};
}  // namespace

TEST(detect_line_door, perfect_door_is_found_with_exact_corners_and_full_score) {
  frame f;
  f.door(250, 350, 60, 420);
  const auto r = f.detect();
  ASSERT_EQ(r.doors.size(), 1u);
  const auto& d = r.doors[0];
  EXPECT_NEAR(d.corners[0].x(), 250, 1e-9);  // TL
  EXPECT_NEAR(d.corners[0].y(), 60, 1e-9);
  EXPECT_NEAR(d.corners[1].x(), 350, 1e-9);  // TR
  EXPECT_NEAR(d.corners[2].y(), 420, 1e-9);  // BR
  EXPECT_NEAR(d.corners[3].x(), 250, 1e-9);  // BL
  EXPECT_DOUBLE_EQ(d.delta, 1.0);
  EXPECT_DOUBLE_EQ(d.lambda, 1.0);
  EXPECT_DOUBLE_EQ(d.fill_ratio, 1.0);
  EXPECT_DOUBLE_EQ(d.extra, 1.0);
  EXPECT_DOUBLE_EQ(d.confidence, 1.0);
  ASSERT_TRUE(d.skirting_left && d.skirting_right);
  EXPECT_NEAR(d.height(), 360, 1e-9);
}

TEST(detect_line_door, delta_rewards_a_head_line_that_reaches_the_corners) {
  // Same door twice, once with a head segment covering the whole top, once a short piece of it
  // (the edge image still shows the whole head line, so FR is 1 for both).
  frame full, short_piece;
  full.door(250, 350, 60, 420);
  short_piece.add(seg(250, 60, 250, 420));
  short_piece.add(seg(350, 60, 350, 420));
  short_piece.add(seg(250, 60, 350, 60));
  short_piece.segments.back() = seg(280, 60, 320, 60);  // detector saw only the middle
  const auto a = full.detect(), b = short_piece.detect();
  ASSERT_EQ(a.doors.size(), 1u);
  ASSERT_EQ(b.doors.size(), 1u);
  EXPECT_GT(a.doors[0].basic, b.doors[0].basic);
  EXPECT_NEAR(b.doors[0].delta, 1.0 - 30.0 / 100.0, 1e-9);  // printed formula would give 0.3
}

TEST(detect_line_door, fire_cabinet_without_interrupted_skirting_gets_no_extra_score) {
  frame f;
  f.door(250, 350, 150, 300, false);  // a cabinet: verticals do not reach the floor
  f.add(seg(0, 420, W - 1, 420));     // continuous skirting under it
  auto p = dg::line_door_params::paper();
  p.length_thres_ratio = 0.2;
  const auto r = f.detect(p);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_DOUBLE_EQ(r.doors[0].extra, 0.0);
  EXPECT_DOUBLE_EQ(r.doors[0].confidence, 0.5);
  p.min_confidence = 0.75;  // demanding the skirting evidence rejects it
  EXPECT_TRUE(f.detect(p).doors.empty());
}

TEST(detect_line_door, head_line_below_fill_ratio_threshold_gives_no_door) {
  frame f;
  f.add(seg(250, 60, 250, 420));
  f.add(seg(350, 60, 350, 420));
  f.add(seg(250, 60, 290, 60));  // only 40 % of the head line shows in the edges
  EXPECT_TRUE(f.detect().doors.empty());
  EXPECT_EQ(f.detect().vertical_pairs, 1u);
}

TEST(detect_line_door, overlapping_candidates_keep_the_higher_score) {
  frame f;
  f.door(250, 350, 60, 420);
  f.add(seg(290, 65, 290, 410));        // an inner vertical (a glass panel's edge, say) ...
  f.add(seg(295, 60, 345, 60), false);  // ... and a head-line fragment above it
  // Candidate (290, 350) scores Delta = 1 - 5/60 and overlaps the door: it must go.
  const auto r = f.detect();
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].corners[1].x(), 350, 1e-9);
  EXPECT_FALSE(r.rejected.empty());
  for (auto why : r.rejected_by) EXPECT_NE(why, dg::rejection::none);
}

TEST(detect_line_door, short_doors_are_filtered_relative_to_the_best) {
  frame f;
  f.door(100, 200, 40, 440);   // height 400
  f.door(400, 470, 180, 380);  // height 200 < 0.6 * 400
  auto p = dg::line_door_params::paper();
  p.length_thres_ratio = 0.1;
  const auto r = f.detect(p);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].corners[0].x(), 100, 1e-9);
  p.height_ratio = 0.4;
  EXPECT_EQ(f.detect(p).doors.size(), 2u);
}

TEST(detect_line_door, broken_verticals_are_merged_first) {
  frame f;
  f.door(250, 350, 60, 420);
  // Neither piece alone qualifies: one ends above the image's middle, the other starts below it.
  f.segments[0] = seg(250, 60, 250, 235);
  f.segments.push_back(seg(250.5, 241, 250.5, 420));
  EXPECT_EQ(f.detect().doors.size(), 1u);
  auto p = dg::line_door_params::paper();
  p.merge_verticals = false;  // each piece alone is too short or misses a half
  EXPECT_TRUE(f.detect(p).doors.empty());
}

TEST(detect_line_door, head_by_delta_prefers_the_head_line_that_reaches_the_corners) {
  // Two head candidates: the leaf's head (FR 0.9, reaches both corners) and a casing top 5 px
  // above (FR 1.0, its segment starts 40 px short of the left corner: Delta 0.6).
  frame f;
  f.add(seg(250, 60, 250, 420));
  f.add(seg(350, 60, 350, 420));
  f.add(seg(250, 60, 340, 60));               // edge drawn over 90 % of the head ...
  f.segments.back() = seg(250, 60, 350, 60);  // ... the segment spans it all
  f.add(seg(250, 55, 350, 55));               // the casing's edge fully drawn ...
  f.segments.back() = seg(290, 55, 350, 55);  // ... its segment only from x = 290
  auto p = dg::line_door_params::paper();
  p.merge_verticals = false;
  const auto by_fr = f.detect(p);
  ASSERT_EQ(by_fr.doors.size(), 1u);
  EXPECT_NEAR(by_fr.doors[0].head.a.y(), 55, 1e-9);  // the paper's rule: highest FR
  EXPECT_NEAR(by_fr.doors[0].delta, 0.6, 0.01);
  p.head_by_delta = true;
  const auto by_q = f.detect(p);
  ASSERT_EQ(by_q.doors.size(), 1u);
  EXPECT_NEAR(by_q.doors[0].head.a.y(), 60, 1e-9);
  EXPECT_NEAR(by_q.doors[0].delta, 1.0, 1e-9);
  EXPECT_GT(by_q.doors[0].basic, by_fr.doors[0].basic);
  EXPECT_TRUE(dg::line_door_params{}.head_by_delta);
  EXPECT_FALSE(dg::line_door_params::paper().head_by_delta);
}

TEST(detect_line_door, merge_others_joins_a_broken_head_line) {
  // The head line comes in two pieces with a 6 px gap: the best piece alone reaches only one
  // corner (Delta = 1 - 53/100), the merged line reaches both (Delta = 1).
  frame f;
  f.add(seg(250, 60, 250, 420));
  f.add(seg(350, 60, 350, 420));
  f.add(seg(250, 60, 350, 60));  // the edge image shows the whole head line
  f.segments.back() = seg(250, 60, 297, 60);
  f.segments.push_back(seg(303, 60, 350, 60));
  auto p = dg::line_door_params::paper();
  p.min_confidence = 0;
  const auto apart = f.detect(p);
  ASSERT_EQ(apart.doors.size(), 1u);
  EXPECT_NEAR(apart.doors[0].delta, 1.0 - 53.0 / 100.0, 1e-9);
  p.merge_others = true;
  const auto merged = f.detect(p);
  ASSERT_EQ(merged.doors.size(), 1u);
  EXPECT_NEAR(merged.doors[0].delta, 1.0, 1e-9);
  EXPECT_TRUE(dg::line_door_params{}.merge_others);
  EXPECT_FALSE(dg::line_door_params::paper().merge_others);
}
TEST(detect_line_door, degenerate_inputs_give_empty_results) {
  auto all_rules = dg::line_door_params{};
  all_rules.bottom_evidence = all_rules.foot_line_evidence = true;
  for (const auto& p : {dg::line_door_params::paper(), dg::line_door_params{}, all_rules}) {
    frame empty;
    EXPECT_TRUE(empty.detect(p).doors.empty());
    frame one;
    one.add(seg(100, 10, 100, 400));
    EXPECT_TRUE(one.detect(p).doors.empty());
    frame all_vertical;
    for (int x = 0; x < W; x += 7) all_vertical.add(seg(x, 10, x, 470));
    EXPECT_TRUE(all_vertical.detect(p).doors.empty());  // no head lines at all
    frame bad;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    bad.segments = {seg(nan, 0, 1, 1), seg(5, 5, 5, 5), seg(0, 0, 0, 1e300)};
    EXPECT_TRUE(bad.detect(p).doors.empty());
    // A 1-pixel-wide and a 0x0 frame.
    const dg::image<std::uint8_t> thin(1, 480, 255), none;
    const std::vector<seg> s{seg(0, 10, 0, 400), seg(0, 10, 0, 10)};
    EXPECT_TRUE(
        dg::detect_line_doors(s, dg::image_view<const std::uint8_t>(thin.view()), p).doors.empty());
    EXPECT_TRUE(
        dg::detect_line_doors(s, dg::image_view<const std::uint8_t>(none.view()), p).doors.empty());
  }
}

TEST(detect_line_door, doors_touching_the_border_are_handled) {
  frame f;
  f.door(0, 120, 0, 479);
  const auto r = f.detect();
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].corners[0].x(), 0, 1e-9);
  auto all_rules = dg::line_door_params{};
  all_rules.bottom_evidence = all_rules.foot_line_evidence = true;
  for (const auto& p : {dg::line_door_params{}, all_rules}) {
    const auto q = f.detect(p);
    ASSERT_EQ(q.doors.size(), 1u);
    for (const auto& c : q.doors[0].corners)
      EXPECT_TRUE(std::isfinite(c.x()) && std::isfinite(c.y()));
  }
}

// The paper preset by what it does: §3.4.1's D_ij bounds decide whole doors at 0.049 / 0.051 W
// and 0.799 / 0.801 W; a door-like box without skirting is kept (the paper keeps every survivor)
// but earns no s_e; converging verticals do not pass; the height filter r = 0.6 decides between
// 0.59 and 0.61 of the best door's height. The recommended preset differs where it should.
TEST(detect_line_door, paper_preset_keeps_the_papers_rules_only) {
  const auto paper = dg::line_door_params::paper();
  const auto doors_of = [&](double x0, double x1) {
    frame f;
    f.door(x0, x1, 60, 420);
    return f.detect(paper).doors.size();
  };
  EXPECT_EQ(doors_of(300, 300 + 0.049 * W), 0u);
  EXPECT_EQ(doors_of(300, 300 + 0.051 * W), 1u);
  EXPECT_EQ(doors_of(60, 60 + 0.799 * W), 1u);
  EXPECT_EQ(doors_of(60, 60 + 0.801 * W), 0u);
  // A box on the wall over a continuous skirting line: kept with confidence 0.5 by the paper,
  // dropped by the recommended preset (min_confidence 0.75: s_e must be earned).
  frame box;
  box.door(250, 350, 100, 300, false);
  box.add(seg(0, 420, W - 1, 420));
  const auto kept = box.detect(paper);
  ASSERT_EQ(kept.doors.size(), 1u);
  EXPECT_DOUBLE_EQ(kept.doors[0].extra, 0.0);
  EXPECT_DOUBLE_EQ(kept.doors[0].confidence, 0.5);
  EXPECT_TRUE(box.detect(dg::line_door_params{}).doors.empty());
  // Converging door edges (theta_lr 6.4 deg, a pitched camera): no pair for the paper.
  frame pitched;
  pitched.add(seg(200, 60, 180, 420));
  pitched.add(seg(400, 60, 420, 420));
  pitched.add(seg(200, 60, 400, 60));
  pitched.add(seg(30, 420, 178, 420));
  pitched.add(seg(422, 420, 600, 420));
  EXPECT_TRUE(pitched.detect(paper).doors.empty());
  auto improved = dg::line_door_params{};
  improved.frameless_max_step = 0;  // no intensity image here
  EXPECT_EQ(pitched.detect(improved).doors.size(), 1u);
  // The height filter: r = 0.6 of the best door's 360 px (216 px).
  const auto with_second = [&](double height) {
    frame f;
    f.door(60, 160, 60, 420);
    f.door(400, 480, 420 - height, 420);
    auto p = paper;
    p.length_thres_ratio = 0.1;
    return f.detect(p).doors.size();
  };
  EXPECT_EQ(with_second(0.59 * 360), 1u);
  EXPECT_EQ(with_second(0.61 * 360), 2u);
}

// A fire cabinet standing on the floor (§3.1, Fig. 1c) whose skirting rectangles do hold
// segments: its plinth's top edge ends at LV's bottom, a slanted floor reflection starts at RV's.
// They are not collinear, so s_e is not earned; with the collinearity test removed it would be.
TEST(detect_line_door, cabinet_with_non_collinear_segments_in_its_skirting_rectangles) {
  frame f;
  f.door(250, 350, 100, 420, false);
  f.add(seg(120, 420, 248, 420));  // SL candidate, right end 2 px from LV's bottom
  f.add(seg(352, 421, 430, 380));  // SR candidate: 28 deg off SL's direction
  const auto r = f.detect(dg::line_door_params::paper());
  ASSERT_EQ(r.doors.size(), 1u);
  ASSERT_TRUE(r.doors[0].skirting_left && r.doors[0].skirting_right);
  EXPECT_DOUBLE_EQ(r.doors[0].extra, 0.0);
  EXPECT_DOUBLE_EQ(r.doors[0].confidence, 0.5);
  // The same segments made collinear (the reflection replaced by the skirting's continuation)
  // earn it: the rectangles and the nearest-each choice work, only collinearity failed.
  f.segments.back() = seg(352, 420, 430, 420);
  const auto c = f.detect(dg::line_door_params::paper());
  ASSERT_EQ(c.doors.size(), 1u);
  EXPECT_DOUBLE_EQ(c.doors[0].extra, 1.0);
}

TEST(detect_line_door, skirting_pair_search_prefers_the_collinear_pair) {
  // A casing foot (a short slanted piece) lies nearer to LV's bottom than the skirting does: the
  // paper's nearest-each rule takes it and finds SL, SR not collinear; the joint search does not.
  frame f;
  f.door(250, 350, 60, 420);
  f.segments[3] = seg(100, 420, 240, 420);  // left skirting ends 10 px before LV
  f.add(seg(236, 432, 249, 421));           // casing foot, its right end 1.4 px from LV's bottom
  const auto paper = f.detect(dg::line_door_params::paper());
  ASSERT_EQ(paper.doors.size(), 1u);
  EXPECT_DOUBLE_EQ(paper.doors[0].extra, 0.0);
  auto p = dg::line_door_params::paper();
  p.skirting_pair_search = true;
  const auto joint = f.detect(p);
  ASSERT_EQ(joint.doors.size(), 1u);
  EXPECT_DOUBLE_EQ(joint.doors[0].extra, 1.0);
  ASSERT_TRUE(joint.doors[0].skirting_left);
  EXPECT_NEAR(joint.doors[0].skirting_left->b.x(), 240, 1e-9);
  // With no collinear pair at all the joint search falls back to the nearest-each choice.
  frame g;
  g.door(250, 350, 60, 420, false);
  g.add(seg(236, 432, 249, 421));
  g.add(seg(352, 400, 450, 380));
  const auto r = g.detect(p);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_TRUE(r.doors[0].skirting_left && r.doors[0].skirting_right);
  EXPECT_DOUBLE_EQ(r.doors[0].extra, 0.0);
}

TEST(detect_line_door, converging_verticals_pass_when_they_meet_at_a_vertical_vanishing_point) {
  // A camera pitched down: the door's edges converge far above the image centre (theta 6.4 deg).
  frame f;
  f.add(seg(200, 60, 180, 420));
  f.add(seg(400, 60, 420, 420));
  f.add(seg(200, 60, 400, 60));
  EXPECT_TRUE(f.detect(dg::line_door_params::paper()).doors.empty());  // theta > ParallelThres
  auto p = dg::line_door_params::paper();
  p.converging_thres_deg = 10;
  const auto r = f.detect(p);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].lambda, std::cos(2 * std::atan(20.0 / 360.0)), 1e-9);
  // A V whose lines meet just below the image (theta 9 deg) is no pair of door edges.
  frame v;
  v.add(seg(300, 60, 300, 420));
  v.add(seg(360, 60, 303, 420));
  v.add(seg(300, 60, 360, 60));
  EXPECT_TRUE(v.detect(p).doors.empty());
  p.vanishing_min_dist = 0;
  EXPECT_EQ(v.detect(p).doors.size(), 1u);  // the vanishing-point test is what rejected it
}

TEST(detect_line_door, bottom_evidence_accepts_a_door_cut_by_the_bottom_border) {
  frame cut, floating;
  cut.door(250, 350, 60, 479, false);       // no skirting in view, bottom at the border
  floating.door(250, 350, 60, 420, false);  // no skirting, bottom in the image
  auto p = dg::line_door_params{};
  p.max_aspect = 0;  // this door (100 x 419 px, aspect 4.2) is narrower than any DIN 18101 leaf
  p.bottom_evidence = false;  // the rule alone (the defaults turn it on for frontal views only,
  p.bottom_max_aspect = 1e9;  // border_evidence_needs_a_nearly_frontal_view)
  EXPECT_TRUE(cut.detect(p).doors.empty());  // confidence 0.5 < 0.75
  p.bottom_evidence = true;
  const auto r = cut.detect(p);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_DOUBLE_EQ(r.doors[0].extra, 1.0);
  EXPECT_TRUE(floating.detect(p).doors.empty());
  // A foot line under the floating door counts only when foot lines are allowed.
  floating.add(seg(245, 421, 355, 419));
  EXPECT_TRUE(floating.detect(p).doors.empty());
  p.foot_line_evidence = true;
  EXPECT_EQ(floating.detect(p).doors.size(), 1u);
  // Too squat for a door (height / width < bottom_min_aspect): a cabinet-like box is not taken.
  frame squat;
  squat.door(150, 450, 200, 479, false);
  p.length_thres_ratio = 0.1;
  EXPECT_TRUE(squat.detect(p).doors.empty());
}

TEST(detect_line_door, invalid_parameters_throw_naming_them) {
  frame f;
  f.door(250, 350, 60, 420);
  auto p = dg::line_door_params::paper();
  p.fill_ratio_min = 1.5;
  try {
    (void)f.detect(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fill_ratio_min"), std::string::npos);
  }
  p = {};
  p.min_width_ratio = 0.9;
  EXPECT_THROW((void)f.detect(p), dg::invalid_argument);
  p = {};
  p.basic_score = 0;
  EXPECT_THROW((void)f.detect(p), dg::invalid_argument);
  p = {};
  p.converging_thres_deg = 50;
  EXPECT_THROW((void)f.detect(p), dg::invalid_argument);
  p = {};
  p.foot_coverage = 1.5;
  EXPECT_THROW((void)f.detect(p), dg::invalid_argument);
}

TEST(detect_line_door, workspace_reuse_and_float_scalar) {
  frame f;
  f.door(250, 350, 60, 420);
  dg::line_door_workspace<double> ws;
  dg::line_door_result<double> r1, r2;
  const dg::image_view<const std::uint8_t> e(f.edges.view());
  dg::detect_line_doors(f.segments, e, W, H, dg::line_door_params::paper(), ws, r1);
  dg::detect_line_doors(f.segments, e, W, H, dg::line_door_params::paper(), ws, r2);
  ASSERT_EQ(r1.doors.size(), r2.doors.size());
  EXPECT_EQ(r1.doors[0].corners[2], r2.doors[0].corners[2]);
  std::vector<dg::segment<float>> sf;
  for (const auto& s : f.segments) sf.push_back(s.cast<float>());
  const auto rf = dg::detect_line_doors(sf, e, dg::line_door_params::paper());
  ASSERT_EQ(rf.doors.size(), 1u);
  EXPECT_NEAR(rf.doors[0].corners[2].x(), 350.f, 1e-3f);
}

#include "allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_detector {

TEST(detect_line_door, same_sized_frame_allocates_nothing_after_the_first) {
#ifdef DOORGEOM_NO_ALLOCATION_COUNTER
  GTEST_SKIP() << "allocation counter disabled in sanitizer builds";
#endif
  frame f;
  f.door(250, 350, 60, 420);
  f.door(450, 540, 70, 410);
  f.add(seg(290, 65, 290, 410));
  dg::line_door_workspace<double> ws;
  dg::line_door_result<double> r;
  const dg::image_view<const std::uint8_t> e(f.edges.view());
  dg::detect_line_doors(f.segments, e, W, H, dg::line_door_params::paper(), ws, r);
  {
    doorgeom::test::count_allocations scope;
    dg::detect_line_doors(f.segments, e, W, H, dg::line_door_params::paper(), ws, r);
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_EQ(r.doors.size(), 2u);
  auto q = dg::line_door_params{};  // every doorgeom rule on
  q.bottom_evidence = q.foot_line_evidence = true;
  dg::detect_line_doors(f.segments, e, W, H, q, ws, r);
  {
    doorgeom::test::count_allocations scope;
    dg::detect_line_doors(f.segments, e, W, H, q, ws, r);
    EXPECT_EQ(scope.count(), 0u);
  }
  {  // the counter itself works
    doorgeom::test::count_allocations scope;
    std::vector<int> v(10);
    EXPECT_GE(scope.count(), 1u);
  }
}

// ---- doorgeom's shape and frame rules (min_aspect, max_aspect, frameless-glazed) ----

namespace {
// Pinhole projection with the detector's assumed camera (60 degrees horizontal field of view,
// principal point at the image centre) of a world point (x right, y down, z forward).
dg::vec2<double> project60(double x, double y, double z) {
  const double f = 0.5 * W / std::tan(30.0 * dg::constants<double>::deg_to_rad());
  return {f * x / z + 0.5 * (W - 1), f * y / z + 0.5 * (H - 1)};
}
}  // namespace

TEST(detect_line_door, corrected_aspect_recovers_a_rectangle_seen_at_an_angle) {
  // A 0.9 m x 2.0 m leaf (aspect 2.22) on a wall turned 60 degrees from the image plane.
  const double c = std::cos(60.0 * dg::constants<double>::deg_to_rad()),
               s = std::sin(60.0 * dg::constants<double>::deg_to_rad());
  const double x0 = -0.6, z0 = 3.0, y_top = -1.2, y_bot = 0.8;
  const dg::quad<double> q{{project60(x0, y_top, z0), project60(x0 + 0.9 * c, y_top, z0 + 0.9 * s),
                            project60(x0 + 0.9 * c, y_bot, z0 + 0.9 * s),
                            project60(x0, y_bot, z0)}};
  const double hfov = 60.0 * dg::constants<double>::deg_to_rad();
  EXPECT_NEAR(dg::detail::corrected_aspect(q, W, H, hfov), 2.0 / 0.9, 1e-6);
  // The image quadrilateral itself is far narrower: the correction matters.
  const double img =
      ((q[3] - q[0]).norm() + (q[2] - q[1]).norm()) / ((q[1] - q[0]).norm() + (q[2] - q[3]).norm());
  EXPECT_GT(img, 3.3);
  // Fronto-parallel: the image's own ratio.
  const dg::quad<double> r{{{100, 50}, {200, 50}, {200, 300}, {100, 300}}};
  EXPECT_NEAR(dg::detail::corrected_aspect(r, W, H, hfov), 2.5, 1e-9);
  // Degenerate corners fall back to the image ratio and never give NaN.
  const dg::quad<double> z{{{10, 10}, {10, 10}, {10, 10}, {10, 10}}};
  EXPECT_EQ(dg::detail::corrected_aspect(z, W, H, hfov), 0.0);
}

TEST(detect_line_door, aspect_bounds_drop_sidelights_and_wall_panels) {
  auto p = dg::line_door_params{};
  p.min_aspect = p.max_aspect = 0;
  frame narrow;  // 40 x 400 px: a sidelight, aspect 10
  narrow.door(300, 340, 40, 440);
  frame wide;  // 400 x 200 px: a wall panel, aspect 0.5
  wide.door(100, 500, 200, 400);
  EXPECT_EQ(narrow.detect(p).doors.size(), 1u);
  EXPECT_EQ(wide.detect(p).doors.size(), 1u);
  const auto q = dg::line_door_params{};
  EXPECT_DOUBLE_EQ(q.max_aspect, 4.0);
  EXPECT_DOUBLE_EQ(q.min_aspect, 0.75);
  for (const frame* f : {&narrow, &wide}) {
    const auto r = f->detect(q);
    EXPECT_TRUE(r.doors.empty());
    ASSERT_FALSE(r.rejected_by.empty());
    EXPECT_EQ(r.rejected_by.back(), dg::rejection::aspect);
  }
  frame door;  // 100 x 360 px: aspect 3.6, kept
  door.door(250, 350, 60, 420);
  const auto r = door.detect(q);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].aspect, 3.6, 1e-6);
}

namespace {
// A door-sized box at x 250..350, y 60..420 on a wall (grey 200): a dark front (60), optionally
// a window inside (grey 150; insets 12 % of the width, from 10 % to 55 % of the height below
// the top, as a glazed fire cabinet's) and optionally a casing band (grey 120, 8 px) around it.
struct box_scene {
  frame f;
  dg::image<std::uint8_t> gray{W, H, 200};
  box_scene(bool window, bool casing) {
    auto fill = [&](int x0, int y0, int x1, int y1, std::uint8_t v) {
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) gray(x, y) = v;
    };
    if (casing) fill(242, 52, 358, 420, 120);
    fill(250, 60, 350, 420, 60);
    f.door(250, 350, 60, 420);
    if (window) {
      fill(262, 96, 338, 258, 150);
      f.add(seg(262, 96, 262, 258));
      f.add(seg(338, 96, 338, 258));
      f.add(seg(262, 96, 338, 96));
      f.add(seg(262, 258, 338, 258));
    }
    if (casing) {
      f.add(seg(242, 52, 242, 420));
      f.add(seg(358, 52, 358, 420));
      f.add(seg(242, 52, 358, 52));
    }
  }
  dg::line_door_result<double> detect(const dg::line_door_params& p) const {
    dg::line_door_workspace<double> ws;
    dg::line_door_result<double> out;
    dg::detect_line_doors(f.segments, dg::image_view<const std::uint8_t>(f.edges.view()), W, H, p,
                          ws, out, dg::image_view<const std::uint8_t>(gray.view()));
    return out;
  }
};
}  // namespace

TEST(detect_line_door, frameless_glazed_box_is_dropped_framed_or_plain_ones_kept) {
  const auto q = dg::line_door_params{};
  ASSERT_GT(q.frameless_max_step, 0.0);
  auto off = q;
  off.frameless_max_step = 0;
  const box_scene cabinet(true, false);
  EXPECT_EQ(cabinet.detect(off).doors.size(), 1u);  // the four-corner model takes it for a door
  const auto r = cabinet.detect(q);
  EXPECT_TRUE(r.doors.empty());
  ASSERT_FALSE(r.rejected_by.empty());
  EXPECT_EQ(r.rejected_by.back(), dg::rejection::frameless);
  EXPECT_LT(r.rejected.back().casing_step, q.frameless_max_step);
  EXPECT_NEAR(r.rejected.back().glazing, (258.0 - 96.0) / (0.8 * 360.0), 0.02);
  // A glazed leaf in a frame: the casing band gives the head a second edge.
  const box_scene glazed_door(true, true);
  const auto g = glazed_door.detect(q);
  ASSERT_GE(g.doors.size(), 1u);
  EXPECT_GE(g.doors[0].casing_step, q.frameless_max_step);
  // A leaf without a visible frame but also without a window stays too.
  const box_scene plain(false, false);
  ASSERT_EQ(plain.detect(q).doors.size(), 1u);
  EXPECT_LT(plain.detect(q).doors[0].glazing, q.glazing_min_cover);
  // Without the intensity image the rule cannot look and keeps the door.
  EXPECT_EQ(cabinet.f.detect(q).doors.size(), 1u);
}

TEST(detect_line_door, shape_rules_are_off_in_the_paper_preset_and_validated) {
  const auto p = dg::line_door_params::paper();
  EXPECT_DOUBLE_EQ(p.min_aspect, 0.0);
  EXPECT_DOUBLE_EQ(p.max_aspect, 0.0);
  EXPECT_DOUBLE_EQ(p.frameless_max_step, 0.0);
  frame f;
  f.door(250, 350, 60, 420);
  auto bad = dg::line_door_params{};
  bad.min_aspect = 5;  // above max_aspect 4
  try {
    (void)f.detect(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_aspect"), std::string::npos);
  }
  bad = dg::line_door_params{};
  bad.glazing_min_cover = 1.5;
  EXPECT_THROW((void)f.detect(bad), dg::invalid_argument);
  bad = dg::line_door_params{};
  bad.casing_min_px = 0;
  EXPECT_THROW((void)f.detect(bad), dg::invalid_argument);
  bad = dg::line_door_params{};
  bad.aspect_hfov_deg = 180;
  EXPECT_THROW((void)f.detect(bad), dg::invalid_argument);
}

namespace {
// A door from x 250 to 350, y 60 to 420, with skirting, whose right edge is cut by a hinge: an
// upper piece down to y 230 and a lower piece from `lower_top` down.
frame door_with_hinge_gap(double lower_top) {
  frame f;
  f.add(seg(250, 60, 250, 420));
  f.add(seg(350, 60, 350, 230));
  f.add(seg(350, lower_top, 350, 420));
  f.add(seg(250, 60, 350, 60));
  f.add(seg(100, 420, 248, 420));
  f.add(seg(352, 420, 500, 420));
  return f;
}
}  // namespace

TEST(detect_line_door, chain_verticals_joins_a_door_edge_cut_by_a_hinge) {
  // The right edge comes in two pieces with a 20 px gap (a hinge): neither piece passes §3.4.1
  // alone (the upper ends above the middle row, the lower starts below it) and the merge gap
  // (12 px) does not bridge them; the chain does.
  frame f = door_with_hinge_gap(250);
  auto p = dg::line_door_params{};
  p.chain_verticals = false;
  EXPECT_TRUE(f.detect(p).doors.empty());
  p.chain_verticals = true;
  const auto r = f.detect(p);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].corners[1].x(), 350, 1e-6);
  EXPECT_NEAR(r.doors[0].corners[2].y(), 420, 1e-6);
  EXPECT_DOUBLE_EQ(r.doors[0].confidence, 1.0);
  EXPECT_TRUE(dg::line_door_params{}.chain_verticals);
  EXPECT_FALSE(dg::line_door_params::paper().chain_verticals);
}

TEST(detect_line_door, chain_gap_per_length_bridges_a_long_gap_between_long_pieces) {
  // The right edge in two long pieces with a 35 px gap (a hinge hiding more of it), over
  // chain_max_gap 0.05 * H = 24 px; with chain_gap_per_length 0.25 the limit is 0.25 * 155 px.
  frame f = door_with_hinge_gap(265);
  auto p = dg::line_door_params{};
  p.chain_gap_per_length = 0;
  EXPECT_TRUE(f.detect(p).doors.empty());
  p.chain_gap_per_length = 0.25;
  const auto r = f.detect(p);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].corners[1].x(), 350, 1e-6);
  EXPECT_NEAR(r.doors[0].corners[2].y(), 420, 1e-6);
  EXPECT_DOUBLE_EQ(dg::line_door_params::paper().chain_gap_per_length, 0.0);
  EXPECT_DOUBLE_EQ(dg::line_door_params{}.chain_gap_per_length, 0.25);
  p.chain_gap_per_length = -0.1;
  EXPECT_THROW((void)f.detect(p), dg::invalid_argument);
}

TEST(detect_line_door, border_evidence_needs_a_nearly_frontal_view) {
  // Doors whose verticals run into the bottom border (no skirting in view).
  auto p = dg::line_door_params{};
  {  // frontal, aspect 2.8: the border stands in for the skirting
    frame f;
    f.door(250, 400, 60, H - 1, false);
    const auto r = f.detect(p);
    ASSERT_EQ(r.doors.size(), 1u);
    EXPECT_DOUBLE_EQ(r.doors[0].extra, 1.0);
    auto q = p;
    q.bottom_evidence = false;
    EXPECT_TRUE(f.detect(q).doors.empty());
  }
  {  // head line 21.8 degrees off horizontal (a box seen at a steep angle): refused
    frame f;
    f.add(seg(250, 60, 250, H - 1));
    f.add(seg(400, 120, 400, H - 1));
    f.add(seg(250, 60, 400, 120));
    EXPECT_TRUE(f.detect(p).doors.empty());
    auto q = p;
    q.bottom_max_head_deg = 90;
    ASSERT_EQ(f.detect(q).doors.size(), 1u);
  }
  {  // aspect 3.5 (narrower than a door cut by the border looks): refused
    frame f;
    f.door(250, 370, 60, H - 1, false);
    EXPECT_TRUE(f.detect(p).doors.empty());
    auto q = p;
    q.bottom_max_aspect = 1e9;
    ASSERT_EQ(f.detect(q).doors.size(), 1u);
  }
  auto bad = p;
  bad.bottom_max_head_deg = 91;
  EXPECT_THROW((void)bad.validate(), std::invalid_argument);
  bad = p;
  bad.chain_max_gap = -0.1;
  EXPECT_THROW((void)bad.validate(), std::invalid_argument);
}

}  // namespace test_detect_line_door_detector

TEST(detect_line_door, shape_rules_first_keeps_the_door_a_rejected_sidelight_displaced) {
  // A sidelight 55 px wide (aspect 6.2) overlapping the door's right edge, with a perfect head
  // line where the door's stops 5 px short: it outscores the door (s_b 1 against 0.95; no
  // skirting, min_confidence 0), wins the overlap filter, and the aspect rule then drops it.
  frame f;
  f.add(seg(250, 60, 250, 420));
  f.add(seg(350, 60, 350, 420));
  f.add(seg(255, 60, 350, 60));
  f.add(seg(340, 80, 340, 420));
  f.add(seg(395, 80, 395, 420));
  f.add(seg(340, 80, 395, 80));
  auto p = dg::line_door_params{};
  p.min_confidence = 0;
  auto has_door = [](const dg::line_door_result<double>& r) {
    for (const auto& d : r.doors)
      if (std::abs(d.corners[0].x() - 250) < 1e-6 && std::abs(d.corners[1].x() - 350) < 1e-6)
        return true;
    return false;
  };
  const auto plain = f.detect(p);
  EXPECT_FALSE(has_door(plain));
  ASSERT_FALSE(plain.rejected_by.empty());
  EXPECT_EQ(plain.rejected_by.back(), dg::rejection::aspect);  // the winner, dropped last
  p.shape_rules_first = true;
  const auto first = f.detect(p);
  EXPECT_TRUE(has_door(first));
  EXPECT_EQ(first.rejected_by.front(), dg::rejection::aspect);  // judged before the overlap
  EXPECT_FALSE(dg::line_door_params::paper().shape_rules_first);
}
