// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Region post-processing of door-leaf-detection-3d-sensor §III-C: "creating a two dimensional
/// convex hull around the segment. Some millimeter depth in each direction is added to get all
/// points from the originally sensed point cloud back into the segment".
///
/// - `plane_frame`: a 2-D frame in a plane (u horizontal, v "up" projected into the plane).
/// - `region_hull`: the 2-D convex hull of a region's points in that frame, by Andrew's monotone
///   chain (doorgeom::convex_hull of core/polygon.hpp, on workspace buffers).
/// - `refill_from_hull`: every finite point of a cloud within `depth_margin` of the plane whose
///   projection lies inside the hull grown by `hull_margin`. The paper's "some millimeter depth in
///   each direction" is read as this slab of +-depth_margin about the plane.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/plane.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/types.hpp"
#include "doorgeom/detail/polygon_kernels.hpp"

namespace doorgeom {

/// Orthonormal frame in a plane: x = origin + s u + t v (+ h n off the plane). v is `up`
/// projected into the plane, u = v x n (to the right when the normal faces the viewer).
struct plane_frame {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f u = Eigen::Vector3f::UnitX();
  Eigen::Vector3f v = Eigen::Vector3f::UnitY();
  Eigen::Vector3f n = Eigen::Vector3f::UnitZ();

  /// The frame of plane `p` through its point closest to `anchor`, with v along `up` projected
  /// into the plane (when `up` is parallel to the normal, any in-plane direction is used).
  static plane_frame make(const plane3f& p, const Eigen::Vector3f& up,
                          const Eigen::Vector3f& anchor) {
    plane_frame f;
    f.n = p.normal.normalized();
    f.origin = p.project(anchor);
    Eigen::Vector3f v = up - up.dot(f.n) * f.n;
    if (!(v.norm() > 1e-3f * std::max(1.0f, up.norm()))) {
      v = f.n.unitOrthogonal();
    }
    f.v = v.normalized();
    f.u = f.v.cross(f.n);
    return f;
  }
  /// 2-D coordinates (s, t) of x's projection.
  Eigen::Vector2f to_2d(const Eigen::Vector3f& x) const noexcept {
    const Eigen::Vector3f d = x - origin;
    return Eigen::Vector2f(d.dot(u), d.dot(v));
  }
  /// The plane point of 2-D coordinates (s, t).
  Eigen::Vector3f to_3d(const Eigen::Vector2f& st) const noexcept {
    return origin + st.x() * u + st.y() * v;
  }
  /// Signed distance of x from the plane.
  float height(const Eigen::Vector3f& x) const noexcept { return (x - origin).dot(n); }
};

/// Scratch for region_hull.
struct hull_workspace {
  std::vector<Eigen::Vector2f> pts;
};

/// 2-D convex hull (positive orientation) of the points [first, last) (indices into `cloud`)
/// projected into `frame` (§III-C), into `out`. Fewer than 3 distinct points yield them as they
/// are; non-finite and out-of-range points are ignored.
template <class It>
void region_hull(const cloud_view& cloud, It first, It last, const plane_frame& frame,
                 hull_workspace& ws, std::vector<Eigen::Vector2f>& out) {
  ws.pts.clear();
  for (It it = first; it != last; ++it) {
    const std::size_t i = static_cast<std::size_t>(*it);
    if (i < cloud.size() && cloud.is_valid(i)) ws.pts.push_back(frame.to_2d(cloud[i]));
  }
  detail::drop_hull_interior(ws.pts);
  out.resize(ws.pts.size() + 1);
  out.resize(detail::convex_hull_raw(ws.pts.data(), ws.pts.size(), out.data()));
}

/// 2-D convex hull of projected cloud points, by value.
template <class It>
[[nodiscard]] std::vector<Eigen::Vector2f> region_hull(const cloud_view& cloud, It first, It last,
                                                       const plane_frame& frame) {
  hull_workspace ws;
  std::vector<Eigen::Vector2f> out;
  region_hull(cloud, first, last, frame, ws, out);
  return out;
}

/// True when 2-D point x lies inside the convex polygon `hull` (positive orientation) grown
/// outwards by `margin` (>= 0): every edge's signed distance >= -margin.
inline bool inside_grown_hull(const std::vector<Eigen::Vector2f>& hull, const Eigen::Vector2f& x,
                              float margin) noexcept {
  const std::size_t h = hull.size();
  if (h < 3) return false;
  for (std::size_t e = 0; e < h; ++e) {
    const Eigen::Vector2f& a = hull[e];
    const Eigen::Vector2f& b = hull[(e + 1) % h];
    const Eigen::Vector2f ab = b - a;
    const float len = ab.norm();
    if (!(len > 0.0f)) continue;
    if (cross2<float>(ab, x - a) < -margin * len) return false;
  }
  return true;
}

/// Indices of the finite points of `cloud` within `depth_margin` of the frame's plane whose
/// projection lies inside `hull` grown by `hull_margin` (§III-C refill), appended to `out`
/// (cleared first). Throws on negative margins.
inline std::size_t refill_from_hull(const cloud_view& cloud, const plane_frame& frame,
                                    const std::vector<Eigen::Vector2f>& hull, float depth_margin,
                                    float hull_margin, std::vector<std::uint32_t>& out) {
  DOORGEOM_CHECK(depth_margin >= 0.0f, "refill_from_hull: depth_margin must be >= 0");
  DOORGEOM_CHECK(hull_margin >= 0.0f, "refill_from_hull: hull_margin must be >= 0");
  out.clear();
  if (hull.size() < 3) return 0;
  Eigen::Vector2f lo = hull[0], hi = hull[0];
  for (const auto& p : hull) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.array() -= hull_margin;
  hi.array() += hull_margin;
  // The edges of inside_grown_hull with their lengths computed once (the same arithmetic, so
  // the same decisions); at most 256 edges on the stack, longer hulls use inside_grown_hull.
  constexpr std::size_t max_edges = 256;
  Eigen::Vector2f ea[max_edges], eab[max_edges];
  float ethr[max_edges];
  std::size_t ne = 0;
  const std::size_t h = hull.size();
  if (h <= max_edges)
    for (std::size_t e = 0; e < h; ++e) {
      const Eigen::Vector2f ab = hull[(e + 1) % h] - hull[e];
      const float len = ab.norm();
      if (!(len > 0.0f)) continue;
      ea[ne] = hull[e];
      eab[ne] = ab;
      ethr[ne] = -hull_margin * len;
      ++ne;
    }
  const std::size_t n = cloud.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f x = cloud[i];
    const float hgt = frame.height(x);
    if (!(std::abs(hgt) <= depth_margin)) continue;  // also rejects NaN
    const Eigen::Vector2f st = frame.to_2d(x);
    if (st.x() < lo.x() || st.y() < lo.y() || st.x() > hi.x() || st.y() > hi.y()) continue;
    bool inside = true;
    if (h <= max_edges) {
      for (std::size_t e = 0; e < ne && inside; ++e)
        inside = !(cross2<float>(eab[e], st - ea[e]) < ethr[e]);
    } else {
      inside = inside_grown_hull(hull, st, hull_margin);
    }
    if (inside) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out.size();
}

}  // namespace doorgeom
