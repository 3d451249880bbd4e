// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Detection metrics for door polygons.
///
/// 1. `match_detections`: one-to-one matching at an IoU threshold, then precision, recall and F1
///    over the counts (monocular-depth thesis eqs. 5.1-5.3, lsd-door-detection §4). Matching is
///    greedy on IoU: all pairs with IoU >= threshold are taken in decreasing IoU (ties: lower
///    detection index, then lower truth index) and a pair is kept when both of its members are
///    still free. Counts add up over a data set (`detection_counts::operator+=`), so data-set
///    figures are micro-averaged.
/// 2. `area_metrics`: the thesis' area-based figures (§5.2, eq. 5.4): TP, FP, FN are *areas*:
///    TP = |(union of predictions) intersect (union of truths)|, FP = |predictions| - TP,
///    FN = |truths| - TP; accuracy = TP / (TP + FP + FN) (the IoU of the two unions). The thesis
///    reports per-image figures and averages them over the images (its Table 5.2).
///
/// Empty cases follow the thesis' Table 5.1 (an image with no prediction scores precision 100%):
/// a ratio whose denominator is 0 is 1 (nothing predicted: no false positive; nothing to find:
/// nothing missed), and F1 is 0 when precision + recall is 0.

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/polygon.hpp"

namespace doorgeom {

/// Precision, recall and F1 from counts or areas, with the empty-case rules above.
struct prf {
  double precision = 1;
  double recall = 1;
  double f1 = 1;

  static prf from(double tp, double fp, double fn) noexcept {
    prf r;
    r.precision = tp + fp > 0 ? tp / (tp + fp) : 1.0;
    r.recall = tp + fn > 0 ? tp / (tp + fn) : 1.0;
    const double s = r.precision + r.recall;
    r.f1 = s > 0 ? 2 * r.precision * r.recall / s : 0.0;
    return r;
  }
};

struct detection_counts {
  std::size_t true_positives = 0;
  std::size_t false_positives = 0;
  std::size_t false_negatives = 0;

  detection_counts& operator+=(const detection_counts& o) noexcept {
    true_positives += o.true_positives;
    false_positives += o.false_positives;
    false_negatives += o.false_negatives;
    return *this;
  }
  prf scores() const noexcept {
    return prf::from(double(true_positives), double(false_positives), double(false_negatives));
  }
};

struct detection_match {
  std::size_t detection = 0;  ///< index into the detections
  std::size_t truth = 0;      ///< index into the ground truth
  double iou = 0;
};

struct detection_result {
  detection_counts counts;
  std::vector<detection_match> matches;           ///< the one-to-one matches
  std::vector<std::size_t> unmatched_detections;  ///< false positives
  std::vector<std::size_t> unmatched_truths;      ///< false negatives
  prf scores() const noexcept { return counts.scores(); }
};

/// Match detections to ground truth one to one at `iou_threshold` (in (0, 1]). `Poly` is any type
/// with an `iou(Poly, Poly)` overload: `quad<S>` (corners in any order) or convex `polygon<S>`.
template <class Poly>
inline detection_result match_detections(const std::vector<Poly>& detections,
                                         const std::vector<Poly>& truths,
                                         double iou_threshold = 0.5) {
  DOORGEOM_CHECK(iou_threshold > 0 && iou_threshold <= 1,
                 "match_detections: iou_threshold must be in (0, 1]");
  std::vector<detection_match> pairs;
  for (std::size_t i = 0; i < detections.size(); ++i)
    for (std::size_t j = 0; j < truths.size(); ++j) {
      const double v = static_cast<double>(iou(detections[i], truths[j]));
      if (v >= iou_threshold) pairs.push_back({i, j, v});
    }
  std::sort(pairs.begin(), pairs.end(), [](const detection_match& a, const detection_match& b) {
    return std::make_tuple(-a.iou, a.detection, a.truth) <
           std::make_tuple(-b.iou, b.detection, b.truth);
  });
  std::vector<char> det_used(detections.size(), 0), gt_used(truths.size(), 0);
  detection_result r;
  for (const auto& p : pairs) {
    if (det_used[p.detection] || gt_used[p.truth]) continue;
    det_used[p.detection] = gt_used[p.truth] = 1;
    r.matches.push_back(p);
  }
  for (std::size_t i = 0; i < detections.size(); ++i)
    if (!det_used[i]) r.unmatched_detections.push_back(i);
  for (std::size_t j = 0; j < truths.size(); ++j)
    if (!gt_used[j]) r.unmatched_truths.push_back(j);
  r.counts.true_positives = r.matches.size();
  r.counts.false_positives = r.unmatched_detections.size();
  r.counts.false_negatives = r.unmatched_truths.size();
  return r;
}

/// The thesis' area-based scores (§5.2) of one image.
struct area_scores {
  double tp_area = 0;    ///< |P intersect G|
  double fp_area = 0;    ///< |P| - TP
  double fn_area = 0;    ///< |G| - TP
  double accuracy = 1;   ///< TP / (TP + FP + FN), eq. 5.4
  double precision = 1;  ///< eq. 5.1 on areas
  double recall = 1;     ///< eq. 5.2 on areas
  double f1 = 1;         ///< eq. 5.3
};

/// Area-based scores of predicted against ground-truth convex polygons (either orientation; use
/// `convex_hull` first for corners in unknown order). Overlaps within one set are counted once.
template <class Scalar>
inline area_scores area_metrics(const std::vector<polygon<Scalar>>& predicted,
                                const std::vector<polygon<Scalar>>& truth) {
  std::vector<polygon<Scalar>> inter;
  for (const auto& p : predicted)
    for (const auto& g : truth) {
      auto x = intersect_convex(p, g);
      if (x.size() >= 3) inter.push_back(std::move(x));
    }
  area_scores s;
  const double tp = static_cast<double>(union_area(inter));
  const double pa = static_cast<double>(union_area(predicted));
  const double ga = static_cast<double>(union_area(truth));
  s.tp_area = tp;
  s.fp_area = std::max(0.0, pa - tp);
  s.fn_area = std::max(0.0, ga - tp);
  const double all = s.tp_area + s.fp_area + s.fn_area;
  s.accuracy = all > 0 ? tp / all : 1.0;
  const prf r = prf::from(s.tp_area, s.fp_area, s.fn_area);
  s.precision = r.precision;
  s.recall = r.recall;
  s.f1 = r.f1;
  return s;
}

/// Quadrilateral overload: each corner list (any order) is replaced by its convex hull.
template <class Scalar>
inline area_scores area_metrics(const std::vector<quad<Scalar>>& predicted,
                                const std::vector<quad<Scalar>>& truth) {
  auto hulls = [](const std::vector<quad<Scalar>>& qs) {
    std::vector<polygon<Scalar>> out;
    out.reserve(qs.size());
    for (const auto& q : qs) out.push_back(convex_hull(polygon<Scalar>(q.begin(), q.end())));
    return out;
  };
  return area_metrics(hulls(predicted), hulls(truth));
}

}  // namespace doorgeom
