// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Scores and filters of the line-segment door detector (lsd-door-detection-indoor-vehicle,
/// §3.6): the score s_b + s_e and its confidence; of two overlapping doors the lower score goes;
/// doors shorter than r times the best door's height go; and (doorgeom's min_confidence) doors
/// below a confidence.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "doorgeom/core/polygon.hpp"
#include "doorgeom/detect/line_door/params.hpp"
#include "doorgeom/detect/line_door/types.hpp"

namespace doorgeom {
namespace line_door_stages {

/// §3.6: score = s_b + s_e, confidence = score / (S_b + S_e) in [0, 1].
template <class Scalar>
inline void score_door(const line_door_params& p, line_door<Scalar>& d) {
  d.score = d.basic + d.extra;
  d.confidence = d.score / (p.basic_score + p.extra_score);
}

/// §3.6, overlap: the candidates ws.candidates by decreasing score (ties: the earlier first), each
/// kept in out.doors unless it overlaps a kept door (IoU of the quadrilaterals > overlap_iou).
template <class Scalar>
inline void overlap_filter(const line_door_params& p, line_door_workspace<Scalar>& ws,
                           line_door_result<Scalar>& out) {
  auto& C = ws.candidates;
  ws.order.resize(C.size());
  for (std::size_t k = 0; k < C.size(); ++k) ws.order[k] = k;
  // std::sort with an index tie-break: deterministic like stable_sort, without its buffer.
  std::sort(ws.order.begin(), ws.order.end(), [&](std::size_t a, std::size_t b) {
    return C[a].score > C[b].score || (C[a].score == C[b].score && a < b);
  });
  for (std::size_t k : ws.order) {
    bool overlaps = false;
    for (const auto& kept : out.doors)
      if (static_cast<double>(iou(kept.corners, C[k].corners)) > p.overlap_iou) {
        overlaps = true;
        break;
      }
    if (overlaps)
      detail::reject_door(out, C[k], rejection::overlap);
    else
      out.doors.push_back(C[k]);
  }
}

/// §3.6, height: doors shorter than height_ratio (r) times the height of the best (first) kept
/// door go; then (doorgeom) doors with confidence below min_confidence.
template <class Scalar>
inline void height_and_confidence_filter(const line_door_params& p, line_door_result<Scalar>& out) {
  if (out.doors.empty()) return;
  const double h_best = static_cast<double>(out.doors.front().height());
  std::size_t keep = 0;
  for (std::size_t k = 0; k < out.doors.size(); ++k) {
    const auto& d = out.doors[k];
    if (static_cast<double>(d.height()) < p.height_ratio * h_best)
      detail::reject_door(out, d, rejection::height);
    else if (d.confidence < p.min_confidence)
      detail::reject_door(out, d, rejection::confidence);
    else
      out.doors[keep++] = d;
  }
  out.doors.resize(keep);
}

}  // namespace line_door_stages
}  // namespace doorgeom
