// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The leaf plane of the door-leaf detector (door-leaf-detection-3d-sensor, §III-C): the 2-D
/// convex hull of a region, the refill from the *input* cloud within a slab of
/// +-(refill_depth_margin + c z^2) and the hull grown by refill_hull_margin, and the RANSAC plane
/// of the refilled points.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "doorgeom/cloud/convex_hull.hpp"
#include "doorgeom/cloud/ransac_plane.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/detect/door_leaf/params.hpp"
#include "doorgeom/detect/door_leaf/types.hpp"

namespace doorgeom {
namespace door_leaf_stages {

/// §III-C for unit r (its indices ws.unit_idx into the downsampled `vcloud`, its plane frame f0):
/// the hull, the refill from `cloud` into ws.refill, and the RANSAC plane of the refill (threshold
/// ransac.threshold_m + depth_tol, seed derived from `seed` and r); nullptr when fewer than 3
/// points are refilled or the plane is not within max_leaf_tilt_rad of vertical. `cell_size`
/// grows to spacing_factor times the mean point spacing sqrt(hull area / inliers).
inline const ransac_plane_result* refill_and_fit(const cloud_view& cloud, const cloud_view& vcloud,
                                                 const door_leaf_params& prm,
                                                 const Eigen::Vector3f& up, const plane_frame& f0,
                                                 std::size_t r, float depth_tol,
                                                 door_leaf_workspace& ws, float& cell_size) {
  const float sin_tilt = std::sin(prm.max_leaf_tilt_rad);
  region_hull(vcloud, ws.unit_idx.begin(), ws.unit_idx.end(), f0, ws.hull, ws.hull_points);
  const auto& hull = ws.hull_points;
  refill_from_hull(cloud, f0, hull, prm.refill_depth_margin + depth_tol, prm.refill_hull_margin,
                   ws.refill);
  if (ws.refill.size() < 3) return nullptr;
  ransac_plane_params rp = prm.ransac;
  rp.threshold_m += depth_tol;
  rp.seed = prm.seed ^ (0x9E3779B97F4A7C15ull * (r + 1));
  ransac_plane(cloud, ws.refill.begin(), ws.refill.end(), rp, ws.ransac, ws.plane);
  const ransac_plane_result& rr = ws.plane;
  if (!rr.found || std::abs(rr.model.normal.dot(up)) > sin_tilt) return nullptr;
  const double hull_area = std::abs(detail::signed_area_raw(hull.data(), hull.size()));
  const double spacing =
      std::sqrt(hull_area / static_cast<double>(std::max<std::size_t>(1, rr.inliers.size())));
  cell_size = std::max(cell_size, static_cast<float>(prm.spacing_factor * spacing));
  return &rr;
}

}  // namespace door_leaf_stages
}  // namespace doorgeom
