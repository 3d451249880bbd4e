// SPDX-License-Identifier: BSD-3-Clause
// Quality floor of the line-door detector on synthetic corridors with exact ground truth
// (corridor_door_views, held-out seed 1; scoring rules in synth/score_doors.hpp). The full-set
// figures (300 frames) are in the README; this reduced set guards against regressions with floors
// a little under what it measures. Both the paper's preset and doorgeom's improved defaults run.
#include <gtest/gtest.h>

#include <doorgeom/detect/line_door_detector.hpp>
#include <doorgeom/synth/corridor_views.hpp>
#include <doorgeom/synth/score_doors.hpp>

namespace dg = doorgeom;

namespace {
dg::synth::door_score run(const dg::line_door_params& p, std::size_t frames) {
  dg::synth::door_score total;
  dg::line_door_detector_workspace ws;
  dg::line_door_result<float> r;
  dg::synth::render_options opt;
  opt.depth = false;
  opt.labels = false;
  opt.segments = false;
  for (std::size_t i = 0; i < frames; ++i) {
    const auto f = dg::synth::render(dg::synth::presets::corridor_door_views(1, i), opt);
    dg::detect_line_doors(dg::image_view<const std::uint8_t>(f.gray.view()), p, {}, ws, r);
    std::vector<dg::quad<float>> q;
    for (const auto& d : r.doors) q.push_back(d.corners);
    total += dg::synth::score_doors(q, f.truth, f.gray.width(), f.gray.height());
  }
  return total;
}
constexpr std::size_t kFrames = 40;
}  // namespace

TEST(detect_line_door_quality, improved_defaults_keep_precision_and_recall) {
  const auto s = run(dg::line_door_params::improved(), kFrames);
  const auto prf = s.counts.scores();
  RecordProperty("precision", std::to_string(prf.precision));
  RecordProperty("recall", std::to_string(prf.recall));
  std::printf("improved: P %.3f R %.3f (TP %zu FP %zu FN %zu, distractor FP %zu)\n", prf.precision,
              prf.recall, s.counts.true_positives, s.counts.false_positives,
              s.counts.false_negatives, s.distractor_fp);
  EXPECT_GE(prf.precision, 0.90);
  EXPECT_GE(prf.recall, 0.75);
  EXPECT_LE(double(s.distractor_fp), 0.05 * double(s.detections));
}

TEST(detect_line_door_quality, paper_preset_finds_the_doors_but_keeps_look_alikes) {
  const auto s = run(dg::line_door_params::paper(), kFrames);
  const auto prf = s.counts.scores();
  std::printf("paper: P %.3f R %.3f (TP %zu FP %zu FN %zu, distractor FP %zu)\n", prf.precision,
              prf.recall, s.counts.true_positives, s.counts.false_positives,
              s.counts.false_negatives, s.distractor_fp);
  EXPECT_GE(prf.recall, 0.85);
  EXPECT_GE(prf.precision, 0.45);
}
