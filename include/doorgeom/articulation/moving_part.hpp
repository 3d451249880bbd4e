// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Moving part hypotheses (teaching-doors-drawers-ddd §IV-A).
///
/// Steps, per frame k of a sequence taken by a static camera:
/// 1. planar_patches: the depth image, subsampled every `stride` pixels (the pixel at the centre
///    of each stride x stride block, no averaging across depth jumps) and with the user's mask
///    applied (non-zero = ignore: the people the paper removes with TensorMask, §IV step 1), is
///    back-projected; normals come from image windows (estimate_normals_organized) and regions
///    grow over the 8-neighbour pixel graph (region_growing, the paper's [21] is a planar
///    segmentation of organized depth). Regions of at least `min_points` points are the patches.
/// 2. displacements: frame k is compared with frame k' = k + window (k - window near the end of
///    the sequence; the paper's "other images within a predefined time window"). For every point
///    of k the closest point of k' gives a displacement vector. Rule chosen where the paper is
///    silent: only pixels measured in both frames whose depth changed by more than
///    `min_depth_change_m` + `depth_change_per_m2` z^2 take part, on both sides (a pixel that
///    merely lost or gained its measurement, as pixels beside depth jumps do at random, does not),
///    since a static camera sees the unchanged scene at the same pixels and those zero
///    displacements would make the static background the "dominant cluster"; closest points farther
///    than `max_displacement_m` give none.
/// 3. dominant_displacement: the displacements are clustered by a flat-kernel mean shift of
///    radius `cluster_radius_m` started from the densest cell of a grid of that size; the mode
///    is the centre of the dominant cluster (the "dominant displacement vector").
/// 4. The planar patch of frame k with the most points whose displacement is within `similar_m`
///    of the dominant one (and at least `min_support`) is the front of the moving part. Rule
///    chosen: the MPH is made of the patch's points that have a displacement (step 2), since a
///    closed door or drawer front is coplanar with its surroundings (a wall, a carcass, the
///    next door) and grows into one patch with them.
/// 5. mph_from_patch: S_B from the patch's bounding box: x_B the plane normal (total least
///    squares) turned towards the camera, y_B and z_B along the minimum-area bounding rectangle
///    of the points in the plane (z_B the side nearer the camera's up direction -y), the origin
///    s_x / 2 behind the rectangle's centre (S_B is the cuboid's centre, §II-A), s = (s_x,
///    width, height) with s_x = `thickness_m` (0.018 m, §IV-B). h = (^C T_B, s, k).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "doorgeom/articulation/model.hpp"
#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/cloud/normals.hpp"
#include "doorgeom/cloud/region_growing.hpp"
#include "doorgeom/core/camera.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom {

/// One depth frame of a sequence: metres (NaN or <= 0 = missing) and an optional mask of the
/// same size (non-zero = ignore the pixel; an empty view = no mask).
struct depth_frame {
  image_view<const float> depth;
  image_view<const std::uint8_t> mask;
};

/// Parameters of planar_patches (§IV-A step 1; the paper takes the method of its [21] and gives
/// no values).
struct planar_patch_params {
  int stride = 4;                      ///< pixel subsampling (1 = every pixel)
  int normal_half_window = 2;          ///< normals from (2 h + 1)^2 subsampled pixels
  float normal_radius_m = 0.15f;       ///< window points farther than this are left out, m
  float neighbour_distance_m = 0.06f;  ///< 8-neighbours farther apart are not connected, m
  float angle_threshold_deg = 8.0f;    ///< region growing: max normal angle, deg
  float curvature_threshold = 0.15f;   ///< region growing: max curvature of a growing point
  std::size_t min_points = 40;         ///< smallest patch, subsampled points

  void validate() const {
    DOORGEOM_CHECK(stride >= 1 && stride <= 64, "planar_patch_params.stride must be in [1, 64]");
    DOORGEOM_CHECK(normal_half_window >= 1 && normal_half_window <= 15,
                   "planar_patch_params.normal_half_window must be in [1, 15]");
    DOORGEOM_CHECK(std::isfinite(normal_radius_m) && normal_radius_m > 0,
                   "planar_patch_params.normal_radius_m must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(neighbour_distance_m) && neighbour_distance_m > 0,
                   "planar_patch_params.neighbour_distance_m must be finite and > 0");
    DOORGEOM_CHECK(
        std::isfinite(angle_threshold_deg) && angle_threshold_deg > 0 && angle_threshold_deg < 90,
        "planar_patch_params.angle_threshold_deg must be in (0, 90)");
    DOORGEOM_CHECK(std::isfinite(curvature_threshold) && curvature_threshold > 0,
                   "planar_patch_params.curvature_threshold must be finite and > 0");
    DOORGEOM_CHECK(min_points >= 3, "planar_patch_params.min_points must be >= 3");
  }
};

/// Parameters of extract_moving_parts (§IV-A).
struct moving_part_params {
  planar_patch_params patches;         ///< step 1
  int window = 2;                      ///< frames between compared images
  float min_depth_change_m = 0.02f;    ///< a pixel takes part when its depth changed by more
                                       ///< than this + depth_change_per_m2 z^2, m
  float depth_change_per_m2 = 0.008f;  ///< growth of that threshold with depth (structured-light
                                       ///< noise grows with z^2), 1/m
  float max_displacement_m = 0.4f;     ///< closest points farther away give no displacement, m
  float cluster_radius_m = 0.03f;      ///< mean-shift radius of the displacement clustering, m
  float similar_m = 0.04f;             ///< "sufficiently similar" to the dominant displacement, m
  std::size_t min_support = 15;        ///< fewest similar points of the chosen patch
  double thickness_m = panel_thickness_m;  ///< s_x (§IV-B: 0.018 m)

  void validate() const {
    patches.validate();
    DOORGEOM_CHECK(window >= 1 && window <= 1000, "moving_part_params.window must be in [1, 1000]");
    DOORGEOM_CHECK(std::isfinite(min_depth_change_m) && min_depth_change_m > 0,
                   "moving_part_params.min_depth_change_m must be finite and > 0");
    DOORGEOM_CHECK(
        std::isfinite(max_displacement_m) && max_displacement_m > 0 && max_displacement_m <= 10,
        "moving_part_params.max_displacement_m must be in (0, 10]");
    DOORGEOM_CHECK(std::isfinite(cluster_radius_m) && cluster_radius_m > 0,
                   "moving_part_params.cluster_radius_m must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(similar_m) && similar_m > 0,
                   "moving_part_params.similar_m must be finite and > 0");
    DOORGEOM_CHECK(min_support >= 3, "moving_part_params.min_support must be >= 3");
    DOORGEOM_CHECK(std::isfinite(thickness_m) && thickness_m > 0 && thickness_m < 1,
                   "moving_part_params.thickness_m must be in (0, 1)");
  }
};

/// h = (^C T_B, s, k) of §IV-A.
struct moving_part_hypothesis {
  Eigen::Isometry3d T_camera_panel = Eigen::Isometry3d::Identity();  ///< ^C T_B
  Eigen::Vector3d size = Eigen::Vector3d::Zero();                    ///< s
  std::size_t frame = 0;                                             ///< k
  std::size_t support = 0;  ///< patch points moving with the dominant displacement
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  ///< dominant displacement, m
};

/// Planar patches of one frame: the subsampled organized cloud and its regions.
struct planar_patches_result {
  point_cloud cloud;                 ///< subsampled, camera frame, NaN = missing or masked
  std::vector<std::int32_t> labels;  ///< patch of each point, -1 = none
  std::vector<std::uint32_t> indices, offsets;  ///< CSR patches, largest first
  std::size_t patches() const noexcept { return offsets.empty() ? 0 : offsets.size() - 1; }
  void clear() {
    cloud.points.clear();
    cloud.width = 0;
    cloud.height = 1;
    labels.clear();
    indices.clear();
    offsets.assign(1, 0);
  }
};

/// Scratch of planar_patches.
struct planar_patches_workspace {
  normals_result normals;
  neighbour_graph graph;
  region_growing_workspace regions;
  region_growing_result patches;
};

/// Scratch of extract_moving_parts.
struct moving_part_workspace {
  planar_patches_workspace patches_ws;
  std::vector<planar_patches_result> frames;
  std::vector<Eigen::Vector3f> q_points;
  std::vector<Eigen::Vector3f> disp;       ///< displacement per point of frame k (NaN = none)
  std::vector<Eigen::Vector3f> disp_list;  ///< the valid displacements
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> nn;
  std::vector<float> nn_d2;
  std::vector<std::size_t> counts;
  std::vector<Eigen::Vector2d> plane_pts;
  grid_index index;
};

/// MPHs of a sequence (at most one per frame).
struct moving_parts_result {
  std::vector<moving_part_hypothesis> hypotheses;
  std::size_t frames = 0;
  void clear() {
    hypotheses.clear();
    frames = 0;
  }
};

namespace detail {

inline bool valid_depth(float z) noexcept {
  return std::isfinite(z) && z > 0.0f;
}

/// The subsampled, masked organized cloud of `f`.
inline void subsampled_cloud(const depth_frame& f, const pinhole_camerad& cam, int stride,
                             point_cloud& out) {
  const int w = f.depth.width() / stride, h = f.depth.height() / stride;
  out.width = static_cast<std::size_t>(std::max(w, 0));
  out.height = static_cast<std::size_t>(std::max(h, 0));
  out.points.resize(out.width * out.height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int o = stride / 2;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int x = u * stride + o, y = v * stride + o;
      const float z = f.depth(x, y);
      const bool masked = !f.mask.empty() && f.mask(x, y) != 0;
      Eigen::Vector3f& p =
          out.points[static_cast<std::size_t>(v) * out.width + static_cast<std::size_t>(u)];
      if (masked || !valid_depth(z)) {
        p = Eigen::Vector3f(nan, nan, nan);
      } else {
        const double zd = z;
        p = Eigen::Vector3f(static_cast<float>((x - cam.cx) / cam.fx * zd),
                            static_cast<float>((y - cam.cy) / cam.fy * zd), z);
      }
    }
}

/// The 8-neighbour pixel graph of an organized cloud (pairs closer than `dist`), CSR.
inline void pixel_graph(const point_cloud& c, float dist, neighbour_graph& g) {
  const auto w = static_cast<std::int64_t>(c.width), h = static_cast<std::int64_t>(c.height);
  const float d2 = dist * dist;
  g.offsets.assign(c.points.size() + 1, 0);
  g.indices.clear();
  for (std::int64_t v = 0; v < h; ++v)
    for (std::int64_t u = 0; u < w; ++u) {
      const auto i = static_cast<std::size_t>(v * w + u);
      const Eigen::Vector3f p = c.points[i];
      if (std::isfinite(p.z()))
        for (std::int64_t y = std::max<std::int64_t>(0, v - 1); y <= std::min(h - 1, v + 1); ++y)
          for (std::int64_t x = std::max<std::int64_t>(0, u - 1); x <= std::min(w - 1, u + 1);
               ++x) {
            const auto j = static_cast<std::size_t>(y * w + x);
            if (j == i || !std::isfinite(c.points[j].z())) continue;
            if ((c.points[j] - p).squaredNorm() <= d2)
              g.indices.push_back(static_cast<std::uint32_t>(j));
          }
      g.offsets[i + 1] = static_cast<std::uint32_t>(g.indices.size());
    }
}

}  // namespace detail

/// §IV-A step 1: planar patches of one depth frame (see the file comment).
inline void planar_patches(const depth_frame& f, const pinhole_camerad& cam,
                           const planar_patch_params& p, planar_patches_workspace& ws,
                           planar_patches_result& out) {
  p.validate();
  cam.validate();
  DOORGEOM_CHECK(
      f.mask.empty() || (f.mask.width() == f.depth.width() && f.mask.height() == f.depth.height()),
      "planar_patches: the mask must have the depth image's size");
  out.clear();
  detail::subsampled_cloud(f, cam, p.stride, out.cloud);
  out.labels.assign(out.cloud.points.size(), -1);
  if (out.cloud.height < 2 || out.cloud.width < 2) return;
  normal_params np;
  np.radius = p.normal_radius_m;
  np.min_neighbours = 5;
  estimate_normals_organized(out.cloud.view(), p.normal_half_window, np, ws.normals);
  detail::pixel_graph(out.cloud, p.neighbour_distance_m, ws.graph);
  region_growing_params rp;
  rp.radius = p.neighbour_distance_m;
  rp.angle_threshold_rad = p.angle_threshold_deg * constants<float>::pi() / 180.0f;
  rp.curvature_threshold = p.curvature_threshold;
  rp.min_region_size = p.min_points;
  region_growing(ws.normals, ws.graph, rp, ws.regions, ws.patches);
  const region_growing_result& r = ws.patches;
  out.labels.assign(r.labels.begin(), r.labels.end());
  out.indices.assign(r.indices.begin(), r.indices.end());
  out.offsets.assign(r.offsets.begin(), r.offsets.end());
  if (out.offsets.empty()) out.offsets.assign(1, 0);
}

/// §IV-A step 5: the cuboid of a planar patch (points `pts` of `cloud`): ^C T_B and s. False
/// when the points do not span a plane.
template <class It>
inline bool mph_from_patch(const point_cloud& cloud, It first, It last, double thickness_m,
                           std::vector<Eigen::Vector2d>& scratch, Eigen::Isometry3d& T_camera_panel,
                           Eigen::Vector3d& size) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (It it = first; it != last; ++it, ++n) c += cloud.points[*it].template cast<double>();
  if (n < 3) return false;
  c /= double(n);
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (It it = first; it != last; ++it) {
    const Eigen::Vector3d d = cloud.points[*it].template cast<double>() - c;
    S.noalias() += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  if (!(es.eigenvalues()(1) > 0)) return false;
  Eigen::Vector3d x = es.eigenvectors().col(0);
  if (x.dot(c) > 0) x = -x;  // towards the camera
  Eigen::Vector3d e1 = es.eigenvectors().col(2), e2 = x.cross(e1);
  scratch.clear();
  for (It it = first; it != last; ++it) {
    const Eigen::Vector3d d = cloud.points[*it].template cast<double>() - c;
    scratch.emplace_back(e1.dot(d), e2.dot(d));
  }
  // minimum-area bounding rectangle over directions 0 .. 89.5 deg in 0.5 deg steps
  double best = std::numeric_limits<double>::infinity(), best_a = 0;
  double lo1 = 0, hi1 = 0, lo2 = 0, hi2 = 0;
  for (int s = 0; s < 180; ++s) {
    const double a = s * 0.5 * M_PI / 180.0, ca = std::cos(a), sa = std::sin(a);
    double l1 = std::numeric_limits<double>::infinity(), h1 = -l1, l2 = l1, h2 = -l1;
    for (const auto& q : scratch) {
      const double t1 = ca * q.x() + sa * q.y(), t2 = -sa * q.x() + ca * q.y();
      l1 = std::min(l1, t1);
      h1 = std::max(h1, t1);
      l2 = std::min(l2, t2);
      h2 = std::max(h2, t2);
    }
    const double area = (h1 - l1) * (h2 - l2);
    if (area < best) {
      best = area;
      best_a = a;
      lo1 = l1;
      hi1 = h1;
      lo2 = l2;
      hi2 = h2;
    }
  }
  const double ca = std::cos(best_a), sa = std::sin(best_a);
  Eigen::Vector3d a1 = ca * e1 + sa * e2, a2 = -sa * e1 + ca * e2;
  const Eigen::Vector3d centre = c + 0.5 * (lo1 + hi1) * a1 + 0.5 * (lo2 + hi2) * a2;
  double w1 = hi1 - lo1, w2 = hi2 - lo2;
  // z_B: the rectangle side nearer the camera's up direction (-y)
  Eigen::Vector3d z = a1, y;
  double sz = w1, sy = w2;
  if (std::abs(a2.y()) > std::abs(a1.y())) {
    z = a2;
    sz = w2;
    sy = w1;
  }
  if (z.y() > 0) z = -z;
  y = z.cross(x);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  T_camera_panel = Eigen::Isometry3d::Identity();
  T_camera_panel.linear() = R;
  T_camera_panel.translation() = centre - 0.5 * thickness_m * x;
  size = Eigen::Vector3d(thickness_m, sy, sz);
  return true;
}

namespace detail {

/// Displacements of the changed points of frame a towards the changed points of frame b
/// (step 2); disp[i] NaN where none.
inline void frame_displacements(const point_cloud& a, const point_cloud& b,
                                const moving_part_params& p, moving_part_workspace& ws) {
  const std::size_t n = a.points.size();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  ws.disp.assign(n, Eigen::Vector3f(nan, nan, nan));
  ws.q_points.clear();
  auto changed = [&](const Eigen::Vector3f& pa, const Eigen::Vector3f& pb) {
    return std::isfinite(pa.z()) && std::isfinite(pb.z()) &&
           std::abs(pa.z() - pb.z()) >
               p.min_depth_change_m + p.depth_change_per_m2 * pa.z() * pa.z();
  };
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(b.points[i].z()) && changed(a.points[i], b.points[i]))
      ws.q_points.push_back(b.points[i]);
  if (ws.q_points.empty()) return;
  ws.index.build(make_cloud_view(ws.q_points), p.max_displacement_m);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f pa = a.points[i];
    if (!std::isfinite(pa.z()) || !changed(pa, b.points[i])) continue;
    float best = std::numeric_limits<float>::infinity();
    std::uint32_t bj = 0;
    ws.index.for_each_in_radius(pa, p.max_displacement_m,
                                [&](std::uint32_t j, float d2, const Eigen::Vector3f&) {
                                  if (d2 < best || (d2 == best && j < bj)) {
                                    best = d2;
                                    bj = j;
                                  }
                                });
    if (std::isfinite(best)) ws.disp[i] = ws.q_points[bj] - pa;
  }
}

}  // namespace detail

/// §IV-A step 3: the dominant displacement vector of `d` (flat-kernel mean shift from the
/// densest grid cell; see the file comment). False when `d` is empty.
inline bool dominant_displacement(const std::vector<Eigen::Vector3f>& d, float radius,
                                  std::vector<std::uint64_t>& keys, Eigen::Vector3f& mode) {
  if (d.empty()) return false;
  keys.clear();
  auto cell = [&](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / radius)) +
                                      (1 << 20)) &
           0x1FFFFFu;
  };
  for (const auto& v : d) keys.push_back((cell(v.x()) << 42) | (cell(v.y()) << 21) | cell(v.z()));
  std::sort(keys.begin(), keys.end());
  std::uint64_t best_key = keys[0];
  std::size_t best_n = 0;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    if (j - i > best_n) {
      best_n = j - i;
      best_key = keys[i];
    }
    i = j;
  }
  auto centre = [&](std::uint64_t k) {
    return (static_cast<float>(static_cast<std::int64_t>(k & 0x1FFFFFu) - (1 << 20)) + 0.5f) *
           radius;
  };
  mode = Eigen::Vector3f(centre(best_key >> 42), centre(best_key >> 21), centre(best_key));
  const float r2 = radius * radius;
  for (int it = 0; it < 20; ++it) {
    Eigen::Vector3f s = Eigen::Vector3f::Zero();
    std::size_t m = 0;
    for (const auto& v : d)
      if ((v - mode).squaredNorm() <= r2) {
        s += v;
        ++m;
      }
    if (m == 0) break;
    const Eigen::Vector3f next = s / float(m);
    const bool done = (next - mode).squaredNorm() < 1e-10f;
    mode = next;
    if (done) break;
  }
  return true;
}

/// §IV-A: the MPHs of a sequence (one per frame at most; see the file comment). Frames must all
/// have the same size (else doorgeom::invalid_argument); masks the depth's size or empty.
inline void extract_moving_parts(const std::vector<depth_frame>& frames, const pinhole_camerad& cam,
                                 const moving_part_params& p, moving_part_workspace& ws,
                                 moving_parts_result& out) {
  p.validate();
  out.clear();
  const std::size_t n = frames.size();
  out.frames = n;
  if (n < 2) return;
  for (const auto& f : frames)
    DOORGEOM_CHECK(
        f.depth.width() == frames[0].depth.width() && f.depth.height() == frames[0].depth.height(),
        "extract_moving_parts: all frames must have the same size");
  if (ws.frames.size() < n) ws.frames.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    planar_patches(frames[k], cam, p.patches, ws.patches_ws, ws.frames[k]);
  const std::size_t win = static_cast<std::size_t>(p.window);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k2 = k + win < n ? k + win : (k >= win ? k - win : n - 1);
    if (k2 == k) continue;
    const planar_patches_result& A = ws.frames[k];
    detail::frame_displacements(A.cloud, ws.frames[k2].cloud, p, ws);
    ws.disp_list.clear();
    for (const auto& v : ws.disp)
      if (std::isfinite(v.x())) ws.disp_list.push_back(v);
    Eigen::Vector3f mode;
    if (!dominant_displacement(ws.disp_list, p.cluster_radius_m, ws.keys, mode)) continue;
    // step 4: the patch with the most points moving with the dominant displacement
    const float s2 = p.similar_m * p.similar_m;
    std::size_t best_r = 0, best_c = 0;
    for (std::size_t r = 0; r < A.patches(); ++r) {
      std::size_t c = 0;
      for (std::uint32_t m = A.offsets[r]; m < A.offsets[r + 1]; ++m) {
        const Eigen::Vector3f& v = ws.disp[A.indices[m]];
        if (std::isfinite(v.x()) && (v - mode).squaredNorm() <= s2) ++c;
      }
      if (c > best_c) {
        best_c = c;
        best_r = r;
      }
    }
    if (best_c < p.min_support) continue;
    // the moving points of the patch (those with a displacement): a closed door or drawer front
    // is coplanar with its surroundings and grows into one patch with them
    ws.nn.clear();
    for (std::uint32_t m = A.offsets[best_r]; m < A.offsets[best_r + 1]; ++m)
      if (std::isfinite(ws.disp[A.indices[m]].x())) ws.nn.push_back(A.indices[m]);
    moving_part_hypothesis h;
    if (!mph_from_patch(A.cloud, ws.nn.begin(), ws.nn.end(), p.thickness_m, ws.plane_pts,
                        h.T_camera_panel, h.size))
      continue;
    h.frame = k;
    h.support = best_c;
    h.displacement = mode.cast<double>();
    out.hypotheses.push_back(h);
  }
}

/// Convenience overload of extract_moving_parts.
[[nodiscard]] inline moving_parts_result extract_moving_parts(
    const std::vector<depth_frame>& frames, const pinhole_camerad& cam,
    const moving_part_params& p = {}) {
  moving_part_workspace ws;
  moving_parts_result out;
  extract_moving_parts(frames, cam, p, ws, out);
  return out;
}

}  // namespace doorgeom
