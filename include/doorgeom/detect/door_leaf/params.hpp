// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Parameters of the door-leaf detector (door-leaf-detection-3d-sensor, §III): defaults are the
/// recommended values, `paper()` the paper's; docs/door_leaf.md says why they differ.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "doorgeom/cloud/boundary.hpp"
#include "doorgeom/cloud/euclidean_cluster.hpp"
#include "doorgeom/cloud/normals.hpp"
#include "doorgeom/cloud/ransac_plane.hpp"
#include "doorgeom/cloud/region_growing.hpp"
#include "doorgeom/cloud/voxel_grid.hpp"
#include "doorgeom/core/check.hpp"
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
  bool project_all_points = false;          ///< §III-C: project every refilled point (paper: true)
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
    p.project_all_points = true;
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
  DOORGEOM_CHECK(in(growing.angle_threshold_rad, 0, 3.14159265),
                 "door_leaf_params.growing.angle_threshold_rad must be in [0, pi] rad");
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
  DOORGEOM_CHECK(ransac.threshold_m > 0 && ransac.threshold_m <= 10,
                 "door_leaf_params.ransac.threshold_m must be in (0, 10] m");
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
  DOORGEOM_CHECK(lines.inlier_threshold_m > 0 && lines.inlier_threshold_m <= 10,
                 "door_leaf_params.lines.inlier_threshold_m must be in (0, 10] m");
  DOORGEOM_CHECK(lines.max_tilt_rad >= 0 && lines.max_tilt_rad < 1.5f,
                 "door_leaf_params.lines.max_tilt_rad must be in [0, 1.5) rad");
  DOORGEOM_CHECK(in(lines.min_separation_m, 0, 100),
                 "door_leaf_params.lines.min_separation_m must be in [0, 100] m");
  DOORGEOM_CHECK(lines.iterations >= 1 && lines.iterations <= 10000000,
                 "door_leaf_params.lines.iterations must be in [1, 1e7]");
  DOORGEOM_CHECK(in(lines.max_gap_m, 0, 100),
                 "door_leaf_params.lines.max_gap_m must be in [0, 100] m");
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

}  // namespace doorgeom
