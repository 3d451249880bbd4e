// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The rating of a door leaf (door-leaf-detection-3d-sensor, §III-E): Table I's eight measures,
/// each rated C = exp(-1/2 (v_dist / v_dev)^2) against its nearest ideal
/// (rating/gaussian_rating.hpp), combined uniformly; the candidates ranked by that confidence,
/// one per leaf, and the doors those at or above the threshold.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/detect/door_leaf/params.hpp"
#include "doorgeom/detect/door_leaf/types.hpp"
#include "doorgeom/rating/gaussian_rating.hpp"

namespace doorgeom {
namespace door_leaf_stages {

/// §III-E: d.measured (Table I order: dwidth, dheight, kwidth, kheight, dfloor, dframe,
/// heightDis, widthDis; the handle's NaN without a handle), d.ratings and d.confidence, the
/// uniform mean of the ratings. dheight is rated against the visible height ("cloud-height") as
/// well as its ideals only when the view cuts the leaf (d.height_cut: "if the camera cannot see
/// the whole height of the door"); a leaf wholly in view is rated against the ideals alone.
inline void rate_leaf(door_leaf& d, const door_leaf_measures<double>& m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  d.measured = {d.width,
                d.height,
                d.has_handle ? d.handle_width : nan,
                d.has_handle ? d.handle_height : nan,
                d.has_handle ? d.handle_floor : nan,
                d.has_handle ? d.handle_frame : nan,
                d.height_discrepancy,
                std::abs(d.width_bottom - d.width_top)};
  const gaussian_measure<double>* ms[8] = {
      &m.door_width,   &m.door_height,  &m.handle_width,       &m.handle_height,
      &m.handle_floor, &m.handle_frame, &m.height_discrepancy, &m.width_discrepancy};
  for (int k = 0; k < 8; ++k)
    d.ratings[static_cast<std::size_t>(k)] =
        gaussian_rate(*ms[k], d.measured[static_cast<std::size_t>(k)],
                      k == 1 && m.visible_height_ideal && d.height_cut ? d.visible_height : nan);
  d.confidence = combine_ratings(d.ratings.begin(), d.ratings.end());
}

/// §III-E: res.candidates by confidence, highest first (ties in candidate order, NaN last); a
/// candidate whose centre lies on a better candidate's leaf (within 0.1 m of its plane, inside its
/// frame lines: one leaf grown as several regions) is dropped; res.doors are those with
/// confidence >= confidence_threshold.
inline void rank_candidates(const door_leaf_params& prm, door_leaf_workspace& ws,
                            door_leaf_result& res) {
  // By confidence, highest first, ties in candidate order (stable, without stable_sort's buffer).
  ws.cand_order.resize(res.candidates.size());
  for (std::size_t k = 0; k < ws.cand_order.size(); ++k) ws.cand_order[k] = k;
  std::sort(ws.cand_order.begin(), ws.cand_order.end(), [&](std::size_t a, std::size_t b) {
    const double lo = -std::numeric_limits<double>::infinity();  // NaN ranks last
    const double ca = std::isnan(res.candidates[a].confidence) ? lo : res.candidates[a].confidence;
    const double cb = std::isnan(res.candidates[b].confidence) ? lo : res.candidates[b].confidence;
    return ca > cb || (!(cb > ca) && a < b);
  });
  ws.cand_sorted.clear();
  for (const std::size_t k : ws.cand_order) ws.cand_sorted.push_back(res.candidates[k]);
  res.candidates.swap(ws.cand_sorted);
  // One leaf can be grown as several regions whose refills cover the same leaf: a candidate whose
  // centre lies on a better candidate's leaf (within 0.1 m of its plane, inside its frame lines)
  // is the same leaf and is dropped.
  std::size_t kept = 0;
  for (std::size_t k = 0; k < res.candidates.size(); ++k) {
    const door_leaf& d = res.candidates[k];
    const Eigen::Vector3f c = 0.25f * (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]);
    bool same = false;
    for (std::size_t j = 0; j < kept && !same; ++j) {
      const door_leaf& b = res.candidates[j];
      if (!(std::abs(b.frame.height(c)) <= 0.1f)) continue;
      const Eigen::Vector2f st = b.frame.to_2d(c);
      const Eigen::Vector2f bl = b.frame.to_2d(b.corners[0]), br = b.frame.to_2d(b.corners[1]);
      const Eigen::Vector2f tr = b.frame.to_2d(b.corners[2]), tl = b.frame.to_2d(b.corners[3]);
      same = st.x() >= std::min(bl.x(), tl.x()) && st.x() <= std::max(br.x(), tr.x()) &&
             st.y() >= std::min(bl.y(), br.y()) && st.y() <= std::max(tl.y(), tr.y());
    }
    if (!same) res.candidates[kept++] = d;
  }
  res.candidates.resize(kept);
  for (const auto& d : res.candidates)
    if (d.confidence >= prm.confidence_threshold) res.doors.push_back(d);
}

}  // namespace door_leaf_stages
}  // namespace doorgeom
