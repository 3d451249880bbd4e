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
///  6. RANSAC plane of the refilled points, projection onto it (§III-C): every refilled point
///     (project_all_points, the paper) or the plane's inliers only   cloud/ransac_plane.hpp
///  7. outer and inner border points; two vertical RANSAC lines on the outer border give the
///     leaf's width (bottom / top) and height (left / right) (§III-C)     cloud/boundary.hpp
///  8. Euclidean clusters of the inner border points = handle candidates (§III-D), each rated by
///     size (kwidth, kheight) and position (dfloor, dframe); the best is kept
///                                                           cloud/euclidean_cluster.hpp
///  9. Gaussian rating of Table I's eight measures, uniform combination, threshold (§III-E)
///                                                           rating/gaussian_rating.hpp
///
/// The stages detect_door_leaves calls live in detect/door_leaf/ (namespace door_leaf_stages):
/// params.hpp, types.hpp, regions.hpp (floors, strip pairs, step 4), leaf_plane.hpp (steps 5-6),
/// leaf_edges.hpp (doorgeom's frame step), frame_lines.hpp (step 7's measures), handle.hpp (step 8)
/// and rating.hpp (step 9); docs/door_leaf.md lists them.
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
///   `visible_band` of the leaf plane and `edge_band` inside the line. It is a second ideal only
///   when the field of view cuts the leaf ("if the camera cannot see the whole height of the door
///   ... the algorithm rates the leaf with the maximum visual height"): when a top corner of the
///   leaf lies at the highest elevation of the cloud's points (within view_cut_tolerance at its
///   range; height_cut_by_view: the low aperture cuts the top; a bottom at the view's lower edge
///   does not count). A leaf whose top is in view (a free-standing stack of boxes) is rated
///   against the dheight ideals alone. heightDis is measured
///   where the view does not cut the sides (see view_cut_tolerance): seen at an angle, the view
///   cuts the two sides at different heights.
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
/// Why `paper()` detects fewer doors than the paper reports (0.72 at 0.8, §IV-B): the readings
/// of the paper that cost detections, each changed alone in `paper()` (door_leaf_3d seed 1, its
/// first two recordings: 168 doors, 42 negatives; paper() itself 0.250, no false positive;
/// docs/door_leaf.md, "Why paper() finds fewer doors"):
/// - Table I's "Var." column read as the deviation v_dev that the formula divides by (doorgeom)
///   and not as a variance: with v_dev = sqrt(Var.) the rate is 0.768, near the paper's 0.72,
///   but 6 of the 42 negatives pass 0.8 (the paper saw none). The largest single cost is dfloor's
///   deviation 0.01 m (a handle hole 2 cm off 1.05 m rates 0.14): 67 of the 126 misses have
///   dfloor as their lowest rating; dfloor's deviation alone at 0.10 m gives 0.637 (1 false
///   positive), all four handle deviations as in the recommended preset 0.667.
/// - No leaf at 2.2 m is found with the paper's radii (2 cm voxels, 5 cm normals, 3 cm growing):
///   0.000 at 2.2 m in every paper variant (no candidate), against 0.167 with the recommended
///   radii; the paper reports 0.111.
/// - The refill's hull margin of 2 cm ("some millimeter depth"): 6 cm gives 0.286.
/// - Projecting every refilled point onto the RANSAC plane (the paper's words, project_all_points)
///   rather than its inliers: 0.250 against 0.280 with the inliers only.
/// - The depth-dependent slab (depth_noise_coefficient) changes nothing at these ranges (0.244).
///
/// Thread safety: a detector call only touches its own workspace; two threads with their own
/// workspaces may run on the same cloud.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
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
#include "doorgeom/detect/door_leaf/frame_lines.hpp"
#include "doorgeom/detect/door_leaf/handle.hpp"
#include "doorgeom/detect/door_leaf/leaf_edges.hpp"
#include "doorgeom/detect/door_leaf/leaf_plane.hpp"
#include "doorgeom/detect/door_leaf/params.hpp"
#include "doorgeom/detect/door_leaf/rating.hpp"
#include "doorgeom/detect/door_leaf/regions.hpp"
#include "doorgeom/detect/door_leaf/types.hpp"
#include "doorgeom/rating/gaussian_rating.hpp"

namespace doorgeom {

/// Detect closed door leaves in `cloud` (any cloud_view, organized or not; points in metres in
/// the sensor frame). Results in `ws.result`, returned by reference.
inline const door_leaf_result& detect_door_leaves(const cloud_view& cloud,
                                                  const door_leaf_params& prm,
                                                  door_leaf_workspace& ws) {
  namespace st = door_leaf_stages;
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
  region_growing(ws.normals, ws.graph, prm.growing, ws.growing, ws.regions);
  const region_growing_result& rg = ws.regions;
  res.regions = rg.regions();

  // The view's vertical limits (is a leaf cut by them? Table I's cloud-height) and the floor
  // candidates for dfloor: the horizontal regions.
  st::view_limits(vg.points, up, ws.view_elevation_lo, ws.view_elevation_hi);
  st::floor_candidates(vg, rg, up, prm, ws);

  // 4a (doorgeom, see strip_merge_angle_rad): pairs of coplanar strips, one leaf split by its
  // glass.
  ws.strip_pairs.clear();
  if (prm.strip_merge_angle_rad > 0.0f) st::find_strip_pairs(vg.points, rg, prm, up, ws);
  const std::size_t units = rg.regions() + ws.strip_pairs.size();
  for (std::size_t r = 0; r < units; ++r) {
    // 4 (§V-A): early pruning of the region (or strip pair): a vertical plane, door-like extent.
    const std::size_t split = st::gather_unit(r, rg, vg.points, ws);
    std::optional<plane_fit<float>> fit;
    if (!st::early_pruning(prm, up, ws.region_pts, fit)) continue;
    const plane_frame f0 = plane_frame::make(fit->model, up, fit->centroid);

    // 5-6 (§III-C): hull, refill from the input cloud, RANSAC plane; the border raster's cell.
    const float range = fit->centroid.norm();
    const float depth_tol = prm.depth_noise_coefficient * range * range;
    boundary_params bp = prm.boundary;
    const ransac_plane_result* rrp =
        st::refill_and_fit(cloud, vcloud, prm, up, f0, r, depth_tol, ws, bp.cell_size);
    if (!rrp) continue;
    const ransac_plane_result& rr = *rrp;
    const plane_frame frame0 = plane_frame::make(rr.model, up, fit->centroid);
    // 7 (§III-C): borders and the two vertical frame lines.
    const float inf = std::numeric_limits<float>::infinity();
    Eigen::Vector2f edge_lo(-inf, -inf), edge_hi(inf, inf);
    // doorgeom (leaf_edge_step): the leaf ends at the frame's depth step.
    st::leaf_edges(cloud, prm, frame0, depth_tol, split, bp.cell_size, ws, edge_lo, edge_hi);
    if (ws.segments.empty()) ws.segments.emplace_back(edge_lo.x(), edge_hi.x());
    for (std::size_t sg = 0; sg < ws.segments.size(); ++sg) {
      door_leaf d;
      d.plane = rr.model;
      d.frame = frame0;
      d.region_points = ws.region_pts.size();
      d.leaf_points = rr.inliers.size();
      edge_lo.x() = ws.segments[sg].first;
      edge_hi.x() = ws.segments[sg].second;
      st::project_onto_plane(cloud, prm, rr, ws.refill, d.frame, edge_lo, edge_hi, ws.leaf_2d);
      find_borders(ws.leaf_2d, bp, ws.boundary, ws.borders);
      const boundary_result& br = ws.borders;
      vertical_lines_params lp = prm.lines;
      lp.seed = prm.seed ^ (0xBF58476D1CE4E5B9ull * (r + 1));
      fit_vertical_lines(ws.leaf_2d, br.outer, lp, ws.lines, ws.frame_lines);
      const vertical_lines_result& vl = ws.frame_lines;
      if (!vl.found) continue;
      vertical_line L = vl.left;
      vertical_line R = vl.right;
      // Side heights, floor, the leaf's measures and its visible extent (§III-C, Table I).
      st::side_heights(prm, ws, L, R);
      st::floor_level(prm, up, ws.floor_heights, vg.points, L, R, d);
      st::leaf_measures(L, R, d);
      st::visible_extent(prm, vg.points, L, R, d);
      st::height_cut_by_view(prm, up, ws.view_elevation_hi, d);

      // 8 (§III-D): the handle.
      st::find_handle(br, L, R, bp.cell_size, prm, ws, d);

      // 9: rating.
      st::rate_leaf(d, prm.measures);
      res.candidates.push_back(d);
    }  // segments
  }
  // §III-E: candidates by confidence, one per leaf; the doors pass the threshold.
  st::rank_candidates(prm, ws, res);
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
