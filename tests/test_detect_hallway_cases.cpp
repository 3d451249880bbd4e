// SPDX-License-Identifier: BSD-3-Clause
// The hallway_cases evaluation set (synth/presets.hpp hallway_sweep_options): the default options
// are hallway_sweep itself, and the 24 sweeps of a cycle hold every combination once.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include <doorgeom/synth/presets.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_hallway_cases {

namespace {
namespace ds = doorgeom::synth;

TEST(DetectHallwayCases, DefaultOptionsAreHallwaySweep) {
  for (std::size_t index : {0u, 5u, 17u}) {
    const ds::shot a = ds::presets::hallway_sweep(3, index);
    const ds::shot b = ds::presets::hallway_sweep(3, index, ds::presets::hallway_sweep_options{});
    EXPECT_EQ(a.world.materials.size(), b.world.materials.size());
    EXPECT_TRUE(a.T_world_camera.isApprox(b.T_world_camera, 0.0));
    EXPECT_EQ(a.effects.exposure, b.effects.exposure);
    EXPECT_EQ(a.noise_seed, b.noise_seed);
  }
}

TEST(DetectHallwayCases, CycleCoversEveryCombinationOnce) {
  std::set<std::tuple<int, bool, bool, bool>> seen;
  for (std::size_t s = 0; s < 24; ++s) {
    const ds::presets::hallway_sweep_options o = ds::presets::hallway_cases_options(s);
    seen.insert({static_cast<int>(o.wall_case), o.markers, o.exposure_per_frame, o.reverse});
  }
  EXPECT_EQ(seen.size(), 24u);
}

TEST(DetectHallwayCases, VariantsChangeWhatTheyName) {
  ds::presets::hallway_sweep_options o;
  o.reverse = true;
  const ds::shot first = ds::presets::hallway_sweep(1, 0),
                 rev = ds::presets::hallway_sweep(1, 0, o);
  const ds::shot last = ds::presets::hallway_sweep(1, ds::presets::hallway_sweep_frames - 1);
  EXPECT_TRUE(rev.T_world_camera.isApprox(last.T_world_camera, 1e-12));  // travels the other way
  EXPECT_FALSE(first.T_world_camera.isApprox(rev.T_world_camera, 1e-6));
  ds::presets::hallway_sweep_options e;
  e.exposure_per_frame = true;
  EXPECT_NE(ds::presets::hallway_sweep(1, 0, e).effects.exposure,
            ds::presets::hallway_sweep(1, 1, e).effects.exposure);
  EXPECT_EQ(ds::presets::hallway_sweep(1, 0).effects.exposure,
            ds::presets::hallway_sweep(1, 1).effects.exposure);
  EXPECT_EQ(ds::presets::hallway_cases(1, 0).preset, "hallway_cases");
}

}  // namespace

}  // namespace test_detect_hallway_cases
