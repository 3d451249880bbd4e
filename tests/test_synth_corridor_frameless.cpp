// SPDX-License-Identifier: BSD-3-Clause
// corridor_frameless (synth/corridor_frameless.hpp): corridor_lines' corridors with a share of the
// doors frameless and some of those glazed, camera of corridor_door_views.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <set>
#include <vector>

#include <doorgeom/synth/corridor_frameless.hpp>
#include <doorgeom/synth/corridor_views.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_synth_corridor_frameless {

namespace ds = doorgeom::synth;

namespace {

std::size_t boxes_of(const ds::scene& s, int instance, ds::surface_class cls) {
  std::size_t n = 0;
  for (const ds::box& b : s.boxes) n += b.instance == instance && b.cls == cls ? 1u : 0u;
  return n;
}

std::size_t edges_of(const ds::scene& s, int instance, ds::edge_kind kind) {
  std::size_t n = 0;
  for (const ds::feature_edge& e : s.edges) n += e.instance == instance && e.kind == kind ? 1u : 0u;
  return n;
}

ds::render_options images_and_labels() {
  ds::render_options opt;
  opt.depth = false;
  return opt;
}

}  // namespace

TEST(synth_corridor_frameless, frameless_doors_have_no_frame_boxes_and_glazed_ones_glass) {
  std::size_t doors = 0, frameless = 0, glazed = 0, flush = 0;
  std::set<std::array<double, 4>> panels;
  for (std::size_t i = 0; i < 20; ++i) {
    const ds::shot sh = ds::presets::corridor_frameless(1, i);
    EXPECT_EQ(sh.preset, "corridor_frameless");
    for (const ds::door_model& d : sh.world.doors) {
      ++doors;
      const std::size_t frame_boxes = boxes_of(sh.world, d.instance, ds::surface_class::door_frame);
      const std::size_t glass_boxes = boxes_of(sh.world, d.instance, ds::surface_class::glass);
      EXPECT_EQ(glass_boxes, d.spec.glass ? 1u : 0u) << "frame " << i << " door " << d.instance;
      if (d.spec.has_frame) {
        // 3 linings + 2 x 3 casing pieces, and the casing's outline
        EXPECT_EQ(frame_boxes, 9u) << "frame " << i << " door " << d.instance;
        EXPECT_GT(edges_of(sh.world, d.instance, ds::edge_kind::door_frame_outer), 0u);
        continue;
      }
      ++frameless;
      EXPECT_EQ(frame_boxes, 0u) << "frame " << i << " door " << d.instance;
      EXPECT_EQ(edges_of(sh.world, d.instance, ds::edge_kind::door_frame_outer), 0u);
      EXPECT_EQ(edges_of(sh.world, d.instance, ds::edge_kind::door_frame_inner), 6u);  // reveals
      for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(d.frame_outline[k], d.doorway[k]);
      EXPECT_GE(d.spec.recess, 0.0);
      EXPECT_LE(d.spec.recess, 0.05);
      flush += d.spec.recess == 0.0 ? 1u : 0u;
      if (d.spec.glass) {
        ++glazed;
        panels.insert(d.spec.glass_rect);
      }
    }
  }
  std::printf(
      "corridor_frameless seed 1, 20 scenes: %zu doors, %zu frameless, %zu of them glazed, "
      "%zu flush, %zu panel shapes\n",
      doors, frameless, glazed, flush, panels.size());
  ASSERT_GT(doors, 100u);
  EXPECT_GT(frameless, doors * 35 / 100);  // share 0.5
  EXPECT_LT(frameless, doors * 65 / 100);
  EXPECT_GT(glazed, frameless * 30 / 100);  // glazed 0.5
  EXPECT_LT(glazed, frameless * 70 / 100);
  EXPECT_GT(flush, frameless * 30 / 100);  // flush 0.5
  EXPECT_GE(panels.size(), 4u);  // all four panel types, the strip on both latch sides (5 shapes)
}

TEST(synth_corridor_frameless, same_corridor_as_corridor_lines) {
  for (std::size_t i = 0; i < 6; ++i) {
    const ds::shot a = ds::presets::corridor_lines(3, i);
    const ds::shot b = ds::presets::corridor_frameless(3, i);
    ASSERT_EQ(a.world.doors.size(), b.world.doors.size()) << i;
    ASSERT_EQ(a.world.distractors.size(), b.world.distractors.size()) << i;
    for (std::size_t k = 0; k < a.world.doors.size(); ++k) {
      const ds::door_spec &da = a.world.doors[k].spec, &db = b.world.doors[k].spec;
      EXPECT_EQ(a.world.doors[k].centre_u, b.world.doors[k].centre_u);
      EXPECT_EQ(da.leaf_width, db.leaf_width);
      EXPECT_EQ(da.leaf_height, db.leaf_height);
      EXPECT_EQ(da.angle, db.angle);
      EXPECT_EQ(da.hinge, db.hinge);
      EXPECT_EQ(da.leaf_material.albedo.r, db.leaf_material.albedo.r);
      if (db.has_frame) {  // a framed door is corridor_lines' own
        EXPECT_EQ(da.glass, db.glass);
        EXPECT_EQ(da.recess, db.recess);
      }
    }
    for (std::size_t k = 0; k < a.world.distractors.size(); ++k) {
      EXPECT_EQ(a.world.distractors[k].kind, b.world.distractors[k].kind);
      EXPECT_EQ(a.world.distractors[k].outline[0], b.world.distractors[k].outline[0]);
    }
    EXPECT_EQ(a.noise_seed, b.noise_seed);
  }
}

TEST(synth_corridor_frameless, share_zero_is_corridor_door_views) {
  for (std::size_t i = 0; i < 3; ++i) {
    const ds::shot a = ds::presets::corridor_door_views(1, i);
    const ds::shot b = ds::presets::corridor_frameless(1, i, ds::frameless_options{});
    EXPECT_TRUE(a.T_world_camera.isApprox(b.T_world_camera, 0.0)) << i;
    EXPECT_EQ(a.world.boxes.size(), b.world.boxes.size());
    const ds::frame fa = ds::render(ds::scaled(a, 0.25), images_and_labels());
    const ds::frame fb = ds::render(ds::scaled(b, 0.25), images_and_labels());
    EXPECT_EQ(fa.gray.pixels(), fb.gray.pixels()) << i;
  }
}

TEST(synth_corridor_frameless, renderer_draws_no_casing_for_frameless_doors) {
  // Frames of seed 1 in which doors of both kinds are in view: no pixel of a frameless door is
  // labelled door_frame, no ground-truth segment is a frame outline of it, its outline is its
  // doorway; framed doors in view do show their casings; glazed leaves show glass.
  std::size_t framed_seen = 0, frameless_seen = 0, glazed_seen = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const ds::frame f =
        ds::render(ds::scaled(ds::presets::corridor_frameless(1, i), 0.5), images_and_labels());
    for (const ds::door_truth& d : f.truth.doors) {
      if (d.leaf_pixels < 200) continue;
      std::size_t glass_px = 0, frame_px = 0;
      for (int v = 0; v < f.camera.height; ++v)
        for (int u = 0; u < f.camera.width; ++u) {
          if (f.instance(u, v) != d.instance) continue;
          const auto c = static_cast<ds::surface_class>(f.label(u, v));
          glass_px += c == ds::surface_class::glass ? 1u : 0u;
          frame_px += c == ds::surface_class::door_frame ? 1u : 0u;
        }
      EXPECT_EQ(frame_px, d.frame_pixels);
      if (d.has_frame) {
        ++framed_seen;
        EXPECT_GT(frame_px, 0u) << "frame " << i << " door " << d.instance;
      } else {
        ++frameless_seen;
        EXPECT_EQ(frame_px, 0u) << "frame " << i << " door " << d.instance;
        EXPECT_EQ(d.frame_px.size(), d.doorway_px.size());
        for (const ds::segment_truth& s : f.truth.segments)
          EXPECT_FALSE(s.instance == d.instance && s.kind == ds::edge_kind::door_frame_outer);
        if (d.glass && !d.open) {
          ++glazed_seen;
          EXPECT_GT(glass_px, 20u) << "frame " << i << " door " << d.instance;
        }
      }
    }
  }
  EXPECT_GE(framed_seen, 3u);
  EXPECT_GE(frameless_seen, 3u);
  EXPECT_GE(glazed_seen, 1u);
}

TEST(synth_corridor_frameless, same_seed_same_bytes_other_seed_other_bytes) {
  const ds::frame a = ds::render(ds::scaled(ds::presets::corridor_frameless(5, 2), 0.25));
  const ds::frame b = ds::render(ds::scaled(ds::presets::corridor_frameless(5, 2), 0.25));
  ASSERT_EQ(a.rgb.pixels().size(), b.rgb.pixels().size());
  EXPECT_EQ(0, std::memcmp(a.rgb.data(), b.rgb.data(), 3 * a.rgb.pixels().size()));
  EXPECT_EQ(a.gray.pixels(), b.gray.pixels());
  EXPECT_EQ(a.label.pixels(), b.label.pixels());
  EXPECT_EQ(a.instance.pixels(), b.instance.pixels());
  EXPECT_EQ(0, std::memcmp(a.depth.data(), b.depth.data(), 4 * a.depth.pixels().size()));
  const ds::frame c = ds::render(ds::scaled(ds::presets::corridor_frameless(6, 2), 0.25));
  EXPECT_NE(a.gray.pixels(), c.gray.pixels());
  // the variant changes the image of the same corridor
  const ds::frame d = ds::render(ds::scaled(ds::presets::corridor_door_views(5, 2), 0.25));
  EXPECT_NE(a.label.pixels(), d.label.pixels());
}

TEST(synth_corridor_frameless, options_all_frameless_and_invalid) {
  const ds::shot sh = ds::presets::corridor_frameless(2, 0, {1.0, 1.0, 1.0});
  ASSERT_FALSE(sh.world.doors.empty());
  for (const ds::door_model& d : sh.world.doors) {
    EXPECT_FALSE(d.spec.has_frame);
    EXPECT_TRUE(d.spec.glass);
    EXPECT_EQ(d.spec.recess, 0.0);
  }
  EXPECT_THROW((void)ds::presets::corridor_frameless(1, 0, {1.5, 0.5, 0.5}),
               doorgeom::invalid_argument);
  EXPECT_THROW((void)ds::presets::corridor_frameless(1, 0, {0.5, -0.1, 0.5}),
               doorgeom::invalid_argument);
  EXPECT_THROW((void)ds::glazing_panel(4, ds::hinge_side::left), doorgeom::invalid_argument);
  // every panel lies inside the leaf
  for (int t = 0; t < 4; ++t)
    for (const auto h : {ds::hinge_side::left, ds::hinge_side::right}) {
      const auto r = ds::glazing_panel(t, h);
      EXPECT_GT(r[0], 0.0);
      EXPECT_LT(r[0], r[2]);
      EXPECT_LT(r[2], 1.0);
      EXPECT_GT(r[1], 0.0);
      EXPECT_LT(r[1], r[3]);
      EXPECT_LT(r[3], 1.0);
    }
}

}  // namespace test_synth_corridor_frameless
