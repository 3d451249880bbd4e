// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Gaussian rating of measurements against ideal values (door-leaf-detection-3d-sensor §III-E).
///
/// For a measured value v_measured, an ideal value v_ideal and a deviation v_dev:
///   v_dist = |v_ideal - v_measured|,   C = exp(-1/2 (v_dist / v_dev)^2).
/// Choices where the paper is terse, each tested:
/// - A measure with several ideal values (door widths 0.735 / 0.86 / 0.985 m) is rated against the
///   nearest one (the one giving the largest C).
/// - Table I's column is headed "Var." but the formula divides by v_dev; the value is used as the
///   deviation v_dev (as the formula requires), not as a variance.
/// - "The algorithm can be forced to ignore it by setting the variance to zero": v_dev = 0 marks
///   the measure ignored (rate() returns NaN and combine() skips it).
/// - A measure that could not be taken (NaN measured value, e.g. no handle found) rates 0.
/// - "All other values will be weighted uniformly for the final rating": the confidence is the
///   arithmetic mean of the ratings of the measures that are not ignored (0 when all are).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>

#include "doorgeom/core/check.hpp"

namespace doorgeom {

/// One rated measure: up to six ideal values and a deviation (§III-E, Table I).
template <class Scalar = double>
struct gaussian_measure {
  static constexpr std::size_t max_ideals = 6;
  std::array<Scalar, max_ideals> ideals{};  ///< v_ideal candidates (first `ideal_count` used)
  std::size_t ideal_count = 1;              ///< how many of `ideals` are set (1..6)
  Scalar deviation = 1;                     ///< v_dev (Table I "Var."); 0 = ignore the measure

  static gaussian_measure make(std::initializer_list<Scalar> ideal_values, Scalar dev) {
    DOORGEOM_CHECK(ideal_values.size() >= 1 && ideal_values.size() <= max_ideals,
                   "gaussian_measure: 1 to 6 ideal values");
    gaussian_measure m;
    std::size_t k = 0;
    for (const Scalar v : ideal_values) m.ideals[k++] = v;
    m.ideal_count = k;
    m.deviation = dev;
    return m;
  }
  bool ignored() const noexcept { return deviation == Scalar(0); }
};

/// C = exp(-1/2 (v_dist / v_dev)^2) against the nearest ideal (§III-E, equations 1-2); NaN when
/// the measure is ignored (v_dev = 0), 0 when `measured` is NaN. `extra_ideal`, when finite, is
/// one more ideal value (Table I's "cloud-height"). Throws on a negative or NaN deviation.
template <class Scalar>
inline Scalar gaussian_rate(const gaussian_measure<Scalar>& m, Scalar measured,
                            Scalar extra_ideal = std::numeric_limits<Scalar>::quiet_NaN()) {
  DOORGEOM_CHECK(m.deviation >= Scalar(0), "gaussian_rate: deviation must be >= 0");
  DOORGEOM_CHECK(m.ideal_count >= 1 && m.ideal_count <= gaussian_measure<Scalar>::max_ideals,
                 "gaussian_rate: ideal_count must be in 1..6");
  if (m.ignored()) return std::numeric_limits<Scalar>::quiet_NaN();
  if (std::isnan(measured)) return Scalar(0);
  Scalar dist = std::numeric_limits<Scalar>::infinity();
  for (std::size_t k = 0; k < m.ideal_count; ++k)
    dist = std::min(dist, std::abs(m.ideals[k] - measured));
  if (std::isfinite(extra_ideal)) dist = std::min(dist, std::abs(extra_ideal - measured));
  if (!std::isfinite(dist)) return Scalar(0);
  const Scalar z = dist / m.deviation;
  return std::exp(Scalar(-0.5) * z * z);
}

/// Uniform combination (§III-E): the mean of the finite ratings in [first, last); NaN entries
/// (ignored measures) are skipped. 0 when none remain.
template <class It>
inline double combine_ratings(It first, It last) {
  double sum = 0;
  std::size_t n = 0;
  for (It it = first; it != last; ++it) {
    const double r = static_cast<double>(*it);
    if (std::isnan(r)) continue;
    sum += r;
    ++n;
  }
  return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

/// The eight measures of Table I (§III-E). Defaults are the paper's values; dimensions in metres.
template <class Scalar = double>
struct door_leaf_measures {
  /// dwidth: mean door width, DIN 18101 widths 0.735 / 0.86 / 0.985, dev 0.06
  gaussian_measure<Scalar> door_width =
      gaussian_measure<Scalar>::make({Scalar(0.735), Scalar(0.86), Scalar(0.985)}, Scalar(0.06));
  /// dheight: mean door height, ideal 1.9 or the visible cloud height, dev 0.10
  gaussian_measure<Scalar> door_height =
      gaussian_measure<Scalar>::make({Scalar(1.9)}, Scalar(0.10));
  /// kwidth: handle set width 0.11, dev 0.08
  gaussian_measure<Scalar> handle_width =
      gaussian_measure<Scalar>::make({Scalar(0.11)}, Scalar(0.08));
  /// kheight: handle set height 0.08, dev 0.06
  gaussian_measure<Scalar> handle_height =
      gaussian_measure<Scalar>::make({Scalar(0.08)}, Scalar(0.06));
  /// dfloor: handle set distance to the floor 1.05, dev 0.01
  gaussian_measure<Scalar> handle_floor =
      gaussian_measure<Scalar>::make({Scalar(1.05)}, Scalar(0.01));
  /// dframe: handle set distance to the frame 0.02, dev 0.04
  gaussian_measure<Scalar> handle_frame =
      gaussian_measure<Scalar>::make({Scalar(0.02)}, Scalar(0.04));
  /// heightDis: discrepancy of height left / right 0, dev 0.04
  gaussian_measure<Scalar> height_discrepancy =
      gaussian_measure<Scalar>::make({Scalar(0)}, Scalar(0.04));
  /// widthDis: discrepancy of width bottom / top 0, dev 0.03
  gaussian_measure<Scalar> width_discrepancy =
      gaussian_measure<Scalar>::make({Scalar(0)}, Scalar(0.03));
  /// Use the visible cloud height as a second dheight ideal (Table I "1,9;cloud-height").
  bool visible_height_ideal = true;
};

/// Names of Table I's measures in door_leaf_ratings order.
inline constexpr std::array<const char*, 8> door_leaf_measure_names = {
    "dwidth", "dheight", "kwidth", "kheight", "dfloor", "dframe", "heightDis", "widthDis"};

}  // namespace doorgeom
