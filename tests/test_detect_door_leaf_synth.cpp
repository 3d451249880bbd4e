// SPDX-License-Identifier: BSD-3-Clause
// Reduced Table II reproduction on the door_leaf_3d preset (door-leaf-detection-3d-sensor §IV):
// all twelve door types and the three negative scenes at 1.4 m head-on and at 0.9 m / +20 deg,
// first recording. The full figures (six recordings, seven positions) are in docs/door_leaf.md
// (`doorgeom eval leaf`); this test keeps a floor under them.
#include <gtest/gtest.h>

#include <doorgeom/detect/door_leaf_detector.hpp>
#include <doorgeom/synth.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_synth {

namespace {
struct tally {
  int hits = 0, doors = 0, false_positives = 0, negatives = 0;
};
}  // namespace

// Each shot is rendered once and run through both presets.
TEST(detect_door_leaf_synth, reduced_table_two_floors) {
  tally t[2];
  const doorgeom::door_leaf_params params[2] = {doorgeom::door_leaf_params{},
                                                doorgeom::door_leaf_params::paper()};
  doorgeom::door_leaf_workspace ws;
  doorgeom::door_leaf_result res;
  doorgeom::synth::render_options ro;
  ro.images = false;
  for (int type = 0; type < 15; ++type)
    for (int pos : {2, 4}) {  // 0.9 m at +20 deg, 1.4 m head-on
      const std::size_t c =
          static_cast<std::size_t>(type < 12 ? type * 7 + pos : 84 + (type - 12) * 7 + pos);
      const auto f = doorgeom::synth::render(doorgeom::synth::presets::door_leaf_3d(1, c), ro);
      for (int k = 0; k < 2; ++k) {
        doorgeom::detect_door_leaves(f.cloud.view(), params[k], ws, res);
        const bool det = !res.doors.empty();
        if (type < 12) {
          ++t[k].doors;
          t[k].hits += det;
        } else {
          ++t[k].negatives;
          t[k].false_positives += det;
        }
      }
    }
  EXPECT_EQ(t[0].doors, 24);
  EXPECT_EQ(t[0].negatives, 6);
  // Improved preset: measured 22 of 24 when this floor was set (21 before the coplanar-strip
  // merge found the glass-split type 8 at 0.9 m, 18 before the frame-step edges, DIN widths and
  // joined-handle split; the two misses are type 4, Fig. 9a); no false positive at 0.8.
  EXPECT_EQ(t[0].false_positives, 0);
  EXPECT_GE(t[0].hits, 22) << t[0].hits << " of " << t[0].doors << " doors detected (improved)";
  // Paper preset: measured 7 of 24 (Table I's 1 cm handle-height deviation rejects most handles).
  EXPECT_EQ(t[1].false_positives, 0);
  EXPECT_GE(t[1].hits, 6) << t[1].hits << " of " << t[1].doors << " doors detected (paper)";
}

// Table I's cloud-height ideal only when the view cuts the leaf: the stack of cardboard boxes of
// door_leaf_3d (a negative, §IV-B) at 2.2 m head-on has its top in view (1.33 m tall, 1.7 m from
// the sensor, where the view reaches 1.5 m), so its dheight is rated against the door heights
// alone (it rated 1.00 when its own visible height was always an ideal).
TEST(detect_door_leaf_synth, a_stack_wholly_in_view_is_rated_against_door_heights) {
  doorgeom::synth::render_options ro;
  ro.images = false;
  const auto f = doorgeom::synth::render(doorgeom::synth::presets::door_leaf_3d(1, 97), ro);
  ASSERT_EQ(doorgeom::synth::presets::decode_door_leaf_3d(97).negative_scene, 1);
  for (const auto& params : {doorgeom::door_leaf_params{}, doorgeom::door_leaf_params::paper()}) {
    const auto r = doorgeom::detect_door_leaves(f.cloud.view(), params);
    EXPECT_TRUE(r.doors.empty());
    int stacks = 0;
    for (const auto& d : r.candidates) {
      if (d.height < 1.0 || d.height > 1.6) continue;  // the stack's face
      ++stacks;
      EXPECT_FALSE(d.height_cut);
      EXPECT_LT(d.ratings[1], 1e-3) << "height " << d.height;
    }
    EXPECT_GE(stacks, 1);
  }
}

}  // namespace test_detect_door_leaf_synth
