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
/// The stages detect_door_leaves calls live in detect/door_leaf/ (namespace door_leaf_stages):
/// params.hpp, types.hpp, regions.hpp (steps 1-3, floors, strip pairs, step 4), leaf_plane.hpp
/// (steps 5-6), leaf_edges.hpp (doorgeom's frame step), candidate.hpp (steps 4-9 of one region),
/// frame_lines.hpp (step 7's measures), handle.hpp (step 8) and rating.hpp (step 9);
/// docs/door_leaf.md lists them.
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
#include "doorgeom/detect/door_leaf/candidate.hpp"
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
/// the sensor frame) into `out` (cleared first; no allocation once `ws` and `out` are warm).
inline void detect_door_leaves(const cloud_view& cloud, const door_leaf_params& prm,
                               door_leaf_workspace& ws, door_leaf_result& out) {
  namespace st = door_leaf_stages;
  prm.validate();
  out.doors.clear();
  out.candidates.clear();
  out.downsampled_points = out.regions = 0;
  const Eigen::Vector3f up = prm.up.normalized();

  // 1-3 (§III-B/C): voxel grid, normals, region growing.
  const bool grown = st::grow_regions(cloud, prm, ws);
  out.downsampled_points = ws.voxels.points.size();
  if (!grown) return;
  out.regions = ws.regions.regions();

  // Floor candidates for dfloor: the horizontal regions.
  st::floor_candidates(ws.voxels, ws.regions, up, prm, ws);

  // 4a (doorgeom, see strip_merge_angle_rad): pairs of coplanar strips, one leaf split by its
  // glass.
  ws.strip_pairs.clear();
  if (prm.strip_merge_angle_rad > 0.0f)
    st::find_strip_pairs(ws.voxels.points, ws.regions, prm, up, ws);

  // 4-9 (§V-A, §III-C/D/E): each region (or strip pair) that passes the early pruning gives
  // rated leaf candidates.
  const std::size_t units = ws.regions.regions() + ws.strip_pairs.size();
  for (std::size_t r = 0; r < units; ++r)
    st::unit_candidates(cloud, prm, up, r, ws, out.candidates);

  // §III-E: candidates by confidence, one per leaf; the doors pass the threshold.
  st::rank_candidates(prm, ws, out);
}

/// Convenience overload that allocates its own workspace.
[[nodiscard]] inline door_leaf_result detect_door_leaves(const cloud_view& cloud,
                                                         const door_leaf_params& params = {}) {
  door_leaf_workspace ws;
  door_leaf_result out;
  detect_door_leaves(cloud, params, ws, out);
  return out;
}

}  // namespace doorgeom
