// SPDX-License-Identifier: BSD-3-Clause
// Quality floors of the line-door detector on synthetic corridors with exact ground truth (scoring
// rules in synth/score_doors.hpp), on held-out seed 1 (doorgeom's improved defaults were chosen on
// seed 7). Two sets: corridor_door_views (the camera aimed at a closed door; 40 frames, 22
// in-scope doors) and the corridor_lines itself (120 frames, 15 in-scope doors: most of
// its doors are open, cut by the border or narrower than 0.05 W). The full-set figures (300 frames
// each) are in the README (`doorgeom eval lines`); these reduced sets guard against regressions
// with floors a little under what they measure. Both the paper's preset and doorgeom's improved
// defaults run; each frame is rendered once.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include <doorgeom/detect/line_door_detector.hpp>
#include <doorgeom/synth/corridor_views.hpp>
#include <doorgeom/synth/score_doors.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_quality {

namespace dg = doorgeom;

namespace {
struct cached_frame {
  dg::image<std::uint8_t> gray;
  dg::synth::frame_truth truth;
};

const std::vector<cached_frame>& frames(const std::string& preset, std::size_t n) {
  static std::map<std::string, std::vector<cached_frame>> cache;
  auto& v = cache[preset];
  if (v.size() == n) return v;
  v.clear();
  dg::synth::render_options opt;
  opt.depth = false;
  opt.labels = false;
  opt.segments = false;
  for (std::size_t i = 0; i < n; ++i) {
    const auto sh = preset == "corridor_lines" ? dg::synth::presets::corridor_lines(1, i)
                                               : dg::synth::presets::corridor_door_views(1, i);
    auto f = dg::synth::render(sh, opt);
    v.push_back({std::move(f.gray), std::move(f.truth)});
  }
  return v;
}

dg::synth::door_score run(const std::string& preset, std::size_t n, const dg::line_door_params& p,
                          const char* name) {
  dg::synth::door_score total;
  dg::line_door_detector_workspace ws;
  dg::line_door_result<float> r;
  for (const auto& f : frames(preset, n)) {
    // The paper's preset runs with the paper's front end (the published LSD).
    const auto fp = std::string(name) == "paper" ? dg::line_door_frontend_params::paper()
                                                 : dg::line_door_frontend_params{};
    dg::detect_line_doors(dg::image_view<const std::uint8_t>(f.gray.view()), p, fp, ws, r);
    std::vector<dg::quad<float>> q;
    for (const auto& d : r.doors) q.push_back(d.corners);
    total += dg::synth::score_doors(q, f.truth, f.gray.width(), f.gray.height());
  }
  const auto prf = total.counts.scores();
  std::printf("%s %s: P %.3f R %.3f (TP %zu FP %zu FN %zu, distractor FP %zu of %zu detections)\n",
              preset.c_str(), name, prf.precision, prf.recall, total.counts.true_positives,
              total.counts.false_positives, total.counts.false_negatives, total.distractor_fp,
              total.detections);
  return total;
}
constexpr std::size_t kViews = 40, kCorridor = 120;
}  // namespace

TEST(detect_line_door_quality, improved_defaults_keep_precision_and_recall) {
  const auto s = run("corridor_door_views", kViews, dg::line_door_params{}, "improved");
  const auto prf = s.counts.scores();
  RecordProperty("precision", std::to_string(prf.precision));
  RecordProperty("recall", std::to_string(prf.recall));
  EXPECT_EQ(s.counts.true_positives + s.counts.false_negatives, 22u);  // the truth did not change
  EXPECT_GE(prf.precision, 0.93);  // measured 1.000 (19 of 19; 0.950 with the border evidence
                                   // before the shape and frame rules)
  EXPECT_GE(prf.recall, 0.77);     // measured 0.864 (19 of 22)
  EXPECT_LE(double(s.distractor_fp), 0.035 * double(s.detections));  // measured 0 of 33
}

TEST(detect_line_door_quality, paper_preset_finds_the_doors_but_keeps_look_alikes) {
  const auto s = run("corridor_door_views", kViews, dg::line_door_params::paper(), "paper");
  const auto prf = s.counts.scores();
  EXPECT_GE(prf.recall, 0.80);     // measured 0.864
  EXPECT_GE(prf.precision, 0.40);  // measured 0.475
  EXPECT_LE(prf.precision, 0.70);  // the look-alikes are the paper model's known weakness
}

TEST(detect_line_door_quality, corridor_lines_improved_beats_paper_precision) {
  const auto imp = run("corridor_lines", kCorridor, dg::line_door_params{}, "improved");
  const auto pap = run("corridor_lines", kCorridor, dg::line_door_params::paper(), "paper");
  EXPECT_EQ(imp.counts.true_positives + imp.counts.false_negatives, 15u);
  const auto a = imp.counts.scores(), b = pap.counts.scores();
  EXPECT_GE(a.recall, 0.8);      // measured 0.933 (14 of 15; 0.733 before the second LSD pass)
  EXPECT_GE(a.precision, 0.90);  // measured 1.000 (14 of 14)
  EXPECT_GE(b.recall, 0.73);     // measured 0.800 (12 of 15)
  EXPECT_LE(double(imp.distractor_fp), 0.05 * double(imp.detections));  // measured 0 of 35
  EXPECT_GT(a.precision, b.precision + 0.5);  // measured 1.000 against 0.235
}

TEST(detect_line_door_quality, floor_standing_fire_cabinets_are_not_taken_for_doors) {
  // The corridor_lines frames of seed 1 in which the improved preset without its frameless-glazed
  // rule takes a fire cabinet for a door (8 of the 12 such frames in 1 000; frames 288, 462 and
  // 770 also hold an in-scope door it finds). The rule must drop the cabinets and keep the doors.
  dg::synth::render_options opt;
  opt.depth = false;
  opt.labels = false;
  opt.segments = false;
  auto without = dg::line_door_params{};
  without.frameless_max_step = 0;
  dg::synth::door_score on, off;
  dg::line_door_detector_workspace ws;
  dg::line_door_result<float> r;
  for (const std::size_t i : {263u, 288u, 352u, 462u, 586u, 596u, 634u, 770u}) {
    const auto f = dg::synth::render(dg::synth::presets::corridor_lines(1, i), opt);
    const dg::image_view<const std::uint8_t> g(f.gray.view());
    for (auto* s : {&on, &off}) {
      dg::detect_line_doors(g, s == &on ? dg::line_door_params{} : without, {}, ws, r);
      std::vector<dg::quad<float>> q;
      for (const auto& d : r.doors) q.push_back(d.corners);
      *s += dg::synth::score_doors(q, f.truth, f.gray.width(), f.gray.height());
    }
  }
  std::printf(
      "fire-cabinet frames: distractor FP %zu without the rule, %zu with it; TP %zu / %zu\n",
      off.distractor_fp, on.distractor_fp, off.counts.true_positives, on.counts.true_positives);
  EXPECT_GE(off.distractor_fp, 7u);  // measured 8
  // measured 1 with the front end the rule was chosen on (LSD scale 0.8, Canny 50 / 150; frame
  // 288: LSD misses one side of its window), 2 with the improved front end (scale 1, 25 / 75),
  // whose whole-set distractor count on these 1 000 frames is the same (4)
  EXPECT_LE(on.distractor_fp, 2u);
  EXPECT_EQ(on.counts.true_positives, off.counts.true_positives);  // measured 3 and 3
}

}  // namespace test_detect_line_door_quality
