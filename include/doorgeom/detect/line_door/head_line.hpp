// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The head line of the line-segment door detector (lsd-door-detection-indoor-vehicle, §3.4.2)
/// and the basic part of a door (§3.6): among the non-vertical segments with both endpoints in
/// the search rectangle around the two tops (head_margin_x D_ij beyond them in x, head_margin_y
/// times the mean vertical length above the higher and below the lower top), the one whose
/// extension p_l p_r between LV and RV has the highest fill ratio FR (Algorithm 2,
/// segments/fill_ratio.hpp), if FR >= fill_ratio_min; then the corners, Delta, lambda and s_b = S_b
/// Delta lambda.

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/line_door/params.hpp"
#include "doorgeom/detect/line_door/types.hpp"
#include "doorgeom/detect/line_door/vertical_pairs.hpp"
#include "doorgeom/segments/fill_ratio.hpp"

namespace doorgeom {
namespace detail {

/// Delta of head segment `h` on its extension `e` (file comment): 1 - max(d_l, d_r) / w clamped
/// to [0, 1] (delta_formula::complement), or max(d_l, d_r) / w as §3.6 prints it
/// (delta_formula::printed, clamped to [0, 1] too: d_l, d_r exceed w only for a head segment
/// reaching beyond a corner by more than the door's width). 0 when w is 0.
template <class Scalar>
inline double head_delta(const segment<Scalar>& h, const segment<Scalar>& e,
                         delta_formula formula = delta_formula::complement) {
  vec2<Scalar> tl = e.a, tr = e.b;
  if (tl.x() > tr.x()) std::swap(tl, tr);
  const double w = static_cast<double>((tr - tl).norm());
  const vec2<Scalar>& hl = h.a.x() <= h.b.x() ? h.a : h.b;
  const vec2<Scalar>& hr = h.a.x() <= h.b.x() ? h.b : h.a;
  const double dl = static_cast<double>((hl - tl).norm()),
               dr = static_cast<double>((hr - tr).norm());
  if (!(w > 0)) return 0.0;
  const double shortfall = std::max(dl, dr) / w;
  return std::clamp(formula == delta_formula::printed ? shortfall : 1.0 - shortfall, 0.0, 1.0);
}

}  // namespace detail

namespace line_door_stages {

/// Sorts the non-verticals by their smaller x, for the rectangle queries of the head search.
template <class Scalar>
inline void sort_by_left_end(std::vector<segment<Scalar>>& O) {
  std::sort(O.begin(), O.end(), [](const segment<Scalar>& s, const segment<Scalar>& t) {
    return std::min(s.a.x(), s.b.x()) < std::min(t.a.x(), t.b.x());
  });
}

/// The head line chosen for a pair: the segment (in the sorted non-verticals) and its FR.
template <class Scalar>
struct head_line_match {
  const segment<Scalar>* head = nullptr;
  fill_ratio_result<Scalar> fr;
  double q = 0;  ///< FR * Delta (head_by_delta only)
};

/// §3.4.2 for one candidate `s`: FR of its extension, kept when >= fill_ratio_min and higher than
/// the best so far. The walk stops once it cannot beat the threshold or the best head line.
template <class Scalar, class E>
inline void try_head_by_fill(const segment<Scalar>& s, const segment<Scalar>& lv,
                             const segment<Scalar>& rv, image_view<const E> edges,
                             const line_door_params& p, head_line_match<Scalar>& m) {
  const double bar = std::max(p.fill_ratio_min, m.head ? m.fr.ratio : 0.0);
  const auto fr = fill_ratio(s, lv, rv, edges, p.fill, bar);
  if (fr.valid && fr.ratio >= p.fill_ratio_min && (!m.head || fr.ratio > m.fr.ratio)) {
    m.head = &s;
    m.fr = fr;
  }
}

/// doorgeom (head_by_delta) for one candidate `s`: of the head lines with FR >= the threshold,
/// the one with the highest FR * Delta (it fills the extended line *and* reaches its corners).
/// Delta needs only the extension, so the walk is skipped when even FR = 1 cannot beat the best
/// so far, and otherwise stops once FR >= best / Delta is out of reach (the same head line wins;
/// the bar sits a hair low so that rounding cannot change that).
template <class Scalar, class E>
inline void try_head_by_delta(const segment<Scalar>& s, const segment<Scalar>& lv,
                              const segment<Scalar>& rv, image_view<const E> edges,
                              const line_door_params& p, head_line_match<Scalar>& m) {
  if (is_degenerate(s)) return;
  const auto hl = line<Scalar>::through(s);
  const auto pl = intersect(hl, line<Scalar>::through(lv));
  const auto pr = intersect(hl, line<Scalar>::through(rv));
  if (!pl || !pr) return;
  const double delta = detail::head_delta(s, segment<Scalar>(*pl, *pr), p.delta);
  if (m.head && !(delta > m.q)) return;
  const double bar = std::max(p.fill_ratio_min, m.head ? m.q / delta * (1 - 1e-9) : 0.0);
  const auto fr = fill_ratio_of(*pl, *pr, edges, p.fill, bar);
  if (!fr.valid || !(fr.ratio >= p.fill_ratio_min)) return;
  const double q = fr.ratio * delta;
  if (!m.head || q > m.q) {
    m.head = &s;
    m.fr = fr;
    m.q = q;
  }
}

/// §3.4.2: the head line of the pair (lv, rv) among `O` (sorted by sort_by_left_end): both of its
/// endpoints in the rectangle reaching head_margin_x D_ij beyond the tops in x and head_margin_y
/// times the mean vertical length above the higher and below the lower top. False when none
/// reaches FR >= fill_ratio_min.
template <class Scalar, class E>
inline bool find_head_line(const segment<Scalar>& lv, const segment<Scalar>& rv,
                           const vertical_pair& g, const std::vector<segment<Scalar>>& O,
                           image_view<const E> edges, const line_door_params& p,
                           head_line_match<Scalar>& m) {
  const double x0 = static_cast<double>(lv.a.x()) - p.head_margin_x * g.D;
  const double x1 = static_cast<double>(rv.a.x()) + p.head_margin_x * g.D;
  const double y0 =
      static_cast<double>(std::min(lv.a.y(), rv.a.y())) - p.head_margin_y * g.mean_len;
  const double y1 =
      static_cast<double>(std::max(lv.a.y(), rv.a.y())) + p.head_margin_y * g.mean_len;
  m = head_line_match<Scalar>{};
  // Both endpoints must lie in the rectangle, so only segments whose smaller x is >= x0 qualify.
  auto first = std::lower_bound(O.begin(), O.end(), x0, [](const segment<Scalar>& s, double x) {
    return static_cast<double>(std::min(s.a.x(), s.b.x())) < x;
  });
  for (auto it = first; it != O.end(); ++it) {
    const auto& s = *it;
    if (static_cast<double>(std::min(s.a.x(), s.b.x())) > x1) break;
    if (!detail::in_rect(s.a, x0, x1, y0, y1) || !detail::in_rect(s.b, x0, x1, y0, y1)) continue;
    if (p.head_by_delta)
      try_head_by_delta(s, lv, rv, edges, p, m);
    else
      try_head_by_fill(s, lv, rv, edges, p, m);
  }
  return m.head != nullptr;
}

/// §3.6, the basic part of the door found by head line `m`: corners TL, TR (the ends of the
/// extended head line) and BR, BL (LV and RV cut by the line through their bottom endpoints, the
/// paper dropping the foot line, §3.1); Delta by `p.delta` (1 - max(d_l, d_r) / w by default,
/// file comment of line_door_detector.hpp), lambda = cos theta_lr and s_b = S_b Delta lambda. False
/// when the bottom corners do not exist or Delta < min_delta (doorgeom).
template <class Scalar>
inline bool basic_part(const segment<Scalar>& lv, const segment<Scalar>& rv,
                       const head_line_match<Scalar>& m, const vertical_pair& g,
                       const line_door_params& p, line_door<Scalar>& d) {
  d.left = lv;
  d.right = rv;
  d.head = *m.head;
  d.fill_ratio = m.fr.ratio;
  const auto bottom = line<Scalar>::through(lv.b, rv.b);
  const auto bl = intersect(bottom, line<Scalar>::through(lv));
  const auto br = intersect(bottom, line<Scalar>::through(rv));
  if (!bl || !br) return false;
  vec2<Scalar> tl = m.fr.extended.a, tr = m.fr.extended.b;
  if (tl.x() > tr.x()) std::swap(tl, tr);
  d.corners = {tl, tr, *br, *bl};
  d.delta = detail::head_delta(d.head, m.fr.extended, p.delta);
  d.lambda = std::cos(g.theta);
  d.basic = p.basic_score * d.delta * d.lambda;
  return !(d.delta < p.min_delta);
}

}  // namespace line_door_stages
}  // namespace doorgeom
