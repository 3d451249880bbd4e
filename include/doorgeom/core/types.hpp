// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Eigen vector aliases used throughout doorgeom. Points are column vectors in the frame the
/// caller names (pixels for image geometry, metres for 3-D); no hidden frame conventions.

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace doorgeom {

/// Index into an input (point, pixel, segment) as stored in a result (docs/conventions.md).
using index_t = std::uint32_t;

template <class Scalar>
using vec2 = Eigen::Matrix<Scalar, 2, 1>;
template <class Scalar>
using vec3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using mat3 = Eigen::Matrix<Scalar, 3, 3>;

/// 2-D cross product (z of the 3-D cross product): positive when `b` is counter-clockwise of `a`
/// in a y-up frame (clockwise on screen, where y points down).
template <class Scalar>
inline Scalar cross2(const vec2<Scalar>& a, const vec2<Scalar>& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}

/// True when every coordinate is finite (no NaN, no infinity). Any Eigen expression (row/column
/// indexing, so also expressions without linear access such as Identity()).
template <class Derived>
inline bool all_finite(const Eigen::MatrixBase<Derived>& v) noexcept {
  for (Eigen::Index c = 0; c < v.cols(); ++c)
    for (Eigen::Index r = 0; r < v.rows(); ++r)
      if (!std::isfinite(static_cast<double>(v.derived().coeff(r, c)))) return false;
  return true;
}

}  // namespace doorgeom
