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

namespace doorgeom {

template <class Scalar>
using polygon = std::vector<vec2<Scalar>>;
template <class Scalar>
using quad = std::array<vec2<Scalar>, 4>;

namespace detail {

template <class Scalar>
inline Scalar signed_area_raw(const vec2<Scalar>* p, std::size_t n) noexcept {
  if (n < 3) return Scalar(0);
  const vec2<Scalar> o = p[0];
  Scalar twice = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) twice += cross2<Scalar>(p[i] - o, p[i + 1] - o);
  return twice / Scalar(2);
}

/// Andrew's monotone chain on a mutable buffer; writes the hull (positive orientation, collinear
/// points removed) to `out` (capacity n + 1) and returns its vertex count. Reorders `pts`.
/// `Small` selects an insertion sort (for the fixed 4-corner buffers of door quads: faster, and it
/// keeps GCC 12's -Warray-bounds from flagging std::sort's large-array branch on them).
template <class Scalar, bool Small = false>
inline std::size_t convex_hull_raw(vec2<Scalar>* pts, std::size_t n, vec2<Scalar>* out) noexcept {
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (all_finite(pts[i])) pts[m++] = pts[i];
  n = m;
  const auto less = [](const vec2<Scalar>& a, const vec2<Scalar>& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  if (Small) {
    for (std::size_t i = 1; i < n; ++i)
      for (std::size_t j = i; j > 0 && less(pts[j], pts[j - 1]); --j) std::swap(pts[j], pts[j - 1]);
  } else {
    std::sort(pts, pts + n, less);
  }
  n = static_cast<std::size_t>(std::unique(pts, pts + n) - pts);
  if (n < 3) {
    for (std::size_t i = 0; i < n; ++i) out[i] = pts[i];
    return n;
  }
  std::size_t k = 0;
  auto turn = [](const vec2<Scalar>& o, const vec2<Scalar>& a, const vec2<Scalar>& b) {
    return cross2<Scalar>(a - o, b - o);
  };
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && turn(out[k - 2], out[k - 1], pts[i]) <= Scalar(0)) --k;
    out[k++] = pts[i];
  }
  for (std::size_t i = n - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(out[k - 2], out[k - 1], pts[i]) <= Scalar(0)) --k;
    out[k++] = pts[i];
  }
  return k - 1;  // the last point repeats the first
}

/// Sutherland-Hodgman clip of convex `subj` (n) by convex `clip` (m, positive orientation).
/// `a` and `b` are scratch buffers of capacity n + m; returns the buffer holding the result and
/// its size in `count`. Coordinates are taken relative to `origin`.
template <class Scalar>
inline const vec2<Scalar>* clip_convex_raw(const vec2<Scalar>* subj, std::size_t n,
                                           const vec2<Scalar>* clip, std::size_t m, vec2<Scalar>* a,
                                           vec2<Scalar>* b, std::size_t& count) noexcept {
  std::copy(subj, subj + n, a);
  std::size_t size = n;
  vec2<Scalar>* in = a;
  vec2<Scalar>* out = b;
  for (std::size_t e = 0; e < m && size > 0; ++e) {
    const vec2<Scalar> c0 = clip[e], edge = clip[(e + 1) % m] - c0;
    std::size_t o = 0;
    vec2<Scalar> prev = in[size - 1];
    Scalar dprev = cross2<Scalar>(edge, prev - c0);
    for (std::size_t i = 0; i < size; ++i) {
      const vec2<Scalar> cur = in[i];
      const Scalar dcur = cross2<Scalar>(edge, cur - c0);
      if (dcur >= Scalar(0)) {
        if (dprev < Scalar(0)) out[o++] = prev + (cur - prev) * (dprev / (dprev - dcur));
        out[o++] = cur;
      } else if (dprev >= Scalar(0)) {
        out[o++] = prev + (cur - prev) * (dprev / (dprev - dcur));
      }
      prev = cur;
      dprev = dcur;
    }
    size = o;
    std::swap(in, out);
  }
  count = size;
  return in;
}

/// Copy `p` into `dst` relative to `origin`, reversed if its orientation is negative.
template <class Scalar>
inline void normalised_copy(const vec2<Scalar>* p, std::size_t n, const vec2<Scalar>& origin,
                            vec2<Scalar>* dst) noexcept {
  const bool reverse = signed_area_raw(p, n) < Scalar(0);
  for (std::size_t i = 0; i < n; ++i) dst[i] = p[reverse ? n - 1 - i : i] - origin;
}

template <class Scalar>
inline Scalar intersection_area_raw(const vec2<Scalar>* p, std::size_t n, const vec2<Scalar>* q,
                                    std::size_t m, vec2<Scalar>* scratch) noexcept {
  // scratch holds 3 (n + m) + ... points: [p'(n)][q'(m)][a(n+m)][b(n+m)]
  if (n < 3 || m < 3) return Scalar(0);
  const vec2<Scalar> origin = p[0];
  vec2<Scalar>* pp = scratch;
  vec2<Scalar>* qq = pp + n;
  normalised_copy(p, n, origin, pp);
  normalised_copy(q, m, origin, qq);
  std::size_t count = 0;
  const vec2<Scalar>* r = clip_convex_raw(pp, n, qq, m, qq + m, qq + m + n + m, count);
  return std::abs(signed_area_raw(r, count));
}

}  // namespace detail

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
