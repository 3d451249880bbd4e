// SPDX-License-Identifier: BSD-3-Clause
// The line-door detector on frameless doors: synth/corridor_frameless.hpp (corridor_door_views
// with half the doors frameless, half of those glazed), held-out seed 1. The full-set figures
// (300 frames) are in docs/line_door.md, "Frameless doors" (`doorgeom eval lines DIR --by-kind`);
// these reduced sets guard against regressions with floors a little under what they measure:
// the first 40 frames per door kind, and 11 frames in which the frameless-glazed rule of the
// improved preset drops a frameless glazed door (6) or a fire cabinet (5).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>
#include <vector>

#include <doorgeom/detect/line_door_detector.hpp>
#include <doorgeom/synth/corridor_frameless.hpp>
#include <doorgeom/synth/score_doors.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_frameless {

namespace dg = doorgeom;

namespace {

struct cached_frame {
  dg::image<std::uint8_t> gray;
  dg::synth::frame_truth truth;
};

const cached_frame& frame(std::size_t index) {
  static std::map<std::size_t, cached_frame> cache;
  auto it = cache.find(index);
  if (it != cache.end()) return it->second;
  dg::synth::render_options opt;
  opt.depth = false;
  opt.labels = false;
  opt.segments = false;
  auto f = dg::synth::render(dg::synth::presets::corridor_frameless(1, index), opt);
  return cache[index] = cached_frame{std::move(f.gray), std::move(f.truth)};
}

/// Door kinds as `doorgeom eval lines --by-kind` counts them.
enum kind { framed = 0, framed_glazed = 1, frameless = 2, frameless_glazed = 3 };
int kind_of(const dg::synth::door_truth& d) {
  return (d.has_frame ? 0 : 2) + (d.glass ? 1 : 0);
}

struct tally {
  dg::synth::door_score all;
  std::array<std::size_t, 4> in_scope{}, tp{};
};

tally run(const std::vector<std::size_t>& indices, const dg::line_door_params& p) {
  tally t;
  dg::line_door_detector_workspace ws;
  dg::line_door_result<float> r;
  for (const std::size_t i : indices) {
    const cached_frame& f = frame(i);
    const int W = f.gray.width(), H = f.gray.height();
    dg::detect_line_doors(dg::image_view<const std::uint8_t>(f.gray.view()), p, {}, ws, r);
    std::vector<dg::quad<float>> q;
    for (const auto& d : r.doors) q.push_back(d.corners);
    t.all += dg::synth::score_doors(q, f.truth, W, H);
    for (int k = 0; k < 4; ++k) {
      dg::synth::frame_truth only = f.truth;
      only.doors.clear();
      for (const auto& d : f.truth.doors)
        if (kind_of(d) == k) {
          only.doors.push_back(d);
          t.in_scope[k] += dg::synth::in_scope(d, W, H);
        }
      t.tp[k] += dg::synth::score_doors(q, only, W, H).counts.true_positives;
    }
  }
  return t;
}

void print(const char* what, const tally& t) {
  const auto prf = t.all.counts.scores();
  std::printf(
      "%s: P %.3f R %.3f, distractor FP %zu; TP / in-scope: framed %zu / %zu, framed glazed "
      "%zu / %zu, frameless %zu / %zu, frameless glazed %zu / %zu\n",
      what, prf.precision, prf.recall, t.all.distractor_fp, t.tp[framed], t.in_scope[framed],
      t.tp[framed_glazed], t.in_scope[framed_glazed], t.tp[frameless], t.in_scope[frameless],
      t.tp[frameless_glazed], t.in_scope[frameless_glazed]);
}

dg::line_door_params without_rule() {
  auto p = dg::line_door_params{};
  p.frameless_max_step = 0;
  return p;
}

}  // namespace

TEST(detect_line_door_frameless, improved_preset_finds_frameless_doors) {
  std::vector<std::size_t> first;
  for (std::size_t i = 0; i < 40; ++i) first.push_back(i);
  const tally t = run(first, dg::line_door_params{});
  print("corridor_frameless seed 1, frames 0-39, improved", t);
  // the truth did not change: 13 framed, 11 frameless doors in scope
  EXPECT_EQ(t.in_scope[framed] + t.in_scope[framed_glazed], 13u);
  EXPECT_EQ(t.in_scope[frameless] + t.in_scope[frameless_glazed], 11u);
  const auto prf = t.all.counts.scores();
  EXPECT_GE(prf.precision, 0.93);                           // measured 1.000 (19 of 19)
  EXPECT_GE(t.tp[framed] + t.tp[framed_glazed], 12u);       // measured 13 of 13
  EXPECT_GE(t.tp[frameless] + t.tp[frameless_glazed], 5u);  // measured 6 of 11
  EXPECT_LE(t.all.distractor_fp, 1u);                       // measured 0
}

TEST(detect_line_door_frameless, frameless_glazed_rule_cost_and_glazing_cap) {
  // Frames 49, 62 (vision panel), 70, 119, 222, 240 (fully glazed leaf): a flush frameless
  // glazed door that the improved preset finds without its frameless-glazed rule and loses with
  // it; frames 35, 80, 106, 116, 175: a fire cabinet the rule removes.
  const std::vector<std::size_t> set = {49, 62, 70, 119, 222, 240, 35, 80, 106, 116, 175};
  auto cap = dg::line_door_params{};
  cap.glazing_max_cover = 0.7;
  const tally off = run(set, without_rule());
  const tally on = run(set, dg::line_door_params{});
  const tally capped = run(set, cap);
  print("rule-cost frames, improved without the rule", off);
  print("rule-cost frames, improved", on);
  print("rule-cost frames, improved + glazing_max_cover 0.7", capped);
  // Without the rule every one of the six doors is found and the cabinets are taken for doors.
  EXPECT_GE(off.tp[frameless_glazed], 6u);  // measured 6
  EXPECT_GE(off.all.distractor_fp, 4u);     // measured 5
  // The rule removes the cabinets, and costs these frameless glazed doors (measured: all six,
  // on.tp[frameless_glazed] == 0; a better discriminator may keep some) but no door of another
  // kind.
  EXPECT_LE(on.all.distractor_fp, 1u);  // measured 0
  for (const int k : {framed, framed_glazed, frameless})
    EXPECT_EQ(on.tp[k], off.tp[k]) << "kind " << k;
  // glazing_max_cover 0.7 keeps the four fully glazed leaves (their windows cover 0.83-0.98 of
  // LV / RV, the cabinets' 0.51-0.62) and still removes every cabinet.
  EXPECT_GE(capped.tp[frameless_glazed], on.tp[frameless_glazed] + 4);  // measured +4
  EXPECT_LE(capped.all.distractor_fp, 1u);                              // measured 0
}

TEST(detect_line_door_frameless, glazing_max_cover_default_is_off_and_validated) {
  EXPECT_EQ(dg::line_door_params{}.glazing_max_cover, 1.0);
  EXPECT_EQ(dg::line_door_params::paper().glazing_max_cover, 1.0);
  auto p = dg::line_door_params{};
  p.glazing_max_cover = 0.4;  // below glazing_min_cover 0.5
  EXPECT_THROW((void)p.validate(), dg::invalid_argument);
  p.glazing_max_cover = 1.2;
  EXPECT_THROW((void)p.validate(), dg::invalid_argument);
  p.glazing_max_cover = 0.7;
  EXPECT_NO_THROW((void)p.validate());
}

}  // namespace test_detect_line_door_frameless
