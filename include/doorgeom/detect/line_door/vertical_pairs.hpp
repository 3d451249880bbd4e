// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The verticals of the line-segment door detector (lsd-door-detection-indoor-vehicle, §3.3 and
/// §3.4.1): the split into vertical and non-vertical segments (assumption 1), the merge of
/// collinear pieces (§3.3), doorgeom's second segment source and chains, the per-segment
/// requirements of §3.4.1, and the pair test of Algorithm 1.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/line_door/params.hpp"
#include "doorgeom/detect/line_door/types.hpp"
#include "doorgeom/segments/merge.hpp"

namespace doorgeom {
namespace line_door_stages {

/// §3.3: splits `segments` by assumption 1 (within vertical_tolerance_deg of the image's vertical
/// axis) into ws.verticals_raw, oriented top to bottom, and ws.others_raw (degenerate and
/// non-finite segments are dropped); then merges collinear verticals (the paper) into
/// ws.verticals and, with merge_others (doorgeom), the non-verticals into ws.others.
template <class Scalar>
inline void split_and_merge(const std::vector<segment<Scalar>>& segments, const line_door_params& p,
                            line_door_workspace<Scalar>& ws) {
  ws.verticals_raw.clear();
  ws.others_raw.clear();
  const is_near_vertical vertical{p.vertical_tolerance_deg};
  for (const auto& s : segments) {
    if (is_degenerate(s) || !all_finite(s.a) || !all_finite(s.b)) continue;
    if (vertical(s))
      ws.verticals_raw.push_back(s.a.y() <= s.b.y() ? s : segment<Scalar>(s.b, s.a));
    else
      ws.others_raw.push_back(s);
  }
  if (p.merge_others)
    merge_collinear(ws.others_raw, p.merge, ws.merge, ws.others);
  else
    ws.others = ws.others_raw;
  if (p.merge_verticals) {
    merge_collinear(ws.verticals_raw, p.merge, ws.merge, ws.verticals);
    for (auto& s : ws.verticals)
      if (s.a.y() > s.b.y()) std::swap(s.a, s.b);
  } else {
    ws.verticals = ws.verticals_raw;
  }
}

/// doorgeom: the door-edge verticals of a second segment source (e.g. the front end's second LSD
/// pass), merged among themselves and appended to ws.verticals, the pair search's candidates.
/// They neither replace nor lengthen the first source's (a merge across the sources joined door
/// edges with floor reflections below them), and ws.verticals_raw, which the glazing rule reads,
/// stays the first source's.
template <class Scalar>
inline void add_edge_verticals(const std::vector<segment<Scalar>>* edge_verticals,
                               const line_door_params& p, line_door_workspace<Scalar>& ws) {
  if (!edge_verticals || edge_verticals->empty()) return;
  const is_near_vertical vertical{p.vertical_tolerance_deg};
  ws.verticals_pool.clear();
  for (const auto& s : *edge_verticals)
    if (!is_degenerate(s) && all_finite(s.a) && all_finite(s.b) && vertical(s))
      ws.verticals_pool.push_back(s.a.y() <= s.b.y() ? s : segment<Scalar>(s.b, s.a));
  if (p.merge_verticals) {
    merge_collinear(ws.verticals_pool, p.merge, ws.merge, ws.edge_merged);
    for (auto s : ws.edge_merged) {
      if (s.a.y() > s.b.y()) std::swap(s.a, s.b);
      ws.verticals.push_back(s);
    }
  } else {
    ws.verticals.insert(ws.verticals.end(), ws.verticals_pool.begin(), ws.verticals_pool.end());
  }
}

/// doorgeom (chain_verticals): a door edge in several collinear pieces (a hinge, a lock, a
/// shadow, lens distortion) is also offered as one vertical: the chains of `chain_collinear`
/// (segments/merge.hpp) over ws.verticals are appended to it, beside their pieces. `H` is the
/// image height the relative limits scale with.
template <class Scalar>
inline void add_vertical_chains(const line_door_params& p, double H,
                                line_door_workspace<Scalar>& ws) {
  if (!p.chain_verticals) return;
  chain_params cp;
  cp.max_gap = p.chain_max_gap * H;
  cp.max_offset = p.chain_max_offset;
  cp.max_angle_deg = p.chain_max_angle_deg;
  cp.min_length = p.chain_min_length * H;
  cp.gap_per_length = p.chain_gap_per_length;
  chain_collinear(ws.verticals, cp, ws.chain, ws.chains);
  for (auto s : ws.chains) {
    if (s.a.y() > s.b.y()) std::swap(s.a, s.b);
    ws.verticals.push_back(s);
  }
}

/// §3.4.1, the requirements on each vertical alone: longer than LengthThres = length_thres_ratio
/// * H, its top in the upper half of the image and its bottom in the lower half. The survivors
/// are sorted by the x of their top endpoint (Algorithm 1; ties by its y).
template <class Scalar>
inline void keep_door_edge_candidates(const line_door_params& p, double H,
                                      std::vector<segment<Scalar>>& V) {
  const double len_thres = p.length_thres_ratio * H;
  V.erase(std::remove_if(V.begin(), V.end(),
                         [&](const segment<Scalar>& s) {
                           return !(static_cast<double>(length(s)) > len_thres) ||
                                  !(static_cast<double>(s.a.y()) < H / 2) ||
                                  !(static_cast<double>(s.b.y()) > H / 2);
                         }),
          V.end());
  std::sort(V.begin(), V.end(), [](const segment<Scalar>& s, const segment<Scalar>& t) {
    return s.a.x() < t.a.x() || (s.a.x() == t.a.x() && s.a.y() < t.a.y());
  });
}

/// What the pair test of Algorithm 1 decided: `stop` ends the inner loop (D_ij beyond the
/// maximum width: every later right vertical lies further right).
enum class pair_test { pass, skip, stop };

/// The measurements of a vertical pair that the later steps use.
struct vertical_pair {
  double D = 0;         ///< D_ij: x distance of the tops, px
  double theta = 0;     ///< theta_lr: angle between LV and RV, rad
  double mean_len = 0;  ///< mean length of LV and RV, px
};

/// §3.4.1 / Algorithm 1 on the pair (lv, rv), lv's top left of rv's: D_ij in
/// [min_width_ratio W, max_width_ratio W], theta_lr < ParallelThres (or, doorgeom, up to
/// converging_thres_deg when the two lines meet at a vertical vanishing point at least
/// vanishing_min_dist H from the middle row and within vanishing_max_dx W of the middle column),
/// and min(len_l, len_r) >= length_similarity max(len_l, len_r).
template <class Scalar>
inline pair_test test_vertical_pair(const segment<Scalar>& lv, const segment<Scalar>& rv,
                                    const line_door_params& p, double W, double H,
                                    vertical_pair& g) {
  const double deg = constants<double>::deg_to_rad();
  g.D = static_cast<double>(rv.a.x() - lv.a.x());
  if (g.D > p.max_width_ratio * W) return pair_test::stop;
  if (g.D < p.min_width_ratio * W) return pair_test::skip;
  g.theta = static_cast<double>(angle_between(lv, rv));
  if (!(g.theta < p.parallel_thres_deg * deg)) {
    // doorgeom: a pitched camera makes the verticals converge to a vanishing point far above or
    // below the middle of the image; such a pair passes up to converging_thres_deg.
    if (!(g.theta < p.converging_thres_deg * deg)) return pair_test::skip;
    const auto vp = intersect(line<Scalar>::through(lv), line<Scalar>::through(rv));
    if (!vp || !(std::abs(static_cast<double>(vp->y()) - H / 2) >= p.vanishing_min_dist * H) ||
        !(std::abs(static_cast<double>(vp->x()) - W / 2) <= p.vanishing_max_dx * W))
      return pair_test::skip;
  }
  const double ll = static_cast<double>(length(lv)), lr = static_cast<double>(length(rv));
  if (std::min(ll, lr) < p.length_similarity * std::max(ll, lr)) return pair_test::skip;
  g.mean_len = (ll + lr) / 2;
  return pair_test::pass;
}

}  // namespace line_door_stages
}  // namespace doorgeom
