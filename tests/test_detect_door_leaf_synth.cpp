// SPDX-License-Identifier: BSD-3-Clause
// Reduced Table II reproduction on the door_leaf_3d preset (door-leaf-detection-3d-sensor §IV):
// all twelve door types and the three negative scenes at 1.4 m head-on and at 0.9 m / +20 deg,
// first recording. The full table (six recordings, seven positions) is in bench/README.md
// (`doorgeom eval leaf`); this test keeps a floor under it.
#include <gtest/gtest.h>

#include <doorgeom/detect/door_leaf_detector.hpp>
#include <doorgeom/synth/synth.hpp>

namespace {
struct tally {
  int hits = 0, doors = 0, false_positives = 0, negatives = 0;
};
tally run(const doorgeom::door_leaf_params& params) {
  tally t;
  doorgeom::door_leaf_workspace ws;
  doorgeom::synth::render_options ro;
  ro.images = false;
  for (int type = 0; type < 15; ++type)
    for (int pos : {2, 4}) {  // 0.9 m at +20 deg, 1.4 m head-on
      const std::size_t c = static_cast<std::size_t>(type < 12 ? type * 7 + pos : 84 + (type - 12) * 7 + pos);
      const auto f = doorgeom::synth::render(doorgeom::synth::presets::door_leaf_3d(1, c), ro);
      const bool det = !doorgeom::detect_door_leaves(f.cloud.view(), params, ws).doors.empty();
      if (type < 12) {
        ++t.doors;
        t.hits += det;
      } else {
        ++t.negatives;
        t.false_positives += det;
      }
    }
  return t;
}
}  // namespace

TEST(detect_door_leaf_synth, reduced_table_two_improved_preset) {
  const tally t = run(doorgeom::door_leaf_params::improved());
  EXPECT_EQ(t.doors, 24);
  EXPECT_EQ(t.false_positives, 0) << "false positives on the negative scenes at confidence 0.8";
  // Measured 18 of 24 when this floor was set.
  EXPECT_GE(t.hits, 17) << t.hits << " of " << t.doors << " doors detected";
}

TEST(detect_door_leaf_synth, reduced_table_two_paper_preset) {
  const tally t = run(doorgeom::door_leaf_params::paper());
  EXPECT_EQ(t.false_positives, 0);
  // Measured 7 of 24 (Table I's 1 cm handle-height deviation rejects most handles).
  EXPECT_GE(t.hits, 6) << t.hits << " of " << t.doors << " doors detected";
}
