// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Polygon kernels on raw buffers, shared by core/polygon.hpp (areas, hulls, clipping, IoU),
/// cloud/convex_hull.hpp and cloud/boundary.hpp: the shoelace area, Andrew's monotone chain, the
/// Sutherland-Hodgman clip of convex polygons, and the Akl-Toussaint interior filter. Internal
/// (namespace doorgeom::detail); the public functions over polygons are in core/polygon.hpp.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/types.hpp"

namespace doorgeom {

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

/// Drop the points that lie well inside the octagon of the extreme points in the eight
/// directions of 45 degree steps (Akl-Toussaint): they cannot be vertices of the convex hull, so
/// the hull of the remaining points is the hull of all of them, and the sort of Andrew's monotone
/// chain only sees the points near the boundary. "Well inside" means more than 1e-5 of the
/// extent (plus 1e-6 of the coordinates' magnitude) from every edge, far beyond the rounding
/// of the orientation tests. Non-finite points are dropped too. Keeps the order of the others.
inline void drop_hull_interior(std::vector<Eigen::Vector2f>& pts) {
  std::size_t m = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (std::isfinite(pts[i].x() + pts[i].y())) pts[m++] = pts[i];
  pts.resize(m);
  if (m < 16) return;
  // Support points in directions 0, 45, ..., 315 degrees: CCW order along the hull.
  const float dirs[8][2] = {{0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}};
  Eigen::Vector2f ext[8];
  float best[8];
  for (int d = 0; d < 8; ++d) {
    ext[d] = pts[0];
    best[d] = dirs[d][0] * pts[0].x() + dirs[d][1] * pts[0].y();
  }
  float mag = 0.0f;
  for (const auto& p : pts) {
    mag = std::max({mag, std::abs(p.x()), std::abs(p.y())});
    for (int d = 0; d < 8; ++d) {
      const float v = dirs[d][0] * p.x() + dirs[d][1] * p.y();
      if (v > best[d]) {
        best[d] = v;
        ext[d] = p;
      }
    }
  }
  const float extent = std::max(ext[2].x() - ext[6].x(), ext[4].y() - ext[0].y());
  if (!(extent > 0.0f)) return;
  const float tol = 1e-5f * extent + 1e-6f * mag;
  Eigen::Vector2f a[8], ab[8];
  float thr[8];
  int ne = 0;
  for (int d = 0; d < 8; ++d) {
    const Eigen::Vector2f e = ext[(d + 1) % 8] - ext[d];
    const float len = e.norm();
    if (!(len > tol)) continue;
    a[ne] = ext[d];
    ab[ne] = e;
    thr[ne] = tol * len;
    ++ne;
  }
  if (ne < 3) return;
  m = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2f p = pts[i];
    bool inner = true;
    for (int e = 0; e < ne && inner; ++e) inner = cross2<float>(ab[e], p - a[e]) > thr[e];
    if (!inner) pts[m++] = p;
  }
  pts.resize(m);
}

}  // namespace detail

}  // namespace doorgeom
