// SPDX-License-Identifier: BSD-3-Clause
// Every preset renders with sane ground truth, reproducing its paper's conditions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <doorgeom/synth.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_synth_presets {

namespace ds = doorgeom::synth;
using ds::vec2d;
using ds::vec3d;

namespace {

std::size_t finite_count(const doorgeom::image<float>& d) {
  std::size_t n = 0;
  for (float z : d.pixels()) n += std::isfinite(z) ? 1u : 0u;
  return n;
}

/// Fraction of the pixels of `instance` with one of the leaf classes that lie inside `poly`.
double inside_fraction(const ds::frame& f, int instance, const doorgeom::polygon<double>& poly) {
  std::size_t in = 0, all = 0;
  for (int v = 0; v < f.camera.height; ++v)
    for (int u = 0; u < f.camera.width; ++u) {
      if (f.instance(u, v) != instance) continue;
      if (f.label(u, v) != static_cast<std::uint8_t>(ds::surface_class::door_leaf)) continue;
      ++all;
      in += doorgeom::contains(poly, vec2d(u, v)) ? 1u : 0u;
    }
  return all == 0 ? 1.0 : double(in) / double(all);
}

void common_checks(const ds::frame& f, const std::string& what) {
  ASSERT_EQ(f.rgb.width(), f.camera.width) << what;
  ASSERT_EQ(f.gray.height(), f.camera.height) << what;
  const auto [mn, mx] = std::minmax_element(f.gray.pixels().begin(), f.gray.pixels().end());
  EXPECT_GT(int(*mx) - int(*mn), 60) << what << ": image has contrast";
  for (auto l : f.label.pixels())
    ASSERT_LE(l, static_cast<std::uint8_t>(ds::surface_class::outside)) << what;
  EXPECT_EQ(f.cloud.points.size(), f.depth.pixels().size()) << what;
  for (const ds::door_truth& d : f.truth.doors) {
    EXPECT_TRUE(std::find(ds::din18101_leaf_widths.begin(), ds::din18101_leaf_widths.end(),
                          d.leaf_width) != ds::din18101_leaf_widths.end())
        << what;
    EXPECT_TRUE(std::find(ds::din18101_leaf_heights.begin(), ds::din18101_leaf_heights.end(),
                          d.leaf_height) != ds::din18101_leaf_heights.end())
        << what;
    EXPECT_GE(d.recess, 0.0);
    EXPECT_LE(d.recess, 0.15 + 1e-12);
    if (d.leaf_pixels > 500 && d.leaf_px.size() == 4 && d.has_leaf && !d.glass && !d.open) {
      EXPECT_GT(inside_fraction(f, d.instance, d.leaf_px), 0.97) << what << " door " << d.instance;
    }
    if (d.has_leaf) {
      // the joint axis is the world's vertical, and the leaf's width axis is perpendicular to it
      EXPECT_NEAR(d.axis_direction.norm(), 1.0, 1e-9);
      EXPECT_NEAR(d.T_camera_leaf.linear().col(1).dot(d.axis_direction), 0.0, 1e-9);
      EXPECT_EQ(d.open, d.angle > doorgeom::deg2rad(1.0));
    }
  }
}

}  // namespace

TEST(synth_presets, corridor_lines_paper_conditions) {
  std::size_t skirting = 0, frames_with_doors = 0, distractors = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const ds::shot sh = ds::presets::corridor_lines(21, i);
    EXPECT_EQ(sh.camera.width, 640);
    EXPECT_EQ(sh.camera.height, i % 2 == 0 ? 480 : 320);  // the paper's 640x480 and 640x320
    const ds::frame f = ds::render(ds::scaled(sh, 0.25));
    common_checks(f, "corridor_lines");
    const double h = f.T_world_camera.translation().z();
    EXPECT_GE(h, 0.45);
    EXPECT_LE(h, 1.0);                                          // robot height
    EXPECT_EQ(finite_count(f.depth), f.depth.pixels().size());  // ideal depth: everything
    for (const auto& s : f.truth.segments) skirting += s.kind == ds::edge_kind::skirting ? 1u : 0u;
    frames_with_doors += ds::visible_doors(f.truth).empty() ? 0u : 1u;
    for (const auto& d : f.truth.distractors)
      if (d.pixels > 100)
        distractors +=
            (d.kind == ds::distractor_kind::fire_cabinet || d.kind == ds::distractor_kind::poster ||
             d.kind == ds::distractor_kind::painting)
                ? 1u
                : 0u;
  }
  EXPECT_GT(skirting, 3u);
  EXPECT_GE(frames_with_doors, 2u);
  EXPECT_GE(distractors, 1u);
}

TEST(synth_presets, door_leaf_3d_positions_and_types) {
  static const double distances[7] = {0.9, 0.9, 0.9, 1.4, 1.4, 1.4, 2.2};
  static const double angles[7] = {-20, 0, 20, -20, 0, 20, 0};
#ifdef NDEBUG
  const std::vector<std::size_t> cases{0,  8,  16, 24, 34, 40,
                                       48, 55, 62, 69, 76, 83};  // every type, every position
#else
  const std::vector<std::size_t> cases{8, 34, 62, 76};  // unoptimised (sanitizer) builds: fewer
#endif
  for (const std::size_t c : cases) {
    ds::shot sh = ds::presets::door_leaf_3d(4, c);
    EXPECT_EQ(sh.camera.width, 640);
    EXPECT_EQ(sh.camera.height, 480);
    EXPECT_DOUBLE_EQ(sh.camera.fx, 525.0);  // PrimeSense nominal focal length
    const ds::frame f = ds::render(ds::scaled(sh, 0.25));
    common_checks(f, "door_leaf_3d");
    EXPECT_EQ(f.truth.sensor, ds::sensor_kind::structured_light);
    ASSERT_EQ(f.truth.doors.size(), 1u);
    const ds::door_truth& d = f.truth.doors[0];
    EXPECT_FALSE(d.open);
    EXPECT_GT(d.leaf_pixels, 1200u);
    // lens at 0.74 m, on the circle of the position's radius, looking horizontally at the door
    const vec3d eye = sh.T_world_camera.translation();
    EXPECT_NEAR(eye.z(), 0.74, 1e-9);
    const vec3d centre = sh.world.doors[0].wall.at(sh.world.doors[0].centre_u, 0, 0.74);
    const std::size_t pos = c % 7;
    EXPECT_NEAR((eye - centre).norm(), distances[pos], 0.011);
    const vec3d n = sh.world.doors[0].wall.n;
    const double az = doorgeom::rad2deg(
        std::atan2((eye - centre).dot(sh.world.doors[0].wall.u), (eye - centre).dot(n)));
    EXPECT_NEAR(az, angles[pos], 0.51);
    EXPECT_NEAR(sh.T_world_camera.linear().col(2).z(), 0.0, 1e-9);  // vertical angle 0
    // the structured-light sensor loses the metal handle and the glass, and has z^2 noise
    const std::size_t valid = finite_count(f.depth);
    EXPECT_LT(valid, f.depth.pixels().size());
    EXPECT_GT(valid, f.depth.pixels().size() / 2);
    for (int v = 0; v < f.camera.height; ++v)
      for (int u = 0; u < f.camera.width; ++u) {
        const auto cls = static_cast<ds::surface_class>(f.label(u, v));
        if (cls == ds::surface_class::glass) {
          EXPECT_TRUE(std::isnan(f.depth(u, v)));
        }
        if (std::isfinite(f.depth(u, v))) {
          const double z = f.exact_depth(u, v);
          const double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
          const double quant = z * z / (f.camera.fx * 0.075) / 8.0;  // one disparity step
          ASSERT_LT(std::abs(f.depth(u, v) - z), 6 * sigma + quant) << u << "," << v;
        }
      }
  }
  // all twelve types are distinct doors
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b) {
      const ds::door_spec da = ds::presets::door_leaf_3d_type(a),
                          db = ds::presets::door_leaf_3d_type(b);
      const bool same = da.leaf_width == db.leaf_width && da.leaf_height == db.leaf_height &&
                        da.handle == db.handle && da.glass == db.glass && da.recess == db.recess &&
                        da.hinge == db.hinge && da.has_frame == db.has_frame;
      EXPECT_FALSE(same) << a << " " << b;
    }
}

TEST(synth_presets, door_leaf_3d_negative_scenes) {
  const ds::distractor_kind expected[3] = {ds::distractor_kind::bricked_doorway,
                                           ds::distractor_kind::stacked_boxes,
                                           ds::distractor_kind::standing_banner};
  for (int neg = 0; neg < 3; ++neg) {
    const ds::frame f = ds::render(
        ds::scaled(ds::presets::door_leaf_3d(4, 84 + 7 * static_cast<std::size_t>(neg) + 4), 0.25));
    common_checks(f, "door_leaf_3d negative");
    EXPECT_TRUE(f.truth.doors.empty());
    ASSERT_EQ(f.truth.distractors.size(), 1u);
    EXPECT_EQ(f.truth.distractors[0].kind, expected[neg]);
    EXPECT_GT(f.truth.distractors[0].pixels, 350u);
  }
  // six recordings of one position: same scene, different noise
  const ds::frame r0 = ds::render(ds::scaled(ds::presets::door_leaf_3d(4, 3), 0.125));
  const ds::frame r1 = ds::render(ds::scaled(ds::presets::door_leaf_3d(4, 3 + 105), 0.125));
  EXPECT_EQ(r0.truth.doors[0].leaf_width, r1.truth.doors[0].leaf_width);
  EXPECT_NE(r0.gray.pixels(), r1.gray.pixels());
}

TEST(synth_presets, open_doors_rgbd_sizes_and_open_doors) {
  std::size_t open = 0, windows = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const ds::shot sh = ds::presets::open_doors_rgbd(8, i);
    EXPECT_EQ(sh.camera.width, i % 2 == 0 ? 600 : 400);
    EXPECT_EQ(sh.camera.height, i % 2 == 0 ? 400 : 600);
    const ds::frame f = ds::render(ds::scaled(sh, 0.25));
    common_checks(f, "open_doors_rgbd");
    EXPECT_EQ(f.truth.sensor, ds::sensor_kind::monocular);
    EXPECT_EQ(finite_count(f.depth), f.depth.pixels().size());
    // the estimate is smooth and wrong: not the exact depth
    double err = 0;
    for (std::size_t k = 0; k < f.depth.pixels().size(); ++k)
      err += std::abs(double(f.depth.pixels()[k]) - double(f.exact_depth.pixels()[k]));
    EXPECT_GT(err / double(f.depth.pixels().size()), 0.02);
    for (const auto& d : f.truth.doors) open += d.open ? 1u : 0u;
    for (const auto& d : f.truth.distractors)
      windows += d.kind == ds::distractor_kind::window ? 1u : 0u;
  }
  EXPECT_GE(open, 2u);
  EXPECT_GE(windows, 1u);
}

TEST(synth_presets, hallway_sweep_translates_parallel_to_the_wall) {
  const auto seq = ds::sequences::hallway_sweep(9, 1);
  ASSERT_EQ(seq.size(), ds::presets::hallway_sweep_frames);
  for (std::size_t k = 1; k < seq.size(); ++k) {
    const vec3d d = seq[k].T_world_camera.translation() - seq[k - 1].T_world_camera.translation();
    EXPECT_NEAR(d.norm(), 0.3, 1e-9);
    EXPECT_NEAR(d.dot(seq[k].world.doors[0].wall.n), 0.0, 1e-9);  // parallel to the wall
    EXPECT_TRUE(seq[k].T_world_camera.linear().isApprox(seq[0].T_world_camera.linear(), 1e-12));
    EXPECT_EQ(seq[k].world.boxes.size(), seq[0].world.boxes.size());
  }
  const ds::frame f = ds::render(ds::scaled(seq[5], 0.25));
  common_checks(f, "hallway_sweep");
  EXPECT_EQ(f.depth.width(), 120);
  EXPECT_EQ(f.depth.height(), 120);
  EXPECT_NEAR(f.T_camera_depth.translation().x(), 0.025, 1e-12);
  // the wall is 0.68 m away
  const double z = f.exact_depth(f.camera.width / 2, f.camera.height / 4);
  EXPECT_GT(z, 0.6);
  EXPECT_LT(z, 0.9);
  EXPECT_GT(finite_count(f.depth), 120u * 60u);
}

TEST(synth_presets, demonstration_opens_one_part_monotonically) {
#ifdef NDEBUG
  const std::vector<std::size_t> sequences{1, 2, 4};
#else
  const std::vector<std::size_t> sequences{2};
#endif
  for (std::size_t seq : sequences) {
    const auto shots = ds::sequences::demonstration(3, seq);
    double prev = -1;
    for (std::size_t k = 0; k < shots.size(); k += 7) {
      const ds::frame f = ds::render(ds::scaled(shots[k], 0.25));
      if (k == 0) common_checks(f, "demonstration");
      ASSERT_FALSE(f.truth.parts.empty());
      double moving = 0;
      std::size_t n_moving = 0;
      for (const auto& p : f.truth.parts)
        if (std::abs(p.state) > 1e-12) {
          moving = std::abs(p.state);
          ++n_moving;
        }
      EXPECT_LE(n_moving, 1u);
      if (k == 0) {
        EXPECT_EQ(moving, 0.0);
      }
      EXPECT_GE(moving, prev);
      prev = moving;
      for (const auto& p : f.truth.parts) {
        EXPECT_NEAR(p.size.x(), 0.018, 1e-12);  // the paper's panel thickness s_x
        // S_A lies on the joint axis: S_B's origin projects onto it along S_A's z (revolute)
        if (p.revolute) {
          const vec3d dlt = p.T_camera_panel.translation() - p.T_camera_joint.translation();
          EXPECT_NEAR(dlt.dot(p.T_camera_joint.linear().col(2)), 0.0, 1e-9);
        }
      }
    }
    EXPECT_GT(prev, 0.2);
  }
}

TEST(synth_presets, approach_drives_towards_the_door) {
  const auto shots = ds::sequences::approach(5, 0);
  ASSERT_EQ(shots.size(), ds::presets::approach_frames);
  const vec3d door = shots[0].world.doors[0].wall.at(shots[0].world.doors[0].centre_u, 0, 0.74);
  double prev = 1e9;
  for (const auto& sh : shots) {
    const double d = (sh.T_world_camera.translation() - door).norm();
    EXPECT_LT(d, prev);
    prev = d;
    EXPECT_NEAR(sh.T_world_camera.translation().z(), 0.74, 1e-12);
  }
  EXPECT_NEAR(prev, 0.8, 0.01);
  const ds::frame f = ds::render(ds::scaled(shots.back(), 0.25));
  common_checks(f, "approach");
  EXPECT_FALSE(ds::visible_doors(f.truth).empty());
}

namespace {

/// The handle (or hand) of the moving part of a demonstration scene: the person's hand.
const ds::person_model& the_person(const ds::shot& sh) {
  EXPECT_EQ(sh.world.people.size(), 1u);
  return sh.world.people.front();
}

/// The object id of the moving part of demonstration sequence `seq` (the room door, the
/// cabinet's drawer or the furniture's first door).
int moving_instance(const ds::frame& f, std::size_t seq) {
  if (seq % 5 == 0) return f.truth.doors.front().instance;
  return f.truth.parts.at(seq % 5 == 2 ? 2 : 0).instance;
}

}  // namespace

TEST(synth_presets, demonstration_people_mask_is_exactly_the_person) {
#ifdef NDEBUG
  const std::vector<std::size_t> sequences{0, 1, 2, 3, 4};
  const double scale = 0.5;
#else
  const std::vector<std::size_t> sequences{2};
  const double scale = 0.25;
#endif
  ds::render_options clean;
  clean.noise_free = true;
  for (std::size_t seq : sequences) {
    for (std::size_t k : {std::size_t{0}, std::size_t{15}}) {
      const std::size_t index = seq * ds::presets::demonstration_frames + k;
      const ds::shot with = ds::presets::demonstration_people(7, index);
      const ds::shot without = ds::presets::demonstration(7, index);
      EXPECT_EQ(with.preset, "demonstration_people");
      EXPECT_TRUE(without.world.people.empty());
      const ds::frame a = ds::render(ds::scaled(with, scale), clean);
      const ds::frame b = ds::render(ds::scaled(without, scale), clean);
      EXPECT_TRUE(b.person_mask.empty());
      EXPECT_FALSE(b.truth.people);
      ASSERT_EQ(a.person_mask.width(), a.depth.width());
      ASSERT_EQ(a.person_mask.height(), a.depth.height());
      EXPECT_TRUE(a.truth.people);
      const int part = moving_instance(b, seq);
      std::size_t masked = 0, on_part = 0;
      const auto person = static_cast<std::uint8_t>(ds::surface_class::person);
      for (int v = 0; v < a.depth.height(); ++v)
        for (int u = 0; u < a.depth.width(); ++u) {
          const bool m = a.person_mask(u, v) != 0;
          ASSERT_EQ(m, a.label(u, v) == person) << seq << " " << k << " " << u << " " << v;
          if (m) {
            ASSERT_EQ(a.person_mask(u, v), 255);
            ++masked;
            // the person stands in front of what the person-free frame sees there
            EXPECT_LT(a.exact_depth(u, v), b.exact_depth(u, v));
            on_part += b.instance(u, v) == part ? 1u : 0u;
          } else {
            // outside the mask the frame is the person-free one
            ASSERT_EQ(a.label(u, v), b.label(u, v));
            ASSERT_EQ(a.instance(u, v), b.instance(u, v));
            const float za = a.depth(u, v), zb = b.depth(u, v);
            ASSERT_TRUE(za == zb || (std::isnan(za) && std::isnan(zb))) << u << " " << v;
          }
        }
      EXPECT_EQ(masked, a.truth.person_pixels);
      // a visible person who covers part of the moving part (not all of it)
      EXPECT_GT(double(masked), 0.01 * double(a.depth.width()) * a.depth.height()) << seq;
      EXPECT_GT(on_part, 0u) << "seq " << seq << " frame " << k;
      const auto part_pixels = [&](const ds::frame& f) {
        std::size_t n = 0;
        for (std::uint16_t id : f.instance.pixels()) n += id == part ? 1u : 0u;
        return n;
      };
      EXPECT_GT(part_pixels(a), part_pixels(b) / 3) << seq << " " << k;
    }
  }
}

TEST(synth_presets, demonstration_people_hand_follows_the_handle) {
  for (std::size_t seq : {std::size_t{1}, std::size_t{2}}) {
    const auto with = ds::sequences::demonstration(4, seq, {true});
    ASSERT_EQ(with.size(), ds::presets::demonstration_frames);
    for (std::size_t k : {std::size_t{0}, std::size_t{15}}) {
      const ds::shot& sh = with[k];
      const ds::person_model& p = the_person(sh);
      // the hand is on the moving part's handle box, wherever the part has moved to
      bool on_handle = false;
      for (const auto& b : sh.world.boxes)
        if (b.cls == ds::surface_class::handle &&
            (b.T_world_box.translation() - p.hand).norm() < 1e-9)
          on_handle = true;
      EXPECT_TRUE(on_handle) << seq << " " << k;
      EXPECT_GE(p.height, 1.6);
      EXPECT_LE(p.height, 1.85);
      // deterministic, and the same scene as without the person apart from the person
      const ds::shot again = ds::presets::demonstration_people(4, sh.index);
      EXPECT_EQ((again.world.people.front().hand - p.hand).norm(), 0.0);
      const ds::shot plain = ds::presets::demonstration(4, sh.index);
      EXPECT_EQ(plain.world.parts.size(), sh.world.parts.size());
      EXPECT_TRUE(plain.T_world_camera.isApprox(sh.T_world_camera, 0.0));
    }
    // the hand travels with the part (a drawer 0.3-0.4 m, a door's handle further)
    EXPECT_GT((the_person(with[15]).hand - the_person(with[0]).hand).norm(), 0.25) << seq;
  }
  EXPECT_NE(ds::presets::find("demonstration_people"), nullptr);
  EXPECT_STREQ(ds::presets::find("demonstration_people")->variant_of, "demonstration");
}

TEST(synth_presets, demonstration_people_sensor_noise_changes_only_the_mask_and_its_rim) {
  // with the structured-light model the person's depth edges drop pixels on the 4-neighbour rim
  // of the mask (edge dropout); every other pixel is the person-free measurement
  const std::size_t index = 3 * ds::presets::demonstration_frames + 8;
  const ds::frame a = ds::render(ds::scaled(ds::presets::demonstration_people(2, index), 0.5));
  const ds::frame b = ds::render(ds::scaled(ds::presets::demonstration(2, index), 0.5));
  const int w = a.depth.width(), h = a.depth.height();
  std::size_t rim_changed = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (a.person_mask(u, v) != 0) continue;
      const float za = a.depth(u, v), zb = b.depth(u, v);
      if (za == zb || (std::isnan(za) && std::isnan(zb))) continue;
      bool rim = false;
      for (auto [du, dv] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        const int x = u + du, y = v + dv;
        if (x >= 0 && y >= 0 && x < w && y < h && a.person_mask(x, y) != 0) rim = true;
      }
      ASSERT_TRUE(rim) << u << " " << v;
      ASSERT_TRUE(std::isnan(za) || std::isnan(zb)) << u << " " << v;
      ++rim_changed;
    }
  EXPECT_LT(rim_changed, a.truth.person_pixels);
}

}  // namespace test_synth_presets
