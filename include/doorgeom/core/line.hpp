// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Infinite 2-D lines, their intersections and segment extension (lsd-door-detection-indoor-vehicle
/// Algorithm 2: a head line is extended until it meets both vertical lines; the door corners are
/// the intersections of LV, RV, HL and the bottom line).
///
/// Parallel and coincident lines have no single intersection: the functions return an empty
/// std::optional. The parallel test is relative: |d1 x d2| <= tolerance * |d1| |d2|.

#include <cmath>
#include <optional>

#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

/// The line { point + t * direction }. `direction` need not be unit length but must not be zero
/// for the line to be meaningful (functions treat a zero direction as "no line").
template <class Scalar>
struct line {
  using scalar = Scalar;
  vec2<Scalar> point = vec2<Scalar>::Zero();
  vec2<Scalar> direction = vec2<Scalar>::UnitX();

  line() = default;
  line(const vec2<Scalar>& p, const vec2<Scalar>& d) : point(p), direction(d) {}

  /// The line through a segment (direction a -> b).
  static line through(const segment<Scalar>& s) { return line(s.a, s.b - s.a); }
  /// The line through two points.
  static line through(const vec2<Scalar>& p, const vec2<Scalar>& q) { return line(p, q - p); }

  /// Point at parameter t.
  vec2<Scalar> at(Scalar t) const { return point + t * direction; }
};

using line2f = line<float>;
using line2d = line<double>;

/// Perpendicular distance from `p` to the line; the distance to `l.point` if the direction is zero.
template <class Scalar>
inline Scalar distance(const vec2<Scalar>& p, const line<Scalar>& l) noexcept {
  const Scalar n = l.direction.norm();
  if (!(n > Scalar(0))) return (p - l.point).norm();
  return std::abs(cross2(l.direction, vec2<Scalar>(p - l.point))) / n;
}

/// Parameters (t, u) with l.at(t) == m.at(u), or empty for parallel, coincident or zero-direction
/// lines.
template <class Scalar>
inline std::optional<vec2<Scalar>> intersection_parameters(const line<Scalar>& l,
                                                           const line<Scalar>& m) noexcept {
  const Scalar denom = cross2(l.direction, m.direction);
  const Scalar scale = l.direction.norm() * m.direction.norm();
  if (!(std::abs(denom) > constants<Scalar>::tolerance() * scale)) return std::nullopt;
  const vec2<Scalar> w = m.point - l.point;
  return vec2<Scalar>(cross2(w, m.direction) / denom, cross2(w, l.direction) / denom);
}

/// Intersection point of two lines, or empty when they are parallel (or coincident).
template <class Scalar>
inline std::optional<vec2<Scalar>> intersect(const line<Scalar>& l,
                                             const line<Scalar>& m) noexcept {
  const auto tu = intersection_parameters(l, m);
  if (!tu) return std::nullopt;
  return l.at((*tu)[0]);
}

/// Intersection point of two segments (both parameters in [0, 1]), or empty.
template <class Scalar>
inline std::optional<vec2<Scalar>> intersect(const segment<Scalar>& s,
                                             const segment<Scalar>& t) noexcept {
  const auto tu = intersection_parameters(line<Scalar>::through(s), line<Scalar>::through(t));
  if (!tu) return std::nullopt;
  const Scalar a = (*tu)[0], b = (*tu)[1];
  if (a < Scalar(0) || a > Scalar(1) || b < Scalar(0) || b > Scalar(1)) return std::nullopt;
  return s.a + a * (s.b - s.a);
}

/// Extend (or trim) the segment so that it ends on the line `l`: the endpoint nearer to the
/// crossing point of the segment's line with `l` is moved onto it, the other endpoint stays.
/// Empty when the segment is degenerate or parallel to `l`.
template <class Scalar>
inline std::optional<segment<Scalar>> extend_to(const segment<Scalar>& s,
                                                const line<Scalar>& l) noexcept {
  if (is_degenerate(s)) return std::nullopt;
  const auto p = intersect(line<Scalar>::through(s), l);
  if (!p) return std::nullopt;
  segment<Scalar> out = s;
  if ((*p - s.a).squaredNorm() <= (*p - s.b).squaredNorm())
    out.a = *p;
  else
    out.b = *p;
  return out;
}

}  // namespace doorgeom
