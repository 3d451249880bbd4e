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
///
/// `match_segments(truth, detected)` is the stricter segment-level score: a detected segment
/// matches a truth segment when their orientations differ by at most `max_angle_deg` (2 deg) and
/// both detected endpoints lie within `max_distance` (2 px) of the truth's line, their projections
/// onto it falling inside the truth segment extended by `max_distance`. Precision is the fraction
/// of detected segments that match some truth segment; recall is the fraction of truth length
/// covered by the projections of the detections that match it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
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

/// Tolerances of `match_segments`.
struct segment_match_params {
  double max_distance = 2.0;   ///< pixels, endpoint to the truth line and beyond its ends
  double max_angle_deg = 2.0;  ///< orientation difference, degrees
};

/// Counts and lengths of `match_segments`; they add up over a data set (micro-average).
struct segment_match_result {
  std::size_t detections = 0;
  std::size_t matched_detections = 0;
  double truth_length = 0;
  double covered_truth_length = 0;
  double precision() const noexcept {
    return detections > 0
               ? static_cast<double>(matched_detections) / static_cast<double>(detections)
               : 1.0;
  }
  double recall() const noexcept {
    return truth_length > 0 ? covered_truth_length / truth_length : 1.0;
  }
  segment_match_result& operator+=(const segment_match_result& o) noexcept {
    detections += o.detections;
    matched_detections += o.matched_detections;
    truth_length += o.truth_length;
    covered_truth_length += o.covered_truth_length;
    return *this;
  }
};

/// Segment-level precision and recall (see the file comment).
template <class Scalar>
[[nodiscard]] inline segment_match_result match_segments(
    const std::vector<segment<Scalar>>& truth, const std::vector<segment<Scalar>>& detected,
    const segment_match_params& p = {}) {
  DOORGEOM_CHECK(p.max_distance >= 0, "match_segments: max_distance must be >= 0");
  DOORGEOM_CHECK(p.max_angle_deg >= 0, "match_segments: max_angle_deg must be >= 0");
  segment_match_result out;
  out.detections = detected.size();
  const double max_angle = p.max_angle_deg * constants<double>::deg_to_rad();
  std::vector<char> matched(detected.size(), 0);
  std::vector<std::pair<double, double>> spans;
  for (const auto& t : truth) {
    const segment<double> g = t.template cast<double>();
    const double len = length(g);
    if (!(len > 0)) continue;
    out.truth_length += len;
    const vec2<double> dir = (g.b - g.a) / len;
    spans.clear();
    for (std::size_t i = 0; i < detected.size(); ++i) {
      const segment<double> d = detected[i].template cast<double>();
      if (!(angle_between(g, d) <= max_angle)) continue;
      if (!(distance_to_line(d.a, g) <= p.max_distance &&
            distance_to_line(d.b, g) <= p.max_distance))
        continue;
      const double ta = (d.a - g.a).dot(dir), tb = (d.b - g.a).dot(dir);
      const double lo = std::min(ta, tb), hi = std::max(ta, tb);
      if (lo < -p.max_distance || hi > len + p.max_distance) continue;
      matched[i] = 1;
      spans.emplace_back(std::max(0.0, lo), std::min(len, hi));
    }
    std::sort(spans.begin(), spans.end());
    double covered = 0, cur_lo = 0, cur_hi = -1;
    for (const auto& sp : spans) {
      if (sp.first > cur_hi) {
        if (cur_hi > cur_lo) covered += cur_hi - cur_lo;
        cur_lo = sp.first;
        cur_hi = sp.second;
      } else {
        cur_hi = std::max(cur_hi, sp.second);
      }
    }
    if (cur_hi > cur_lo) covered += cur_hi - cur_lo;
    out.covered_truth_length += covered;
  }
  for (char m : matched) out.matched_detections += m ? 1 : 0;
  return out;
}

}  // namespace doorgeom
