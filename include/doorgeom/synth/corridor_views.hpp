// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// `corridor_door_views`: the corridor_lines scenes with the camera aimed at one closed door, as
/// in lsd-door-detection-indoor-vehicle §4 ("each [image] contains at least one door", seen along
/// or obliquely from a vehicle at robot height, Fig. 6).
///
/// The corridor_lines preset places the camera anywhere in the corridor, so most of its doors are
/// cut by the image border or too small for the paper's door model (D_ij >= 0.05 W_im). This
/// variant keeps the same scene (same seed and index give the same corridor) and re-poses the
/// camera: a closed side-wall door is picked, and the camera stands inside the corridor at robot
/// height (0.45-1.0 m), pitch 0-5 degrees, at a distance and viewing angle from which the whole
/// door frame is in view (oblique views of up to about 70 degrees from the wall normal are what a
/// corridor allows). Index parity keeps corridor_lines' sizes: 640x480 (even) and 640x320 (odd).
/// When no door of the scene can be framed, the shot is corridor_lines' own.

#include <cmath>
#include <cstdint>

#include "doorgeom/synth/presets.hpp"
#include "doorgeom/synth/render.hpp"

namespace doorgeom::synth {

namespace detail {

/// corridor_door_views' camera: re-poses `sh`'s camera (kept when no door can be framed) on a
/// closed side-wall door of its scene, drawn with a generator seeded by (seed, index).
inline void aim_at_closed_door(shot& sh, std::uint64_t seed, std::size_t index) {
  random_engine rng(detail::mix_seed(seed, index, 9001));
  const auto& doors = sh.world.doors;
  if (doors.empty()) return;
  const double hfov = 2 * std::atan2(sh.camera.width / 2.0, sh.camera.fx);
  const double vfov = 2 * std::atan2(sh.camera.height / 2.0, sh.camera.fy);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const auto& d = doors[rng.uniform_index(doors.size())];
    if (std::abs(d.signed_angle) > 1e-6) continue;  // closed doors only
    if (std::abs(d.wall.n.z()) > 1e-6 || std::abs(d.wall.n.x()) > 0.5) continue;  // side walls
    const double corridor_w = 2 * std::abs(d.wall.origin.y());
    vec3d c = vec3d::Zero(), top = vec3d::Zero();
    double half_w = 0, door_h = 0;
    for (const auto& p : d.frame_outline) c += p / 4.0;
    for (const auto& p : d.frame_outline) {
      door_h = std::max(door_h, p.z());
      half_w = std::max(half_w, std::abs((p - c).dot(d.wall.u)));
    }
    top = c;
    const double cam_h = rng.uniform(0.45, 1.0), pitch = deg2rad(rng.uniform(0.0, 5.0));
    // Distance at which the frame's top and bottom fit with a margin, then a bit more.
    const double up = std::tan(vfov / 2 + pitch) * 0.9, down = std::tan(vfov / 2 - pitch) * 0.9;
    if (!(down > 0)) continue;
    const double d_min = std::max((door_h - cam_h) / up, cam_h / down);
    const double dist = d_min * rng.uniform(1.0, 1.5) + half_w;
    // Viewing angle from the wall normal: frontal when the corridor is wide enough, else oblique.
    const double max_normal = corridor_w - 0.35;
    const double phi_min = dist <= max_normal ? 0.0 : std::acos(max_normal / dist);
    if (phi_min > deg2rad(72.0)) continue;
    const double phi = rng.uniform(phi_min, std::max(phi_min, deg2rad(72.0)));
    const double side = rng.uniform01() < 0.5 ? -1.0 : 1.0;
    const vec3d eye_xy = c + dist * (std::cos(phi) * d.wall.n + side * std::sin(phi) * d.wall.u);
    const vec3d eye(eye_xy.x(), eye_xy.y(), cam_h);
    // Stay inside the corridor's length (doors sit at least 0.5 m from its ends).
    const double along = (eye - d.wall.origin).dot(d.wall.u);
    if (along < 0.3 || along > d.wall.length - 0.3) continue;
    // The door's horizontal extent must fit in the horizontal field of view.
    const double half_angle = std::atan2(half_w * std::cos(phi), dist) + 0.05;
    if (half_angle > hfov / 2 * 0.9) continue;
    const vec3d to = vec3d(c.x(), c.y(), cam_h) - eye;
    const double yaw =
        std::atan2(to.y(), to.x()) + deg2rad(rng.uniform(-0.25, 0.25)) * (hfov / 2 - half_angle);
    sh.T_world_camera = camera_pose(eye, yaw, pitch, deg2rad(rng.uniform(-0.5, 0.5)));
    (void)top;
    return;
  }
}

}  // namespace detail

namespace presets {

inline shot corridor_door_views(std::uint64_t seed, std::size_t index) {
  shot sh = corridor_lines(seed, index);
  sh.preset = "corridor_door_views";
  detail::aim_at_closed_door(sh, seed, index);
  return sh;
}

}  // namespace presets

}  // namespace doorgeom::synth
