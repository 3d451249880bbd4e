// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Steps 4-9 of the door-leaf detector for one region (door-leaf-detection-3d-sensor §V-A,
/// §III-C/D/E): early pruning, hull and refill, RANSAC plane, borders and frame lines, the
/// handle and the rating. detect_door_leaves calls unit_candidates once per grown region (or
/// doorgeom's strip pair); the steps themselves are in the sibling stage headers.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/boundary.hpp"
#include "doorgeom/cloud/ransac_plane.hpp"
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

namespace doorgeom {
namespace door_leaf_stages {

/// Steps 7-9 for the leaf part [lo.x, hi.x] of a fitted plane: its points in the plane frame,
/// outer and inner borders, the two vertical frame lines (§III-C), the leaf's measures, the
/// handle (§III-D) and the rating (§III-E). Appends the rated candidate to `out`, or nothing when
/// no pair of frame lines is found.
inline void part_candidate(const cloud_view& cloud, const door_leaf_params& prm,
                           const Eigen::Vector3f& up, std::size_t r, const ransac_plane_result& rr,
                           const plane_frame& frame, const Eigen::Vector2f& lo,
                           const Eigen::Vector2f& hi, const boundary_params& bp,
                           door_leaf_workspace& ws, std::vector<door_leaf>& out) {
  door_leaf d;
  d.plane = rr.model;
  d.frame = frame;
  d.region_points = ws.region_pts.size();
  d.leaf_points = rr.inliers.size();
  ws.leaf_2d.clear();
  for (const auto i : rr.inliers) {
    const Eigen::Vector2f st = d.frame.to_2d(cloud[i]);
    if ((st.array() >= lo.array()).all() && (st.array() <= hi.array()).all())
      ws.leaf_2d.push_back(st);
  }
  find_borders(ws.leaf_2d, bp, ws.boundary, ws.borders);
  vertical_lines_params lp = prm.lines;
  lp.seed = prm.seed ^ (0xBF58476D1CE4E5B9ull * (r + 1));
  fit_vertical_lines(ws.leaf_2d, ws.borders.outer, lp, ws.lines, ws.frame_lines);
  if (!ws.frame_lines.found) return;
  vertical_line L = ws.frame_lines.left;
  vertical_line R = ws.frame_lines.right;
  // Side heights, floor, the leaf's measures and its visible extent (§III-C, Table I).
  side_heights(prm, ws, L, R);
  floor_level(prm, up, ws.floor_heights, ws.voxels.points, L, R, d);
  leaf_measures(L, R, d);
  visible_extent(prm, ws.voxels.points, L, R, d);
  // 8 (§III-D): the handle.
  find_handle(ws.borders, L, R, bp.cell_size, prm, ws, d);
  // 9 (§III-E): rating.
  rate_leaf(d, prm.measures);
  out.push_back(d);
}

/// Steps 4-9 for unit r (a grown region, or a strip pair after the regions): early pruning
/// (§V-A), hull, refill and RANSAC plane (§III-C), doorgeom's frame-step edges (leaf_edge_step),
/// then part_candidate for each leaf part between them. Appends the candidates to `out`.
inline void unit_candidates(const cloud_view& cloud, const door_leaf_params& prm,
                            const Eigen::Vector3f& up, std::size_t r, door_leaf_workspace& ws,
                            std::vector<door_leaf>& out) {
  // 4 (§V-A): early pruning of the region (or strip pair): a vertical plane, door-like extent.
  const std::size_t split = gather_unit(r, ws.regions, ws.voxels.points, ws);
  std::optional<plane_fit<float>> fit;
  if (!early_pruning(prm, up, ws.region_pts, fit)) return;
  const plane_frame f0 = plane_frame::make(fit->model, up, fit->centroid);

  // 5-6 (§III-C): hull, refill from the input cloud, RANSAC plane; the border raster's cell.
  const float range = fit->centroid.norm();
  const float depth_tol = prm.depth_noise_coefficient * range * range;
  boundary_params bp = prm.boundary;
  const ransac_plane_result* rr =
      refill_and_fit(cloud, ws.voxels.view(), prm, up, f0, r, depth_tol, ws, bp.cell_size);
  if (!rr) return;
  const plane_frame frame = plane_frame::make(rr->model, up, fit->centroid);

  // 7 (§III-C), doorgeom (leaf_edge_step): the leaf ends at the frame's depth step.
  const float inf = std::numeric_limits<float>::infinity();
  Eigen::Vector2f lo(-inf, -inf), hi(inf, inf);
  leaf_edges(cloud, prm, frame, depth_tol, split, bp.cell_size, ws, lo, hi);
  if (ws.segments.empty()) ws.segments.emplace_back(lo.x(), hi.x());
  for (std::size_t sg = 0; sg < ws.segments.size(); ++sg) {
    lo.x() = ws.segments[sg].first;
    hi.x() = ws.segments[sg].second;
    part_candidate(cloud, prm, up, r, *rr, frame, lo, hi, bp, ws, out);
  }
}

}  // namespace door_leaf_stages
}  // namespace doorgeom
