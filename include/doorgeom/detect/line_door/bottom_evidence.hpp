// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The bottom of a door in the line-segment door detector (lsd-door-detection-indoor-vehicle,
/// §3.5 and §3.6): the skirting lines SL, SR that a doorway interrupts, found in rectangles at the
/// bottom endpoints of LV and RV, which earn the extra score s_e = S_e when they are collinear;
/// doorgeom's joint search for them, its bottom evidence (the bottom border or a foot line) and
/// its bottom corners on the skirting line.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/line_door/params.hpp"
#include "doorgeom/detect/line_door/types.hpp"
#include "doorgeom/detect/line_door/vertical_pairs.hpp"

namespace doorgeom {
namespace detail {

/// The nearest non-vertical segment whose `right_end` (or left end) lies in the rectangle.
template <class Scalar>
inline std::optional<segment<Scalar>> find_skirting(const std::vector<segment<Scalar>>& others,
                                                    const vec2<Scalar>& bottom, bool right_end,
                                                    double mx, double my) {
  std::optional<segment<Scalar>> best;
  double best_d = std::numeric_limits<double>::infinity();
  const double bx = static_cast<double>(bottom.x()), by = static_cast<double>(bottom.y());
  // The rectangle lies on the outer side of the vertical: left of LV, right of RV (plus a
  // little slack inside, for frames and casings).
  const double x0 = right_end ? bx - mx : bx - 0.2 * mx, x1 = right_end ? bx + 0.2 * mx : bx + mx;
  for (const auto& s : others) {
    const vec2<Scalar>& e = (s.a.x() > s.b.x()) == right_end ? s.a : s.b;
    if (!in_rect(e, x0, x1, by - my, by + my)) continue;
    const double d = static_cast<double>((e - bottom).norm());
    if (d < best_d) best_d = d, best = s;
  }
  return best;
}

/// doorgeom's joint skirting search: of the segments whose right end lies in LV's rectangle and
/// those whose left end lies in RV's, the collinear pair with the smallest summed endpoint
/// distance; false when there is none (the caller then keeps the paper's nearest-each choice).
template <class Scalar>
inline bool find_skirting_pair(const std::vector<segment<Scalar>>& others, const vec2<Scalar>& lb,
                               const vec2<Scalar>& rb, double mx, double my, Scalar max_angle,
                               Scalar max_dist, std::optional<segment<Scalar>>& sl,
                               std::optional<segment<Scalar>>& sr) {
  const double lx = static_cast<double>(lb.x()), ly = static_cast<double>(lb.y());
  const double rx = static_cast<double>(rb.x()), ry = static_cast<double>(rb.y());
  double best = std::numeric_limits<double>::infinity();
  const segment<Scalar>* bl = nullptr;
  const segment<Scalar>* br = nullptr;
  for (const auto& s : others) {
    const vec2<Scalar>& e = s.a.x() > s.b.x() ? s.a : s.b;  // right end
    if (!in_rect(e, lx - mx, lx + 0.2 * mx, ly - my, ly + my)) continue;
    const double ds = static_cast<double>((e - lb).norm());
    if (ds >= best) continue;
    for (const auto& t : others) {
      const vec2<Scalar>& f = t.a.x() > t.b.x() ? t.b : t.a;  // left end
      if (&t == &s || !in_rect(f, rx - 0.2 * mx, rx + mx, ry - my, ry + my)) continue;
      const double d = ds + static_cast<double>((f - rb).norm());
      if (d < best && collinear(s, t, max_angle, max_dist)) best = d, bl = &s, br = &t;
    }
  }
  if (!bl) return false;
  sl = *bl;
  sr = *br;
  return true;
}

/// doorgeom's foot line: the non-vertical segment that runs through both bottom endpoints (within
/// `my` at their x) and covers at least `coverage` of the x range between them.
template <class Scalar>
inline bool has_foot_line(const std::vector<segment<Scalar>>& others, const vec2<Scalar>& lb,
                          const vec2<Scalar>& rb, double my, double coverage) {
  const double lx = static_cast<double>(lb.x()), rx = static_cast<double>(rb.x());
  if (!(rx > lx)) return false;
  for (const auto& s : others) {
    const double x0 = static_cast<double>(std::min(s.a.x(), s.b.x()));
    const double x1 = static_cast<double>(std::max(s.a.x(), s.b.x()));
    if (x1 <= x0 || std::min(x1, rx) - std::max(x0, lx) < coverage * (rx - lx)) continue;
    const double ax = static_cast<double>(s.a.x()), ay = static_cast<double>(s.a.y());
    const double slope =
        static_cast<double>(s.b.y() - s.a.y()) / static_cast<double>(s.b.x() - s.a.x());
    const double yl = ay + slope * (lx - ax), yr = ay + slope * (rx - ax);
    if (std::abs(yl - static_cast<double>(lb.y())) <= my &&
        std::abs(yr - static_cast<double>(rb.y())) <= my)
      return true;
  }
  return false;
}

}  // namespace detail

namespace line_door_stages {

/// §3.5: SL and SR, the non-vertical segments whose right (left) endpoint lies in the rectangle
/// at LV's (RV's) bottom endpoint (half-width skirting_margin_x D_ij on the outer side, a fifth of
/// that inside; half-height skirting_margin_y times the mean vertical length), each the nearest
/// to that endpoint; or (doorgeom, skirting_pair_search) the nearest collinear pair, falling back
/// to the paper's choice. Returns whether SL and SR are collinear (skirting_collinear_deg,
/// skirting_collinear_dist H).
template <class Scalar>
inline bool find_skirting_lines(const std::vector<segment<Scalar>>& O, const segment<Scalar>& lv,
                                const segment<Scalar>& rv, const vertical_pair& g,
                                const line_door_params& p, double H, line_door<Scalar>& d) {
  const double deg = constants<double>::deg_to_rad();
  const double smx = p.skirting_margin_x * g.D, smy = p.skirting_margin_y * g.mean_len;
  const auto sk_angle = static_cast<Scalar>(p.skirting_collinear_deg * deg);
  const auto sk_dist = static_cast<Scalar>(p.skirting_collinear_dist * H);
  if (!p.skirting_pair_search ||
      !detail::find_skirting_pair(O, lv.b, rv.b, smx, smy, sk_angle, sk_dist, d.skirting_left,
                                  d.skirting_right)) {
    d.skirting_left = detail::find_skirting(O, lv.b, true, smx, smy);
    d.skirting_right = detail::find_skirting(O, rv.b, false, smx, smy);
  }
  return d.skirting_left && d.skirting_right &&
         collinear(*d.skirting_left, *d.skirting_right, sk_angle, sk_dist);
}

/// doorgeom (bottom_evidence): without collinear skirting lines (frame casings, a door bottom at
/// the image border), both verticals reaching the bottom border (within border_margin H) or, with
/// foot_line_evidence, a foot line through both bottom endpoints stand in for them, when the rest
/// of the door is convincing: FR >= bottom_min_fill, Delta >= bottom_min_delta, height / width in
/// [bottom_min_aspect, bottom_max_aspect] and the head line at most bottom_max_head_deg off
/// horizontal. `d` holds the basic part (corners TL, TR from the head line).
template <class Scalar>
inline bool other_bottom_evidence(const std::vector<segment<Scalar>>& O, const segment<Scalar>& lv,
                                  const segment<Scalar>& rv, const vertical_pair& g,
                                  const line_door_params& p, double H, const line_door<Scalar>& d) {
  if (!(p.bottom_evidence && d.fill_ratio >= p.bottom_min_fill && d.delta >= p.bottom_min_delta))
    return false;
  const double deg = constants<double>::deg_to_rad();
  const vec2<Scalar>& tl = d.corners[0];
  const vec2<Scalar>& tr = d.corners[1];
  const double door_w = static_cast<double>((tr - tl).norm());
  const double door_h = static_cast<double>(d.height());
  const double border = H - 1 - p.border_margin * H;
  const bool at_border =
      static_cast<double>(lv.b.y()) >= border && static_cast<double>(rv.b.y()) >= border;
  const double head_deg = std::atan2(std::abs(static_cast<double>(tr.y() - tl.y())),
                                     std::abs(static_cast<double>(tr.x() - tl.x()))) /
                          deg;
  return door_w > 0 && door_h >= p.bottom_min_aspect * door_w &&
         door_h <= p.bottom_max_aspect * door_w && head_deg <= p.bottom_max_head_deg &&
         (at_border ||
          (p.foot_line_evidence &&
           detail::has_foot_line(O, lv.b, rv.b, p.foot_margin_y * g.mean_len, p.foot_coverage)));
}

/// doorgeom (bottom_from_skirting): the skirting lines run along the wall-floor line, so where LV
/// and RV meet the line through SL's left and SR's right end is where the door meets the floor,
/// even when LSD cut a vertical short above it: the bottom corners move there.
template <class Scalar>
inline void bottom_corners_on_skirting(const segment<Scalar>& lv, const segment<Scalar>& rv,
                                       line_door<Scalar>& d) {
  const auto& sl = *d.skirting_left;
  const auto& sr = *d.skirting_right;
  const auto floor =
      line<Scalar>::through(sl.a.x() < sl.b.x() ? sl.a : sl.b, sr.a.x() > sr.b.x() ? sr.a : sr.b);
  const auto fl = intersect(floor, line<Scalar>::through(lv));
  const auto fr = intersect(floor, line<Scalar>::through(rv));
  if (fl && fr) {
    d.corners[3] = *fl;
    d.corners[2] = *fr;
  }
}

/// §3.5-3.6, the extra part of door `d`: SL, SR, s_e = S_e when they are collinear (or, doorgeom,
/// with the other bottom evidence), and (doorgeom) the bottom corners on the skirting line.
template <class Scalar>
inline void bottom_evidence(const std::vector<segment<Scalar>>& O, const segment<Scalar>& lv,
                            const segment<Scalar>& rv, const vertical_pair& g,
                            const line_door_params& p, double H, line_door<Scalar>& d) {
  const bool skirting = find_skirting_lines(O, lv, rv, g, p, H, d);
  d.extra = skirting ? p.extra_score : 0.0;
  if (!skirting && other_bottom_evidence(O, lv, rv, g, p, H, d)) d.extra = p.extra_score;
  if (skirting && p.bottom_from_skirting) bottom_corners_on_skirting(lv, rv, d);
}

}  // namespace line_door_stages
}  // namespace doorgeom
