// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Scoring door detections against a synthetic frame's ground truth, the way the line-door
/// detector (lsd-door-detection-indoor-vehicle) is evaluated in doorgeom.
///
/// In-scope doors are the ones the paper's model is meant to find (its assumptions in §3.1 and
/// the door-pair range of §3.4.1): closed doors whose outer frame lies entirely inside the image
/// and whose leaf is at least `min_width_ratio` of the image wide. The leaf's width is its
/// horizontal chord at mid-height (the distance between its two vertical edges there), the
/// quantity §3.4.1 bounds by D_ij >= 0.05 W; not the x extent of its outline, which a door seen
/// at a steep angle inflates by the lean of its edges (a leaf 20 px wide whose edges lean 20 px
/// spans 40 px in x). Every other door (open, cut by the border, too small) is "don't
/// care": a detection overlapping one (IoU >= dont_care_iou) is
/// neither a true nor a false positive. A detection matches an in-scope door when its IoU with
/// the door's leaf or with its outer frame (whichever is larger: the detector may pick either
/// pair of verticals) is >= iou_threshold, one to one (eval/detection_metrics.hpp). Unmatched,
/// not-ignored detections are false positives; those overlapping a distractor outline (IoU >=
/// dont_care_iou) are counted apart as distractor false positives.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "doorgeom/core/polygon.hpp"
#include "doorgeom/eval/detection_metrics.hpp"
#include "doorgeom/synth/render.hpp"

namespace doorgeom::synth {

struct door_scoring {
  double iou_threshold = 0.5;     ///< detection / truth match
  double dont_care_iou = 0.3;     ///< overlap that ties a detection to an out-of-scope object
  double min_width_ratio = 0.05;  ///< in-scope leaf width, fraction of the image width
};

struct door_score {
  detection_counts counts;        ///< TP, FP, FN over in-scope doors
  std::size_t ignored = 0;        ///< detections on don't-care doors
  std::size_t distractor_fp = 0;  ///< false positives on distractors
  std::size_t detections = 0;     ///< all detections
  door_score& operator+=(const door_score& o) {
    counts += o.counts;
    ignored += o.ignored;
    distractor_fp += o.distractor_fp;
    detections += o.detections;
    return *this;
  }
};

namespace detail {
inline bool polygon_inside(const polygon<double>& p, int w, int h) {
  if (p.size() < 3) return false;
  for (const auto& v : p)
    if (!(v.x() >= 0 && v.y() >= 0 && v.x() <= w - 1 && v.y() <= h - 1)) return false;
  return true;
}
/// Length of the horizontal chord of a convex polygon at the middle of its y extent.
inline double mid_height_chord(const polygon<double>& p) {
  if (p.size() < 3) return 0;
  double lo = p[0].y(), hi = lo;
  for (const auto& v : p) lo = std::min(lo, v.y()), hi = std::max(hi, v.y());
  const double y = (lo + hi) / 2;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    if ((a.y() - y) * (b.y() - y) > 0 || a.y() == b.y()) continue;  // edge does not cross y
    const double x = a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y());
    x0 = std::min(x0, x), x1 = std::max(x1, x);
  }
  return x1 > x0 ? x1 - x0 : 0;
}
}  // namespace detail

/// True when `d` is an in-scope door of a width x height frame (file comment).
inline bool in_scope(const door_truth& d, int width, int height, const door_scoring& s = {}) {
  if (d.open || !d.has_leaf) return false;
  const polygon<double>& outline = d.frame_px.size() >= 3 ? d.frame_px : d.leaf_px;
  if (!detail::polygon_inside(outline, width, height) || d.leaf_px.size() < 3) return false;
  return detail::mid_height_chord(convex_hull(d.leaf_px)) >= s.min_width_ratio * width;
}

/// Score detected door quadrilaterals (any corner order) against one frame's truth. With
/// `matched_doors`, the indices into truth.doors of the in-scope doors that a detection matched
/// (one per true positive) replace its contents.
template <class Scalar>
inline door_score score_doors(const std::vector<quad<Scalar>>& detections, const frame_truth& truth,
                              int width, int height, const door_scoring& s = {},
                              std::vector<std::size_t>* matched_doors = nullptr) {
  std::vector<polygon<double>> det, leaf, outer, dont_care, distractors;
  std::vector<std::size_t> leaf_door;  // leaf[j] is truth.doors[leaf_door[j]]
  for (const auto& q : detections) {
    polygon<double> p;
    for (const auto& c : q) p.push_back(c.template cast<double>());
    det.push_back(convex_hull(p));
  }
  for (std::size_t k = 0; k < truth.doors.size(); ++k) {
    const auto& d = truth.doors[k];
    const auto l = convex_hull(d.leaf_px);
    if (in_scope(d, width, height, s)) {
      leaf.push_back(l);
      leaf_door.push_back(k);
      outer.push_back(convex_hull(d.frame_px.size() >= 3 ? d.frame_px : d.leaf_px));
    } else {
      dont_care.push_back(l);
      if (d.frame_px.size() >= 3) dont_care.push_back(convex_hull(d.frame_px));
    }
  }
  for (const auto& x : truth.distractors) distractors.push_back(convex_hull(x.outline_px));
  // One-to-one matching on max(IoU with leaf, IoU with frame), greedy by that IoU.
  std::vector<detection_match> pairs;
  for (std::size_t i = 0; i < det.size(); ++i)
    for (std::size_t j = 0; j < leaf.size(); ++j) {
      const double v = std::max(iou(det[i], leaf[j]), iou(det[i], outer[j]));
      if (v >= s.iou_threshold) pairs.push_back({i, j, v});
    }
  std::sort(pairs.begin(), pairs.end(), [](const detection_match& a, const detection_match& b) {
    return a.iou > b.iou || (a.iou == b.iou && (a.detection < b.detection ||
                                                (a.detection == b.detection && a.truth < b.truth)));
  });
  std::vector<char> used_d(det.size(), 0), used_t(leaf.size(), 0);
  door_score out;
  out.detections = det.size();
  if (matched_doors) matched_doors->clear();
  for (const auto& p : pairs)
    if (!used_d[p.detection] && !used_t[p.truth]) {
      used_d[p.detection] = used_t[p.truth] = 1;
      ++out.counts.true_positives;
      if (matched_doors) matched_doors->push_back(leaf_door[p.truth]);
    }
  out.counts.false_negatives = leaf.size() - out.counts.true_positives;
  for (std::size_t i = 0; i < det.size(); ++i) {
    if (used_d[i]) continue;
    bool ignored = false;
    for (const auto& q : dont_care) ignored = ignored || iou(det[i], q) >= s.dont_care_iou;
    if (ignored) {
      ++out.ignored;
      continue;
    }
    ++out.counts.false_positives;
    for (const auto& q : distractors)
      if (iou(det[i], q) >= s.dont_care_iou) {
        ++out.distractor_fp;
        break;
      }
  }
  return out;
}

}  // namespace doorgeom::synth
