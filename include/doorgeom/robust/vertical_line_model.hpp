// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The near-vertical 2-D line model for robust/ransac.hpp (door-leaf-detection-3d-sensor §III-C,
/// the two frame lines): s = a + b t in plane coordinates (s right, t up), |b| <= tan(max tilt).
/// A two-point minimal solver that rejects pairs too close in t, too tilted, or (for the second
/// line) nearer than a separation to the first line at its middle; residual = perpendicular
/// distance |s - (a + b t)| / sqrt(1 + b^2); refit = least squares of s on t over the inliers.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "doorgeom/core/types.hpp"

namespace doorgeom {

/// A near-vertical line s = a + b t.
struct vertical_line_model {
  float a = 0, b = 0;
  float s_at(float t) const noexcept { return a + b * t; }
};

/// RANSAC estimator of a near-vertical line through the points `pool` of `points` (non-owning;
/// item k is points[pool[k]]).
struct vertical_line_estimator {
  using model_type = vertical_line_model;
  static constexpr std::size_t sample_size = 2;
  const Eigen::Vector2f* points = nullptr;
  const std::uint32_t* pool = nullptr;
  std::size_t count = 0;
  float max_slope = 0;                         ///< tan of the largest tilt from vertical
  const vertical_line_model* other = nullptr;  ///< the first line, for the second's separation
  float other_mid_t = 0;                       ///< t at which the separation is measured
  float min_separation = 0;                    ///< |s - s_other| at other_mid_t, metres

  std::size_t size() const noexcept { return count; }
  bool fit_minimal(const index_t* s, model_type& out) const noexcept {
    const Eigen::Vector2f& p = points[pool[s[0]]];
    const Eigen::Vector2f& q = points[pool[s[1]]];
    const float dt = q.y() - p.y();
    if (!(std::abs(dt) > 1e-6f)) return false;
    const float b = (q.x() - p.x()) / dt;
    if (!(std::abs(b) <= max_slope)) return false;
    const float a = p.x() - b * p.y();
    if (other && !(std::abs((a + b * other_mid_t) - other->s_at(other_mid_t)) >= min_separation))
      return false;
    out = model_type{a, b};
    return true;
  }
  double residual(const model_type& m, std::size_t i) const noexcept {
    const Eigen::Vector2f& p = points[pool[i]];
    return static_cast<double>(std::abs(p.x() - m.s_at(p.y()))) /
           std::sqrt(1.0 + double(m.b) * double(m.b));
  }
  bool refit(const index_t* inliers, std::size_t n, model_type& out) const noexcept {
    double st = 0, ss = 0, stt = 0, sts = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2f& p = points[pool[inliers[k]]];
      st += p.y();
      ss += p.x();
      stt += double(p.y()) * p.y();
      sts += double(p.y()) * p.x();
    }
    const double den = double(n) * stt - st * st;
    if (n < 2 || !(std::abs(den) > 1e-12)) return false;
    const double b = (double(n) * sts - st * ss) / den;
    if (!(std::abs(b) <= max_slope)) return false;
    out.b = static_cast<float>(b);
    out.a = static_cast<float>((ss - b * st) / double(n));
    return true;
  }
};

}  // namespace doorgeom
