// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// 3-D planes, ray-plane intersection and rigid transforms (door-leaf-detection-3d-sensor §III:
/// the leaf is a plane; points are projected onto it and measured in it).
///
/// A plane is { x : n . x + d = 0 } with unit normal n. `fit_plane` returns the total least squares
/// plane (the eigenvector of the scatter matrix with the smallest eigenvalue, closed form) with
/// its normal oriented towards the origin of the frame, i.e. towards the sensor in a sensor frame.

#include <cmath>
#include <cstddef>
#include <optional>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

template <class Scalar>
using isometry3 = Eigen::Transform<Scalar, 3, Eigen::Isometry>;

/// Rigid transform from a rotation matrix and a translation (`T_to_from` names the frames).
template <class Scalar>
inline isometry3<Scalar> make_isometry(const mat3<Scalar>& R, const vec3<Scalar>& t) {
  isometry3<Scalar> T = isometry3<Scalar>::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

template <class Scalar>
struct plane {
  using scalar = Scalar;
  vec3<Scalar> normal = vec3<Scalar>::UnitZ();  ///< unit normal n
  Scalar d = 0;                                 ///< offset: n . x + d = 0

  plane() = default;
  plane(const vec3<Scalar>& n, Scalar d_) : normal(n), d(d_) {}

  /// The plane through `p` with normal `n` (normalised here; a zero or NaN `n` gives a NaN plane,
  /// whose distances are NaN, so no point ever counts as lying on it. Eigen's normalized() would
  /// keep a zero normal, a plane that every point lies on).
  static plane from_point_normal(const vec3<Scalar>& p, const vec3<Scalar>& n) {
    const Scalar len = n.norm();
    if (!(len > Scalar(0)))
      return plane(vec3<Scalar>::Constant(constants<Scalar>::nan()), constants<Scalar>::nan());
    const vec3<Scalar> u = n / len;
    return plane(u, -u.dot(p));
  }

  /// The plane through three points, or empty when they are collinear or coincide.
  static std::optional<plane> through(const vec3<Scalar>& p, const vec3<Scalar>& q,
                                      const vec3<Scalar>& r) {
    const vec3<Scalar> n = (q - p).cross(r - p);
    const Scalar scale = (q - p).norm() * (r - p).norm();
    if (!(n.norm() > constants<Scalar>::tolerance() * scale)) return std::nullopt;
    return from_point_normal(p, n);
  }

  /// Signed distance n . x + d (positive on the side the normal points to).
  Scalar signed_distance(const vec3<Scalar>& x) const noexcept { return normal.dot(x) + d; }
  /// |signed_distance|.
  Scalar distance(const vec3<Scalar>& x) const noexcept { return std::abs(signed_distance(x)); }
  /// Orthogonal projection of x onto the plane.
  vec3<Scalar> project(const vec3<Scalar>& x) const noexcept {
    return x - signed_distance(x) * normal;
  }
  /// A point on the plane (the one closest to the origin).
  vec3<Scalar> origin_point() const noexcept { return -d * normal; }
};

using plane3f = plane<float>;
using plane3d = plane<double>;

/// The plane in another frame: if `p` is expressed in frame A and `T_b_a` maps A to B, the result
/// is the same plane expressed in B.
template <class Scalar>
inline plane<Scalar> transform(const plane<Scalar>& p, const isometry3<Scalar>& T_b_a) {
  const vec3<Scalar> n = T_b_a.linear() * p.normal;
  return plane<Scalar>(n, p.d - n.dot(T_b_a.translation()));
}

/// Result of a least-squares plane fit.
template <class Scalar>
struct plane_fit {
  plane<Scalar> model;    ///< the fitted plane, normal towards the frame's origin
  vec3<Scalar> centroid;  ///< mean of the points
  Scalar curvature = 0;   ///< surface variation lambda_0 / (lambda_0 + lambda_1 + lambda_2)
  Scalar rms = 0;         ///< root-mean-square point-to-plane distance
  std::size_t count = 0;  ///< points used
};

/// Total least squares plane through the points yielded by [first, last) (any iterator over
/// something convertible to vec3<Scalar>); non-finite points are skipped. Empty when fewer than
/// three finite points remain or they are collinear.
template <class Scalar, class It>
inline std::optional<plane_fit<Scalar>> fit_plane(It first, It last) {
  vec3<Scalar> sum = vec3<Scalar>::Zero();
  std::size_t n = 0;
  for (It it = first; it != last; ++it) {
    const vec3<Scalar> p = (*it).template cast<Scalar>();
    if (!all_finite(p)) continue;
    sum += p;
    ++n;
  }
  if (n < 3) return std::nullopt;
  const vec3<Scalar> c = sum / Scalar(n);
  mat3<Scalar> C = mat3<Scalar>::Zero();
  for (It it = first; it != last; ++it) {
    const vec3<Scalar> p = (*it).template cast<Scalar>();
    if (!all_finite(p)) continue;
    const vec3<Scalar> q = p - c;
    C.noalias() += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<mat3<Scalar>> es;
  es.computeDirect(C);
  const vec3<Scalar> ev = es.eigenvalues();  // ascending
  const Scalar total = ev.sum();
  if (!(total > Scalar(0)) || !(ev[1] > constants<Scalar>::tolerance() * total))
    return std::nullopt;  // all points equal, or collinear
  plane_fit<Scalar> fit;
  vec3<Scalar> nrm = es.eigenvectors().col(0).normalized();
  if (nrm.dot(-c) < Scalar(0)) nrm = -nrm;
  fit.model = plane<Scalar>(nrm, -nrm.dot(c));
  fit.centroid = c;
  fit.curvature = std::max(Scalar(0), ev[0]) / total;
  fit.rms = std::sqrt(std::max(Scalar(0), ev[0]) / Scalar(n));
  fit.count = n;
  return fit;
}

/// Parameter t >= 0 where the ray origin + t * direction meets the plane; empty when the ray is
/// parallel to the plane or the plane lies behind the origin.
template <class Scalar>
inline std::optional<Scalar> ray_plane_parameter(const vec3<Scalar>& origin,
                                                 const vec3<Scalar>& direction,
                                                 const plane<Scalar>& p) noexcept {
  const Scalar denom = p.normal.dot(direction);
  if (!(std::abs(denom) > constants<Scalar>::tolerance() * direction.norm())) return std::nullopt;
  const Scalar t = -p.signed_distance(origin) / denom;
  if (!(t >= Scalar(0))) return std::nullopt;
  return t;
}

/// The point where the ray meets the plane, or empty (see ray_plane_parameter).
template <class Scalar>
inline std::optional<vec3<Scalar>> intersect_ray(const vec3<Scalar>& origin,
                                                 const vec3<Scalar>& direction,
                                                 const plane<Scalar>& p) noexcept {
  const auto t = ray_plane_parameter(origin, direction, p);
  if (!t) return std::nullopt;
  return vec3<Scalar>(origin + *t * direction);
}

}  // namespace doorgeom
