// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Presets reproducing the five papers' experimental conditions, and the sequences (demonstration,
/// hallway sweep, approach). Each preset is a function (seed, index) -> shot: the same arguments
/// always give the same scene, camera and noise seed; render(shot) gives the frame.
///
/// The presets, each with its paper, native size and depth sensor:
/// - corridor_lines: lsd-door-detection-indoor-vehicle; 640x480 and 640x320; ideal depth.
/// - open_doors_rgbd: monocular-depth-door-detection-thesis; 600x400 and 400x600; monocular.
/// - door_leaf_3d: door-leaf-detection-3d-sensor; 640x480; structured light.
/// - hallway_sweep: hallway-doorway-depth-colour; 640x480 (+120x120); time of flight.
/// - demonstration: teaching-doors-drawers-ddd; 640x480; structured light.
/// - approach: a robot driving towards a door; 640x480; structured light.
///
/// Sequences are indexed flat: index = sequence * frames_per_sequence + frame.
///
/// Order of draws: C++ leaves the order in which a call's arguments (and an operator's operands)
/// are evaluated to the compiler, so no call here takes two random draws as arguments; each draw
/// is a statement of its own, and a scene is the same whichever compiler built it
/// (tests/test_synth_determinism.cpp holds fingerprints of every preset). Where the draws below
/// run last argument first, that is the order the published figures' scenes were built in.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/synth/render.hpp"
#include "doorgeom/synth/scene.hpp"
#include "doorgeom/synth/sensors.hpp"

namespace doorgeom::synth {

/// Camera pose (x right, y down, z forward) at `eye` looking along the world direction given by
/// `yaw` (about +z from +x) and `pitch` (up positive), with `roll` about the optical axis.
inline isometry3d camera_pose(const vec3d& eye, double yaw, double pitch, double roll = 0.0) {
  const vec3d fwd(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                  std::sin(pitch));
  const vec3d up = vec3d::UnitZ();
  vec3d right = fwd.cross(up);
  if (right.norm() < 1e-9) right = vec3d(std::sin(yaw), -std::cos(yaw), 0);
  right.normalize();
  const vec3d down = fwd.cross(right);
  mat3d R;
  R.col(0) = right;
  R.col(1) = down;
  R.col(2) = fwd;
  if (roll != 0.0) R = R * Eigen::AngleAxisd(roll, vec3d::UnitZ()).toRotationMatrix();
  return make_isometry<double>(R, eye);
}

/// Camera pose at `eye` looking at `target` (world up = +z).
inline isometry3d look_at(const vec3d& eye, const vec3d& target) {
  const vec3d d = target - eye;
  DOORGEOM_CHECK(d.norm() > 1e-9, "look_at: eye and target must differ");
  return camera_pose(eye, std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y())));
}

namespace detail {

inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t salt) {
  std::uint64_t s = seed ^ (salt * 0x9E3779B97F4A7C15ull);
  std::uint64_t x = splitmix64(s);
  s ^= a * 0xBF58476D1CE4E5B9ull;
  return x ^ splitmix64(s);
}

/// What every preset's shot starts with: its name, seed and index, the sequence and frame
/// numbers (-1 for single frames) and the seed of its image and sensor noise (salted per preset).
inline shot new_shot(const char* preset, std::uint64_t seed, std::size_t index,
                     std::uint64_t noise_salt, int sequence = -1, int frame_in_sequence = -1) {
  shot sh;
  sh.preset = preset;
  sh.seed = seed;
  sh.index = index;
  sh.sequence = sequence;
  sh.frame_in_sequence = frame_in_sequence;
  sh.noise_seed = mix_seed(seed, index, noise_salt);
  return sh;
}

inline colour jitter(random_engine& rng, colour c, double amount) {
  return {std::clamp(c.r + rng.uniform(-amount, amount), 0.0, 1.0),
          std::clamp(c.g + rng.uniform(-amount, amount), 0.0, 1.0),
          std::clamp(c.b + rng.uniform(-amount, amount), 0.0, 1.0)};
}

inline colour pick(random_engine& rng, const std::vector<colour>& palette) {
  return palette[static_cast<std::size_t>(rng.uniform_index(palette.size()))];
}

inline std::array<double, 3> three(random_engine& rng) {
  return {rng.uniform01(), rng.uniform01(), rng.uniform01()};
}

inline const std::vector<colour>& wall_palette() {
  static const std::vector<colour> p{{0.86, 0.84, 0.78},
                                     {0.8, 0.8, 0.8},
                                     {0.78, 0.84, 0.78},
                                     {0.9, 0.88, 0.84},
                                     {0.82, 0.8, 0.86}};
  return p;
}
inline const std::vector<colour>& leaf_palette() {
  static const std::vector<colour> p{{0.55, 0.38, 0.22}, {0.42, 0.27, 0.15}, {0.7, 0.55, 0.38},
                                     {0.35, 0.4, 0.45},  {0.25, 0.4, 0.3},   {0.3, 0.35, 0.55},
                                     {0.6, 0.62, 0.6},   {0.95, 0.95, 0.93}};
  return p;
}
inline const std::vector<colour>& frame_palette() {
  static const std::vector<colour> p{
      {0.92, 0.92, 0.9}, {0.45, 0.45, 0.47}, {0.5, 0.34, 0.2}, {0.25, 0.25, 0.27}};
  return p;
}

/// A random DIN 18101 door. `p_open`: probability of an open or semi-open leaf.
inline door_spec random_door(random_engine& rng, double p_open, double max_recess = 0.08) {
  door_spec d;
  const double wr = rng.uniform01();
  d.leaf_width =
      din18101_leaf_widths[wr < 0.1 ? 0 : (wr < 0.3 ? 1 : (wr < 0.7 ? 2 : (wr < 0.9 ? 3 : 4)))];
  d.leaf_height = din18101_leaf_heights[rng.uniform01() < 0.7 ? 0 : 1];
  d.recess = rng.uniform01() < 0.3 ? 0.0 : rng.uniform(0.0, max_recess);
  d.hinge = rng.uniform01() < 0.5 ? hinge_side::left : hinge_side::right;
  d.opens_towards = rng.uniform01() < 0.5 ? 1 : -1;
  if (rng.uniform01() < p_open) {
    d.angle = rng.uniform01() < 0.4 ? deg2rad(rng.uniform(15.0, 55.0))
                                    : deg2rad(rng.uniform(65.0, 100.0));
  }
  const double hr = rng.uniform01();
  d.handle = hr < 0.7 ? handle_kind::lever : (hr < 0.92 ? handle_kind::knob : handle_kind::none);
  d.glass = rng.uniform01() < 0.2;
  d.leaf_material.albedo = jitter(rng, pick(rng, leaf_palette()), 0.04);
  d.leaf_material.texture = rng.uniform(0.0, 0.08);
  d.frame_material.albedo = jitter(rng, pick(rng, frame_palette()), 0.03);
  d.casing_width = rng.uniform(0.045, 0.08);
  d.casing_depth = rng.uniform(0.006, 0.02);
  return d;
}

/// One thing on a wall, placed along u.
struct wall_item {
  bool is_door = true;
  double u = 0;  ///< centre along the wall
  door_spec door;
  distractor_kind kind = distractor_kind::poster;
  double width = 0.6, height = 0.8, bottom = 1.0;
};

/// Build a wall with doors and distractors, and its skirting (interrupted at doorways).
inline void furnish_wall(scene& s, random_engine& rng, const wall_frame& w,
                         const std::vector<wall_item>& items, int wall_mat, int skirting_mat,
                         double skirting_height) {
  std::vector<wall_opening> openings;
  std::vector<std::array<double, 2>> gaps;
  std::vector<int> opening_ids(items.size(), 0);
  std::vector<wall_item> fitted = items;
  for (wall_item& it : fitted)  // a recess cannot be deeper than the wall allows
    if (it.is_door)
      it.door.recess = std::clamp(it.door.recess, 0.0,
                                  std::max(0.0, w.thickness - it.door.leaf_thickness - 0.01));
  for (std::size_t i = 0; i < fitted.size(); ++i) {
    const wall_item& it = fitted[i];
    if (it.is_door) {
      const wall_opening o = door_opening(it.door, it.u);
      openings.push_back(o);
      const double cw = it.door.has_frame ? it.door.casing_width : 0.0;
      gaps.push_back({o.u0 - cw, o.u1 + cw});
    } else if (it.kind == distractor_kind::window || it.kind == distractor_kind::bricked_doorway) {
      const wall_opening o = distractor_opening(s, it.kind, it.u, it.width, it.height, it.bottom,
                                                rng.uniform(0.02, 0.06));
      opening_ids[i] = o.instance;
      openings.push_back(o);
      if (it.bottom < skirting_height) gaps.push_back({o.u0, o.u1});
    } else if (it.kind == distractor_kind::fire_cabinet && it.bottom < skirting_height) {
      gaps.push_back({it.u - 0.5 * it.width, it.u + 0.5 * it.width});
    }
  }
  build_wall(s, w, openings, wall_mat, !(skirting_height > 0));
  for (std::size_t i = 0; i < fitted.size(); ++i) {
    const wall_item& it = fitted[i];
    if (it.is_door)
      add_door(s, w, it.door, it.u);
    else
      add_distractor(s, w, it.kind, it.u, it.width, it.height, it.bottom, three(rng),
                     opening_ids[i]);
  }
  if (skirting_height > 0) add_skirting(s, w, skirting_height, 0.015, skirting_mat, gaps);
}

inline double item_width(const wall_item& it) {
  if (it.is_door) {
    const wall_opening o = door_opening(it.door, 0);
    return (o.u1 - o.u0) + 2 * (it.door.has_frame ? it.door.casing_width : 0.0);
  }
  return it.width;
}

inline wall_item random_distractor(random_engine& rng, bool with_openings) {
  wall_item it;
  it.is_door = false;
  const double r = rng.uniform01();
  if (r < 0.35) {
    it.kind = distractor_kind::fire_cabinet;
    it.width = rng.uniform(0.6, 0.8);
    it.height = rng.uniform(0.8, 1.8);
    it.bottom = it.height > 1.4 ? rng.uniform(0.0, 0.2) : rng.uniform(0.3, 0.7);
  } else if (r < 0.65) {
    it.kind = distractor_kind::poster;
    it.width = rng.uniform(0.42, 0.7);
    it.height = it.width * rng.uniform(1.3, 1.5);
    it.bottom = rng.uniform(1.0, 1.3);
  } else if (r < 0.85 || !with_openings) {
    it.kind = distractor_kind::painting;
    it.width = rng.uniform(0.5, 1.0);
    it.height = rng.uniform(0.4, 0.8);
    it.bottom = rng.uniform(1.1, 1.4);
  } else {
    it.kind = distractor_kind::window;
    it.width = rng.uniform(0.8, 1.4);
    it.height = rng.uniform(1.0, 1.3);
    it.bottom = rng.uniform(0.85, 1.0);
  }
  return it;
}

/// Common room dressing: floor, ceiling, materials.
struct dressing {
  int wall = 0, wall2 = 0, floor = 0, ceiling = 0, skirting = 0;
  double skirting_height = 0.08;
};

inline dressing dress(scene& s, random_engine& rng) {
  dressing d;
  const colour wc = jitter(rng, pick(rng, wall_palette()), 0.03);
  d.wall = s.add_material({wc, finish::matte, rng.uniform(0.0, 0.04), 0.08});
  d.wall2 =
      s.add_material({jitter(rng, pick(rng, wall_palette()), 0.05), finish::matte, 0.02, 0.1});
  d.floor = s.add_material(
      {jitter(rng, colour{0.45, 0.42, 0.38}, 0.1), finish::glossy, rng.uniform(0.05, 0.2), 0.15});
  d.ceiling = s.add_material({{0.93, 0.93, 0.92}, finish::matte, 0.0, 0.1});
  d.skirting =
      s.add_material({jitter(rng, colour{0.3, 0.28, 0.26}, 0.08), finish::glossy, 0.0, 0.1});
  d.skirting_height = rng.uniform(0.06, 0.1);
  return d;
}

/// Place items along a wall of length L from `start`, spaced by random gaps; returns the items.
inline std::vector<wall_item> populate(random_engine& rng, double L, double start, double p_door,
                                       double p_open, bool with_openings, double max_recess) {
  std::vector<wall_item> items;
  double u = start;
  while (true) {
    wall_item it = rng.uniform01() < p_door ? wall_item{} : random_distractor(rng, with_openings);
    if (it.is_door) it.door = random_door(rng, p_open, max_recess);
    const double wdt = item_width(it);
    const double c = u + rng.uniform(0.4, 2.5) + 0.5 * wdt;
    if (c + 0.5 * wdt > L - 0.5) break;
    it.u = c;
    items.push_back(it);
    u = c + 0.5 * wdt;
  }
  return items;
}

}  // namespace detail

/// How the corridor_frameless variant (synth/corridor_frameless.hpp) changes corridor_lines'
/// doors. The default changes nothing: corridor_lines itself.
struct frameless_options {
  double share = 0.0;   ///< probability that a door has no frame (no jamb linings, no casings)
  double glazed = 0.0;  ///< probability that a frameless door's leaf has a glazing panel
  double flush = 0.0;   ///< probability that a frameless leaf's face is flush with the wall
                        ///< (recess 0; else 0 ... 0.05 m)
};

/// The glazing panels of corridor_frameless' glazed frameless leaves, (u0, v0, u1, v1) as
/// fractions of the leaf's width (from its left edge seen from the front) and height: 0 a vision
/// panel in the upper half (door_spec's default, the inlay corridor_lines' framed doors have),
/// 1 a narrow vision strip on the latch side, 2 a fully glazed leaf (stiles and rails 15 % of
/// the width, 8 % of the height), 3 the upper half glazed. `hinge` picks the latch side of 1.
inline std::array<double, 4> glazing_panel(int type, hinge_side hinge) {
  DOORGEOM_CHECK(type >= 0 && type < 4, "glazing_panel: type must be in [0, 4)");
  switch (type) {
    case 1:
      return hinge == hinge_side::left ? std::array<double, 4>{{0.62, 0.35, 0.8, 0.88}}
                                       : std::array<double, 4>{{0.2, 0.35, 0.38, 0.88}};
    case 2:
      return {{0.15, 0.08, 0.85, 0.92}};
    case 3:
      return {{0.15, 0.5, 0.85, 0.9}};
    default:
      return {{0.2, 0.45, 0.8, 0.9}};
  }
}

namespace detail {

/// corridor_frameless' change to one wall's items, drawn from its own generator `vrng` so that
/// the corridor (and every other random choice of corridor_lines) stays the same: each door loses
/// its frame with probability o.share; a frameless leaf gets a glazing panel (glazing_panel,
/// type uniform in 0..3) with probability o.glazed, else none, and is flush with probability
/// o.flush. The doors keep their places along the wall (their casings' room stays empty wall).
inline void strip_frames(std::vector<wall_item>& items, random_engine& vrng,
                         const frameless_options& o) {
  for (wall_item& it : items) {
    if (!it.is_door) continue;
    if (!(vrng.uniform01() < o.share)) continue;
    door_spec& d = it.door;
    d.has_frame = false;
    d.glass = vrng.uniform01() < o.glazed;
    const int type = static_cast<int>(vrng.uniform_index(4));
    if (d.glass) d.glass_rect = glazing_panel(type, d.hinge);
    d.recess = vrng.uniform01() < o.flush ? 0.0 : vrng.uniform(0.0, 0.05);
  }
}

/// corridor_lines' scene, camera and effects under the preset name `name`; `o` varies the doors
/// (strip_frames; nothing when o.share == 0).
inline shot corridor_lines_shot(std::uint64_t seed, std::size_t index, const char* name,
                                const frameless_options& o) {
  DOORGEOM_CHECK(o.share >= 0 && o.share <= 1 && o.glazed >= 0 && o.glazed <= 1 && o.flush >= 0 &&
                     o.flush <= 1,
                 "frameless_options: share, glazed and flush must be in [0, 1]");
  random_engine rng(mix_seed(seed, index, 1));
  random_engine vrng(mix_seed(seed, index, 77));  // only strip_frames draws from it
  shot sh = new_shot(name, seed, index, 101);
  scene& s = sh.world;
  const double L = rng.uniform(16.0, 24.0), W = rng.uniform(1.8, 2.6), H = rng.uniform(2.6, 3.0);
  const double t = rng.uniform(0.12, 0.2);
  const detail::dressing dr = detail::dress(s, rng);
  s.floor_reflectivity = rng.uniform(0.08, 0.3);
  s.ambient = rng.uniform(0.2, 0.3);
  const double room_depth = rng.uniform(3.0, 4.5);
  add_floor_and_ceiling(s, -1.0, L + 1.0, -0.5 * W - room_depth - 1, 0.5 * W + room_depth + 1, H,
                        dr.floor, dr.ceiling);
  // side walls (left: y = +W/2, right: y = -W/2), rooms behind them, end walls
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 0.5 * W : -0.5 * W;
    const wall_frame w = make_wall(vec3d(0, y, 0), vec3d(L, y, 0), vec3d(0, 0, 0), H, t);
    auto items = detail::populate(rng, L, 0.5, 0.6, 0.25, false, 0.08);
    if (o.share > 0) strip_frames(items, vrng, o);
    detail::furnish_wall(s, rng, w, items, dr.wall, dr.skirting, dr.skirting_height);
    const double yb = side == 0 ? 0.5 * W + t + room_depth : -0.5 * W - t - room_depth;
    const wall_frame back =
        make_wall(vec3d(-1, yb, 0), vec3d(L + 1, yb, 0), vec3d(0, 0, 0), H, 0.1);
    build_wall(s, back, {}, dr.wall2);
  }
  const wall_frame end_wall =
      make_wall(vec3d(L, -0.5 * W, 0), vec3d(L, 0.5 * W, 0), vec3d(0, 0, 0), H, 0.15);
  detail::furnish_wall(s, rng, end_wall, {}, dr.wall2, dr.skirting, dr.skirting_height);
  const wall_frame start_wall =
      make_wall(vec3d(0, -0.5 * W, 0), vec3d(0, 0.5 * W, 0), vec3d(1, 0, 0), H, 0.15);
  build_wall(s, start_wall, {}, dr.wall2);
  const double spacing = rng.uniform(2.5, 3.5);
  const double tube_falloff = rng.uniform(2.0, 3.0);
  const double tube_intensity = rng.uniform(0.7, 1.0);
  add_light_tubes(s, vec3d(1.0, 0, H), vec3d(L - 1.0, 0, H),
                  std::max(2, static_cast<int>((L - 2.0) / spacing)), tube_intensity, tube_falloff);
  // camera
  const bool landscape43 = index % 2 == 0;
  sh.camera = pinhole_camerad::from_hfov(640, landscape43 ? 480 : 320, deg2rad(60.0));
  const double height = rng.uniform(0.45, 1.0);
  const double x = rng.uniform(0.6, 3.0);
  const double y = rng.uniform(-0.25, 0.25) * W;
  double yaw;
  if (index % 3 == 0) {
    yaw = deg2rad(rng.uniform(-5.0, 5.0));
  } else {
    const double magnitude = deg2rad(rng.uniform(20.0, 45.0));
    yaw = magnitude * (rng.uniform01() < 0.5 ? 1.0 : -1.0);
  }
  const double pitch = deg2rad(rng.uniform(-2.0, 8.0));
  sh.T_world_camera = camera_pose(vec3d(x, y, height), yaw, pitch, deg2rad(rng.uniform(-1.0, 1.0)));
  sh.sensor = sensors::ideal();
  sh.effects.blur_sigma = 0.7;
  sh.effects.noise_sigma = 2.0;
  sh.effects.vignetting = 0.15;
  sh.effects.exposure = rng.uniform(0.9, 1.15);
  return sh;
}

}  // namespace detail

namespace presets {

/// lsd-door-detection-indoor-vehicle (§4): corridor images at 640x480 (even index) and 640x320
/// (odd index, the paper's timing size), camera at the height of an indoor autonomous vehicle
/// (0.45-1.0 m), along-the-corridor views (index % 3 == 0) and oblique views towards a wall; fire
/// cabinets, posters and paintings as door-like distractors; light tubes; polished floor
/// reflections; ideal depth.
inline shot corridor_lines(std::uint64_t seed, std::size_t index) {
  return detail::corridor_lines_shot(seed, index, "corridor_lines", frameless_options{});
}

/// monocular-depth-door-detection-thesis (§5): a wall with open and semi-open doors and empty
/// doorways (the doorway differs from the leaf), windows as negatives, 600x400 (even index) or
/// 400x600 (odd index) images from a small drone at 1.0-1.7 m; depth from the monocular
/// estimator model (ZoeDepth stand-in).
inline shot open_doors_rgbd(std::uint64_t seed, std::size_t index) {
  random_engine rng(detail::mix_seed(seed, index, 2));
  shot sh = detail::new_shot("open_doors_rgbd", seed, index, 102);
  scene& s = sh.world;
  const double L = rng.uniform(6.0, 9.0), H = rng.uniform(2.6, 3.0), D = rng.uniform(4.0, 6.0);
  const detail::dressing dr = detail::dress(s, rng);
  s.floor_reflectivity = rng.uniform(0.0, 0.1);
  add_floor_and_ceiling(s, -L, 2 * L, -2.0, D + 6.0, H, dr.floor, dr.ceiling);
  // the wall facing the camera, at y = D, front towards -y; a room behind it
  const wall_frame w =
      make_wall(vec3d(0, D, 0), vec3d(L, D, 0), vec3d(0, 0, 0), H, rng.uniform(0.12, 0.2));
  std::vector<detail::wall_item> items;
  const int n_doors = rng.uniform01() < 0.5 ? 1 : 2;
  double u = rng.uniform(0.8, 1.5);
  for (int k = 0; k < n_doors + 2; ++k) {
    detail::wall_item it;
    const bool door = k < n_doors ? true : false;
    if (door) {
      it.door = detail::random_door(rng, 0.85, 0.06);
      if (rng.uniform01() < 0.15) it.door.has_leaf = false;  // an empty doorway
      if (it.door.has_leaf && it.door.angle == 0.0 && rng.uniform01() < 0.5)
        it.door.angle = deg2rad(rng.uniform(20.0, 90.0));
    } else {
      it = detail::random_distractor(rng, true);
      if (rng.uniform01() < 0.6) {
        it.kind = distractor_kind::window;
        it.width = rng.uniform(0.8, 1.4);
        it.height = rng.uniform(1.0, 1.3);
        it.bottom = rng.uniform(0.85, 1.0);
      }
    }
    const double wd = detail::item_width(it);
    const double c = u + 0.5 * wd;
    if (c + 0.5 * wd > L - 0.4) break;
    it.u = c;
    items.push_back(it);
    u = c + 0.5 * wd + rng.uniform(0.3, 1.2);
  }
  // shuffle the order along the wall: doors are not always first
  if (items.size() > 1 && rng.uniform01() < 0.5) {
    std::vector<detail::wall_item> rev(items.rbegin(), items.rend());
    for (std::size_t i = 0; i < rev.size(); ++i) rev[i].u = L - items[items.size() - 1 - i].u;
    items = rev;
  }
  detail::furnish_wall(s, rng, w, items, dr.wall, dr.skirting, dr.skirting_height);
  const wall_frame back =
      make_wall(vec3d(-L, D + 4.0, 0), vec3d(2 * L, D + 4.0, 0), vec3d(0, 0, 0), H, 0.1);
  build_wall(s, back, {}, dr.wall2);
  // a cupboard in the room behind, visible through open doors
  const auto wardrobe_rv = detail::three(rng);
  const double wardrobe_u = L + rng.uniform(0.0, 2.0);
  add_furniture(s,
                make_wall(vec3d(-L, D + 3.9, 0), vec3d(2 * L, D + 3.9, 0), vec3d(0, 0, 0), H, 0.01),
                furniture_kind::wardrobe, wardrobe_u, 0, 0, wardrobe_rv);
  add_light_tubes(s, vec3d(1, 0.5 * D, H), vec3d(L - 1, 0.5 * D, H), 3, 0.8, 2.5);
  add_light_tubes(s, vec3d(1, D + 2, H), vec3d(L - 1, D + 2, H), 2, 0.8, 2.5, false);
  const bool landscape = index % 2 == 0;
  sh.camera = landscape ? pinhole_camerad::from_hfov(600, 400, deg2rad(65.0))
                        : pinhole_camerad::from_hfov(400, 600, deg2rad(48.0));
  // look at one of the doors
  const double target_u =
      items.empty() ? 0.5 * L : items[static_cast<std::size_t>(rng.uniform_index(items.size()))].u;
  const vec3d target = w.at(target_u, 0, rng.uniform(1.0, 1.4));
  const double dist = rng.uniform(2.0, std::max(2.1, D - 0.5));
  const double az = deg2rad(rng.uniform(-30.0, 30.0));
  const vec3d eye = target + dist * (std::cos(az) * w.n + std::sin(az) * w.u) +
                    vec3d(0, 0, rng.uniform(-0.3, 0.4));
  sh.T_world_camera = look_at(eye, target);
  sh.sensor = sensors::monocular();
  sh.effects.blur_sigma = 0.8;
  sh.effects.noise_sigma = 2.5;
  sh.effects.vignetting = 0.1;
  return sh;
}

/// The twelve door types of door-leaf-detection-3d-sensor §IV (Fig. 4), as doorgeom defines
/// them (the paper shows but does not tabulate its doors): DIN sizes, lever or knob, with and
/// without glass inlays, recesses from flush to 0.15 m, a flat steel-sheet leaf (Fig. 9a).
inline door_spec door_leaf_3d_type(int k) {
  DOORGEOM_CHECK(k >= 0 && k < 12, "door_leaf_3d_type: k must be in [0, 12)");
  door_spec d;
  d.angle = 0;
  const colour wood{0.55, 0.38, 0.22}, white{0.93, 0.93, 0.9}, grey{0.55, 0.56, 0.57},
      dark{0.35, 0.22, 0.12};
  switch (k) {
    case 0:
      d.leaf_width = 0.86;
      d.leaf_material.albedo = wood;
      d.recess = 0.02;
      break;
    case 1:
      d.leaf_width = 0.985;
      d.leaf_material.albedo = white;
      d.recess = 0.0;
      break;
    case 2:
      d.leaf_width = 0.735;
      d.leaf_material.albedo = grey;
      d.handle = handle_kind::knob;
      d.recess = 0.03;
      break;
    case 3:
      d.leaf_width = 0.86;
      d.leaf_height = 2.11;
      d.leaf_material.albedo = dark;
      d.glass = true;
      d.recess = 0.02;
      break;
    case 4:  // flat steel sheet leaf: the frame barely stands out (Fig. 9a)
      d.leaf_width = 1.11;
      d.leaf_height = 2.11;
      d.leaf_material = {{0.6, 0.62, 0.64}, finish::glossy, 0.0, 0.05};
      d.recess = 0.003;
      d.casing_depth = 0.003;
      break;
    case 5:
      d.leaf_width = 0.86;
      d.leaf_material.albedo = white;
      d.handle = handle_kind::knob;
      d.recess = 0.05;
      break;
    case 6:
      d.leaf_width = 0.985;
      d.leaf_height = 2.11;
      d.leaf_material.albedo = {0.25, 0.4, 0.3};
      d.recess = 0.1;
      break;
    case 7:
      d.leaf_width = 0.61;
      d.leaf_material.albedo = {0.7, 0.55, 0.38};
      d.handle = handle_kind::knob;
      d.recess = 0.015;
      break;
    case 8:  // large glass element that splits the leaf (Fig. 9b)
      d.leaf_width = 0.86;
      d.leaf_material.albedo = wood;
      d.glass = true;
      d.glass_rect = {0.3, 0.15, 0.7, 0.9};
      d.recess = 0.02;
      break;
    case 9:
      d.leaf_width = 0.735;
      d.leaf_height = 2.11;
      d.leaf_material.albedo = {0.3, 0.35, 0.55};
      d.recess = 0.15;
      break;
    case 10:
      d.leaf_width = 0.86;
      d.leaf_material.albedo = grey;
      d.hinge = hinge_side::right;
      d.has_frame = false;
      d.recess = 0.04;
      break;
    default:
      d.leaf_width = 0.985;
      d.leaf_material.albedo = wood;
      d.handle = handle_kind::knob;
      d.hinge = hinge_side::right;
      d.recess = 0.04;
      break;
  }
  return d;
}

/// What a door_leaf_3d index stands for (see door_leaf_3d): the case index % 105, the recording
/// index / 105, whether the scene holds a door (cases 0-83) or a negative (84-104), the door type
/// (door_leaf_3d_type, -1 for negatives) or negative scene (0 bricked-up doorway, 1 cardboard
/// stack, 2 standing banner; -1 for doors), and the sensor position (0-6) with its distance and
/// azimuth.
struct door_leaf_3d_case {
  std::size_t case_index = 0;
  std::size_t recording = 0;
  bool positive = true;
  int door_type = -1;
  int negative_scene = -1;
  int position = 0;
  double distance_m = 0;
  double angle_deg = 0;
};

/// Decodes a door_leaf_3d index (the one place its layout is written down).
inline door_leaf_3d_case decode_door_leaf_3d(std::size_t index) noexcept {
  static const double distances[7] = {0.9, 0.9, 0.9, 1.4, 1.4, 1.4, 2.2};
  static const double angles[7] = {-20, 0, 20, -20, 0, 20, 0};
  door_leaf_3d_case k;
  k.case_index = index % 105;
  k.recording = index / 105;
  k.positive = k.case_index < 84;
  k.position = static_cast<int>(k.positive ? k.case_index % 7 : (k.case_index - 84) % 7);
  if (k.positive)
    k.door_type = static_cast<int>(k.case_index / 7);
  else
    k.negative_scene = static_cast<int>((k.case_index - 84) / 7);
  k.distance_m = distances[k.position];
  k.angle_deg = angles[k.position];
  return k;
}

/// door-leaf-detection-3d-sensor §IV: closed doors recorded at distances 0.9 / 1.4 / 2.2 m and
/// angles -20 / 0 / +20 degrees (2.2 m head-on only: 7 positions), lens 0.74 m above the floor,
/// vertical angle 0, PrimeSense structured light at 640x480. index % 105 selects the case: 0-83
/// are the twelve door types x 7 positions (type = c / 7), 84-104 the three negative scenes
/// (bricked-up doorway, stack of cardboard boxes, standing banner) x 7 positions; index / 105 is
/// the recording (the paper took six per position), which changes the sensor noise and jitters
/// the pose by up to 1 cm / 0.5 degree. The sensor stands on the circle of radius `distance`
/// around the door centre (on the wall's front plane), at azimuth `angle` from the wall normal,
/// and looks at the door centre horizontally.
inline shot door_leaf_3d(std::uint64_t seed, std::size_t index) {
  const door_leaf_3d_case k = decode_door_leaf_3d(index);
  const std::size_t c = k.case_index, recording = k.recording;
  random_engine rng(detail::mix_seed(seed, c, 3));       // the scene: same for all recordings
  random_engine jit(detail::mix_seed(seed, index, 33));  // per-recording pose jitter
  shot sh = detail::new_shot("door_leaf_3d", seed, index, 103, static_cast<int>(recording));
  scene& s = sh.world;
  const bool positive = k.positive;
  const double H = 2.7, L = 7.0, t = 0.2;
  const detail::dressing dr = detail::dress(s, rng);
  add_floor_and_ceiling(s, -4, L + 4, -4, 6, H, dr.floor, dr.ceiling);
  const wall_frame w =
      make_wall(vec3d(0, 0, 0), vec3d(L, 0, 0), vec3d(0, -1, 0), H, t);  // front towards -y
  std::vector<detail::wall_item> items;
  detail::wall_item it;
  it.u = 0.5 * L;
  if (positive) {
    it.door = door_leaf_3d_type(k.door_type);
    it.door.frame_material.albedo = detail::jitter(rng, it.door.frame_material.albedo, 0.03);
    items.push_back(it);
    detail::furnish_wall(s, rng, w, items, dr.wall, dr.skirting, dr.skirting_height);
  } else {
    const int neg = k.negative_scene;
    if (neg == 0) {
      it.is_door = false;
      it.kind = distractor_kind::bricked_doorway;
      it.width = 0.9;
      it.height = 2.02;
      it.bottom = 0;
      items.push_back(it);
      detail::furnish_wall(s, rng, w, items, dr.wall, dr.skirting, dr.skirting_height);
    } else {
      detail::furnish_wall(s, rng, w, {}, dr.wall, dr.skirting, dr.skirting_height);
      if (neg == 1) {
        const auto rv = detail::three(rng);
        const double height = rng.uniform(1.2, 1.7);
        const double width = rng.uniform(0.5, 0.7);
        add_distractor(s, w, distractor_kind::stacked_boxes, 0.5 * L, width, height, 0, rv);
      } else {
        add_distractor(s, w, distractor_kind::standing_banner, 0.5 * L, 0.85, 1.95, 0.08,
                       detail::three(rng));
      }
    }
  }
  const wall_frame back =
      make_wall(vec3d(-4, 4.0, 0), vec3d(L + 4, 4.0, 0), vec3d(0, 0, 0), H, 0.1);
  build_wall(s, back, {}, dr.wall2);
  add_light_tubes(s, vec3d(1.5, -1.5, H), vec3d(L - 1.5, -1.5, H), 2, 0.9, 2.5);
  add_light_tubes(s, vec3d(2, 2.0, H), vec3d(L - 2, 2.0, H), 2, 0.6, 2.0, false);
  sh.camera = pinhole_camerad();  // 640x480, f = 525 px (PrimeSense nominal)
  const vec3d centre = w.at(0.5 * L, 0, 0);
  const double az = deg2rad(k.angle_deg + jit.uniform(-0.5, 0.5));
  const double dist = k.distance_m + jit.uniform(-0.01, 0.01);
  const vec3d eye = centre + dist * (std::cos(az) * w.n + std::sin(az) * w.u) + vec3d(0, 0, 0.74);
  const vec3d look = centre + vec3d(0, 0, 0.74);
  sh.T_world_camera = look_at(eye, look);
  sh.sensor = sensors::structured_light();
  sh.effects.blur_sigma = 0.5;
  sh.effects.noise_sigma = 1.5;
  return sh;
}

inline constexpr std::size_t hallway_sweep_frames = 12;  ///< frames per sweep
inline constexpr std::size_t demonstration_frames = 16;  ///< frames per demonstration
inline constexpr std::size_t approach_frames = 20;       ///< frames per approach

/// What a hallway sweep shows (hallway_sweep_options::wall_case).
enum class hallway_case : std::uint8_t {
  recessed_door,       ///< a recessed door of its own colours (the paper's positive case)
  same_colour_recess,  ///< a recessed door whose leaf and frame have the wall's colour (§6.3.2)
  flush_poster,        ///< no door: a door-sized coloured poster flush with the wall
};

/// Variations of hallway_sweep. The defaults give hallway_sweep's own shots, byte for byte.
struct hallway_sweep_options {
  hallway_case wall_case = hallway_case::recessed_door;  ///< what stands in the middle of the sweep
  bool markers = true;                                   ///< the square stitching markers of §4.1
  bool exposure_per_frame = false;  ///< a new exposure for every frame (else one per sweep)
  bool reverse = false;  ///< the camera travels the other way (hallway_sweep's own sweeps show
                         ///< the wall further to the left in every next frame)
};

/// hallway-doorway-depth-colour §4: the camera faces a hallway wall perpendicularly at 0.68 m
/// and translates parallel to it (frames overlap by about 60 %); one (recessed, differently
/// coloured) door per sweep, square markers on the wall for stitching (§4.2); a DepthSense-like
/// ToF camera (120x120) beside the 640x480 colour camera. index = sweep * 12 + frame.
/// `o` varies the sweep (hallway_sweep_options); its extra draws come from generators of their
/// own, so a default `o` gives the same shot as before the options existed.
inline shot hallway_sweep(std::uint64_t seed, std::size_t index, const hallway_sweep_options& o) {
  const std::size_t sweep = index / hallway_sweep_frames, k = index % hallway_sweep_frames;
  random_engine rng(detail::mix_seed(seed, sweep, 4));
  shot sh = detail::new_shot("hallway_sweep", seed, index, 104, static_cast<int>(sweep),
                             static_cast<int>(k));
  scene& s = sh.world;
  const double L = 8.0, H = 2.7, W = rng.uniform(1.6, 2.2);
  const detail::dressing dr = detail::dress(s, rng);
  add_floor_and_ceiling(s, -2, L + 2, -W - 1, 5, H, dr.floor, dr.ceiling);
  const wall_frame w = make_wall(vec3d(0, 0, 0), vec3d(L, 0, 0), vec3d(0, -1, 0), H, 0.25);
  std::vector<detail::wall_item> items;
  detail::wall_item door;
  door.door = detail::random_door(rng, 0.0, 0.15);
  door.door.recess = rng.uniform(0.05, 0.15);
  door.u = rng.uniform(3.6, 4.4);
  if (o.wall_case == hallway_case::same_colour_recess) {
    door.door.leaf_material = s.materials[static_cast<std::size_t>(dr.wall)];
    door.door.frame_material = s.materials[static_cast<std::size_t>(dr.wall)];
  }
  detail::wall_item poster;
  poster.is_door = false;
  poster.kind = distractor_kind::poster;
  poster.u = door.u;
  poster.width = detail::item_width(door);
  poster.height = 2.0;
  poster.bottom = 0.1;
  items.push_back(o.wall_case == hallway_case::flush_poster ? poster : door);
  detail::furnish_wall(s, rng, w, items, dr.wall, dr.skirting, dr.skirting_height);
  // stitching markers: small high-contrast squares every ~0.45 m
  for (double u = 1.2; u < L - 1.0; u += rng.uniform(0.4, 0.5)) {
    const wall_opening op = door_opening(door.door, door.u);
    if (u > op.u0 - 0.2 && u < op.u1 + 0.2) continue;
    const double sz = 0.15, z = rng.uniform(0.95, 1.25);
    const int black = s.add_material({{0.05, 0.05, 0.05}, finish::matte, 0.0, 0.05});
    const int colourful =
        s.add_material({{rng.uniform(0.2, 1.0), rng.uniform(0.2, 1.0), rng.uniform(0.0, 0.4)},
                        finish::matte,
                        0.0,
                        0.05});
    if (!o.markers) continue;
    const int id = s.new_instance();
    add_wall_panel(s, w, u - 0.5 * sz, u + 0.5 * sz, z - 0.5 * sz, z + 0.5 * sz, 0, 0.001, black,
                   surface_class::distractor, id, edge_kind::distractor);
    add_wall_panel(s, w, u - 0.25 * sz, u + 0.15 * sz, z - 0.2 * sz, z + 0.25 * sz, 0.001, 0.001,
                   colourful, surface_class::distractor, id, edge_kind::distractor);
    distractor_model dm;
    dm.instance = id;
    dm.kind = distractor_kind::poster;
    dm.outline = {w.at(u - 0.5 * sz, 0.001, z - 0.5 * sz), w.at(u + 0.5 * sz, 0.001, z - 0.5 * sz),
                  w.at(u + 0.5 * sz, 0.001, z + 0.5 * sz), w.at(u - 0.5 * sz, 0.001, z + 0.5 * sz)};
    s.distractors.push_back(dm);
  }
  const wall_frame opposite =
      make_wall(vec3d(-2, -W, 0), vec3d(L + 2, -W, 0), vec3d(0, 0, 0), H, 0.15);
  build_wall(s, opposite, {}, dr.wall2);
  const wall_frame back =
      make_wall(vec3d(-2, 4.0, 0), vec3d(L + 2, 4.0, 0), vec3d(0, 0, 0), H, 0.1);
  build_wall(s, back, {}, dr.wall2);
  add_light_tubes(s, vec3d(0.5, -0.5 * W, H), vec3d(L - 0.5, -0.5 * W, H), 4, 0.9, 2.5);
  sh.camera = pinhole_camerad::from_hfov(640, 480, deg2rad(60.0));
  const double step = 0.3, height = rng.uniform(0.75, 1.0);
  const double kk = o.reverse ? double(hallway_sweep_frames - 1 - k) : double(k);
  const double u = door.u - 0.5 * step * double(hallway_sweep_frames - 1) + step * kk;
  const vec3d eye = w.at(u, 0.68, height);
  sh.T_world_camera = camera_pose(eye, std::atan2(-w.n.y(), -w.n.x()), 0.0);
  sh.sensor = sensors::tof();
  sh.effects.blur_sigma = 0.6;
  sh.effects.noise_sigma = 2.0;
  sh.effects.exposure = rng.uniform(0.8, 1.2);  // the paper's frames differ in exposure (§5)
  if (o.exposure_per_frame) {
    random_engine ex(detail::mix_seed(seed, index, 44));
    sh.effects.exposure = ex.uniform(0.75, 1.25);
  }
  return sh;
}

/// hallway_sweep with the default options (a recessed coloured door, markers, one exposure per
/// sweep).
inline shot hallway_sweep(std::uint64_t seed, std::size_t index) {
  return hallway_sweep(seed, index, hallway_sweep_options{});
}

/// The options of sweep number `sweep` of the `hallway_cases` set: the case cycles with the sweep
/// (recessed door, same-colour recess, flush poster), markers are off for (sweep / 3) odd, the
/// exposure changes every frame for (sweep / 6) odd and the camera travels the other way for
/// (sweep / 12) odd, so 24 consecutive sweeps hold every combination once.
inline hallway_sweep_options hallway_cases_options(std::size_t sweep) {
  hallway_sweep_options o;
  o.wall_case = static_cast<hallway_case>(sweep % 3);
  o.markers = (sweep / 3) % 2 == 0;
  o.exposure_per_frame = (sweep / 6) % 2 == 1;
  o.reverse = (sweep / 12) % 2 == 1;
  return o;
}

/// hallway_sweep over all its variations (hallway_cases_options); index = sweep * 12 + frame.
inline shot hallway_cases(std::uint64_t seed, std::size_t index) {
  shot sh = hallway_sweep(seed, index, hallway_cases_options(index / hallway_sweep_frames));
  sh.preset = "hallway_cases";
  return sh;
}

/// Variations of demonstration. The defaults give demonstration's own shots, byte for byte.
struct demonstration_options {
  bool people = false;  ///< the demonstrating person, opening the part by its handle
};

}  // namespace presets

namespace detail {

/// A box of class surface_class::person spanning the segment a -> b (its x axis), `half_w`
/// half-thick in the other two directions (y horizontal where possible).
inline box limb_box(const vec3d& a, const vec3d& b, double half_w, int material, int instance) {
  vec3d x = b - a;
  const double len = x.norm();
  x = len > 1e-9 ? vec3d(x / len) : vec3d(vec3d::UnitZ());
  vec3d y = vec3d::UnitZ().cross(x);
  if (y.norm() < 1e-6) y = vec3d::UnitX().cross(x);
  y.normalize();
  mat3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return make_box(R, 0.5 * (a + b), vec3d(0.5 * len, half_w, half_w), material,
                  surface_class::person, instance);
}

/// A simple articulated person of boxes (two legs, torso, head, a hanging arm and an arm reaching
/// `hand`) standing on the floor at `feet` (z ignored), facing the hand. `rv` in [0, 1)^3 sets the
/// height (1.60-1.85 m) and the clothing colours. The body crouches (shoulder lowered, legs
/// shortened) when the hand is too low for a standing arm to reach. Adds a person_model.
inline void add_person(scene& s, const vec3d& feet, const vec3d& hand, std::array<double, 3> rv) {
  const int id = s.new_instance();
  const double height = 1.60 + 0.25 * rv[0];
  const int cloth = s.add_material(
      {{0.15 + 0.6 * rv[1], 0.15 + 0.5 * rv[2], 0.2 + 0.4 * rv[0]}, finish::matte, 0.05, 0.04});
  const int trousers = s.add_material({{0.12, 0.14, 0.2 + 0.3 * rv[2]}, finish::matte, 0.0, 0.05});
  const int skin = s.add_material({{0.85, 0.65, 0.52}, finish::matte, 0.0, 0.05});
  vec3d f = vec3d(hand.x() - feet.x(), hand.y() - feet.y(), 0);
  f = f.norm() > 1e-6 ? vec3d(f.normalized()) : vec3d(vec3d::UnitX());
  const vec3d side = vec3d::UnitZ().cross(f);  // the person's left
  const vec3d base(feet.x(), feet.y(), 0);
  const double arm = 0.42 * height, torso = 0.3 * height;
  double shoulder = 0.82 * height;
  const double reach = (vec3d(hand.x(), hand.y(), shoulder) - base).norm();
  if (hand.z() < shoulder && reach < arm)
    shoulder = std::max(0.75, hand.z() + std::sqrt(arm * arm - std::min(reach * reach, arm * arm)));
  else if (hand.z() < shoulder - arm)
    shoulder = std::max(0.75, hand.z() + 0.8 * arm);
  const double hip = std::max(0.25, shoulder - torso);
  mat3d R;
  R.col(0) = f;
  R.col(1) = side;
  R.col(2) = vec3d::UnitZ();
  for (double sg : {-1.0, 1.0})  // legs
    s.boxes.push_back(make_box(R, base + vec3d(0, 0, 0.5 * hip) + sg * 0.09 * side,
                               vec3d(0.07, 0.07, 0.5 * hip), trousers, surface_class::person, id));
  s.boxes.push_back(make_box(R, base + vec3d(0, 0, 0.5 * (hip + shoulder + 0.04)),
                             vec3d(0.11, 0.18, 0.5 * (shoulder + 0.04 - hip)), cloth,
                             surface_class::person, id));
  s.boxes.push_back(make_box(R, base + vec3d(0, 0, shoulder + 0.16) + 0.02 * f,
                             vec3d(0.1, 0.08, 0.11), skin, surface_class::person, id));
  const double hand_side = side.dot(hand - base) >= 0 ? 1.0 : -1.0;
  const vec3d reach_shoulder = base + vec3d(0, 0, shoulder) + hand_side * 0.22 * side;
  const vec3d other_shoulder = base + vec3d(0, 0, shoulder) - hand_side * 0.22 * side;
  s.boxes.push_back(limb_box(reach_shoulder, hand, 0.045, cloth, id));
  s.boxes.push_back(limb_box(other_shoulder,
                             other_shoulder - vec3d(0, 0, std::min(arm, shoulder - 0.05)), 0.045,
                             cloth, id));
  person_model pm;
  pm.instance = id;
  pm.hand = hand;
  pm.height = height;
  s.people.push_back(pm);
}

/// The demonstrator of a demonstration shot (demonstration_options::people): the hand on the
/// handle (or, without one, a point near the free edge at 1 m) of the moving part (scene::parts
/// number `moving_part`, or the first door when there is no such part); a door's demonstrator
/// stands 0.4 m beside the handle across the line of sight (on the side the closed panel's free
/// edge points to) and 0.15 m nearer the camera, a drawer's 0.4 m in front of it and 0.3 m beyond
/// the left or right end of its front (drawn from `prng`): the person moves with the part and
/// covers part of it.
inline void add_demonstrator(scene& s, std::size_t moving_part, const vec3d& eye,
                             random_engine& prng) {
  vec3d centre, hand, y_axis, normal;
  double half_width = 0.2, opened = 0;  // opened: the rotation about +z from closed, rad
  bool revolute = true;
  int instance = 0;
  if (moving_part < s.parts.size()) {
    const part_model* pm = &s.parts[moving_part];
    centre = pm->T_world_panel.translation();
    y_axis = pm->T_world_panel.linear().col(1);
    normal = pm->T_world_panel.linear().col(0);
    revolute = pm->revolute;
    instance = pm->instance;
    half_width = 0.5 * pm->size.y();
    opened = pm->revolute ? pm->state : 0.0;
    hand = centre + normal * 0.03;
    for (const box& b : s.boxes)
      if (b.instance == instance && b.cls == surface_class::handle)
        hand = b.T_world_box.translation();
    if (revolute && (centre - pm->T_world_joint.translation()).dot(y_axis) < 0) y_axis = -y_axis;
  } else if (!s.doors.empty()) {
    const door_model& d = s.doors.front();
    opened = d.signed_angle;
    centre = d.T_world_leaf.translation();
    y_axis = d.T_world_leaf.linear().col(1);
    normal = d.T_world_leaf.linear().col(0);
    const vec3d to_axis = d.axis_point - centre;
    if (vec3d(to_axis.x(), to_axis.y(), 0).dot(y_axis) > 0) y_axis = -y_axis;
    hand = d.has_handle_box ? d.T_world_handle.translation()
                            : vec3d(centre + (0.5 * d.leaf_size.y() - 0.07) * y_axis);
    if (!d.has_handle_box) hand.z() = 1.0;
  } else {
    return;
  }
  if (normal.dot(eye - centre) < 0) normal = -normal;
  const std::array<double, 3> rv = three(prng);
  if (!revolute) y_axis = prng.uniform01() < 0.5 ? y_axis : vec3d(-y_axis);
  const vec3d n_h = vec3d(normal.x(), normal.y(), 0).normalized();
  const vec3d y_h = vec3d(y_axis.x(), y_axis.y(), 0).normalized();
  // a door's demonstrator stands beside the free edge as the camera sees it: sideways to the
  // line of sight, on the side the closed panel's free edge points to, and a little nearer the
  // camera, so that an opened panel seen edge-on is not hidden behind the body
  const vec3d view = vec3d(centre.x() - eye.x(), centre.y() - eye.y(), 0).normalized();
  vec3d sideways = vec3d::UnitZ().cross(view);
  const vec3d y0 = Eigen::AngleAxisd(-opened, vec3d::UnitZ()) * y_h;
  if (sideways.dot(y0) < 0) sideways = -sideways;
  const vec3d feet = revolute ? vec3d(hand + 0.4 * sideways - 0.15 * view)
                              : vec3d(hand + 0.4 * n_h + (half_width + 0.3) * y_h);
  add_person(s, feet, hand, rv);
}

}  // namespace detail

namespace presets {

/// teaching-doors-drawers-ddd §VI: a static RGB-D camera watches one articulated part open from
/// closed to fully open over 16 frames. Sequence objects cycle through the paper's four test
/// objects: room door, kitchen cabinet (door), kitchen cabinet (drawer), nightstand, wardrobe.
/// With `o.people` the demonstrating person stands at the part and holds its handle in every
/// frame (detail::add_demonstrator; its own random stream, so the rest of the scene is the same
/// as without), and render() writes the person's pixels into frame::person_mask. index =
/// sequence * 16 + frame.
inline shot demonstration(std::uint64_t seed, std::size_t index, const demonstration_options& o) {
  const std::size_t seq = index / demonstration_frames, k = index % demonstration_frames;
  random_engine rng(detail::mix_seed(seed, seq, 5));
  shot sh = detail::new_shot("demonstration", seed, index, 105, static_cast<int>(seq),
                             static_cast<int>(k));
  scene& s = sh.world;
  const double H = 2.6, L = 5.0;
  const detail::dressing dr = detail::dress(s, rng);
  add_floor_and_ceiling(s, -3, L + 3, -5, 5, H, dr.floor, dr.ceiling);
  const wall_frame w = make_wall(vec3d(0, 0, 0), vec3d(L, 0, 0), vec3d(0, -1, 0), H, 0.15);
  const double f = double(k) / double(demonstration_frames - 1);
  const double ease = f * f * (3 - 2 * f);
  const int object = static_cast<int>(seq % 5);
  std::size_t moving_index = s.parts.size() + 1;  // the room door: not a furniture part
  vec3d target;
  double dist;
  if (object == 0) {
    detail::wall_item it;
    it.door = detail::random_door(rng, 0.0, 0.05);
    it.door.opens_towards = 1;
    it.door.glass = false;
    it.door.angle = ease * deg2rad(rng.uniform(70.0, 85.0));
    it.u = 0.5 * L;
    detail::furnish_wall(s, rng, w, {it}, dr.wall, dr.skirting, dr.skirting_height);
    target = w.at(0.5 * L, 0, 1.0);
    dist = rng.uniform(2.4, 2.9);
  } else {
    detail::furnish_wall(s, rng, w, {}, dr.wall, dr.skirting, dr.skirting_height);
    const furniture_kind kinds[5] = {
        furniture_kind::kitchen_cabinet, furniture_kind::kitchen_cabinet,
        furniture_kind::kitchen_cabinet, furniture_kind::nightstand, furniture_kind::wardrobe};
    const furniture_kind kind = kinds[object];
    const bool drawer = object == 2;
    const double angle = drawer ? 0.0 : ease * deg2rad(rng.uniform(75.0, 95.0));
    const double ext = drawer ? ease * rng.uniform(0.3, 0.4) : 0.0;
    const int moving = drawer ? 2 : 0;  // cabinet: doors 0, 1 then the drawer; others: door 0
    moving_index = s.parts.size() + static_cast<std::size_t>(moving);
    add_furniture(s, w, kind, 0.5 * L, angle, ext, detail::three(rng), moving);
    const double hgt =
        kind == furniture_kind::wardrobe ? 1.0 : (kind == furniture_kind::nightstand ? 0.3 : 0.5);
    target = w.at(0.5 * L, 0.4, hgt);
    dist = kind == furniture_kind::wardrobe ? rng.uniform(2.3, 2.8) : rng.uniform(1.5, 2.0);
  }
  add_light_tubes(s, vec3d(1, -1.5, H), vec3d(L - 1, -1.5, H), 2, 0.9, 2.5);
  const wall_frame back =
      make_wall(vec3d(-3, 4.0, 0), vec3d(L + 3, 4.0, 0), vec3d(0, 0, 0), H, 0.1);
  build_wall(s, back, {}, dr.wall2);
  sh.camera = pinhole_camerad();
  const double az = deg2rad(rng.uniform(-25.0, 25.0));
  const vec3d eye = vec3d(target.x(), 0, 0) + dist * (std::cos(az) * w.n + std::sin(az) * w.u) +
                    vec3d(0, 0, rng.uniform(1.1, 1.35));
  sh.T_world_camera = look_at(eye, target);
  sh.sensor = sensors::structured_light();
  sh.effects.blur_sigma = 0.5;
  sh.effects.noise_sigma = 1.5;
  if (o.people) {
    random_engine prng(detail::mix_seed(seed, seq, 55));
    detail::add_demonstrator(s, moving_index, eye, prng);
  }
  return sh;
}

/// demonstration with the default options (no people).
inline shot demonstration(std::uint64_t seed, std::size_t index) {
  return demonstration(seed, index, demonstration_options{});
}

/// demonstration with the demonstrating person (demonstration_options::people) and its mask.
inline shot demonstration_people(std::uint64_t seed, std::size_t index) {
  demonstration_options o;
  o.people = true;
  shot sh = demonstration(seed, index, o);
  sh.preset = "demonstration_people";
  return sh;
}

/// A robot driving towards a door: 20 frames from 3-4 m (diagonally) to 0.8 m in front of it, lens
/// at 0.74 m, heading at the door with a small wobble; structured-light depth. index = run * 20 +
/// frame.
inline shot approach(std::uint64_t seed, std::size_t index) {
  const std::size_t run = index / approach_frames, k = index % approach_frames;
  random_engine rng(detail::mix_seed(seed, run, 6));
  random_engine wob(detail::mix_seed(seed, index, 66));
  shot sh =
      detail::new_shot("approach", seed, index, 106, static_cast<int>(run), static_cast<int>(k));
  scene& s = sh.world;
  const double L = 10.0, H = rng.uniform(2.6, 2.9), W = rng.uniform(1.8, 2.4);
  const detail::dressing dr = detail::dress(s, rng);
  s.floor_reflectivity = rng.uniform(0.0, 0.2);
  add_floor_and_ceiling(s, -1, L + 1, -W - 5, 5, H, dr.floor, dr.ceiling);
  const wall_frame w = make_wall(vec3d(0, 0, 0), vec3d(L, 0, 0), vec3d(0, -1, 0), H, 0.15);
  auto items = detail::populate(rng, L, 0.5, 0.5, 0.2, false, 0.08);
  detail::wall_item target_door;
  target_door.door = detail::random_door(rng, 0.3, 0.08);
  target_door.u = 0.5 * L;
  // keep the target door free
  std::vector<detail::wall_item> kept{target_door};
  const double half = 0.5 * detail::item_width(target_door) + 0.3;
  for (const auto& it : items)
    if (std::abs(it.u - 0.5 * L) > half + 0.5 * detail::item_width(it)) kept.push_back(it);
  detail::furnish_wall(s, rng, w, kept, dr.wall, dr.skirting, dr.skirting_height);
  const wall_frame opposite =
      make_wall(vec3d(-1, -W, 0), vec3d(L + 1, -W, 0), vec3d(0, 0, 0), H, 0.15);
  build_wall(s, opposite, {}, dr.wall2);
  const wall_frame back =
      make_wall(vec3d(-1, 4.0, 0), vec3d(L + 1, 4.0, 0), vec3d(0, 0, 0), H, 0.1);
  build_wall(s, back, {}, dr.wall2);
  add_light_tubes(s, vec3d(1, -0.5 * W, H), vec3d(L - 1, -0.5 * W, H), 3, 0.9, 2.5);
  sh.camera = pinhole_camerad();
  // start in the corridor, diagonal to the door, end 0.8 m in front of it
  const vec3d door_c = w.at(0.5 * L, 0, 0);
  const double side = rng.uniform01() < 0.5 ? 1.0 : -1.0;
  const vec3d start = door_c + (W - 0.4) * w.n + side * rng.uniform(2.5, 3.5) * w.u;
  const vec3d end = door_c + 0.8 * w.n;
  const double f = double(k) / double(approach_frames - 1);
  vec3d pos = start + f * (end - start);
  pos.z() = 0.74;
  const vec3d look = door_c + vec3d(0, 0, 0.74) + (1.0 - f) * 0.3 * side * w.u;
  const vec3d dir = look - pos;
  const double pitch_wobble = deg2rad(wob.uniform(-1.0, 1.0));
  const double yaw_wobble = deg2rad(wob.uniform(-2.0, 2.0));
  sh.T_world_camera = camera_pose(pos, std::atan2(dir.y(), dir.x()) + yaw_wobble, pitch_wobble);
  sh.sensor = sensors::structured_light();
  sh.effects.blur_sigma = 0.6;
  sh.effects.noise_sigma = 2.0;
  return sh;
}

}  // namespace presets

namespace sequences {

/// The frames of demonstration number `sequence` (16 shots, closed to open).
inline std::vector<shot> demonstration(std::uint64_t seed, std::size_t sequence,
                                       const presets::demonstration_options& o = {}) {
  std::vector<shot> out;
  for (std::size_t k = 0; k < presets::demonstration_frames; ++k)
    out.push_back(presets::demonstration(seed, sequence * presets::demonstration_frames + k, o));
  return out;
}
/// The frames of hallway sweep number `sequence` (12 overlapping shots).
inline std::vector<shot> hallway_sweep(std::uint64_t seed, std::size_t sequence) {
  std::vector<shot> out;
  for (std::size_t k = 0; k < presets::hallway_sweep_frames; ++k)
    out.push_back(presets::hallway_sweep(seed, sequence * presets::hallway_sweep_frames + k));
  return out;
}
/// The frames of approach number `sequence` (20 shots).
inline std::vector<shot> approach(std::uint64_t seed, std::size_t sequence) {
  std::vector<shot> out;
  for (std::size_t k = 0; k < presets::approach_frames; ++k)
    out.push_back(presets::approach(seed, sequence * presets::approach_frames + k));
  return out;
}

}  // namespace sequences

}  // namespace doorgeom::synth
