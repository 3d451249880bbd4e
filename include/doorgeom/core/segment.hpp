// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// 2-D line segments in image coordinates (x right, y down, pixels) and the measures the door
/// detectors build on: length, direction, orientation-free angles, distances, overlap and
/// collinearity (lsd-door-detection-indoor-vehicle §3.3-3.4, monocular-depth thesis §4.2.4).
///
/// Degenerate data: a zero-length segment has no direction. `direction()` returns the zero vector,
/// `angle()`, `angle_to_horizontal()` and `angle_between()` return NaN, so every angle threshold
/// test on it is false; distances fall back to the distance to its single point. NaN coordinates
/// propagate NaN; no function here throws.

#include <algorithm>
#include <array>
#include <cmath>

#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

/// A segment from `a` to `b`. The direction a->b matters only where a function says so.
template <class Scalar>
struct segment {
  using scalar = Scalar;
  vec2<Scalar> a = vec2<Scalar>::Zero();
  vec2<Scalar> b = vec2<Scalar>::Zero();

  segment() = default;
  segment(const vec2<Scalar>& a_, const vec2<Scalar>& b_) : a(a_), b(b_) {}
  segment(Scalar x1, Scalar y1, Scalar x2, Scalar y2) : a(x1, y1), b(x2, y2) {}

  template <class Other>
  segment<Other> cast() const {
    return {a.template cast<Other>(), b.template cast<Other>()};
  }
};

using segment2f = segment<float>;
using segment2d = segment<double>;

/// |b - a|.
template <class Scalar>
inline Scalar length(const segment<Scalar>& s) noexcept {
  return (s.b - s.a).norm();
}

/// |b - a|^2.
template <class Scalar>
inline Scalar squared_length(const segment<Scalar>& s) noexcept {
  return (s.b - s.a).squaredNorm();
}

/// True when the segment has no direction: zero (or underflowing) length, or a NaN coordinate.
/// The test is scale-free on purpose: a 1e-9 px segment still has a well-defined direction.
template <class Scalar>
inline bool is_degenerate(const segment<Scalar>& s) noexcept {
  return !(squared_length(s) > Scalar(0));
}

/// Unit vector from a to b; the zero vector for a degenerate segment.
template <class Scalar>
inline vec2<Scalar> direction(const segment<Scalar>& s) noexcept {
  if (is_degenerate(s)) return vec2<Scalar>::Zero();
  return (s.b - s.a) / length(s);
}

/// (a + b) / 2.
template <class Scalar>
inline vec2<Scalar> midpoint(const segment<Scalar>& s) noexcept {
  return (s.a + s.b) * Scalar(0.5);
}

/// Undirected orientation in [0, pi): the angle of the segment's line to the +x image axis.
/// NaN for a degenerate segment.
template <class Scalar>
inline Scalar angle(const segment<Scalar>& s) noexcept {
  if (is_degenerate(s)) return constants<Scalar>::nan();
  const vec2<Scalar> d = s.b - s.a;
  Scalar t = std::atan2(d.y(), d.x());
  if (t < Scalar(0)) t += constants<Scalar>::pi();
  if (t >= constants<Scalar>::pi()) t -= constants<Scalar>::pi();
  return t;
}

/// Angle to the horizontal image axis in [0, pi/2]: 0 for a horizontal segment, pi/2 for a
/// vertical one (the thesis' "angle to the horizontal axis", §4.1 assumptions 3-4). NaN if
/// degenerate.
template <class Scalar>
inline Scalar angle_to_horizontal(const segment<Scalar>& s) noexcept {
  if (is_degenerate(s)) return constants<Scalar>::nan();
  const vec2<Scalar> d = s.b - s.a;
  return std::atan2(std::abs(d.y()), std::abs(d.x()));
}

/// Angle to the vertical image axis in [0, pi/2]: pi/2 - angle_to_horizontal. NaN if degenerate.
template <class Scalar>
inline Scalar angle_to_vertical(const segment<Scalar>& s) noexcept {
  return constants<Scalar>::half_pi() - angle_to_horizontal(s);
}

/// Orientation-free angle between the two segments' lines, in [0, pi/2]. NaN if either is
/// degenerate.
template <class Scalar>
inline Scalar angle_between(const segment<Scalar>& s, const segment<Scalar>& t) noexcept {
  if (is_degenerate(s) || is_degenerate(t)) return constants<Scalar>::nan();
  const vec2<Scalar> u = s.b - s.a, v = t.b - t.a;
  // atan2(|u x v|, |u . v|) is accurate for both tiny and near-right angles.
  return std::atan2(std::abs(cross2(u, v)), std::abs(u.dot(v)));
}

/// Perpendicular distance from `p` to the infinite line through `s`; the distance to `s.a` when
/// the segment is degenerate.
template <class Scalar>
inline Scalar distance_to_line(const vec2<Scalar>& p, const segment<Scalar>& s) noexcept {
  if (is_degenerate(s)) return (p - s.a).norm();
  const vec2<Scalar> d = s.b - s.a;
  return std::abs(cross2(d, vec2<Scalar>(p - s.a))) / d.norm();
}

/// Euclidean distance from `p` to the closest point of the segment.
template <class Scalar>
inline Scalar distance_to_segment(const vec2<Scalar>& p, const segment<Scalar>& s) noexcept {
  const vec2<Scalar> d = s.b - s.a;
  const Scalar len2 = d.squaredNorm();
  if (!(len2 > Scalar(0))) return (p - s.a).norm();
  const Scalar t = std::clamp((p - s.a).dot(d) / len2, Scalar(0), Scalar(1));
  return (p - (s.a + t * d)).norm();
}

/// The four endpoint distances |s.a-t.a|, |s.a-t.b|, |s.b-t.a|, |s.b-t.b|.
template <class Scalar>
inline std::array<Scalar, 4> endpoint_distances(const segment<Scalar>& s,
                                                const segment<Scalar>& t) noexcept {
  return {(s.a - t.a).norm(), (s.a - t.b).norm(), (s.b - t.a).norm(), (s.b - t.b).norm()};
}

/// The smallest of the four endpoint distances: the gap between the facing endpoints. NaN when a
/// coordinate is NaN (std::min alone would keep or drop the NaN depending on endpoint order).
template <class Scalar>
inline Scalar min_endpoint_distance(const segment<Scalar>& s, const segment<Scalar>& t) noexcept {
  const auto d = endpoint_distances(s, t);
  Scalar m = d[0];
  for (const Scalar x : d)
    if (x < m || std::isnan(x)) m = x;
  return m;
}

/// Projection interval [lo, hi] of the segment onto the axis `dir` (not necessarily unit: the
/// interval is in units of |dir|). Both ends are NaN when either projection is NaN.
template <class Scalar>
inline std::array<Scalar, 2> projection_interval(const segment<Scalar>& s,
                                                 const vec2<Scalar>& dir) noexcept {
  const Scalar p = s.a.dot(dir), q = s.b.dot(dir);
  if (std::isnan(p) || std::isnan(q)) return {constants<Scalar>::nan(), constants<Scalar>::nan()};
  return {std::min(p, q), std::max(p, q)};
}

/// Signed overlap of the two segments' projections onto the unit axis `dir`: positive is the
/// length they share, negative the gap between them. NaN when a projection is NaN.
template <class Scalar>
inline Scalar overlap_along(const segment<Scalar>& s, const segment<Scalar>& t,
                            const vec2<Scalar>& dir) noexcept {
  const auto i = projection_interval(s, dir), j = projection_interval(t, dir);
  if (std::isnan(i[0]) || std::isnan(j[0])) return constants<Scalar>::nan();
  return std::min(i[1], j[1]) - std::max(i[0], j[0]);
}

/// True when the two segments lie on one line: their angle is at most `max_angle` (radians) and
/// every endpoint of each lies within `max_distance` of the other's line. Degenerate segments are
/// never collinear.
template <class Scalar>
inline bool collinear(const segment<Scalar>& s, const segment<Scalar>& t, Scalar max_angle,
                      Scalar max_distance) noexcept {
  const Scalar ang = angle_between(s, t);
  if (!(ang <= max_angle)) return false;
  return distance_to_line(t.a, s) <= max_distance && distance_to_line(t.b, s) <= max_distance &&
         distance_to_line(s.a, t) <= max_distance && distance_to_line(s.b, t) <= max_distance;
}

}  // namespace doorgeom
