// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Pre-clustering angle filter (monocular-depth thesis §4.2.4 "Pre-Clustering Filtering", with the
/// angles of §4.1): split segments into vertical, horizontal and outlier groups so that vertical
/// and horizontal lines are clustered independently.
///
/// The angle used is alpha = `angle_to_horizontal(s)` in [0, 90] degrees (0 = horizontal, 90 =
/// vertical, orientation-free). Assumption 3 (§4.1): vertical door edges make 80-90 degrees with
/// the horizontal image axis, so vertical means alpha in [vertical_min_deg, vertical_max_deg] =
/// [80, 90]. Assumption 4: the upper edge makes 60-90 degrees with the *vertical* axis, i.e. at
/// most 30 degrees with the horizontal one, so horizontal means alpha in [horizontal_min_deg,
/// horizontal_max_deg] = [0, 30]. Bounds are inclusive. Everything else, and every degenerate
/// segment (zero length or a NaN coordinate: its angle is NaN), is an outlier.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/segment.hpp"

namespace doorgeom {

/// Angle bounds of the filter, in degrees to the horizontal image axis (§4.1 assumptions 3-4).
struct angle_filter_params {
  double vertical_min_deg = 80;    ///< deg: vertical if alpha >= this (§4.1 assumption 3)
  double vertical_max_deg = 90;    ///< deg: vertical if alpha <= this (§4.1 assumption 3)
  double horizontal_min_deg = 0;   ///< deg: horizontal if alpha >= this (§4.1 assumption 4)
  double horizontal_max_deg = 30;  ///< deg: horizontal if alpha <= this (90 - 60, assumption 4)

  /// Throws doorgeom::invalid_argument naming the bound when a bound is outside [0, 90] (NaN
  /// included), a range is reversed (min > max) or the two ranges overlap.
  void validate() const {
    const auto in_range = [](double v) { return v >= 0 && v <= 90; };
    DOORGEOM_CHECK(in_range(vertical_min_deg),
                   "angle_filter_params.vertical_min_deg must be in [0, 90]");
    DOORGEOM_CHECK(in_range(vertical_max_deg),
                   "angle_filter_params.vertical_max_deg must be in [0, 90]");
    DOORGEOM_CHECK(in_range(horizontal_min_deg),
                   "angle_filter_params.horizontal_min_deg must be in [0, 90]");
    DOORGEOM_CHECK(in_range(horizontal_max_deg),
                   "angle_filter_params.horizontal_max_deg must be in [0, 90]");
    DOORGEOM_CHECK(vertical_min_deg <= vertical_max_deg,
                   "angle_filter_params.vertical_min_deg must be <= vertical_max_deg");
    DOORGEOM_CHECK(horizontal_min_deg <= horizontal_max_deg,
                   "angle_filter_params.horizontal_min_deg must be <= horizontal_max_deg");
    DOORGEOM_CHECK(horizontal_max_deg < vertical_min_deg || vertical_max_deg < horizontal_min_deg,
                   "angle_filter_params: horizontal_min_deg..horizontal_max_deg and "
                   "vertical_min_deg..vertical_max_deg must not overlap");
  }
};

/// The three groups of the filter.
enum class segment_orientation : std::uint8_t { vertical, horizontal, outlier };

/// The group of one segment (§4.2.4, angles of §4.1). Does not validate `p` (filter_by_angle
/// does); degenerate segments are outliers.
template <class Scalar>
inline segment_orientation classify_orientation(const segment<Scalar>& s,
                                                const angle_filter_params& p = {}) noexcept {
  // Clamped: pi/2 in radians converts to a hair above 90 degrees, and an exactly vertical
  // segment must stay inside [80, 90].
  const double raw = rad2deg(static_cast<double>(angle_to_horizontal(s)));
  if (std::isnan(raw)) return segment_orientation::outlier;  // degenerate
  const double alpha = std::min(90.0, std::max(0.0, raw));
  if (alpha >= p.vertical_min_deg && alpha <= p.vertical_max_deg)
    return segment_orientation::vertical;
  if (alpha >= p.horizontal_min_deg && alpha <= p.horizontal_max_deg)
    return segment_orientation::horizontal;
  return segment_orientation::outlier;
}

/// Indices into the input of each group, in input order.
struct angle_filter_result {
  std::vector<std::size_t> vertical;
  std::vector<std::size_t> horizontal;
  std::vector<std::size_t> outliers;
};

/// Split `segments` into vertical, horizontal and outlier groups (§4.2.4). Empty input gives
/// empty groups. Throws on bad bounds (see validate).
template <class Scalar>
[[nodiscard]] angle_filter_result filter_by_angle(const std::vector<segment<Scalar>>& segments,
                                                  const angle_filter_params& p = {}) {
  p.validate();
  angle_filter_result r;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    switch (classify_orientation(segments[i], p)) {
      case segment_orientation::vertical:
        r.vertical.push_back(i);
        break;
      case segment_orientation::horizontal:
        r.horizontal.push_back(i);
        break;
      case segment_orientation::outlier:
        r.outliers.push_back(i);
        break;
    }
  }
  return r;
}

/// The segments with the given indices, in that order (to cluster one group on its own).
template <class Scalar>
[[nodiscard]] std::vector<segment<Scalar>> select(const std::vector<segment<Scalar>>& segments,
                                                  const std::vector<std::size_t>& indices) {
  std::vector<segment<Scalar>> out;
  out.reserve(indices.size());
  for (const std::size_t i : indices) {
    DOORGEOM_CHECK(i < segments.size(), "indices must be < segments.size()");
    out.push_back(segments[i]);
  }
  return out;
}

}  // namespace doorgeom
