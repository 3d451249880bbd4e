// SPDX-License-Identifier: BSD-3-Clause
// The scene generator gives the same scene, and the same rendered frame, whichever compiler built
// it. C++ leaves the order of a call's argument evaluations to the compiler: a call taking two
// random draws as arguments makes a scene that GCC and Clang build differently (they evaluate
// arguments in opposite orders). The fingerprints below were taken with GCC; CI runs this file
// under GCC and under Clang. A deliberate change of a preset changes its fingerprint: update the
// table in the same commit and say why in its message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include <doorgeom/synth.hpp>

#include "fnv1a.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_synth_determinism {

namespace ds = doorgeom::synth;

namespace {

/// FNV-1a over values rounded to a micro-unit (metres, radians, reflectance), so that a last-bit
/// difference in a sine does not change the fingerprint, while a different random draw does.
struct fingerprint {
  doorgeom::test::fnv1a hash;
  void add(std::int64_t v) {  // little-endian bytes on every platform
    unsigned char b[8];
    for (int i = 0; i < 8; ++i)
      b[i] = static_cast<unsigned char>(static_cast<std::uint64_t>(v) >> (8 * i));
    hash.add_bytes(b, sizeof b);
  }
  void add(double v) {
    add(std::isfinite(v) ? static_cast<std::int64_t>(std::llround(v * 1e6)) : -1);
  }
  template <class Derived>
  void add_matrix(const Eigen::MatrixBase<Derived>& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) add(static_cast<double>(m.derived().data()[i]));
  }
};

void add_shot(fingerprint& f, const ds::shot& s) {
  for (const auto& b : s.world.boxes) {
    f.add_matrix(b.T_world_box.matrix());
    f.add_matrix(b.half);
    f.add(static_cast<std::int64_t>(b.material));
  }
  for (const auto& m : s.world.materials) {
    f.add(m.albedo.r);
    f.add(m.albedo.g);
    f.add(m.albedo.b);
    f.add(m.texture);
  }
  for (const auto& l : s.world.lights) {
    f.add_matrix(l.position);
    f.add(l.intensity);
    f.add(l.falloff);
  }
  f.add_matrix(s.T_world_camera.matrix());
  f.add(static_cast<std::int64_t>(s.noise_seed));
}

/// Frames (or whole sequences) a preset is fingerprinted over: enough to reach every branch of
/// the single-frame presets' index decoding (door_leaf_3d's negatives start at type 12).
std::size_t frames_of(const ds::presets::preset_entry& e) {
  return e.frames_per_sequence == 1 ? 120 : 2 * e.frames_per_sequence;
}

struct expected_print {
  const char* preset;
  std::uint64_t scenes;  ///< fingerprint of frames_of() scenes, seed 1
  std::uint64_t frame;   ///< fingerprint of frame 0 rendered at a quarter of its size, seed 1
};

}  // namespace

TEST(synth_determinism, every_preset_builds_the_same_scenes_and_frames) {
  // A rendered pixel goes through thousands of floating-point operations, so a rounded 8-bit
  // value may differ now and then where the compiler fuses multiply-adds: frames are compared on
  // the platform the figures below were taken on only. The scenes, a few operations per value
  // and rounded to a micro-unit, are compared everywhere.
  // Printed by this test on a mismatch (the "actual" line), taken with GCC 12 on x86-64.
  const expected_print expected[] = {
      {"corridor_lines", 0x920443b4fee4fb07ull, 0x063b5ea236b6998eull},
      {"open_doors_rgbd", 0x13f6a9f8c60c3fa3ull, 0xaa760d831f7e3892ull},
      {"door_leaf_3d", 0x4f1bf0d369f2aa1eull, 0xb97abefe3f67e4beull},
      {"hallway_sweep", 0xb5e43d5f1f8958a0ull, 0x496c855513b26cdbull},
      {"demonstration", 0x82c2c30b315d260eull, 0x5a11d4ee949f66acull},
      {"approach", 0xcc89bef10237362full, 0x3af5454a2a41d903ull},
      {"corridor_door_views", 0xe8af5b03ba0ca34full, 0x7a344409912b6723ull},
      {"corridor_frameless", 0x9706cf5880b6d4cbull, 0xfa55b48efb7ee3a0ull},
      {"hallway_cases", 0x9923d73b91cd8640ull, 0x496c855513b26cdbull},
      {"demonstration_people", 0x493b50513d53e337ull, 0x00a3e00399d348ccull},
  };
  ASSERT_EQ(std::size(expected), ds::presets::registry().size());
  for (const auto& want : expected) {
    const auto* e = ds::presets::find(want.preset);
    ASSERT_NE(e, nullptr) << want.preset;
    fingerprint scenes;
    for (std::size_t i = 0; i < frames_of(*e); ++i) add_shot(scenes, e->make(1, i));
    fingerprint frame;
    const ds::frame f = ds::render(ds::scaled(e->make(1, 0), 0.25));
    for (const auto& p : f.rgb.pixels()) {
      frame.add(static_cast<std::int64_t>(p.r));
      frame.add(static_cast<std::int64_t>(p.g));
      frame.add(static_cast<std::int64_t>(p.b));
    }
    for (float z : f.depth.pixels()) frame.add(static_cast<double>(z) * 1e-2);  // 0.1 mm steps
    EXPECT_EQ(scenes.hash.h, want.scenes) << want.preset << ": the scenes differ";
    if (doorgeom::test::pinned_float_platform) {
      EXPECT_EQ(frame.hash.h, want.frame) << want.preset << ": the rendered frame differs";
    }
    std::printf("actual: {\"%s\", 0x%016llxull, 0x%016llxull},\n", want.preset,
                static_cast<unsigned long long>(scenes.hash.h),
                static_cast<unsigned long long>(frame.hash.h));
  }
}

}  // namespace test_synth_determinism
