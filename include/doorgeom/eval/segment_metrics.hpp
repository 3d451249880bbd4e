// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Length-weighted coverage of line segments: how much of a set of reference segments is "passed"
/// by segments of another set, the figure used to compare segment detectors against ground truth
/// (e.g. the York Urban line segments, Denis, Elder and Estrada, ECCV 2008).
///
/// A reference segment is sampled every `step` pixels (both endpoints included); a sample is
/// covered when some other segment whose orientation differs by at most `max_angle_deg` degrees
/// lies within `max_distance` pixels of it (Euclidean distance to the segment, not its line).
/// The coverage is the covered length over the total length:
/// - `segment_coverage(truth, detected)` is the length-weighted recall,
/// - `segment_coverage(detected, truth)` is the length-weighted precision.
/// Degenerate (zero-length) reference segments carry no length; empty sets give 0 / 0, reported
/// as ratio 1 (nothing to find).

#include <algorithm>
#include <cmath>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/segment.hpp"

namespace doorgeom {

/// Tolerances of `segment_coverage`.
struct segment_coverage_params {
  double max_distance = 2.0;   ///< pixels from a reference sample to a covering segment
  double max_angle_deg = 3.0;  ///< orientation difference, degrees
  double step = 1.0;           ///< sampling step along the reference segments, pixels
};

/// Covered and total reference length.
struct segment_coverage_result {
  double covered_length = 0;
  double total_length = 0;
  double ratio() const noexcept { return total_length > 0 ? covered_length / total_length : 1.0; }
};

/// Length of `reference` covered by `other` (see the file comment). O(|reference| |other|) pair
/// tests with a cheap angle and bounding-box reject.
template <class Scalar>
[[nodiscard]] inline segment_coverage_result segment_coverage(
    const std::vector<segment<Scalar>>& reference, const std::vector<segment<Scalar>>& other,
    const segment_coverage_params& p = {}) {
  DOORGEOM_CHECK(p.max_distance >= 0, "segment_coverage: max_distance must be >= 0");
  DOORGEOM_CHECK(p.max_angle_deg >= 0, "segment_coverage: max_angle_deg must be >= 0");
  DOORGEOM_CHECK(p.step > 0, "segment_coverage: step must be > 0");
  segment_coverage_result out;
  const double max_angle = p.max_angle_deg * constants<double>::deg_to_rad();
  std::vector<const segment<Scalar>*> near;
  for (const auto& r : reference) {
    const segment<double> rd = r.template cast<double>();
    const double len = length(rd);
    if (!(len > 0)) continue;
    out.total_length += len;
    const int n = std::max(1, static_cast<int>(std::ceil(len / p.step)));
    const double lox = std::min(rd.a.x(), rd.b.x()) - p.max_distance;
    const double hix = std::max(rd.a.x(), rd.b.x()) + p.max_distance;
    const double loy = std::min(rd.a.y(), rd.b.y()) - p.max_distance;
    const double hiy = std::max(rd.a.y(), rd.b.y()) + p.max_distance;
    near.clear();
    for (const auto& o : other) {
      if (std::max(o.a.x(), o.b.x()) < lox || std::min(o.a.x(), o.b.x()) > hix ||
          std::max(o.a.y(), o.b.y()) < loy || std::min(o.a.y(), o.b.y()) > hiy)
        continue;
      const double ang = angle_between(rd, o.template cast<double>());
      if (ang <= max_angle) near.push_back(&o);
    }
    if (near.empty()) continue;
    int covered = 0;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const vec2<double> q = rd.a + t * (rd.b - rd.a);
      for (const auto* o : near)
        if (distance_to_segment(q, o->template cast<double>()) <= p.max_distance) {
          ++covered;
          break;
        }
    }
    out.covered_length += len * covered / (n + 1);
  }
  return out;
}

}  // namespace doorgeom
