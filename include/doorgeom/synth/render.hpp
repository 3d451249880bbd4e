// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Rendering a synthetic scene with a pinhole camera at any pose: exact per-pixel depth by ray
/// casting against the scene's boxes, a shaded RGB and grayscale image, an organized point cloud,
/// per-pixel class and instance labels, and the frame's full ground truth (doors, distractors,
/// articulated parts, visible line segments with occlusion).
///
/// \code
/// auto frame = doorgeom::synth::render(doorgeom::synth::presets::corridor_lines(seed, index));
/// // frame.gray, frame.rgb, frame.depth (metres, NaN = missing), frame.cloud, frame.truth
/// \endcode
///
/// Ray casting: one ray per pixel centre through the camera centre, exact slab intersection with
/// every box whose projection covers the pixel's 16 x 16 tile (boxes are binned per frame by the
/// bounding rectangle of their near-plane-clipped projection). Depth is the hit's z in the camera
/// frame (not the range along the ray), so depth_to_cloud(frame.depth, frame.depth_camera)
/// reproduces the hit points.
///
/// Shading (linear radiance, then 8 bits): albedo with procedural texture x (ambient + a floor
/// bounce term on downward-facing surfaces + sum over point lights of max(0, n.l) /
/// (1 + (d / falloff)^2)), a Blinn-Phong highlight on glossy and
/// metal surfaces, glass blended with what lies behind it, an optional mirror reflection of the
/// floor, then vignetting, Gaussian blur and Gaussian noise (image_effects). No cast shadows.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "doorgeom/core/camera.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/synth/scene.hpp"
#include "doorgeom/synth/sensors.hpp"

namespace doorgeom::synth {

using pinhole_camerad = ::doorgeom::pinhole_camera<double>;

/// An 8-bit RGB pixel (image<rgb8> is interleaved RGB, 3 bytes per pixel).
struct rgb8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};
static_assert(sizeof(rgb8) == 3, "rgb8 must be 3 bytes");

/// Image formation effects applied after shading.
struct image_effects {
  double exposure = 1.0;     ///< 8-bit value = 255 * exposure * radiance
  double blur_sigma = 0.0;   ///< Gaussian blur, px
  double noise_sigma = 0.0;  ///< additive Gaussian noise, 8-bit levels
  double vignetting = 0.0;   ///< relative brightness loss at the image corners
};

/// Everything needed to render one frame: a scene, a camera and its pose, a sensor, effects.
/// Presets return these; edit any field before rendering.
struct shot {
  std::string preset;          ///< preset name ("" for hand-made shots)
  std::uint64_t seed = 0;      ///< preset seed
  std::size_t index = 0;       ///< preset index
  int sequence = -1;           ///< sequence number, -1 for single frames
  int frame_in_sequence = -1;  ///< frame number in the sequence
  scene world;                 ///< the scene
  pinhole_camerad camera;      ///< colour camera intrinsics
  isometry3d T_world_camera =
      isometry3d::Identity();    ///< colour camera pose (x right, y down, z forward)
  sensor_model sensor;           ///< depth sensor
  image_effects effects;         ///< image formation
  std::uint64_t noise_seed = 0;  ///< seed of image noise and sensor noise
};

/// The same shot with the colour camera's resolution scaled by `factor` (same field of view):
/// quick previews and fast tests. The ToF depth camera keeps its own resolution.
inline shot scaled(shot sh, double factor) {
  DOORGEOM_CHECK(factor > 0 && std::isfinite(factor), "scaled: factor must be finite and > 0");
  pinhole_camerad& c = sh.camera;
  c.width = std::max(1, static_cast<int>(std::lround(c.width * factor)));
  c.height = std::max(1, static_cast<int>(std::lround(c.height * factor)));
  c.fx *= factor;
  c.fy *= factor;
  c.cx = (c.cx + 0.5) * factor - 0.5;
  c.cy = (c.cy + 0.5) * factor - 0.5;
  return sh;
}

/// What to compute.
struct render_options {
  bool images = true;               ///< rgb and gray
  bool depth = true;                ///< depth and cloud
  bool labels = true;               ///< class and instance images
  bool segments = true;             ///< ground-truth line segments
  bool noise_free = false;          ///< skip image blur/noise/vignetting and sensor noise/dropouts
  double min_segment_length = 5.0;  ///< shortest ground-truth segment kept, px
};

/// A ground-truth line segment: the visible part of a feature edge in the image.
struct segment_truth {
  segment<double> seg;  ///< endpoints, px
  edge_kind kind = edge_kind::door_leaf;
  int instance = 0;                 ///< object (0 = scenery)
  double depth_a = 0, depth_b = 0;  ///< z of the endpoints, m
  double contrast =
      0;  ///< mean |intensity step| across the segment in the noise-free gray image, 8-bit levels
};

/// A door as seen in one frame (camera frame, pixels).
struct door_truth {
  int instance = 0;
  double leaf_width = 0, leaf_height = 0, leaf_thickness = 0, recess = 0;
  bool has_leaf = true, has_frame = true, glass = false;
  handle_kind handle = handle_kind::none;
  hinge_side hinge = hinge_side::left;
  int opens_towards = -1;
  bool open = false;                      ///< angle > 1 degree
  double angle = 0;                       ///< theta >= 0, rad
  double signed_angle = 0;                ///< rotation about the world's +z from closed, rad
  polygon<double> doorway_px;             ///< clear opening (near-plane clipped, not image clipped)
  polygon<double> frame_px;               ///< outer frame outline
  polygon<double> leaf_px;                ///< leaf front face
  std::array<vec3d, 4> doorway_camera{};  ///< clear opening corners (bl, br, tr, tl), camera frame
  isometry3d T_camera_leaf =
      isometry3d::Identity();            ///< leaf box: x = normal, y = width, z = height
  vec3d leaf_size = vec3d::Zero();       ///< (thickness, width, height)
  vec3d axis_point = vec3d::Zero();      ///< hinge axis point (floor level), camera frame
  vec3d axis_direction = vec3d::Zero();  ///< hinge axis direction (world up), camera frame
  bool has_handle = false;
  isometry3d T_camera_handle = isometry3d::Identity();
  vec3d handle_size = vec3d::Zero();
  std::array<double, 4> handle_bbox_px{{0, 0, 0, 0}};  ///< x0 y0 x1 y1 of the projected handle box
  std::size_t leaf_pixels = 0;   ///< pixels labelled door_leaf/glass/handle of this door
  std::size_t frame_pixels = 0;  ///< pixels labelled door_frame of this door
};

struct distractor_truth {
  int instance = 0;
  distractor_kind kind = distractor_kind::poster;
  polygon<double> outline_px;
  std::size_t pixels = 0;
};

/// An articulated furniture part in one frame (teaching-doors-drawers-ddd §II).
struct part_truth {
  int instance = 0;
  std::string furniture;
  bool revolute = true;
  isometry3d T_camera_panel = isometry3d::Identity();  ///< ^C T_B
  vec3d size = vec3d::Zero();                          ///< s
  isometry3d T_camera_joint = isometry3d::Identity();  ///< ^C T_A
  double state = 0;                                    ///< theta (rad) or extension (m)
  int opening_direction = 1;                           ///< o
  polygon<double> front_px;                            ///< panel front face
  std::size_t pixels = 0;
};

struct frame_truth {
  std::string preset;
  std::uint64_t seed = 0;
  std::size_t index = 0;
  int sequence = -1;
  int frame_in_sequence = -1;
  pinhole_camerad camera;
  isometry3d T_world_camera = isometry3d::Identity();
  sensor_kind sensor = sensor_kind::ideal;
  pinhole_camerad depth_camera;
  isometry3d T_camera_depth = isometry3d::Identity();
  std::vector<door_truth> doors;
  std::vector<distractor_truth> distractors;
  std::vector<part_truth> parts;
  std::vector<segment_truth> segments;
  bool people = false;            ///< the scene has people (scene::people)
  std::size_t person_pixels = 0;  ///< pixels labelled surface_class::person
};

/// A rendered frame.
struct frame {
  pinhole_camerad camera;  ///< colour camera
  isometry3d T_world_camera = isometry3d::Identity();
  image<rgb8> rgb;               ///< colour image
  image<std::uint8_t> gray;      ///< BT.601 luminance of the same image
  pinhole_camerad depth_camera;  ///< camera of `depth` (the colour camera unless tof)
  isometry3d T_camera_depth = isometry3d::Identity();  ///< depth camera in the colour camera frame
  image<float> depth;                                  ///< z in metres, NaN = no measurement
  point_cloud cloud;                ///< organized, depth camera frame, NaN = missing
  image<std::uint8_t> label;        ///< surface_class per pixel (colour camera)
  image<std::uint16_t> instance;    ///< object id per pixel (colour camera)
  image<float> exact_depth;         ///< exact z per colour pixel (before the sensor model)
  image<std::uint8_t> person_mask;  ///< 255 where a person is seen, else 0 (colour camera);
                                    ///< empty when the scene has no people (scene::people)
  frame_truth truth;
};

namespace detail {

/// A box prepared for casting rays from one camera centre: the camera centre and the rotation
/// into box coordinates.
struct cast_box {
  mat3d R_box_camera;  ///< camera-frame vectors to box coordinates
  vec3d origin_box;    ///< camera centre in box coordinates
  vec3d half;
  int index = 0;          ///< index into scene::boxes
  bool mirrored = false;  ///< mirror image below the floor (reflections)
  // the same as plain arrays for the inner loop (fast also in unoptimised builds)
  double r[9] = {};  ///< R_box_camera, row-major
  double o[3] = {};  ///< origin_box
  double h[3] = {};  ///< half
  void pack() {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r[3 * i + j] = R_box_camera(i, j);
      o[i] = origin_box[i];
      h[i] = half[i];
    }
  }
};

struct hit {
  double t = std::numeric_limits<double>::infinity();  ///< z of the hit (ray direction has z = 1)
  int item = -1;                                       ///< index into view::items
  int axis = 0;
  int sign = 1;
};

/// Slab test of the ray t * d (camera frame, d.z() = 1) against a box for t in (t_min, best.t).
inline bool intersect(const cast_box& b, const double* d, double t_min, double t_max, double& t_hit,
                      int& axis, int& sign) noexcept {
  const double db[3] = {b.r[0] * d[0] + b.r[1] * d[1] + b.r[2] * d[2],
                        b.r[3] * d[0] + b.r[4] * d[1] + b.r[5] * d[2],
                        b.r[6] * d[0] + b.r[7] * d[1] + b.r[8] * d[2]};
  double t0 = t_min, t1 = t_max;
  int ax = -1, sg = 0;
  for (int i = 0; i < 3; ++i) {
    const double o = b.o[i], h = b.h[i], di = db[i];
    if (std::abs(di) < 1e-14) {
      if (o < -h || o > h) return false;
      continue;
    }
    const double inv = 1.0 / di;
    double ta = (-h - o) * inv, tb = (h - o) * inv;
    int s_enter = di > 0 ? -1 : 1;
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) {
      t0 = ta;
      ax = i;
      sg = s_enter;
    }
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  if (ax < 0) return false;  // the ray starts inside the box: ignored
  t_hit = t0;
  axis = ax;
  sign = sg;
  return true;
}

/// Boxes binned into screen tiles for one camera.
struct view {
  static constexpr int tile = 16;
  pinhole_camerad camera;
  isometry3d T_world_camera = isometry3d::Identity();
  isometry3d T_camera_world = isometry3d::Identity();
  std::vector<cast_box> items;
  int tiles_x = 0, tiles_y = 0;
  std::vector<std::uint32_t> offsets;  ///< per tile, into bins (size tiles + 1)
  std::vector<std::uint32_t> bins;     ///< item indices

  void add_items(const scene& s, bool mirrored) {
    const mat3d M = vec3d(1, 1, -1).asDiagonal();
    for (std::size_t i = 0; i < s.boxes.size(); ++i) {
      const box& b = s.boxes[i];
      if (mirrored && b.cls == surface_class::floor) continue;
      mat3d R = b.T_world_box.linear();
      vec3d c = b.T_world_box.translation();
      if (mirrored) {
        R = M * R;
        c = M * c;
      }
      cast_box cb;
      const mat3d R_camera_box = T_camera_world.linear() * R;
      const vec3d c_camera = T_camera_world * c;
      cb.R_box_camera = R_camera_box.transpose();
      cb.origin_box = -(cb.R_box_camera * c_camera);
      cb.half = b.half;
      cb.index = static_cast<int>(i);
      cb.mirrored = mirrored;
      cb.pack();
      items.push_back(cb);
    }
  }

  /// Bounding rectangle (pixels) of an item's projection after clipping at z = near; false when
  /// the box lies entirely behind the near plane.
  bool screen_rect(const cast_box& b, double& x0, double& y0, double& x1, double& y1) const {
    const double near_z = 1e-4;
    const mat3d R = b.R_box_camera.transpose();  // box -> camera
    const vec3d c = -(R * b.origin_box);         // box centre in camera
    std::array<vec3d, 8> p;
    for (int k = 0; k < 8; ++k) {
      const vec3d o((k & 1) ? b.half.x() : -b.half.x(), (k & 2) ? b.half.y() : -b.half.y(),
                    (k & 4) ? b.half.z() : -b.half.z());
      p[static_cast<std::size_t>(k)] = c + R * o;
    }
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -std::numeric_limits<double>::infinity();
    bool any = false;
    auto take = [&](const vec3d& q) {
      const double u = camera.fx * q.x() / q.z() + camera.cx,
                   v = camera.fy * q.y() / q.z() + camera.cy;
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
      any = true;
    };
    for (const vec3d& q : p)
      if (q.z() >= near_z) take(q);
    for (int k = 0; k < 8; ++k)
      for (int bit = 1; bit < 8; bit <<= 1) {
        if (k & bit) continue;
        const vec3d& a = p[static_cast<std::size_t>(k)];
        const vec3d& e = p[static_cast<std::size_t>(k | bit)];
        if ((a.z() < near_z) != (e.z() < near_z)) {
          const double f = (near_z - a.z()) / (e.z() - a.z());
          take(a + f * (e - a));
        }
      }
    return any;
  }

  void build(const scene& s, const pinhole_camerad& cam, const isometry3d& T_wc, bool with_mirror) {
    camera = cam;
    T_world_camera = T_wc;
    T_camera_world = T_wc.inverse();
    items.clear();
    add_items(s, false);
    if (with_mirror) add_items(s, true);
    tiles_x = (cam.width + tile - 1) / tile;
    tiles_y = (cam.height + tile - 1) / tile;
    const std::size_t n_tiles =
        static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y);
    std::vector<std::array<int, 4>> rects(items.size());
    std::vector<std::uint32_t> counts(n_tiles + 1, 0);
    for (std::size_t i = 0; i < items.size(); ++i) {
      double x0, y0, x1, y1;
      std::array<int, 4>& r = rects[i];
      r = {1, 1, 0, 0};
      if (!screen_rect(items[i], x0, y0, x1, y1)) continue;
      const double lim = 1e7;
      x0 = std::clamp(x0, -lim, lim) - 1.0;
      x1 = std::clamp(x1, -lim, lim) + 1.0;
      y0 = std::clamp(y0, -lim, lim) - 1.0;
      y1 = std::clamp(y1, -lim, lim) + 1.0;
      const int tx0 = std::max(0, static_cast<int>(std::floor(x0 / tile)));
      const int ty0 = std::max(0, static_cast<int>(std::floor(y0 / tile)));
      const int tx1 = std::min(tiles_x - 1, static_cast<int>(std::floor(x1 / tile)));
      const int ty1 = std::min(tiles_y - 1, static_cast<int>(std::floor(y1 / tile)));
      r = {tx0, ty0, tx1, ty1};
      for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx)
          ++counts[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x) +
                   static_cast<std::size_t>(tx)];
    }
    offsets.assign(n_tiles + 1, 0);
    for (std::size_t t = 0; t < n_tiles; ++t) offsets[t + 1] = offsets[t] + counts[t];
    bins.assign(offsets[n_tiles], 0);
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::array<int, 4>& r = rects[i];
      for (int ty = r[1]; ty <= r[3]; ++ty)
        for (int tx = r[0]; tx <= r[2]; ++tx)
          bins[fill[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x) +
                    static_cast<std::size_t>(tx)]++] = static_cast<std::uint32_t>(i);
    }
  }

  /// Unnormalised ray direction (z = 1) through pixel (u, v), camera frame.
  vec3d ray(double u, double v) const {
    return vec3d((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
  }

  /// Nearest hit of the ray through pixel position (u, v) with t in (t_min, inf), skipping item
  /// `skip` and items of the other kind (direct / mirrored).
  hit cast(double u, double v, const vec3d& d, double t_min, int skip, bool mirrored) const {
    hit h;
    const int tx = std::clamp(static_cast<int>(std::floor((u + 0.5) / tile)), 0, tiles_x - 1);
    const int ty = std::clamp(static_cast<int>(std::floor((v + 0.5) / tile)), 0, tiles_y - 1);
    const std::size_t t = static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x) +
                          static_cast<std::size_t>(tx);
    const double dd[3] = {d.x(), d.y(), d.z()};
    const std::uint32_t* bin = bins.data();
    const cast_box* it = items.data();
    for (std::uint32_t k = offsets[t]; k < offsets[t + 1]; ++k) {
      const std::uint32_t i = bin[k];
      const cast_box& b = it[i];
      if (b.mirrored != mirrored || static_cast<int>(i) == skip) continue;
      double th;
      int ax, sg;
      if (intersect(b, dd, t_min, h.t, th, ax, sg)) {
        h.t = th;
        h.item = static_cast<int>(i);
        h.axis = ax;
        h.sign = sg;
      }
    }
    return h;
  }
};

/// Approximately standard normal deviate for image noise: the Irwin-Hall sum of four uniforms
/// (one 64-bit draw split into four 16-bit parts), scaled to unit variance; cheaper than
/// Box-Muller and bounded to +-3.46 sigma.
inline double fast_normal(random_engine& rng) noexcept {
  const std::uint64_t u = rng();
  const double sum = double(u & 0xFFFFu) + double((u >> 16) & 0xFFFFu) +
                     double((u >> 32) & 0xFFFFu) + double((u >> 48) & 0xFFFFu);
  return (sum / 65536.0 - 2.0) * 1.7320508075688772;
}

inline std::uint64_t hash3(std::int64_t x, std::int64_t y, std::int64_t z) noexcept {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^
                    static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull;
  return splitmix64(h);
}

/// Smooth value noise in [0, 1) at point p / scale.
inline double value_noise(const vec3d& p, double scale) noexcept {
  const vec3d q = p / scale;
  const double fx = std::floor(q.x()), fy = std::floor(q.y()), fz = std::floor(q.z());
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy),
             iz = static_cast<std::int64_t>(fz);
  auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  const double tx = smooth(q.x() - fx), ty = smooth(q.y() - fy), tz = smooth(q.z() - fz);
  double acc = 0;
  for (int k = 0; k < 8; ++k) {
    const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
    const double w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dz ? tz : 1 - tz);
    acc += w * double(hash3(ix + dx, iy + dy, iz + dz) >> 11) * 0x1.0p-53;
  }
  return acc;
}

/// Surface point hit by a ray, in world coordinates, with its normal and material.
struct surface_point {
  vec3d p = vec3d::Zero();
  vec3d n = vec3d::UnitZ();
  const box* b = nullptr;
};

inline surface_point surface_at(const scene& s, const view& v, const hit& h, const vec3d& d) {
  surface_point sp;
  const cast_box& cb = v.items[static_cast<std::size_t>(h.item)];
  sp.b = &s.boxes[static_cast<std::size_t>(cb.index)];
  vec3d p = v.T_world_camera * vec3d(h.t * d);
  vec3d n = sp.b->T_world_box.linear().col(h.axis) * double(h.sign);
  if (cb.mirrored) {
    // the mirror image's surface point is the real point reflected in the floor plane z = 0
    p.z() = -p.z();
  }
  sp.p = p;
  sp.n = n;
  return sp;
}

/// Linear radiance of a surface point seen from `eye` (no transparency, no reflection).
inline colour shade_point(const scene& s, const surface_point& sp, const vec3d& eye) {
  const material& m = s.materials[static_cast<std::size_t>(sp.b->material)];
  if (m.kind == finish::emissive) return m.albedo;
  double tex = 1.0;
  if (m.texture > 0) tex = 1.0 + m.texture * (2.0 * value_noise(sp.p, m.texture_scale) - 1.0);
  const vec3d view_dir = (eye - sp.p).normalized();
  vec3d n = sp.n;
  if (n.dot(view_dir) < 0) n = -n;
  double diffuse = s.ambient + s.bounce * std::max(0.0, -n.z()), spec = 0;
  const double ks = m.kind == finish::metal ? 0.9 : (m.kind == finish::glossy ? 0.12 : 0.0);
  for (const light& l : s.lights) {
    vec3d L = l.position - sp.p;
    const double dist = L.norm();
    if (!(dist > 1e-9)) continue;
    L /= dist;
    const double fall = l.intensity / (1.0 + (dist / l.falloff) * (dist / l.falloff));
    const double ndl = n.dot(L);
    if (ndl <= 0) continue;
    diffuse += fall * ndl;
    if (ks > 0) {
      const vec3d hv = (L + view_dir).normalized();
      double p = std::max(0.0, n.dot(hv));  // Blinn-Phong exponent 32 by squaring
      p *= p;
      p *= p;
      p *= p;
      p *= p;
      p *= p;
      spec += fall * ks * p;
    }
  }
  const double kd = m.kind == finish::metal ? 0.45 : 1.0;
  return {m.albedo.r * tex * kd * diffuse + spec, m.albedo.g * tex * kd * diffuse + spec,
          m.albedo.b * tex * kd * diffuse + spec};
}

/// Near-plane clipped projection of a planar polygon given in the camera frame.
template <std::size_t N>
inline polygon<double> project_polygon(const pinhole_camerad& cam,
                                       const std::array<vec3d, N>& pts_camera) {
  const double near_z = 0.01;
  std::vector<vec3d> in(pts_camera.begin(), pts_camera.end()), out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const vec3d& a = in[i];
    const vec3d& b = in[(i + 1) % in.size()];
    const bool ia = a.z() >= near_z, ib = b.z() >= near_z;
    if (ia) out.push_back(a);
    if (ia != ib) out.push_back(a + (near_z - a.z()) / (b.z() - a.z()) * (b - a));
  }
  polygon<double> px;
  for (const vec3d& q : out)
    px.emplace_back(cam.fx * q.x() / q.z() + cam.cx, cam.fy * q.y() / q.z() + cam.cy);
  return px;
}

template <std::size_t N>
inline std::array<vec3d, N> to_camera(const isometry3d& T_cw, const std::array<vec3d, N>& w) {
  std::array<vec3d, N> c;
  for (std::size_t i = 0; i < N; ++i) c[i] = T_cw * w[i];
  return c;
}

inline std::array<vec3d, 8> box_corners(const isometry3d& T, const vec3d& size) {
  std::array<vec3d, 8> c;
  for (int k = 0; k < 8; ++k)
    c[static_cast<std::size_t>(k)] =
        T * vec3d(((k & 1) ? 0.5 : -0.5) * size.x(), ((k & 2) ? 0.5 : -0.5) * size.y(),
                  ((k & 4) ? 0.5 : -0.5) * size.z());
  return c;
}

/// Bilinear sample of a float image with clamping at the border.
inline double bilinear(const std::vector<float>& img, int w, int h, double x, double y) {
  x = std::clamp(x, 0.0, double(w - 1));
  y = std::clamp(y, 0.0, double(h - 1));
  const int x0 = std::min(static_cast<int>(x), w - 2 < 0 ? 0 : w - 2);
  const int y0 = std::min(static_cast<int>(y), h - 2 < 0 ? 0 : h - 2);
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int xx, int yy) {
    return double(img[static_cast<std::size_t>(yy) * static_cast<std::size_t>(w) +
                      static_cast<std::size_t>(xx)]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) +
         fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
}

/// Visible parts of the scene's feature edges as image segments (occlusion by ray casting).
inline void visible_segments(const scene& s, const view& v, const std::vector<float>& luminance,
                             double min_length, std::vector<segment_truth>& out) {
  const pinhole_camerad& cam = v.camera;
  const int w = cam.width, h = cam.height;
  const vec3d eye = v.T_world_camera.translation();
  const double near_z = 0.05;
  for (const feature_edge& e : s.edges) {
    const vec3d mid = 0.5 * (e.a + e.b);
    const bool f1 = e.n1.dot(eye - mid) > 1e-9;
    const bool f2 = e.n2.squaredNorm() > 0 && e.n2.dot(eye - mid) > 1e-9;
    if (!f1 && !f2) continue;
    vec3d a = v.T_camera_world * e.a, b = v.T_camera_world * e.b;
    if (a.z() < near_z && b.z() < near_z) continue;
    if (a.z() < near_z) a = a + (near_z - a.z()) / (b.z() - a.z()) * (b - a);
    if (b.z() < near_z) b = b + (near_z - b.z()) / (a.z() - b.z()) * (a - b);
    const vec2d pa(cam.fx * a.x() / a.z() + cam.cx, cam.fy * a.y() / a.z() + cam.cy);
    const vec2d pb(cam.fx * b.x() / b.z() + cam.cx, cam.fy * b.y() / b.z() + cam.cy);
    const double len = (pb - pa).norm();
    if (!(len >= min_length) || len > 1e6) continue;
    const int n = static_cast<int>(std::ceil(len / 0.5)) + 1;
    int run_start = -1;
    vec2d first_px = vec2d::Zero(), last_px = vec2d::Zero();
    double first_z = 0, last_z = 0;
    auto flush = [&]() {
      if (run_start < 0) return;
      run_start = -1;
      if ((last_px - first_px).norm() < min_length) return;
      segment_truth st;
      st.seg = segment<double>(first_px, last_px);
      st.kind = e.kind;
      st.instance = e.instance;
      st.depth_a = first_z;
      st.depth_b = last_z;
      // contrast: intensity step across the segment at a few places along it
      const vec2d dir = (last_px - first_px).normalized();
      const vec2d nrm(-dir.y(), dir.x());
      double acc = 0;
      int cnt = 0;
      for (int k = 1; k <= 7; ++k) {
        const vec2d q = first_px + (double(k) / 8.0) * (last_px - first_px);
        const vec2d qa = q + 1.5 * nrm, qb = q - 1.5 * nrm;
        acc += std::abs(bilinear(luminance, w, h, qa.x(), qa.y()) -
                        bilinear(luminance, w, h, qb.x(), qb.y()));
        ++cnt;
      }
      st.contrast = acc / cnt;
      out.push_back(st);
    };
    for (int i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : double(i) / double(n - 1);
      // point on the 3-D edge whose projection is a fraction f along the image segment
      const vec2d q = pa + f * (pb - pa);
      const vec3d d = v.ray(q.x(), q.y());
      // intersect the ray t*d with the 3-D line a + s (b - a): least squares in s
      // a + s (b - a) is parallel to d where (a x d) + s ((b - a) x d) = 0
      const vec3d ab = b - a;
      const vec3d abd = ab.cross(d);
      const double denom = abd.squaredNorm();
      double z;
      if (denom > 1e-18) {
        const double sp = -(a.cross(d)).dot(abd) / denom;
        const vec3d P = a + std::clamp(sp, 0.0, 1.0) * ab;
        z = P.z();
      } else {
        z = a.z() + f * (b.z() - a.z());
      }
      bool visible = q.x() >= 0 && q.y() >= 0 && q.x() <= w - 1 && q.y() <= h - 1 && z >= near_z;
      if (visible) {
        const hit hh = v.cast(q.x(), q.y(), d, 1e-6, -1, false);
        const double tol = 2e-3 + 2e-3 * z;
        visible = !(hh.t < z - tol);
      }
      if (visible) {
        if (run_start < 0) {
          run_start = i;
          first_px = q;
          first_z = z;
        }
        last_px = q;
        last_z = z;
      } else {
        flush();
      }
    }
    flush();
  }
}

}  // namespace detail

/// Ray-cast the exact depth samples of a camera at a pose (`supersample` x `supersample` rays per
/// pixel, row-major at the supersampled resolution).
inline std::vector<depth_sample> cast_depth(const scene& s, const pinhole_camerad& cam,
                                            const isometry3d& T_world_camera, int supersample = 1) {
  DOORGEOM_CHECK(supersample >= 1, "cast_depth: supersample must be >= 1");
  pinhole_camerad c2 = cam;
  c2.width = cam.width * supersample;
  c2.height = cam.height * supersample;
  c2.fx = cam.fx * supersample;
  c2.fy = cam.fy * supersample;
  c2.cx = (cam.cx + 0.5) * supersample - 0.5;
  c2.cy = (cam.cy + 0.5) * supersample - 0.5;
  detail::view v;
  v.build(s, c2, T_world_camera, false);
  std::vector<depth_sample> out(static_cast<std::size_t>(c2.width) *
                                static_cast<std::size_t>(c2.height));
  for (int y = 0; y < c2.height; ++y)
    for (int x = 0; x < c2.width; ++x) {
      const vec3d d = v.ray(x, y);
      const detail::hit h = v.cast(x, y, d, 1e-6, -1, false);
      depth_sample& ds = out[static_cast<std::size_t>(y) * static_cast<std::size_t>(c2.width) +
                             static_cast<std::size_t>(x)];
      if (h.item < 0) continue;
      const detail::cast_box& cb = v.items[static_cast<std::size_t>(h.item)];
      const box& b = s.boxes[static_cast<std::size_t>(cb.index)];
      ds.z = static_cast<float>(h.t);
      const vec3d n_cam = cb.R_box_camera.row(h.axis).transpose();
      ds.cos_incidence = static_cast<float>(std::abs(n_cam.dot(d)) / d.norm());
      ds.kind = s.materials[static_cast<std::size_t>(b.material)].kind;
    }
  return out;
}

/// Render a shot: images, depth through its sensor model, cloud, labels and ground truth.
inline frame render(const shot& sh, const render_options& opt = {}) {
  const scene& s = sh.world;
  const pinhole_camerad& cam = sh.camera;
  cam.validate();
  DOORGEOM_CHECK(cam.width > 0 && cam.height > 0, "render: camera width and height must be > 0");
  for (const box& b : s.boxes)
    DOORGEOM_CHECK(b.material >= 0 && static_cast<std::size_t>(b.material) < s.materials.size(),
                   "render: box material index out of range");
  const int w = cam.width, h = cam.height;
  const std::size_t npx = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  frame f;
  f.camera = cam;
  f.T_world_camera = sh.T_world_camera;
  const bool mirror = opt.images && s.floor_reflectivity > 0;
  detail::view v;
  v.build(s, cam, sh.T_world_camera, mirror);
  const vec3d eye = sh.T_world_camera.translation();

  std::vector<float> rgbf(opt.images ? 3 * npx : 0);
  std::vector<depth_sample> samples(npx);
  f.label.resize(w, h, 0);
  f.instance.resize(w, h, 0);
  f.exact_depth.resize(w, h, std::numeric_limits<float>::quiet_NaN());
  const double scale255 = 255.0 * sh.effects.exposure;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      const vec3d d = v.ray(x, y);
      const detail::hit hh = v.cast(x, y, d, 1e-6, -1, false);
      if (hh.item < 0) continue;
      const detail::cast_box& cb = v.items[static_cast<std::size_t>(hh.item)];
      const box& b = s.boxes[static_cast<std::size_t>(cb.index)];
      const material& m = s.materials[static_cast<std::size_t>(b.material)];
      depth_sample& ds = samples[i];
      ds.z = static_cast<float>(hh.t);
      const vec3d n_cam = cb.R_box_camera.row(hh.axis).transpose();
      ds.cos_incidence = static_cast<float>(std::abs(n_cam.dot(d)) / d.norm());
      ds.kind = m.kind;
      f.exact_depth(x, y) = ds.z;
      f.label(x, y) = static_cast<std::uint8_t>(b.cls);
      f.instance(x, y) = static_cast<std::uint16_t>(std::clamp(b.instance, 0, 65535));
      if (!opt.images) continue;
      const detail::surface_point sp = detail::surface_at(s, v, hh, d);
      colour c = detail::shade_point(s, sp, eye);
      if (m.kind == finish::glass) {
        // what lies behind the pane, tinted
        const detail::hit hb = v.cast(x, y, d, hh.t + 1e-6, hh.item, false);
        colour behind{0, 0, 0};
        if (hb.item >= 0) {
          const detail::surface_point sb = detail::surface_at(s, v, hb, d);
          const material& mb = s.materials[static_cast<std::size_t>(sb.b->material)];
          if (mb.kind == finish::glass) {
            const detail::hit hc = v.cast(x, y, d, hb.t + 1e-6, hb.item, false);
            if (hc.item >= 0) behind = detail::shade_point(s, detail::surface_at(s, v, hc, d), eye);
          } else {
            behind = detail::shade_point(s, sb, eye);
          }
        }
        c = {0.25 * c.r + 0.75 * m.albedo.r * behind.r, 0.25 * c.g + 0.75 * m.albedo.g * behind.g,
             0.25 * c.b + 0.75 * m.albedo.b * behind.b};
      } else if (mirror && b.cls == surface_class::floor) {
        const detail::hit hm = v.cast(x, y, d, hh.t + 1e-6, -1, true);
        if (hm.item >= 0) {
          const detail::surface_point sm = detail::surface_at(s, v, hm, d);
          const colour r = detail::shade_point(s, sm, vec3d(eye.x(), eye.y(), -eye.z()));
          const double k = s.floor_reflectivity;
          c = {(1 - k) * c.r + k * r.r, (1 - k) * c.g + k * r.g, (1 - k) * c.b + k * r.b};
        }
      }
      rgbf[3 * i] = static_cast<float>(c.r * scale255);
      rgbf[3 * i + 1] = static_cast<float>(c.g * scale255);
      rgbf[3 * i + 2] = static_cast<float>(c.b * scale255);
    }

  if (!s.people.empty()) {
    f.truth.people = true;
    f.person_mask.resize(w, h, 0);
    for (std::size_t i = 0; i < npx; ++i)
      if (f.label.data()[i] == static_cast<std::uint8_t>(surface_class::person)) {
        f.person_mask.data()[i] = 255;
        ++f.truth.person_pixels;
      }
  }

  random_engine rng(sh.noise_seed ^ 0x5DEECE66Dull);
  std::vector<float> clean_lum;
  if (opt.images) {
    clean_lum.resize(npx);
    for (std::size_t i = 0; i < npx; ++i)
      clean_lum[i] = std::min(
          255.0f, 0.299f * rgbf[3 * i] + 0.587f * rgbf[3 * i + 1] + 0.114f * rgbf[3 * i + 2]);
    if (!opt.noise_free) {
      if (sh.effects.vignetting > 0) {
        const double r2max = 0.25 * (double(w) * w + double(h) * h);
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const double dx = x - 0.5 * (w - 1), dy = y - 0.5 * (h - 1);
            const auto g =
                static_cast<float>(1.0 - sh.effects.vignetting * (dx * dx + dy * dy) / r2max);
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                  static_cast<std::size_t>(x);
            for (int c = 0; c < 3; ++c) rgbf[3 * i + static_cast<std::size_t>(c)] *= g;
          }
      }
      detail::gaussian_blur(rgbf, w, h, 3, sh.effects.blur_sigma);
    }
    f.rgb.resize(w, h);
    f.gray.resize(w, h);
    const bool noisy = !opt.noise_free && sh.effects.noise_sigma > 0;
    auto q8 = [](double val) {
      return static_cast<std::uint8_t>(std::clamp(std::lround(val), 0L, 255L));
    };
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i =
            static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        double r = rgbf[3 * i], g = rgbf[3 * i + 1], bl = rgbf[3 * i + 2];
        const double lum = 0.299 * r + 0.587 * g + 0.114 * bl;
        double gl = lum;
        if (noisy) {
          const double sg = sh.effects.noise_sigma;
          r += sg * detail::fast_normal(rng);
          g += sg * detail::fast_normal(rng);
          bl += sg * detail::fast_normal(rng);
          gl += sg * detail::fast_normal(rng);
        }
        f.rgb(x, y) = rgb8{q8(r), q8(g), q8(bl)};
        f.gray(x, y) = q8(gl);
      }
  }

  // depth through the sensor model
  f.depth_camera = cam;
  f.T_camera_depth = isometry3d::Identity();
  if (opt.depth) {
    const std::uint64_t dseed = sh.noise_seed ^ 0xD1B54A32D192ED03ull;
    sensor_model sm = sh.sensor;
    if (opt.noise_free) {
      sm.structured_light.sigma_a = sm.structured_light.sigma_b = 0;
      sm.structured_light.subpixel = 0;
      sm.structured_light.edge_dropout = 0;
      sm.tof.sigma_relative = 0;
      sm.monocular.sigma_relative = 0;
    }
    switch (sm.kind) {
      case sensor_kind::ideal:
        f.depth = f.exact_depth;
        break;
      case sensor_kind::structured_light:
        apply_structured_light(samples, w, h, cam.fx, sm.structured_light, dseed, f.depth);
        break;
      case sensor_kind::monocular:
        apply_monocular(samples, w, h, sm.monocular, dseed, f.depth);
        break;
      case sensor_kind::tof: {
        const tof_params& tp = sm.tof;
        f.depth_camera = pinhole_camerad::from_hfov(tp.width, tp.height, deg2rad(tp.hfov_deg));
        f.T_camera_depth = isometry3d::Identity();
        f.T_camera_depth.translation() = vec3d(tp.baseline, 0, 0);
        const std::vector<depth_sample> sub =
            cast_depth(s, f.depth_camera, sh.T_world_camera * f.T_camera_depth, 2);
        apply_tof(sub, tp.width, tp.height, tp, dseed, f.depth);
        break;
      }
    }
    depth_to_cloud(f.depth.view(), f.depth_camera, 1.0, f.cloud);
  }

  // ground truth
  frame_truth& t = f.truth;
  t.preset = sh.preset;
  t.seed = sh.seed;
  t.index = sh.index;
  t.sequence = sh.sequence;
  t.frame_in_sequence = sh.frame_in_sequence;
  t.camera = cam;
  t.T_world_camera = sh.T_world_camera;
  t.sensor = sh.sensor.kind;
  t.depth_camera = f.depth_camera;
  t.T_camera_depth = f.T_camera_depth;
  const isometry3d T_cw = v.T_camera_world;
  // pixel counts per instance and class
  std::vector<std::array<std::size_t, 16>> counts(static_cast<std::size_t>(s.next_instance) + 1);
  for (std::size_t i = 0; i < npx; ++i) {
    const std::uint16_t id = f.instance.data()[i];
    if (id < counts.size()) ++counts[id][std::min<std::size_t>(f.label.data()[i], 15)];
  }
  auto count = [&](int id, std::initializer_list<surface_class> cls) {
    std::size_t n = 0;
    if (id < 0 || static_cast<std::size_t>(id) >= counts.size()) return n;
    for (surface_class c : cls)
      n += counts[static_cast<std::size_t>(id)][static_cast<std::size_t>(c)];
    return n;
  };
  for (const door_model& d : s.doors) {
    door_truth dt;
    dt.instance = d.instance;
    dt.leaf_width = d.spec.leaf_width;
    dt.leaf_height = d.spec.leaf_height;
    dt.leaf_thickness = d.spec.leaf_thickness;
    dt.recess = d.spec.recess;
    dt.has_leaf = d.spec.has_leaf;
    dt.has_frame = d.spec.has_frame;
    dt.glass = d.spec.glass && d.spec.has_leaf;
    dt.handle = d.spec.has_leaf ? d.spec.handle : handle_kind::none;
    dt.hinge = d.spec.hinge;
    dt.opens_towards = d.spec.opens_towards;
    dt.angle = d.spec.has_leaf ? d.spec.angle : 0.0;
    dt.open = !d.spec.has_leaf || d.spec.angle > deg2rad(1.0);
    dt.signed_angle = d.signed_angle;
    dt.doorway_camera = detail::to_camera(T_cw, d.doorway);
    dt.doorway_px = detail::project_polygon(cam, dt.doorway_camera);
    dt.frame_px = detail::project_polygon(cam, detail::to_camera(T_cw, d.frame_outline));
    if (d.spec.has_leaf) {
      dt.leaf_px = detail::project_polygon(cam, detail::to_camera(T_cw, d.leaf_front));
      dt.T_camera_leaf = T_cw * d.T_world_leaf;
      dt.leaf_size = d.leaf_size;
      dt.axis_point = T_cw * d.axis_point;
      dt.axis_direction = T_cw.linear() * d.axis_direction;
    }
    if (d.has_handle_box) {
      dt.has_handle = true;
      dt.T_camera_handle = T_cw * d.T_world_handle;
      dt.handle_size = d.handle_size;
      const auto corners = detail::box_corners(dt.T_camera_handle, d.handle_size);
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      bool any = false;
      for (const vec3d& c : corners)
        if (c.z() > 0.01) {
          const double u = cam.fx * c.x() / c.z() + cam.cx, vv = cam.fy * c.y() / c.z() + cam.cy;
          x0 = std::min(x0, u);
          x1 = std::max(x1, u);
          y0 = std::min(y0, vv);
          y1 = std::max(y1, vv);
          any = true;
        }
      if (any) dt.handle_bbox_px = {x0, y0, x1, y1};
    }
    dt.leaf_pixels =
        count(d.instance, {surface_class::door_leaf, surface_class::glass, surface_class::handle});
    dt.frame_pixels = count(d.instance, {surface_class::door_frame});
    t.doors.push_back(dt);
  }
  for (const distractor_model& dm : s.distractors) {
    distractor_truth dt;
    dt.instance = dm.instance;
    dt.kind = dm.kind;
    dt.outline_px = detail::project_polygon(cam, detail::to_camera(T_cw, dm.outline));
    dt.pixels = count(dm.instance,
                      {surface_class::distractor, surface_class::glass, surface_class::outside});
    t.distractors.push_back(dt);
  }
  for (const part_model& p : s.parts) {
    part_truth pt;
    pt.instance = p.instance;
    pt.furniture = p.furniture;
    pt.revolute = p.revolute;
    pt.T_camera_panel = T_cw * p.T_world_panel;
    pt.size = p.size;
    pt.T_camera_joint = T_cw * p.T_world_joint;
    pt.state = p.state;
    pt.opening_direction = p.opening_direction;
    const vec3d hs = 0.5 * p.size;
    const std::array<vec3d, 4> front{p.T_world_panel * vec3d(hs.x(), -hs.y(), -hs.z()),
                                     p.T_world_panel * vec3d(hs.x(), hs.y(), -hs.z()),
                                     p.T_world_panel * vec3d(hs.x(), hs.y(), hs.z()),
                                     p.T_world_panel * vec3d(hs.x(), -hs.y(), hs.z())};
    pt.front_px = detail::project_polygon(cam, detail::to_camera(T_cw, front));
    pt.pixels = count(p.instance, {surface_class::furniture_door, surface_class::furniture_drawer,
                                   surface_class::handle});
    t.parts.push_back(pt);
  }
  if (opt.segments) {
    if (clean_lum.empty()) {
      clean_lum.assign(npx, 0.0f);  // no image: contrast is reported as 0
    }
    detail::visible_segments(s, v, clean_lum, opt.min_segment_length, t.segments);
  }
  return f;
}

/// Doors whose leaf or frame covers at least `min_pixels` pixels.
inline std::vector<const door_truth*> visible_doors(const frame_truth& t,
                                                    std::size_t min_pixels = 200) {
  std::vector<const door_truth*> out;
  for (const door_truth& d : t.doors)
    if (d.leaf_pixels + d.frame_pixels >= min_pixels) out.push_back(&d);
  return out;
}

}  // namespace doorgeom::synth
