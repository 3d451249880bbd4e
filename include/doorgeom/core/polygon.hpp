// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Convex polygons: area, containment, convex hull, convex-convex intersection, IoU, and the exact
/// area of a union of convex polygons. Door and doorway outlines are quadrilaterals whose corners
/// come from line intersections; the evaluation of monocular-depth thesis §5.2 compares them by
/// overlapping area.
///
/// Conventions and choices:
/// - Orientation: a polygon may be given clockwise or counter-clockwise; functions that need one
///   normalise it. Functions that *produce* polygons return them with positive signed area
///   (counter-clockwise in a y-up frame, which is clockwise on screen in image coordinates).
/// - A corner list in any order, a bow-tie included, becomes a convex polygon through
///   `convex_hull` (for four corners: `order_quad`). Corners that are not in convex position yield
///   their hull (a triangle or fewer vertices): the region they bound is taken to be that hull.
/// - Non-finite vertices are dropped by `convex_hull`; an empty or collinear polygon has area 0,
///   and the IoU of two zero-area polygons is 0.
/// - To keep precision for small polygons far from the origin (coordinates near 1e6), clipping and
///   areas are computed relative to a reference vertex.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "doorgeom/core/types.hpp"
#include "doorgeom/detail/polygon_kernels.hpp"

namespace doorgeom {

template <class Scalar>
using polygon = std::vector<vec2<Scalar>>;
template <class Scalar>
using quad = std::array<vec2<Scalar>, 4>;

/// Signed area by the shoelace formula: positive for counter-clockwise order in a y-up frame.
template <class Scalar>
inline Scalar signed_area(const polygon<Scalar>& p) noexcept {
  return detail::signed_area_raw(p.data(), p.size());
}
template <class Scalar, std::size_t N>
inline Scalar signed_area(const std::array<vec2<Scalar>, N>& p) noexcept {
  return detail::signed_area_raw(p.data(), N);
}

/// Area of a simple polygon (either orientation); 0 for fewer than three vertices.
template <class Scalar>
inline Scalar area(const polygon<Scalar>& p) noexcept {
  return std::abs(signed_area(p));
}
template <class Scalar, std::size_t N>
inline Scalar area(const std::array<vec2<Scalar>, N>& p) noexcept {
  return std::abs(signed_area(p));
}

/// True when the polygon is convex (either orientation, collinear vertices allowed) with
/// non-zero area. All turns having one sign is not enough (a pentagram has that too): the edge
/// directions must also turn once around, not twice or more. A vertex where the boundary doubles
/// back on itself (a spike) makes the polygon non-convex.
template <class Scalar>
inline bool is_convex(const polygon<Scalar>& p) noexcept {
  const std::size_t n = p.size();
  if (n < 3) return false;
  int sign = 0;
  Scalar turning = 0;  // total turning angle of the edge directions
  for (std::size_t i = 0; i < n; ++i) {
    const vec2<Scalar> e0 = p[(i + 1) % n] - p[i], e1 = p[(i + 2) % n] - p[(i + 1) % n];
    const Scalar c = cross2<Scalar>(e0, e1);
    if (c == Scalar(0)) {
      if (e0.dot(e1) < Scalar(0)) return false;  // doubles back
      continue;
    }
    const int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
    turning += std::atan2(std::abs(c), e0.dot(e1));
  }
  // A simple convex polygon turns by 2 pi in total; a star winding k times by 2 k pi.
  return sign != 0 && turning < Scalar(3) * Scalar(3.14159265358979323846) &&
         std::abs(signed_area(p)) > Scalar(0);
}

/// True when `x` lies inside or on the boundary of the convex polygon `p` (either orientation).
/// A polygon without area (fewer than three vertices, all collinear or coincident, or a
/// non-finite vertex) contains nothing.
template <class Scalar>
inline bool contains(const polygon<Scalar>& p, const vec2<Scalar>& x) noexcept {
  const std::size_t n = p.size();
  if (n < 3 || !all_finite(x)) return false;
  const Scalar sa = signed_area(p);
  if (!(std::abs(sa) > Scalar(0))) return false;
  const Scalar orient = sa < Scalar(0) ? Scalar(-1) : Scalar(1);
  for (std::size_t i = 0; i < n; ++i) {
    const vec2<Scalar>& a = p[i];
    const vec2<Scalar>& b = p[(i + 1) % n];
    if (!(orient * cross2<Scalar>(b - a, x - a) >= Scalar(0))) return false;
  }
  return true;
}

/// Convex hull (Andrew's monotone chain), positive orientation, collinear and duplicate points
/// removed, non-finite points ignored. Fewer than three distinct points are returned as they are.
template <class Scalar>
inline polygon<Scalar> convex_hull(polygon<Scalar> points) {
  polygon<Scalar> out(points.size() + 1);
  out.resize(detail::convex_hull_raw(points.data(), points.size(), out.data()));
  return out;
}

/// Order four corners given in any order (a bow-tie included) into their convex hull with
/// positive orientation. Returns the number of hull vertices (4 for a proper quadrilateral);
/// entries past it are left as the last hull vertex.
template <class Scalar>
inline std::size_t order_quad(const quad<Scalar>& corners, quad<Scalar>& ordered) noexcept {
  quad<Scalar> tmp = corners;
  std::array<vec2<Scalar>, 5> hull;
  const std::size_t k = detail::convex_hull_raw<Scalar, true>(tmp.data(), 4, hull.data());
  for (std::size_t i = 0; i < 4; ++i) ordered[i] = hull[k == 0 ? 0 : std::min(i, k - 1)];
  if (k == 0) ordered.fill(vec2<Scalar>::Zero());
  return k;
}

/// Intersection of two convex polygons (either orientation) as a convex polygon with positive
/// orientation; empty when they do not overlap with positive area.
template <class Scalar>
inline polygon<Scalar> intersect_convex(const polygon<Scalar>& p, const polygon<Scalar>& q) {
  const std::size_t n = p.size(), m = q.size();
  if (n < 3 || m < 3) return {};
  std::vector<vec2<Scalar>> scratch(n + m + 2 * (n + m));
  const vec2<Scalar> origin = p[0];
  detail::normalised_copy(p.data(), n, origin, scratch.data());
  detail::normalised_copy(q.data(), m, origin, scratch.data() + n);
  std::size_t count = 0;
  const vec2<Scalar>* r =
      detail::clip_convex_raw(scratch.data(), n, scratch.data() + n, m, scratch.data() + n + m,
                              scratch.data() + 2 * (n + m), count);
  polygon<Scalar> out;
  if (count < 3 || !(std::abs(detail::signed_area_raw(r, count)) > Scalar(0))) return out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(r[i] + origin);
  return out;
}

/// Area of the intersection of two convex polygons (either orientation).
template <class Scalar>
inline Scalar intersection_area(const polygon<Scalar>& p, const polygon<Scalar>& q) {
  if (p.size() < 3 || q.size() < 3) return Scalar(0);
  std::vector<vec2<Scalar>> scratch(3 * (p.size() + q.size()));
  return detail::intersection_area_raw(p.data(), p.size(), q.data(), q.size(), scratch.data());
}

/// Intersection over union of two convex polygons (either orientation); 0 when the union has no
/// area.
template <class Scalar>
inline Scalar iou(const polygon<Scalar>& p, const polygon<Scalar>& q) {
  const Scalar inter = intersection_area(p, q);
  const Scalar uni = area(p) + area(q) - inter;
  return uni > Scalar(0) ? std::clamp(inter / uni, Scalar(0), Scalar(1)) : Scalar(0);
}

/// IoU of two quadrilaterals whose corners may come in any order (bow-ties included): each is
/// first replaced by its convex hull. Allocation-free.
template <class Scalar>
inline Scalar iou(const quad<Scalar>& p, const quad<Scalar>& q) noexcept {
  std::array<vec2<Scalar>, 4> tp = p, tq = q;
  std::array<vec2<Scalar>, 5> hp, hq;
  const std::size_t n = detail::convex_hull_raw<Scalar, true>(tp.data(), 4, hp.data());
  const std::size_t m = detail::convex_hull_raw<Scalar, true>(tq.data(), 4, hq.data());
  const Scalar ap = std::abs(detail::signed_area_raw(hp.data(), n));
  const Scalar aq = std::abs(detail::signed_area_raw(hq.data(), m));
  std::array<vec2<Scalar>, 3 * 8> scratch;
  const Scalar inter = detail::intersection_area_raw(hp.data(), n, hq.data(), m, scratch.data());
  const Scalar uni = ap + aq - inter;
  return uni > Scalar(0) ? std::clamp(inter / uni, Scalar(0), Scalar(1)) : Scalar(0);
}

/// Exact area of the union of convex polygons (either orientation each), by integrating the
/// boundary portions that lie outside every other polygon (Green's theorem). A boundary edge
/// shared by two polygons with the same direction is counted once; shared edges with opposite
/// directions (adjacent polygons) cancel. Polygons without a finite positive area (fewer than
/// three vertices, collinear, NaN or infinite vertices) are ignored. O(N^2 m^2) for N polygons of m
/// vertices: meant for the handful of doors in one image.
template <class Scalar>
inline Scalar union_area(const std::vector<polygon<Scalar>>& polys) {
  // Normalise orientation once, relative to a common origin.
  std::vector<polygon<Scalar>> ps;
  ps.reserve(polys.size());
  vec2<Scalar> origin = vec2<Scalar>::Zero();
  Scalar scale = 0;  // magnitude of the un-shifted coordinates, for the collinearity tolerance
  bool have_origin = false;
  for (const auto& p : polys) {
    const Scalar pa = std::abs(signed_area(p));
    if (p.size() < 3 || !(pa > Scalar(0)) || !std::isfinite(pa)) continue;  // no finite area
    if (!have_origin) origin = p[0], have_origin = true;
    scale = std::max(scale, origin.cwiseAbs().maxCoeff());
    polygon<Scalar> q(p.size());
    detail::normalised_copy(p.data(), p.size(), origin, q.data());
    ps.push_back(std::move(q));
  }
  std::vector<std::array<Scalar, 2>> removed;
  Scalar twice = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto& P = ps[i];
    for (std::size_t e = 0; e < P.size(); ++e) {
      const vec2<Scalar> a = P[e], b = P[(e + 1) % P.size()];
      const vec2<Scalar> d = b - a;
      const Scalar len = d.norm();
      if (!(len > Scalar(0))) continue;
      removed.clear();
      for (std::size_t j = 0; j < ps.size(); ++j) {
        if (j == i) continue;
        const auto& Q = ps[j];
        // Cyrus-Beck: the parameter interval of a + t d inside Q's closed half-planes.
        Scalar t0 = 0, t1 = 1;
        bool empty = false;
        for (std::size_t f = 0; f < Q.size() && !empty; ++f) {
          const vec2<Scalar> c = Q[f], g = Q[(f + 1) % Q.size()] - c;
          const Scalar glen = g.norm();
          if (!(glen > Scalar(0))) continue;
          const Scalar da = cross2<Scalar>(g, a - c) / glen;  // signed distance of a (inside >= 0)
          const Scalar db = cross2<Scalar>(g, b - c) / glen;
          // Relative to the coordinates' magnitude (before and after the shift to `origin`), so
          // that the test is scale-free: an absolute floor would swallow polygons near 1e-6 in
          // float.
          const Scalar tol = Scalar(64) * std::numeric_limits<Scalar>::epsilon() *
                             std::max({scale, a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(),
                                       c.cwiseAbs().maxCoeff()});
          if (std::abs(da) <= tol && std::abs(db) <= tol) {
            // The edge runs along Q's boundary edge f: it is removed only when both run the same
            // way and Q comes first (so the shared boundary is counted exactly once).
            if (!(d.dot(g) > Scalar(0) && j < i)) empty = true;
            continue;
          }
          if (da < 0 && db < 0) {
            empty = true;
          } else if (da < 0 || db < 0) {
            const Scalar t = da / (da - db);
            if (da < 0)
              t0 = std::max(t0, t);
            else
              t1 = std::min(t1, t);
          }
        }
        if (!empty && t1 > t0) removed.push_back({t0, t1});
      }
      // Integrate the kept parts of [0, 1].
      std::sort(removed.begin(), removed.end());
      Scalar cursor = 0;
      auto integrate = [&](Scalar s, Scalar t) {
        if (t > s) twice += cross2<Scalar>(a + s * d, a + t * d);
      };
      for (const auto& r : removed) {
        integrate(cursor, r[0]);
        cursor = std::max(cursor, r[1]);
      }
      integrate(cursor, Scalar(1));
    }
  }
  return std::abs(twice) / Scalar(2);
}

}  // namespace doorgeom
