// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Hand-made organized test clouds for the cloud primitives and the door-leaf detector: a pinhole
// sensor (640x480, f = 525 px, level, y down) looking at a wall with a recessed door leaf, a floor,
// and a NaN "handle shadow" on the leaf. Depth noise follows a structured-light model
// (sigma_z = 1.2 mm + 1.9 mm (z - 0.4)^2, Nguyen et al. 2012), seeded.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include <doorgeom/core/cloud_view.hpp>
#include <doorgeom/core/random.hpp>

namespace doorgeom_test {

struct door_scene {
  int width = 640, height = 480;
  float f = 525.0f;
  float camera_height = 1.0f;  // lens above the floor, m
  float distance = 3.4f;       // to the wall, m
  float door_x = -0.2f;        // left edge of the leaf, camera x, m
  float door_width = 0.86f;
  float door_height = 1.985f;
  float recess = 0.04f;  // leaf behind the wall surface, m
  bool door = true;      // false: a plain wall (negative)
  bool handle = true;
  float handle_width = 0.12f, handle_height = 0.06f;  // the NaN shadow box
  float handle_floor = 1.05f;                         // its centre above the floor
  float handle_inset = 0.06f;                         // from the leaf's right edge to the box
  // A glass inlay without depth (NaN), in leaf coordinates: from the leaf's left edge and above
  // the floor, m (glass_x1 <= glass_x0: none).
  float glass_x0 = 0.0f, glass_x1 = 0.0f, glass_y0 = 0.0f, glass_y1 = 0.0f;
  float casing_width = 0.0f;    // frame face around the opening on the wall, m (0 = none)
  float casing_depth = 0.012f;  // how far the casing stands proud of the wall, m
  float noise_scale = 1.0f;     // 0 = noise-free
  std::uint64_t seed = 1;

  doorgeom::point_cloud render() const {
    doorgeom::point_cloud c;
    c.width = static_cast<std::size_t>(width);
    c.height = static_cast<std::size_t>(height);
    c.points.resize(c.width * c.height);
    doorgeom::random_engine rng(seed);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float floor_y = camera_height;  // y down
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) {
        const Eigen::Vector3f d((u - (width - 1) * 0.5f) / f, (v - (height - 1) * 0.5f) / f, 1.0f);
        float t = distance;  // wall z = distance
        Eigen::Vector3f p = d * t;
        bool on_leaf = false;
        if (door) {
          const float y_top = floor_y - door_height;
          const float tl = distance + recess;
          const Eigen::Vector3f q = d * tl;
          const bool in_open = p.x() >= door_x && p.x() <= door_x + door_width && p.y() >= y_top;
          if (in_open && q.x() >= door_x && q.x() <= door_x + door_width && q.y() >= y_top) {
            p = q;
            t = tl;
            on_leaf = true;
          } else if (in_open) {
            p = Eigen::Vector3f(nan, nan, nan);  // jamb, not modelled
          }
          if (!on_leaf && casing_width > 0.0f) {
            const float tc = distance - casing_depth;
            const Eigen::Vector3f k = d * tc;
            const bool in_casing = k.x() >= door_x - casing_width &&
                                   k.x() <= door_x + door_width + casing_width &&
                                   k.y() >= y_top - casing_width;
            const bool in_opening = k.x() > door_x && k.x() < door_x + door_width && k.y() > y_top;
            if (in_casing && !in_opening) {
              p = k;
              t = tc;
            }
          }
        }
        if (d.y() > 0.0f) {  // floor
          const float tf = floor_y / d.y();
          if (tf < t) {
            p = d * tf;
            t = tf;
            on_leaf = false;
          }
        }
        if (on_leaf && glass_x1 > glass_x0) {
          const float gx = p.x() - door_x, gy = floor_y - p.y();
          if (gx >= glass_x0 && gx <= glass_x1 && gy >= glass_y0 && gy <= glass_y1)
            p = Eigen::Vector3f(nan, nan, nan);
        }
        if (on_leaf && handle) {
          const float hx1 = door_x + door_width - handle_inset, hx0 = hx1 - handle_width;
          const float hy = floor_y - handle_floor;
          if (p.x() >= hx0 && p.x() <= hx1 && std::abs(p.y() - hy) <= handle_height * 0.5f)
            p = Eigen::Vector3f(nan, nan, nan);
        }
        if (noise_scale > 0.0f && std::isfinite(p.z())) {
          const float sz = noise_scale * (0.0012f + 0.0019f * (p.z() - 0.4f) * (p.z() - 0.4f));
          p *= (p.z() + rng.normal<float>(0.0f, sz)) / p.z();
        }
        c.points[static_cast<std::size_t>(v * width + u)] = p;
      }
    return c;
  }
};

/// n points on the plane z = z0 on a jittered grid of spacing s (unorganized).
inline std::vector<Eigen::Vector3f> plane_patch(int nx, int ny, float s, float z0,
                                                std::uint64_t seed = 3, float noise = 0.0f) {
  doorgeom::random_engine rng(seed);
  std::vector<Eigen::Vector3f> pts;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      pts.emplace_back(i * s + rng.uniform<float>(-0.1f, 0.1f) * s,
                       j * s + rng.uniform<float>(-0.1f, 0.1f) * s,
                       z0 + (noise > 0 ? rng.normal<float>(0.0f, noise) : 0.0f));
  return pts;
}

}  // namespace doorgeom_test
