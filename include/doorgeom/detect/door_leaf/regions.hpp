// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The regions of the door-leaf detector (door-leaf-detection-3d-sensor, §III-B/C, §V-A): the
/// floor candidates among the grown regions, and doorgeom's pairs of coplanar strips (a leaf
/// split by a glass pane, Fig. 9b; off in `door_leaf_params::paper()`).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/convex_hull.hpp"
#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/cloud/normals.hpp"
#include "doorgeom/cloud/region_growing.hpp"
#include "doorgeom/cloud/voxel_grid.hpp"
#include "doorgeom/core/plane.hpp"
#include "doorgeom/detect/door_leaf/params.hpp"
#include "doorgeom/detect/door_leaf/types.hpp"

namespace doorgeom {
namespace door_leaf_stages {

/// Steps 1-3 (§III-B/C): the voxel grid's centroids (ws.voxels), their normals and radius graph,
/// and the regions grown over them (ws.regions). False, with no regions, when fewer than three
/// centroids remain.
inline bool grow_regions(const cloud_view& cloud, const door_leaf_params& prm,
                         door_leaf_workspace& ws) {
  voxel_grid(cloud, prm.voxel, ws.voxel, ws.voxels);
  if (ws.voxels.points.size() < 3) return false;
  const cloud_view vcloud = ws.voxels.view();
  ws.index.build(vcloud, prm.normals.radius);
  estimate_normals(vcloud, ws.index, prm.normals, ws.normals, &ws.graph, prm.growing.radius,
                   ws.normals_scratch_);
  region_growing(ws.normals, ws.graph, prm.growing, ws.growing, ws.regions);
  return true;
}

/// The floor candidates for dfloor (file comment of door_leaf_detector.hpp): the mean height
/// along `up` of every region whose summed normal lies within floor_max_tilt_rad of up, into
/// ws.floor_heights.
inline void floor_candidates(const voxel_grid_result& vg, const region_growing_result& rg,
                             const Eigen::Vector3f& up, const door_leaf_params& prm,
                             door_leaf_workspace& ws) {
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

/// Unit r of the early pruning: region r, or (r >= the regions) strip pair r - regions; its
/// point indices into ws.unit_idx, its points into ws.region_pts. Returns the number of points of
/// a pair's first strip (0 for a region).
inline std::size_t gather_unit(std::size_t r, const region_growing_result& rg,
                               const std::vector<Eigen::Vector3f>& points,
                               door_leaf_workspace& ws) {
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
  for (const std::uint32_t i : ws.unit_idx) ws.region_pts.push_back(points[i]);
  return split;
}

/// §V-A early pruning of a unit's points: a plane fits them (into `fit`), it is within
/// max_leaf_tilt_rad of vertical, and the points' extent in its frame is min_region_width to
/// max_region_width wide and at least min_region_height tall.
inline bool early_pruning(const door_leaf_params& prm, const Eigen::Vector3f& up,
                          const std::vector<Eigen::Vector3f>& pts,
                          std::optional<plane_fit<float>>& fit) {
  const float sin_tilt = std::sin(prm.max_leaf_tilt_rad);
  fit = fit_plane<float>(pts.begin(), pts.end());
  if (!fit) return false;
  if (std::abs(fit->model.normal.dot(up)) > sin_tilt) return false;
  const plane_frame f0 = plane_frame::make(fit->model, up, fit->centroid);
  Eigen::Vector2f lo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()),
      hi = -lo;
  for (const auto& p : pts) {
    const Eigen::Vector2f st = f0.to_2d(p);
    lo = lo.cwiseMin(st);
    hi = hi.cwiseMax(st);
  }
  const Eigen::Vector2f ext = hi - lo;
  return !(ext.x() < prm.min_region_width || ext.x() > prm.max_region_width ||
           ext.y() < prm.min_region_height);
}

}  // namespace door_leaf_stages
}  // namespace doorgeom
