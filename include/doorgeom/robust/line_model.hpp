// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The orientation-free 2-D line model for robust/ransac.hpp: a point and a unit direction, a
/// two-point minimal solver, residual = perpendicular distance, and a total-least-squares refit.
///
/// Why not y = f(x): the monocular-depth thesis (§4.2.5) used scikit-learn's RANSACRegressor,
/// which regresses y on x and so cannot fit a vertical line (x = const makes every sample
/// degenerate). Door side edges are vertical; this model fits them exactly as well as horizontal
/// ones (tests/test_segments_ransac_line.cpp).

#include <cmath>
#include <cstddef>
#include <optional>

#include "doorgeom/core/line.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

/// Total-least-squares line through the points with the given indices (all points when `indices`
/// is null): the centroid and the principal direction of the 2x2 scatter matrix in closed form
/// (direction angle atan2(2 Sxy, Sxx - Syy) / 2). Empty when there are no points or they all
/// coincide. The direction is unit length.
template <class Scalar, class Index = index_t>
[[nodiscard]] std::optional<line<Scalar>> fit_line_tls(const vec2<Scalar>* points,
                                                       const Index* indices,
                                                       std::size_t count) noexcept {
  if (count == 0) return std::nullopt;
  auto at = [&](std::size_t k) -> const vec2<Scalar>& {
    return points[indices ? static_cast<std::size_t>(indices[k]) : k];
  };
  double cx = 0, cy = 0;
  for (std::size_t k = 0; k < count; ++k) cx += double(at(k).x()), cy += double(at(k).y());
  cx /= double(count);
  cy /= double(count);
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = double(at(k).x()) - cx, dy = double(at(k).y()) - cy;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
  }
  if (!(sxx + syy > 0)) return std::nullopt;
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return line<Scalar>(vec2<Scalar>(Scalar(cx), Scalar(cy)),
                      vec2<Scalar>(Scalar(std::cos(theta)), Scalar(std::sin(theta))));
}

/// RANSAC estimator of a 2-D line through `count` points (non-owning).
template <class Scalar>
struct line_estimator {
  using model_type = line<Scalar>;
  static constexpr std::size_t sample_size = 2;
  const vec2<Scalar>* points = nullptr;
  std::size_t count = 0;

  std::size_t size() const noexcept { return count; }
  bool fit_minimal(const index_t* sample, model_type& out) const noexcept {
    const vec2<Scalar> d = points[sample[1]] - points[sample[0]];
    const Scalar len = d.norm();
    if (!(len > Scalar(0))) return false;
    out = model_type(points[sample[0]], d / len);
    return true;
  }
  double residual(const model_type& m, std::size_t i) const noexcept {
    return static_cast<double>(std::abs(cross2(m.direction, vec2<Scalar>(points[i] - m.point))));
  }
  bool refit(const index_t* inliers, std::size_t n, model_type& out) const noexcept {
    const auto l = fit_line_tls(points, inliers, n);
    if (!l) return false;
    out = *l;
    return true;
  }
};

}  // namespace doorgeom
