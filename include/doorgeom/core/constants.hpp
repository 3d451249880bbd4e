// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Scalar-dependent constants and tolerances. Algorithms take tolerances from here, never from
/// bare literals, so that `float` and `double` instantiations each get a sensible value.

#include <cmath>
#include <limits>
#include <type_traits>

namespace doorgeom {

template <class Scalar>
struct constants {
  static_assert(std::is_floating_point<Scalar>::value, "doorgeom: Scalar must be float or double");
  /// pi to the scalar's precision.
  static constexpr Scalar pi() noexcept { return Scalar(3.141592653589793238462643383279502884L); }
  static constexpr Scalar two_pi() noexcept { return Scalar(2) * pi(); }
  static constexpr Scalar half_pi() noexcept { return pi() / Scalar(2); }
  static constexpr Scalar deg_to_rad() noexcept { return pi() / Scalar(180); }
  static constexpr Scalar rad_to_deg() noexcept { return Scalar(180) / pi(); }
  /// Relative tolerance used for geometric predicates (parallel lines, collinearity, zero length):
  /// about 1000 ulps at unit scale (2.2e-13 for double, 1.2e-4 for float).
  static constexpr Scalar tolerance() noexcept {
    return Scalar(1000) * std::numeric_limits<Scalar>::epsilon();
  }
  static constexpr Scalar nan() noexcept { return std::numeric_limits<Scalar>::quiet_NaN(); }
  static constexpr Scalar infinity() noexcept { return std::numeric_limits<Scalar>::infinity(); }
};

/// Degrees to radians.
template <class Scalar>
constexpr Scalar deg2rad(Scalar degrees) noexcept {
  return degrees * constants<Scalar>::deg_to_rad();
}
/// Radians to degrees.
template <class Scalar>
constexpr Scalar rad2deg(Scalar radians) noexcept {
  return radians * constants<Scalar>::rad_to_deg();
}

}  // namespace doorgeom
