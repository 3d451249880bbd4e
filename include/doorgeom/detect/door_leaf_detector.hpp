// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Closed-door leaf detection in 3-D point clouds (door-leaf-detection-3d-sensor, "Automated Door
/// Detection with a 3D-Sensor"): the nine steps of its Fig. 2 composed from doorgeom's cloud
/// primitives and the Gaussian rating.
///
///  1. voxel grid to centroids (§III-B)                      cloud/voxel_grid.hpp
///  2. normals and curvature by local plane fit (§III-B)     cloud/normals.hpp
///  3. normal-based region growing, lowest curvature first (§III-C)   cloud/region_growing.hpp
///  4. early pruning (§V-A): too few points, not vertical, far from door-sized; optionally
///     (doorgeom) pairs of coplanar strips split by a glass pane join as one candidate
///  5. 2-D convex hull of the region, refill from the *input* cloud within a slab of
///     +-refill_depth_margin and hull_margin (§III-C)          cloud/convex_hull.hpp
///  6. RANSAC plane of the refilled points, projection onto it (§III-C)  cloud/ransac_plane.hpp
///  7. outer and inner border points; two vertical RANSAC lines on the outer border give the
///     leaf's width (bottom / top) and height (left / right) (§III-C)     cloud/boundary.hpp
///  8. Euclidean clusters of the inner border points = handle candidates (§III-D), each rated by
///     size (kwidth, kheight) and position (dfloor, dframe); the best is kept
///                                                           cloud/euclidean_cluster.hpp
///  9. Gaussian rating of Table I's eight measures, uniform combination, threshold (§III-E)
///                                                           rating/gaussian_rating.hpp
///
/// Frames and choices (the paper leaves them open):
/// - Points are in the sensor frame; `up` is the world's up direction in that frame (default
///   (0, -1, 0): a level camera, y down, as in §IV-A "the vertical angle was fixed to 0").
/// - The floor for dfloor is, in this order: the highest horizontal region found by step 3 that
///   lies just below the leaf's bottom (at most floor_snap + 0.1 m below, 0.05 m above: tables
///   and shelves elsewhere are not taken); else, when the leaf's bottom is cut by the field of
///   view, the plane `sensor_height` below the sensor (§IV-A: the lens is 0.74 m above the
///   floor); else the bottom of the leaf.
/// - Table I's "cloud-height" ideal of dheight is the visible extent along the frame lines: the
///   mean over both sides of the vertical extent of the downsampled points within
///   `visible_band` of the leaf plane and `edge_band` inside the line. When the leaf is cut off by
///   the field of view, that is its visible height ("the algorithm rates the leaf with the maximum
///   visual height"). heightDis is measured where the view does not cut the sides (see
///   view_cut_tolerance): seen at an angle, the view cuts the two sides at different heights.
/// - Border holes include notches inside the leaf's convex hull (boundary_params::
///   holes_within_hull), so that a handle shadow reaching the leaf's edge still counts (§III-D).
/// - Several regions refilled onto the same leaf are reported once (the best).
/// - Without a handle candidate kwidth, kheight, dfloor and dframe rate 0 (NaN measures).
/// - dframe is the gap between the handle box and the nearer frame line, in metres.
/// - doorgeom additions, off in paper() and on by default (measured in docs/door_leaf.md):
///   the leaf ends at the frame's depth step before the borders are found (leaf_edge_step: the
///   refill's hull margin otherwise takes the casing or jamb into the leaf), all five DIN 18101
///   widths of §II-C as dwidth ideals, a handle joined to a larger hole (a glass inlay) is
///   searched within that hole's border (handle_split_deviations), and two coplanar strips with
///   a depth hole between them are also rated as one leaf (strip_merge_angle_rad: a glass pane
///   through the leaf's visible height, Fig. 9b, leaves only the stiles beside it, each too
///   narrow for a leaf), and a hole box below 1.5 border-raster cells is no handle
///   (min_handle_cells: a dropout slit).
///
/// Thread safety: a detector call only touches its own workspace; two threads with their own
/// workspaces may run on the same cloud.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/boundary.hpp"
#include "doorgeom/cloud/convex_hull.hpp"
#include "doorgeom/cloud/euclidean_cluster.hpp"
#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/cloud/normals.hpp"
#include "doorgeom/cloud/ransac_plane.hpp"
#include "doorgeom/cloud/region_growing.hpp"
#include "doorgeom/cloud/voxel_grid.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/plane.hpp"
#include "doorgeom/rating/gaussian_rating.hpp"

namespace doorgeom {

/// Parameters of detect_door_leaves. Default-constructed: doorgeom's recommended values (the
/// paper's method with the extensions of the file comment and wider Table I deviations);
/// `paper()`: the paper's settings (Table I, threshold 0.8, sensor height 0.74 m) with doorgeom's
/// choices where it gives none. Why each default differs and what it measured: docs/door_leaf.md.
struct door_leaf_params {
  voxel_grid_params voxel = [] {  ///< §III-B voxel grid (paper: leaf 0.02 m; here 0.025 m)
    voxel_grid_params v;
    v.leaf_size = 0.025f;
    return v;
  }();
  normal_params normals = [] {  ///< §III-B normals (paper: radius 0.05 m; here 0.06 m)
    normal_params n;
    n.radius = 0.06f;
    return n;
  }();
  region_growing_params growing = [] {  ///< §III-C region growing (radius 0.04 m; paper pre. 0.03)
    region_growing_params g;
    g.radius = 0.04f;
    return g;
  }();
  float max_leaf_tilt_rad = 0.2618f;   ///< max angle of the leaf plane from vertical (15 deg)
  float min_region_width = 0.3f;       ///< early pruning (§V-A): region extent along u, m
  float max_region_width = 2.0f;       ///< early pruning: at most this wide, m
  float min_region_height = 0.4f;      ///< early pruning: extent along v at least this, m
  float refill_depth_margin = 0.015f;  ///< §III-C refill slab, "some millimeter" each way, m
  float refill_hull_margin = 0.06f;  ///< hull grown by this before the refill, m (paper pre.: 0.02)
  float depth_noise_coefficient = 0.0029f;  ///< c: slab and RANSAC threshold + c z^2 (paper: 0)
  ransac_plane_params ransac{};             ///< §III-C plane for the projection
  boundary_params boundary{};               ///< §III-C/D border raster
  float spacing_factor = 2.0f;  ///< raster cell >= this * the mean point spacing (doorgeom)
  float leaf_edge_step = 0.4f;  ///< leaf ends at the frame's depth step, * slab (paper: 0, off)
  float edge_min_fill = 0.2f;   ///< ... or at a column below this * the median count
  float strip_merge_angle_rad = 0.1745f;  ///< coplanar strips as one leaf, normals within this (0)
  float strip_gap_band = 0.2f;    ///< ... the gap must be a depth hole within this of the plane, m
  vertical_lines_params lines{};  ///< §III-C frame lines
  float edge_band = 0.1f;         ///< side heights from the leaf points this close to a line, m
  euclidean_cluster_params handle_cluster{0.025f, 3};  ///< §III-D clustering of inner borders
  float handle_split_deviations = 2.0f;  ///< split a hole above ideal + this * dev (paper: 0)
  float min_handle_cells = 1.5f;         ///< a handle spans at least this many cells (paper: 0)
  door_leaf_measures<double> measures = recommended_measures();  ///< Table I, wider (docs)
  Eigen::Vector3f up = Eigen::Vector3f(0.0f, -1.0f, 0.0f);       ///< world up in the sensor frame
  float sensor_height = 0.74f;         ///< lens above the floor, m (§IV-A); NaN = unknown
  float floor_max_tilt_rad = 0.1745f;  ///< a floor region's normal within this of up (10 deg)
  float floor_snap = 0.3f;             ///< a side ending this close above the floor reaches it (0)
  float visible_band = 0.3f;           ///< "cloud-height" band about the leaf plane, m
  float view_cut_tolerance = 0.05f;    ///< a side ending this close to the view's limit is cut, m
  double confidence_threshold = 0.8;   ///< §IV-B: no false positives at or above 0.8
  std::uint64_t seed = 0;              ///< seeds the RANSAC steps

  /// Table I with doorgeom's wider deviations and DIN 18101's leaf sizes (docs/door_leaf.md).
  static door_leaf_measures<double> recommended_measures() {
    door_leaf_measures<double> m;
    m.handle_floor.deviation = 0.10;
    m.handle_width.deviation = 0.10;
    m.handle_height.deviation = 0.10;
    m.handle_frame = gaussian_measure<double>::make({0.04}, 0.05);
    m.door_height = gaussian_measure<double>::make({1.985, 2.11}, 0.10);
    m.door_width = gaussian_measure<double>::make({0.61, 0.735, 0.86, 0.985, 1.11}, 0.06);
    return m;
  }

  /// The paper's settings (Table I, threshold 0.8, voxels 2 cm, normals 5 cm) with doorgeom's
  /// choices where it gives none; every doorgeom extension off.
  static door_leaf_params paper() {
    door_leaf_params p;
    p.voxel = voxel_grid_params{};
    p.normals = normal_params{};
    p.growing = region_growing_params{};
    p.refill_hull_margin = 0.02f;
    p.depth_noise_coefficient = 0.0f;
    p.leaf_edge_step = 0.0f;
    p.strip_merge_angle_rad = 0.0f;
    p.handle_split_deviations = 0.0f;
    p.min_handle_cells = 0.0f;
    p.measures = door_leaf_measures<double>{};
    p.floor_snap = 0.0f;
    return p;
  }

  /// Throws doorgeom::invalid_argument naming the first bad field ("door_leaf_params.field must
  /// ..."); checks every field, nested ones included: finite, in range, bounded work.
  void validate() const;
};

namespace detail {
inline void check_leaf_measure(const gaussian_measure<double>& m, const char* message) {
  bool ok = m.ideal_count >= 1 && m.ideal_count <= gaussian_measure<double>::max_ideals &&
            std::isfinite(m.deviation) && m.deviation >= 0;
  for (std::size_t k = 0; ok && k < m.ideal_count; ++k) ok = std::isfinite(m.ideals[k]);
  DOORGEOM_CHECK(ok, message);
}
}  // namespace detail

inline void door_leaf_params::validate() const {
  const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  const double half_pi = 1.5707963267948966;
  DOORGEOM_CHECK(in(voxel.leaf_size, 1e-3, 10),
                 "door_leaf_params.voxel.leaf_size must be in [0.001, 10] m");
  DOORGEOM_CHECK(voxel.min_points_per_voxel <= 1000000,
                 "door_leaf_params.voxel.min_points_per_voxel must be <= 1e6");
  DOORGEOM_CHECK(in(normals.radius, 1e-3, 10),
                 "door_leaf_params.normals.radius must be in [0.001, 10] m");
  DOORGEOM_CHECK(normals.min_neighbours <= 1000000,
                 "door_leaf_params.normals.min_neighbours must be <= 1e6");
  DOORGEOM_CHECK(normals.viewpoint.allFinite(),
                 "door_leaf_params.normals.viewpoint must be finite");
  DOORGEOM_CHECK(growing.radius > 0 && growing.radius <= normals.radius,
                 "door_leaf_params.growing.radius must be in (0, normals.radius]");
  DOORGEOM_CHECK(in(growing.angle_threshold, 0, 3.14159265),
                 "door_leaf_params.growing.angle_threshold must be in [0, pi] rad");
  DOORGEOM_CHECK(in(growing.curvature_threshold, 0, 1e6),
                 "door_leaf_params.growing.curvature_threshold must be in [0, 1e6]");
  DOORGEOM_CHECK(growing.min_region_size <= growing.max_region_size,
                 "door_leaf_params.growing.min_region_size must be <= max_region_size");
  DOORGEOM_CHECK(in(max_leaf_tilt_rad, 0, half_pi),
                 "door_leaf_params.max_leaf_tilt_rad must be in [0, pi/2]");
  DOORGEOM_CHECK(in(min_region_width, 0, 100),
                 "door_leaf_params.min_region_width must be in [0, 100] m");
  DOORGEOM_CHECK(in(max_region_width, min_region_width, 100),
                 "door_leaf_params.max_region_width must be in [min_region_width, 100] m");
  DOORGEOM_CHECK(in(min_region_height, 0, 100),
                 "door_leaf_params.min_region_height must be in [0, 100] m");
  DOORGEOM_CHECK(in(refill_depth_margin, 0, 10),
                 "door_leaf_params.refill_depth_margin must be in [0, 10] m");
  DOORGEOM_CHECK(in(refill_hull_margin, 0, 10),
                 "door_leaf_params.refill_hull_margin must be in [0, 10] m");
  DOORGEOM_CHECK(in(depth_noise_coefficient, 0, 1),
                 "door_leaf_params.depth_noise_coefficient must be in [0, 1]");
  DOORGEOM_CHECK(ransac.threshold > 0 && ransac.threshold <= 10,
                 "door_leaf_params.ransac.threshold must be in (0, 10] m");
  DOORGEOM_CHECK(ransac.confidence > 0 && ransac.confidence < 1,
                 "door_leaf_params.ransac.confidence must be in (0, 1)");
  DOORGEOM_CHECK(ransac.max_iterations >= 1 && ransac.max_iterations <= 10000000,
                 "door_leaf_params.ransac.max_iterations must be in [1, 1e7]");
  DOORGEOM_CHECK(in(boundary.cell_size, 1e-3, 10),
                 "door_leaf_params.boundary.cell_size must be in [0.001, 10] m");
  DOORGEOM_CHECK(in(spacing_factor, 0, 100), "door_leaf_params.spacing_factor must be in [0, 100]");
  DOORGEOM_CHECK(in(leaf_edge_step, 0, 100), "door_leaf_params.leaf_edge_step must be in [0, 100]");
  DOORGEOM_CHECK(in(edge_min_fill, 0, 1), "door_leaf_params.edge_min_fill must be in [0, 1]");
  DOORGEOM_CHECK(in(strip_merge_angle_rad, 0, half_pi),
                 "door_leaf_params.strip_merge_angle_rad must be in [0, pi/2]");
  DOORGEOM_CHECK(in(strip_gap_band, 0, 10), "door_leaf_params.strip_gap_band must be in [0, 10] m");
  DOORGEOM_CHECK(lines.inlier_threshold > 0 && lines.inlier_threshold <= 10,
                 "door_leaf_params.lines.inlier_threshold must be in (0, 10] m");
  DOORGEOM_CHECK(lines.max_tilt >= 0 && lines.max_tilt < 1.5f,
                 "door_leaf_params.lines.max_tilt must be in [0, 1.5) rad");
  DOORGEOM_CHECK(in(lines.min_separation, 0, 100),
                 "door_leaf_params.lines.min_separation must be in [0, 100] m");
  DOORGEOM_CHECK(lines.iterations >= 1 && lines.iterations <= 10000000,
                 "door_leaf_params.lines.iterations must be in [1, 1e7]");
  DOORGEOM_CHECK(in(lines.max_gap, 0, 100), "door_leaf_params.lines.max_gap must be in [0, 100] m");
  DOORGEOM_CHECK(in(edge_band, 0, 10), "door_leaf_params.edge_band must be in [0, 10] m");
  DOORGEOM_CHECK(handle_cluster.tolerance > 0 && handle_cluster.tolerance <= 10,
                 "door_leaf_params.handle_cluster.tolerance must be in (0, 10] m");
  DOORGEOM_CHECK(handle_cluster.min_size <= handle_cluster.max_size,
                 "door_leaf_params.handle_cluster.min_size must be <= max_size");
  DOORGEOM_CHECK(in(handle_split_deviations, 0, 100),
                 "door_leaf_params.handle_split_deviations must be in [0, 100]");
  DOORGEOM_CHECK(in(min_handle_cells, 0, 1e6),
                 "door_leaf_params.min_handle_cells must be in [0, 1e6]");
  detail::check_leaf_measure(measures.door_width,
                             "door_leaf_params.measures.door_width must have finite ideals and "
                             "a finite deviation >= 0");
  detail::check_leaf_measure(measures.door_height,
                             "door_leaf_params.measures.door_height must have finite ideals and "
                             "a finite deviation >= 0");
  detail::check_leaf_measure(measures.handle_width,
                             "door_leaf_params.measures.handle_width must have finite ideals and "
                             "a finite deviation >= 0");
  detail::check_leaf_measure(measures.handle_height,
                             "door_leaf_params.measures.handle_height must have finite ideals "
                             "and a finite deviation >= 0");
  detail::check_leaf_measure(measures.handle_floor,
                             "door_leaf_params.measures.handle_floor must have finite ideals and "
                             "a finite deviation >= 0");
  detail::check_leaf_measure(measures.handle_frame,
                             "door_leaf_params.measures.handle_frame must have finite ideals and "
                             "a finite deviation >= 0");
  detail::check_leaf_measure(measures.height_discrepancy,
                             "door_leaf_params.measures.height_discrepancy must have finite "
                             "ideals and a finite deviation >= 0");
  detail::check_leaf_measure(measures.width_discrepancy,
                             "door_leaf_params.measures.width_discrepancy must have finite "
                             "ideals and a finite deviation >= 0");
  DOORGEOM_CHECK(up.allFinite() && up.norm() > 0.0f,
                 "door_leaf_params.up must be a finite non-zero vector");
  DOORGEOM_CHECK(std::isnan(sensor_height) || in(sensor_height, 0, 100),
                 "door_leaf_params.sensor_height must be in [0, 100] m or NaN (unknown)");
  DOORGEOM_CHECK(in(floor_max_tilt_rad, 0, half_pi),
                 "door_leaf_params.floor_max_tilt_rad must be in [0, pi/2]");
  DOORGEOM_CHECK(in(floor_snap, 0, 10), "door_leaf_params.floor_snap must be in [0, 10] m");
  DOORGEOM_CHECK(in(visible_band, 0, 10), "door_leaf_params.visible_band must be in [0, 10] m");
  DOORGEOM_CHECK(in(view_cut_tolerance, 0, 10),
                 "door_leaf_params.view_cut_tolerance must be in [0, 10] m");
  DOORGEOM_CHECK(in(confidence_threshold, 0, 1),
                 "door_leaf_params.confidence_threshold must be in [0, 1]");
}

/// One rated leaf candidate.
struct door_leaf {
  plane3f plane;                             ///< leaf plane (RANSAC, §III-C), normal to the sensor
  plane_frame frame;                         ///< u right, v up in the leaf plane
  std::array<Eigen::Vector3f, 4> corners{};  ///< bottom-left, bottom-right, top-right, top-left, m
  double width = 0, height = 0;              ///< mean leaf width and height, metres
  double width_bottom = 0, width_top = 0;    ///< width at the bottom and top of the frame lines
  double height_left = 0, height_right = 0;  ///< lengths of the two frame lines
  double visible_height = 0;                 ///< Table I "cloud-height" (see the file comment)
  double height_discrepancy = 0;             ///< heightDis as rated (see view_cut_tolerance)
  double floor_t = 0;                        ///< floor level along frame.v, metres
  bool has_handle = false;                   ///< a handle candidate was found (§III-D)
  std::array<Eigen::Vector3f, 4> handle_corners{};  ///< handle box in the leaf plane, metres
  double handle_width = 0, handle_height = 0;       ///< kwidth, kheight
  double handle_floor = 0, handle_frame = 0;        ///< dfloor, dframe
  std::array<double, 8> measured{};                 ///< Table I order (door_leaf_measure_names)
  std::array<double, 8> ratings{};                  ///< per-measure C (NaN: ignored)
  double confidence = 0;                            ///< uniform mean of the ratings (§III-E)
  std::size_t region_points = 0;                    ///< points of the grown region (downsampled)
  std::size_t leaf_points = 0;                      ///< refilled input points on the RANSAC plane
};

/// Detected doors (confidence >= threshold) and every rated candidate.
struct door_leaf_result {
  std::vector<door_leaf> doors;        ///< sorted by confidence, highest first
  std::vector<door_leaf> candidates;   ///< all rated leaves (doors included), same order, one per
                                       ///< leaf (duplicates of a better candidate dropped)
  std::size_t downsampled_points = 0;  ///< after the voxel grid
  std::size_t regions = 0;             ///< after region growing
};

/// Caller-owned scratch: repeated frames of the same size do not allocate (after the first).
struct door_leaf_workspace {
  voxel_grid_workspace voxel;
  grid_index index;
  normals_result normals;
  normals_scratch normals_scratch_;
  neighbour_graph graph;
  region_growing_workspace growing;
  hull_workspace hull;
  std::vector<std::uint32_t> refill;
  ransac_plane_workspace ransac;
  std::vector<Eigen::Vector2f> leaf_2d;
  boundary_workspace boundary;
  vertical_lines_workspace lines;
  std::vector<Eigen::Vector3f> inner_pts, region_pts;
  std::vector<float> edge_t;
  std::vector<double> col_sum;
  std::vector<float> split_lo, split_hi;
  std::vector<std::pair<float, float>> segments;
  std::vector<std::uint32_t> col_cnt, col_tmp;
  std::vector<double> floor_heights;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> strip_pairs;  ///< merged region pairs
  std::vector<std::uint32_t> unit_idx;                               ///< a region or pair's points
  std::vector<Eigen::Vector3f> part_pts;
  struct strip_info {
    Eigen::Vector3f normal = Eigen::Vector3f::Zero(), centroid = Eigen::Vector3f::Zero();
    bool usable = false, narrow = false;
  };
  std::vector<strip_info> strips;
  std::vector<std::size_t> cand_order;  ///< candidate ranking
  std::vector<door_leaf> cand_sorted;   ///< candidates in ranked order (swapped with the result)
  euclidean_cluster_workspace clusters;
  door_leaf_result result;
};

namespace detail {

/// The leaf's edges along `axis` (frame.u: left and right; frame.v: bottom and top) from the
/// frame's depth step (see door_leaf_params::leaf_edge_step). `region` holds the grown region's
/// points; `cell` is the column width, `step` the raised-offset threshold in metres. An edge
/// stays infinite when no column ends the leaf on that side.
inline void leaf_edges_from_frame_step(
    const cloud_view& cloud, const std::vector<std::uint32_t>& refill, const plane_frame& frame,
    const Eigen::Vector3f& axis, const std::vector<Eigen::Vector3f>& region, float cell, float step,
    float min_fill, door_leaf_workspace& ws, float& edge_lo, float& edge_hi,
    std::vector<std::pair<float, float>>* runs = nullptr, float min_run = 0.0f) {
  if (runs) runs->clear();
  if (region.empty() || refill.empty() || !(cell > 0.0f)) return;
  // Offsets are measured towards the sensor (at the origin of the sensor frame).
  const float sign = frame.height(Eigen::Vector3f::Zero()) >= 0.0f ? 1.0f : -1.0f;
  float s0 = std::numeric_limits<float>::max(), s1 = -s0;
  for (const auto i : refill) {
    const float s = axis.dot(cloud[i] - frame.origin);
    s0 = std::min(s0, s);
    s1 = std::max(s1, s);
  }
  const double ncol = std::floor(double(s1 - s0) / cell) + 1.0;
  if (!(ncol >= 1.0 && ncol < 1e6)) return;
  const auto n = static_cast<std::size_t>(ncol);
  ws.col_sum.assign(n, 0.0);
  ws.col_cnt.assign(n, 0u);
  const auto col_of = [&](float s) {
    return std::min(n - 1, static_cast<std::size_t>(std::max(0.0f, (s - s0) / cell)));
  };
  for (const auto i : refill) {
    const Eigen::Vector3f x = cloud[i];
    const std::size_t c = col_of(axis.dot(x - frame.origin));
    ws.col_sum[c] += double(sign * frame.height(x));
    ++ws.col_cnt[c];
  }
  float r0 = std::numeric_limits<float>::max(), r1 = -r0;
  for (const auto& p : region) {
    const float s = axis.dot(p - frame.origin);
    r0 = std::min(r0, s);
    r1 = std::max(r1, s);
  }
  const std::size_t c0 = col_of(r0), c1 = col_of(r1);
  // The leaf's level: a least-squares line offset(s) through the central half of the region's
  // columns (the RANSAC plane may be tilted within its slab), weighted by the column counts.
  const std::size_t q = (c1 - c0) / 4, m0 = c0 + q, m1 = c1 - q;
  double w = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  ws.col_tmp.clear();
  for (std::size_t c = m0; c <= m1; ++c) {
    if (ws.col_cnt[c] == 0) continue;
    const double x = double(c), y = ws.col_sum[c] / double(ws.col_cnt[c]),
                 wc = double(ws.col_cnt[c]);
    w += wc;
    sx += wc * x;
    sy += wc * y;
    sxx += wc * x * x;
    sxy += wc * x * y;
    ws.col_tmp.push_back(ws.col_cnt[c]);
  }
  if (ws.col_tmp.empty()) return;
  const double den = w * sxx - sx * sx;
  const double slope = std::abs(den) > 1e-9 ? (w * sxy - sx * sy) / den : 0.0;
  const double icpt = (sy - slope * sx) / w;
  std::nth_element(ws.col_tmp.begin(),
                   ws.col_tmp.begin() + static_cast<std::ptrdiff_t>(ws.col_tmp.size() / 2),
                   ws.col_tmp.end());
  const double min_cnt = double(min_fill) * double(ws.col_tmp[ws.col_tmp.size() / 2]);
  const auto ends_leaf = [&](std::size_t c) {
    return double(ws.col_cnt[c]) < min_cnt ||
           ws.col_sum[c] / double(ws.col_cnt[c]) - (icpt + slope * double(c)) > double(step);
  };
  const std::size_t mid = (m0 + m1) / 2;
  for (std::size_t c = mid; c-- > 0;)
    if (ends_leaf(c)) {
      edge_lo = s0 + float(c + 1) * cell;
      break;
    }
  for (std::size_t c = mid + 1; c < n; ++c)
    if (ends_leaf(c)) {
      edge_hi = s0 + float(c) * cell;
      break;
    }
  // Every run of columns between frame steps that overlaps the region and is at least min_run
  // wide: a region grown across a flush leaf's casing into the wall holds the leaf as one run.
  if (runs)
    for (std::size_t c = 0; c < n;) {
      if (ends_leaf(c)) {
        ++c;
        continue;
      }
      std::size_t e = c;
      while (e < n && !ends_leaf(e)) ++e;
      const float lo = c == 0 ? -std::numeric_limits<float>::infinity() : s0 + float(c) * cell;
      const float hi = e == n ? std::numeric_limits<float>::infinity() : s0 + float(e) * cell;
      if (e > c0 && c <= c1 && float(e - c) * cell >= min_run) runs->emplace_back(lo, hi);
      c = e;
    }
}

/// The region pairs to be rated as one leaf split by a glass pane (see
/// door_leaf_params::strip_merge_angle_rad), in `ws.strip_pairs`.
inline void find_strip_pairs(const std::vector<Eigen::Vector3f>& points,
                             const region_growing_result& rg, const door_leaf_params& prm,
                             const Eigen::Vector3f& up, door_leaf_workspace& ws) {
  ws.strip_pairs.clear();
  const float sin_tilt = std::sin(prm.max_leaf_tilt_rad),
              cos_merge = std::cos(prm.strip_merge_angle_rad);
  ws.strips.assign(rg.regions(), door_leaf_workspace::strip_info{});
  bool any_narrow = false;
  for (std::size_t r = 0; r < rg.regions(); ++r) {
    ws.part_pts.clear();
    for (const std::uint32_t* it = rg.region_begin(r); it != rg.region_end(r); ++it)
      ws.part_pts.push_back(points[*it]);
    const auto fit = fit_plane<float>(ws.part_pts.begin(), ws.part_pts.end());
    if (!fit || std::abs(fit->model.normal.dot(up)) > sin_tilt) continue;
    const plane_frame f = plane_frame::make(fit->model, up, fit->centroid);
    Eigen::Vector2f lo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()),
        hi = -lo;
    for (const auto& p : ws.part_pts) {
      const Eigen::Vector2f st = f.to_2d(p);
      lo = lo.cwiseMin(st);
      hi = hi.cwiseMax(st);
    }
    const Eigen::Vector2f ext = hi - lo;
    auto& si = ws.strips[r];
    si.normal = fit->model.normal;
    si.centroid = fit->centroid;
    si.usable = ext.y() >= prm.min_region_height && ext.x() <= prm.max_region_width;
    si.narrow = ext.x() < prm.min_region_width;
    any_narrow = any_narrow || (si.usable && si.narrow);
  }
  if (!any_narrow) return;
  const float big = std::numeric_limits<float>::max();
  for (std::size_t a = 0; a < rg.regions(); ++a) {
    const auto& sa = ws.strips[a];
    if (!sa.usable) continue;
    for (std::size_t b = a + 1; b < rg.regions(); ++b) {
      const auto& sb = ws.strips[b];
      if (!sb.usable || !(sa.narrow || sb.narrow) || sa.normal.dot(sb.normal) < cos_merge) continue;
      const Eigen::Vector3f n = (sa.normal + sb.normal).normalized();
      const float range = 0.5f * (sa.centroid.norm() + sb.centroid.norm());
      const float slab = prm.refill_depth_margin + prm.depth_noise_coefficient * range * range;
      if (!(std::abs(n.dot(sb.centroid - sa.centroid)) <= slab)) continue;
      const Eigen::Vector3f mid = 0.5f * (sa.centroid + sb.centroid);
      const plane_frame f = plane_frame::make(plane3f(n, -n.dot(mid)), up, mid);
      Eigen::Vector2f lo[2], hi[2];
      for (int k = 0; k < 2; ++k) {
        lo[k] = Eigen::Vector2f(big, big);
        hi[k] = -lo[k];
        const std::size_t r = k == 0 ? a : b;
        for (const std::uint32_t* it = rg.region_begin(r); it != rg.region_end(r); ++it) {
          const Eigen::Vector2f st = f.to_2d(points[*it]);
          lo[k] = lo[k].cwiseMin(st);
          hi[k] = hi[k].cwiseMax(st);
        }
      }
      const int left = lo[0].x() <= lo[1].x() ? 0 : 1, right = 1 - left;
      const float gap = lo[right].x() - hi[left].x();
      const float width = std::max(hi[0].x(), hi[1].x()) - lo[left].x();
      const float overlap = std::min(hi[0].y(), hi[1].y()) - std::max(lo[0].y(), lo[1].y());
      const float shorter = std::min(hi[0].y() - lo[0].y(), hi[1].y() - lo[1].y());
      if (!(gap > 0.0f) || width < prm.min_region_width || width > prm.max_region_width ||
          !(overlap >= 0.5f * shorter))
        continue;
      // The gap must be a hole in the depth image (glass returns nothing, or the room behind
      // it): at most half as densely covered, within strip_gap_band of the plane, as the strips.
      const float g0 = hi[left].x(), g1 = lo[right].x();
      const float t0 = std::max(lo[0].y(), lo[1].y()), t1 = std::min(hi[0].y(), hi[1].y());
      std::size_t in_gap = 0;
      for (const auto& p : points) {
        if (!(std::abs(f.height(p)) <= prm.strip_gap_band)) continue;
        const Eigen::Vector2f st = f.to_2d(p);
        in_gap += st.x() > g0 && st.x() < g1 && st.y() > t0 && st.y() < t1 ? 1u : 0u;
      }
      const double leaf = double(prm.voxel.leaf_size);
      if (double(in_gap) > 0.5 * double(g1 - g0) * double(t1 - t0) / (leaf * leaf)) continue;
      ws.strip_pairs.emplace_back(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
    }
  }
}

inline void rate_leaf(door_leaf& d, const door_leaf_measures<double>& m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  d.measured = {d.width,
                d.height,
                d.has_handle ? d.handle_width : nan,
                d.has_handle ? d.handle_height : nan,
                d.has_handle ? d.handle_floor : nan,
                d.has_handle ? d.handle_frame : nan,
                d.height_discrepancy,
                std::abs(d.width_bottom - d.width_top)};
  const gaussian_measure<double>* ms[8] = {
      &m.door_width,   &m.door_height,  &m.handle_width,       &m.handle_height,
      &m.handle_floor, &m.handle_frame, &m.height_discrepancy, &m.width_discrepancy};
  for (int k = 0; k < 8; ++k)
    d.ratings[static_cast<std::size_t>(k)] =
        gaussian_rate(*ms[k], d.measured[static_cast<std::size_t>(k)],
                      k == 1 && m.visible_height_ideal ? d.visible_height : nan);
  d.confidence = combine_ratings(d.ratings.begin(), d.ratings.end());
}

}  // namespace detail

/// Detect closed door leaves in `cloud` (any cloud_view, organized or not; points in metres in
/// the sensor frame). Results in `ws.result`, returned by reference.
inline const door_leaf_result& detect_door_leaves(const cloud_view& cloud,
                                                  const door_leaf_params& prm,
                                                  door_leaf_workspace& ws) {
  prm.validate();
  auto& res = ws.result;
  res.doors.clear();
  res.candidates.clear();
  res.downsampled_points = res.regions = 0;
  const Eigen::Vector3f up = prm.up.normalized();

  // 1-3: voxel grid, normals, region growing.
  const voxel_grid_result& vg = voxel_grid(cloud, prm.voxel, ws.voxel);
  const cloud_view vcloud = vg.view();
  res.downsampled_points = vg.points.size();
  if (vg.points.size() < 3) return res;
  ws.index.build(vcloud, prm.normals.radius);
  estimate_normals(vcloud, ws.index, prm.normals, ws.normals, &ws.graph, prm.growing.radius,
                   ws.normals_scratch_);
  const region_growing_result& rg = region_growing(ws.normals, ws.graph, prm.growing, ws.growing);
  res.regions = rg.regions();

  // Floor candidates: the horizontal regions (their mean height along up).
  auto& floors = ws.floor_heights;
  floors.clear();
  const float cos_floor = std::cos(prm.floor_max_tilt_rad);
  for (std::size_t r = 0; r < rg.regions(); ++r) {
    Eigen::Vector3d nsum = Eigen::Vector3d::Zero();
    double hsum = 0;
    for (const std::uint32_t* it = rg.region_begin(r); it != rg.region_end(r); ++it) {
      nsum += ws.normals.normals[*it].cast<double>();
      hsum += up.dot(vg.points[*it]);
    }
    if (!(nsum.norm() > 0)) continue;
    if (nsum.normalized().dot(up.cast<double>()) < cos_floor) continue;
    floors.push_back(hsum / static_cast<double>(rg.region_size(r)));
  }

  const float sin_tilt = std::sin(prm.max_leaf_tilt_rad);
  // 4a (doorgeom, see strip_merge_angle_rad): pairs of coplanar strips, one leaf split by its
  // glass.
  ws.strip_pairs.clear();
  if (prm.strip_merge_angle_rad > 0.0f) detail::find_strip_pairs(vg.points, rg, prm, up, ws);
  const std::size_t units = rg.regions() + ws.strip_pairs.size();
  for (std::size_t r = 0; r < units; ++r) {
    // 4: early pruning: vertical plane, door-like extent. Units past the regions are merged
    // strip pairs: their first `split` points are one strip, the rest the other.
    ws.unit_idx.clear();
    std::size_t split = 0;
    if (r < rg.regions()) {
      ws.unit_idx.assign(rg.region_begin(r), rg.region_end(r));
    } else {
      const auto pr = ws.strip_pairs[r - rg.regions()];
      ws.unit_idx.assign(rg.region_begin(pr.first), rg.region_end(pr.first));
      split = ws.unit_idx.size();
      ws.unit_idx.insert(ws.unit_idx.end(), rg.region_begin(pr.second), rg.region_end(pr.second));
    }
    ws.region_pts.clear();
    for (const std::uint32_t i : ws.unit_idx) ws.region_pts.push_back(vg.points[i]);
    const auto fit = fit_plane<float>(ws.region_pts.begin(), ws.region_pts.end());
    if (!fit) continue;
    if (std::abs(fit->model.normal.dot(up)) > sin_tilt) continue;
    const plane_frame f0 = plane_frame::make(fit->model, up, fit->centroid);
    Eigen::Vector2f lo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()),
        hi = -lo;
    for (const auto& p : ws.region_pts) {
      const Eigen::Vector2f st = f0.to_2d(p);
      lo = lo.cwiseMin(st);
      hi = hi.cwiseMax(st);
    }
    const Eigen::Vector2f ext = hi - lo;
    if (ext.x() < prm.min_region_width || ext.x() > prm.max_region_width ||
        ext.y() < prm.min_region_height)
      continue;

    // 5: hull and refill from the input cloud.
    const float range = fit->centroid.norm();
    const float depth_tol = prm.depth_noise_coefficient * range * range;
    const auto& hull = region_hull(vcloud, ws.unit_idx.begin(), ws.unit_idx.end(), f0, ws.hull);
    refill_from_hull(cloud, f0, hull, prm.refill_depth_margin + depth_tol, prm.refill_hull_margin,
                     ws.refill);
    if (ws.refill.size() < 3) continue;

    // 6: RANSAC plane and projection.
    ransac_plane_params rp = prm.ransac;
    rp.threshold += depth_tol;
    rp.seed = prm.seed ^ (0x9E3779B97F4A7C15ull * (r + 1));
    const ransac_plane_result& rr =
        ransac_plane(cloud, ws.refill.begin(), ws.refill.end(), rp, ws.ransac);
    if (!rr.found || std::abs(rr.model.normal.dot(up)) > sin_tilt) continue;
    const plane_frame frame0 = plane_frame::make(rr.model, up, fit->centroid);
    // 7: borders and the two vertical frame lines.
    boundary_params bp = prm.boundary;
    const double hull_area = std::abs(detail::signed_area_raw(hull.data(), hull.size()));
    const double spacing =
        std::sqrt(hull_area / static_cast<double>(std::max<std::size_t>(1, rr.inliers.size())));
    bp.cell_size = std::max(bp.cell_size, static_cast<float>(prm.spacing_factor * spacing));
    const float inf = std::numeric_limits<float>::infinity();
    Eigen::Vector2f edge_lo(-inf, -inf), edge_hi(inf, inf);
    ws.segments.clear();
    if (prm.leaf_edge_step > 0.0f) {
      const float step = prm.leaf_edge_step * (prm.refill_depth_margin + depth_tol);
      for (int axis = 0; axis < 2; ++axis) {
        if (axis == 1 || split == 0) {
          detail::leaf_edges_from_frame_step(
              cloud, ws.refill, frame0, axis == 0 ? frame0.u : frame0.v, ws.region_pts,
              bp.cell_size, step, prm.edge_min_fill, ws, edge_lo[axis], edge_hi[axis],
              axis == 0 && split == 0 ? &ws.segments : nullptr, prm.min_region_width);
          continue;
        }
        // A strip pair: the left edge from the left strip, the right edge from the right one.
        double mean[2] = {0, 0};
        for (std::size_t k = 0; k < ws.region_pts.size(); ++k)
          mean[k < split ? 0 : 1] += double(frame0.to_2d(ws.region_pts[k]).x());
        mean[0] /= double(split);
        mean[1] /= double(ws.region_pts.size() - split);
        for (int side = 0; side < 2; ++side) {
          const bool first = (side == 0) == (mean[0] <= mean[1]);
          ws.part_pts.assign(first ? ws.region_pts.begin()
                                   : ws.region_pts.begin() + static_cast<std::ptrdiff_t>(split),
                             first ? ws.region_pts.begin() + static_cast<std::ptrdiff_t>(split)
                                   : ws.region_pts.end());
          float part_lo = -inf, part_hi = inf;
          detail::leaf_edges_from_frame_step(cloud, ws.refill, frame0, frame0.u, ws.part_pts,
                                             bp.cell_size, step, prm.edge_min_fill, ws, part_lo,
                                             part_hi);
          (side == 0 ? edge_lo.x() : edge_hi.x()) = side == 0 ? part_lo : part_hi;
        }
      }
    }
    if (ws.segments.empty()) ws.segments.emplace_back(edge_lo.x(), edge_hi.x());
    for (std::size_t sg = 0; sg < ws.segments.size(); ++sg) {
      door_leaf d;
      d.plane = rr.model;
      d.frame = frame0;
      d.region_points = ws.region_pts.size();
      d.leaf_points = rr.inliers.size();
      edge_lo.x() = ws.segments[sg].first;
      edge_hi.x() = ws.segments[sg].second;
      ws.leaf_2d.clear();
      for (const auto i : rr.inliers) {
        const Eigen::Vector2f st = d.frame.to_2d(cloud[i]);
        if ((st.array() >= edge_lo.array()).all() && (st.array() <= edge_hi.array()).all())
          ws.leaf_2d.push_back(st);
      }
      const boundary_result& br = find_borders(ws.leaf_2d, bp, ws.boundary);
      vertical_lines_params lp = prm.lines;
      lp.seed = prm.seed ^ (0xBF58476D1CE4E5B9ull * (r + 1));
      const vertical_lines_result& vl = fit_vertical_lines(ws.leaf_2d, br.outer, lp, ws.lines);
      if (!vl.found) continue;
      vertical_line L = vl.left;
      vertical_line R = vl.right;
      // Side heights from the leaf points along each line (see edge_band).
      for (int side = 0; side < 2; ++side) {
        vertical_line& ln = side == 0 ? L : R;
        ws.edge_t.clear();
        for (const auto& q : ws.leaf_2d) {
          const float ds = side == 0 ? q.x() - ln.s_at(q.y()) : ln.s_at(q.y()) - q.x();
          if (ds >= -prm.lines.inlier_threshold && ds <= prm.edge_band) ws.edge_t.push_back(q.y());
        }
        if (ws.edge_t.empty()) continue;
        std::sort(ws.edge_t.begin(), ws.edge_t.end());
        std::size_t rb = 0, bb = 0, be = 0;
        for (std::size_t k = 1; k <= ws.edge_t.size(); ++k)
          if (k == ws.edge_t.size() || ws.edge_t[k] - ws.edge_t[k - 1] > prm.lines.max_gap) {
            if (ws.edge_t[k - 1] - ws.edge_t[rb] > ws.edge_t[be] - ws.edge_t[bb]) {
              bb = rb;
              be = k - 1;
            }
            rb = k;
          }
        ln.t_min = ws.edge_t[bb];
        ln.t_max = ws.edge_t[be];
      }
      // Floor level along the leaf's v axis (see the file comment).
      const double up_v = up.dot(d.frame.v), up_o = up.dot(d.frame.origin);
      const double leaf_bottom = std::min(L.t_min, R.t_min);
      bool floor_known = false, bottom_out_of_view = false;
      d.floor_t = leaf_bottom;
      if (up_v > 0.5) {
        double best_floor = std::numeric_limits<double>::quiet_NaN();
        for (const double h : floors) {  // the highest horizontal region just below the leaf
          const double t = (h - up_o) / up_v;
          if (t <= leaf_bottom + 0.05 &&
              t >= leaf_bottom - static_cast<double>(prm.floor_snap) - 0.1 && !(t <= best_floor))
            best_floor = t;
        }
        float vis_min = std::numeric_limits<float>::max();
        for (const auto& p : vg.points) {
          if (!(std::abs(d.frame.height(p)) <= prm.visible_band)) continue;
          const Eigen::Vector2f st = d.frame.to_2d(p);
          if (st.x() >= L.s_at(st.y()) && st.x() <= R.s_at(st.y()))
            vis_min = std::min(vis_min, st.y());
        }
        const bool bottom_cut = leaf_bottom - static_cast<double>(vis_min) < 0.05;
        if (std::isfinite(best_floor)) {
          d.floor_t = best_floor;
          floor_known = true;
        } else if (bottom_cut && std::isfinite(prm.sensor_height)) {
          // The leaf's bottom is out of view: the floor from the sensor height, no snapping.
          d.floor_t = (-static_cast<double>(prm.sensor_height) - up_o) / up_v;
          bottom_out_of_view = true;
        }
      }
      const double snap_to = floor_known ? d.floor_t : leaf_bottom;
      if (!bottom_out_of_view && prm.floor_snap > 0.0f)
        for (vertical_line* ln : {&L, &R})
          if (ln->t_min - snap_to <= prm.floor_snap) ln->t_min = static_cast<float>(snap_to);

      const float tb = std::max(L.t_min, R.t_min), tt = std::min(L.t_max, R.t_max);
      d.width_bottom = R.s_at(tb) - L.s_at(tb);
      d.width_top = R.s_at(tt) - L.s_at(tt);
      d.width = 0.5 * (d.width_bottom + d.width_top);
      d.height_left = L.length();
      d.height_right = R.length();
      d.height = 0.5 * (d.height_left + d.height_right);
      d.corners = {
          d.frame.to_3d({L.s_at(L.t_min), L.t_min}), d.frame.to_3d({R.s_at(R.t_min), R.t_min}),
          d.frame.to_3d({R.s_at(R.t_max), R.t_max}), d.frame.to_3d({L.s_at(L.t_max), L.t_max})};

      // Visible extent ("cloud-height") along each frame line: the downsampled points within
      // visible_band of the leaf plane and edge_band inside the line. A side whose end reaches the
      // visible limit (within view_cut_tolerance) is cut by the field of view there.
      float vis_lo[2], vis_hi[2];
      for (int side = 0; side < 2; ++side) {
        const vertical_line& ln = side == 0 ? L : R;
        vis_lo[side] = std::numeric_limits<float>::max();
        vis_hi[side] = -vis_lo[side];
        for (const auto& p : vg.points) {
          if (!(std::abs(d.frame.height(p)) <= prm.visible_band)) continue;
          const Eigen::Vector2f st = d.frame.to_2d(p);
          const float ds = side == 0 ? st.x() - ln.s_at(st.y()) : ln.s_at(st.y()) - st.x();
          if (ds < -prm.lines.inlier_threshold || ds > prm.edge_band) continue;
          vis_lo[side] = std::min(vis_lo[side], st.y());
          vis_hi[side] = std::max(vis_hi[side], st.y());
        }
        if (vis_hi[side] < vis_lo[side]) vis_lo[side] = vis_hi[side] = 0.5f * (ln.t_min + ln.t_max);
      }
      d.visible_height = 0.5 * (double(vis_hi[0] - vis_lo[0]) + double(vis_hi[1] - vis_lo[1]));
      {
        const float tol = prm.view_cut_tolerance;
        const bool top_cut = L.t_max >= vis_hi[0] - tol && R.t_max >= vis_hi[1] - tol;
        const bool bottom_cut = L.t_min <= vis_lo[0] + tol && R.t_min <= vis_lo[1] + tol;
        // heightDis compares the sides where the view does not cut them (both ends cut: 0).
        if (top_cut && bottom_cut) {
          d.height_discrepancy = 0.0;
        } else if (top_cut) {
          d.height_discrepancy = std::abs(double(L.t_min) - double(R.t_min));
        } else if (bottom_cut) {
          d.height_discrepancy = std::abs(double(L.t_max) - double(R.t_max));
        } else {
          d.height_discrepancy = std::abs(d.height_left - d.height_right);
        }
      }

      // 8: handle candidates from the inner border points.
      ws.inner_pts.clear();
      for (const auto i : br.inner)
        ws.inner_pts.emplace_back(ws.leaf_2d[i].x(), ws.leaf_2d[i].y(), 0.0f);
      const euclidean_cluster_result& cl =
          euclidean_cluster(make_cloud_view(ws.inner_pts), prm.handle_cluster, ws.clusters);
      double best = -1;
      const auto consider = [&](const Eigen::Vector2f& blo, const Eigen::Vector2f& bhi) {
        const float tc = 0.5f * (blo.y() + bhi.y());
        // Outside the frame lines (a shadow may touch a line: tolerance 2 inlier thresholds).
        const float slack = 2.0f * prm.lines.inlier_threshold;
        if (blo.x() < L.s_at(tc) - slack || bhi.x() > R.s_at(tc) + slack) return;
        const double kw = bhi.x() - blo.x(), kh = bhi.y() - blo.y();
        const double min_extent = double(prm.min_handle_cells) * double(bp.cell_size);
        if (kw < min_extent || kh < min_extent) return;
        const double dfl = tc - d.floor_t;
        const double dfr =
            std::max(0.0, double(std::min(blo.x() - L.s_at(tc), R.s_at(tc) - bhi.x())));
        const double r4[4] = {gaussian_rate(prm.measures.handle_width, kw),
                              gaussian_rate(prm.measures.handle_height, kh),
                              gaussian_rate(prm.measures.handle_floor, dfl),
                              gaussian_rate(prm.measures.handle_frame, dfr)};
        const double score = combine_ratings(r4, r4 + 4);
        if (score > best) {
          best = score;
          d.has_handle = true;
          d.handle_width = kw;
          d.handle_height = kh;
          d.handle_floor = dfl;
          d.handle_frame = dfr;
          d.handle_corners = {d.frame.to_3d({blo.x(), blo.y()}), d.frame.to_3d({bhi.x(), blo.y()}),
                              d.frame.to_3d({bhi.x(), bhi.y()}), d.frame.to_3d({blo.x(), bhi.y()})};
        }
      };
      const double kw_max = prm.measures.handle_width.ideals[0] +
                            prm.handle_split_deviations * prm.measures.handle_width.deviation;
      const double kh_max = prm.measures.handle_height.ideals[0] +
                            prm.handle_split_deviations * prm.measures.handle_height.deviation;
      for (std::size_t c = 0; c < cl.clusters(); ++c) {
        Eigen::Vector2f blo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()),
            bhi = -blo;
        for (std::uint32_t k = cl.offsets[c]; k < cl.offsets[c + 1]; ++k) {
          const Eigen::Vector2f q = ws.inner_pts[cl.indices[k]].head<2>();
          blo = blo.cwiseMin(q);
          bhi = bhi.cwiseMax(q);
        }
        consider(blo, bhi);
        if (!(prm.handle_split_deviations > 0.0f) ||
            (bhi.x() - blo.x() <= kw_max && bhi.y() - blo.y() <= kh_max))
          continue;
        // A handle's shadow joined to a larger hole (a glass inlay next to the handle): the hole's
        // border in columns (rows) that are handle-sized across is the handle's part.
        for (int axis = 0; axis < 2; ++axis) {
          const int other = 1 - axis;
          const float cell = bp.cell_size;
          const double nb = std::floor(double(bhi[axis] - blo[axis]) / cell) + 1.0;
          if (!(nb >= 1.0 && nb < 1e5)) continue;
          const auto nbins = static_cast<std::size_t>(nb);
          const float big = std::numeric_limits<float>::max();
          ws.split_lo.assign(nbins, big);
          ws.split_hi.assign(nbins, -big);
          for (std::uint32_t k = cl.offsets[c]; k < cl.offsets[c + 1]; ++k) {
            const Eigen::Vector2f q = ws.inner_pts[cl.indices[k]].head<2>();
            const auto bin =
                std::min(nbins - 1, static_cast<std::size_t>((q[axis] - blo[axis]) / cell));
            ws.split_lo[bin] = std::min(ws.split_lo[bin], q[other]);
            ws.split_hi[bin] = std::max(ws.split_hi[bin], q[other]);
          }
          const double across_max = axis == 0 ? kh_max : kw_max;
          for (std::size_t r0 = 0; r0 < nbins;) {
            const auto small = [&](std::size_t k) {
              return ws.split_hi[k] >= ws.split_lo[k] &&
                     double(ws.split_hi[k] - ws.split_lo[k]) <= across_max;
            };
            if (!small(r0)) {
              ++r0;
              continue;
            }
            std::size_t r1 = r0;
            Eigen::Vector2f slo(big, big), shi(-big, -big);
            while (r1 < nbins && small(r1)) {
              slo[other] = std::min(slo[other], ws.split_lo[r1]);
              shi[other] = std::max(shi[other], ws.split_hi[r1]);
              ++r1;
            }
            slo[axis] = blo[axis] + float(r0) * cell;
            shi[axis] = std::min(bhi[axis], blo[axis] + float(r1) * cell);
            // A run that spans the whole hole is not a part of it.
            if (r0 > 0 || r1 < nbins) consider(slo, shi);
            r0 = r1;
          }
        }
      }

      // 9: rating.
      detail::rate_leaf(d, prm.measures);
      res.candidates.push_back(d);
    }  // segments
  }
  // By confidence, highest first, ties in candidate order (stable, without stable_sort's buffer).
  ws.cand_order.resize(res.candidates.size());
  for (std::size_t k = 0; k < ws.cand_order.size(); ++k) ws.cand_order[k] = k;
  std::sort(ws.cand_order.begin(), ws.cand_order.end(), [&](std::size_t a, std::size_t b) {
    const double lo = -std::numeric_limits<double>::infinity();  // NaN ranks last
    const double ca = std::isnan(res.candidates[a].confidence) ? lo : res.candidates[a].confidence;
    const double cb = std::isnan(res.candidates[b].confidence) ? lo : res.candidates[b].confidence;
    return ca > cb || (!(cb > ca) && a < b);
  });
  ws.cand_sorted.clear();
  for (const std::size_t k : ws.cand_order) ws.cand_sorted.push_back(res.candidates[k]);
  res.candidates.swap(ws.cand_sorted);
  // One leaf can be grown as several regions whose refills cover the same leaf: a candidate whose
  // centre lies on a better candidate's leaf (within 0.1 m of its plane, inside its frame lines)
  // is the same leaf and is dropped.
  std::size_t kept = 0;
  for (std::size_t k = 0; k < res.candidates.size(); ++k) {
    const door_leaf& d = res.candidates[k];
    const Eigen::Vector3f c = 0.25f * (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]);
    bool same = false;
    for (std::size_t j = 0; j < kept && !same; ++j) {
      const door_leaf& b = res.candidates[j];
      if (!(std::abs(b.frame.height(c)) <= 0.1f)) continue;
      const Eigen::Vector2f st = b.frame.to_2d(c);
      const Eigen::Vector2f bl = b.frame.to_2d(b.corners[0]), br = b.frame.to_2d(b.corners[1]);
      const Eigen::Vector2f tr = b.frame.to_2d(b.corners[2]), tl = b.frame.to_2d(b.corners[3]);
      same = st.x() >= std::min(bl.x(), tl.x()) && st.x() <= std::max(br.x(), tr.x()) &&
             st.y() >= std::min(bl.y(), br.y()) && st.y() <= std::max(tl.y(), tr.y());
    }
    if (!same) res.candidates[kept++] = d;
  }
  res.candidates.resize(kept);
  for (const auto& d : res.candidates)
    if (d.confidence >= prm.confidence_threshold) res.doors.push_back(d);
  return res;
}

/// Convenience overload that allocates its own workspace.
[[nodiscard]] inline door_leaf_result detect_door_leaves(const cloud_view& cloud,
                                                         const door_leaf_params& params = {}) {
  door_leaf_workspace ws;
  detect_door_leaves(cloud, params, ws);
  return std::move(ws.result);
}

}  // namespace doorgeom
