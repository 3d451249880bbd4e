// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// doorgeom's shape and frame rules for the line-segment door detector (not in
/// lsd-door-detection-indoor-vehicle; off in `line_door_params::paper()`): against the door-like
/// distractors that the skirting cue of §3.1 does not remove (a floor-standing fire cabinet
/// interrupts the skirting like a door: the four-corner model's failure the paper names, §2),
/// applied to the doors the overlap filter of §3.6 kept, before its height filter.
///  - aspect: the perspective-corrected height / width of the door (corrected_aspect) must lie
///    in [min_aspect, max_aspect];
///  - frameless-glazed: a door with no casing edge beside its head (casing_step below
///    frameless_max_step) AND a window inside (parallel_cover of LV and RV by inner verticals in
///    [glazing_min_cover, glazing_max_cover]) goes. It needs the intensity image.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/line_door/params.hpp"
#include "doorgeom/detect/line_door/types.hpp"
#include "doorgeom/segments/fill_ratio.hpp"

namespace doorgeom {
namespace detail {

/// doorgeom: the height / width of the planar rectangle whose image is the quadrilateral `q`
/// (TL, TR, BR, BL), for a pinhole camera with horizontal field of view `hfov_rad` and the
/// principal point at the image centre. The corners' rays r_i are scaled so that the 3-D points
/// P_i = s_i r_i form a parallelogram (P_TL + P_BR = P_TR + P_BL, s_TL = 1: three linear
/// equations); height / width are then the mean lengths of its sides. Falls back to the image
/// quadrilateral's own ratio when the system is singular or a scale comes out non-positive.
template <class Scalar>
inline double corrected_aspect(const quad<Scalar>& q, int width, int height, double hfov_rad) {
  auto dist = [](double ax, double ay, double bx, double by) {
    return std::hypot(ax - bx, ay - by);
  };
  const double img_w =
      (dist(double(q[0].x()), double(q[0].y()), double(q[1].x()), double(q[1].y())) +
       dist(double(q[3].x()), double(q[3].y()), double(q[2].x()), double(q[2].y()))) /
      2;
  const double img_h =
      (dist(double(q[0].x()), double(q[0].y()), double(q[3].x()), double(q[3].y())) +
       dist(double(q[1].x()), double(q[1].y()), double(q[2].x()), double(q[2].y()))) /
      2;
  const double fallback = img_w > 0 ? img_h / img_w : 0.0;
  const double f = 0.5 * double(width) / std::tan(0.5 * hfov_rad);
  const double cx = 0.5 * (double(width) - 1), cy = 0.5 * (double(height) - 1);
  if (!(f > 0)) return fallback;
  double r[4][3];
  for (int i = 0; i < 4; ++i) {
    r[i][0] = (double(q[static_cast<std::size_t>(i)].x()) - cx) / f;
    r[i][1] = (double(q[static_cast<std::size_t>(i)].y()) - cy) / f;
    r[i][2] = 1.0;
  }
  // s_TR r_TR + s_BL r_BL - s_BR r_BR = r_TL, by Cramer's rule.
  const double* c0 = r[1];
  const double* c1 = r[3];
  const double c2[3] = {-r[2][0], -r[2][1], -r[2][2]};
  auto det3 = [](const double* a, const double* b, const double* c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) +
           c[0] * (a[1] * b[2] - a[2] * b[1]);
  };
  const double D = det3(c0, c1, c2);
  if (!(std::abs(D) > 1e-12) || !std::isfinite(D)) return fallback;
  const double s_tr = det3(r[0], c1, c2) / D, s_bl = det3(c0, r[0], c2) / D,
               s_br = det3(c0, c1, r[0]) / D;
  if (!(s_tr > 0 && s_bl > 0 && s_br > 0)) return fallback;
  auto d3 = [](const double* a, double sa, const double* b, double sb) {
    return std::sqrt((sa * a[0] - sb * b[0]) * (sa * a[0] - sb * b[0]) +
                     (sa * a[1] - sb * b[1]) * (sa * a[1] - sb * b[1]) +
                     (sa * a[2] - sb * b[2]) * (sa * a[2] - sb * b[2]));
  };
  const double w3 = (d3(r[0], 1.0, r[1], s_tr) + d3(r[3], s_bl, r[2], s_br)) / 2;
  const double h3 = (d3(r[0], 1.0, r[3], s_bl) + d3(r[1], s_tr, r[2], s_br)) / 2;
  return w3 > 0 && std::isfinite(h3) ? h3 / w3 : fallback;
}

/// doorgeom's glazing measure: the share of the middle 80 % of the side a -> b covered by
/// segments of `segs` that run parallel to it (within `max_angle_rad`) at an offset from `lo` to
/// `hi` pixels, wholly on one side of it: the side of the normal (-dy, dx) of a -> b for
/// `side` > 0, the other for `side` < 0, the larger of the two for 0. Pieces are summed (capped
/// at 1).
template <class Scalar>
inline double parallel_cover(const vec2<Scalar>& a, const vec2<Scalar>& b, double lo, double hi,
                             const std::vector<segment<Scalar>>& segs, double max_angle_rad,
                             int side = 0) {
  const double ax = static_cast<double>(a.x()), ay = static_cast<double>(a.y());
  const double dx = static_cast<double>(b.x()) - ax, dy = static_cast<double>(b.y()) - ay;
  const double L = std::hypot(dx, dy);
  if (!(L > 0) || !std::isfinite(L)) return 0.0;
  const double ux = dx / L, uy = dy / L, nx = -uy, ny = ux;
  const double sin_max = std::sin(max_angle_rad), t0 = 0.1 * L, t1 = 0.9 * L;
  double cover[2] = {0, 0};
  for (const auto& s : segs) {
    const double sx = static_cast<double>(s.a.x()) - ax, sy = static_cast<double>(s.a.y()) - ay;
    const double ex = static_cast<double>(s.b.x()) - ax, ey = static_cast<double>(s.b.y()) - ay;
    const double sl = std::hypot(ex - sx, ey - sy);
    if (!(sl > 0) || std::abs(ux * (ey - sy) - uy * (ex - sx)) > sin_max * sl) continue;
    const double oa = sx * nx + sy * ny, ob = ex * nx + ey * ny;
    if ((oa > 0) != (ob > 0)) continue;
    if (std::min(std::abs(oa), std::abs(ob)) < lo || std::max(std::abs(oa), std::abs(ob)) > hi)
      continue;
    const double ta = sx * ux + sy * uy, tb = ex * ux + ey * uy;
    const double c = std::min(t1, std::max(ta, tb)) - std::max(t0, std::min(ta, tb));
    if (c > 0) cover[oa > 0 ? 1 : 0] += c;
  }
  const double c = side > 0 ? cover[1] : side < 0 ? cover[0] : std::max(cover[0], cover[1]);
  return std::min(1.0, c / (t1 - t0));
}

/// doorgeom's casing measure on the intensity image: the mean grey value m(o) along the lines
/// parallel to the side a -> b (its middle 70 %) at offsets o = -hi .. hi pixels, its central
/// difference g(o) = m(o + 1) - m(o - 1), and the largest |g(o)| at lo <= |o| <= hi that is a
/// local maximum of |g|: the strength of a second edge beside the door's own (at o = 0), in grey
/// levels per 2 px. Pixels outside `gray` are skipped (an offset line mostly outside it gives 0).
/// 0 when the image is empty, the side degenerate or longer than 1e5 px, or not
/// 1 <= lo <= hi <= 128.
template <class Scalar>
inline double casing_step(const vec2<Scalar>& a, const vec2<Scalar>& b, int lo, int hi,
                          image_view<const std::uint8_t> gray) {
  if (gray.empty() || hi < lo || lo < 1 || hi > 128) return 0.0;
  const double ax = static_cast<double>(a.x()), ay = static_cast<double>(a.y());
  const double dx = static_cast<double>(b.x()) - ax, dy = static_cast<double>(b.y()) - ay;
  const double L = std::hypot(dx, dy);
  if (!(L > 1) || !(L < 1e5)) return 0.0;  // degenerate, or corners far outside any image
  const double nx = -dy / L, ny = dx / L;
  const int n = static_cast<int>(0.7 * L) + 1;
  const double sx = 0.7 * dx / double(n), sy = 0.7 * dy / double(n);
  const double p0x = ax + 0.15 * dx, p0y = ay + 0.15 * dy;
  double m[2 * 128 + 5];
  const int K = hi + 1;
  for (int o = -K; o <= K; ++o) {
    double sum = 0;
    int cnt = 0;
    for (int k = 0; k < n; ++k) {
      const long x = round_half_up(p0x + k * sx + o * nx), y = round_half_up(p0y + k * sy + o * ny);
      if (x < 0 || y < 0 || x >= gray.width() || y >= gray.height()) continue;
      sum += gray(static_cast<int>(x), static_cast<int>(y));
      ++cnt;
    }
    if (cnt < n / 2) return 0.0;  // mostly outside the image
    m[o + K] = sum / cnt;
  }
  auto g = [&](int o) { return std::abs(m[o + 1 + K] - m[o - 1 + K]); };
  double best = 0;
  for (int o = lo; o <= hi; ++o)
    for (const int sg : {-1, 1}) {
      const int q = sg * o;
      const double v = g(q);
      if (v >= g(q - 1 < -hi ? q : q - 1) && v >= g(q + 1 > hi ? q : q + 1) && v > best) best = v;
    }
  return best;
}

/// True when some segment of `pool` runs along `s`: both ends of `s` within `tol` pixels of its

}  // namespace detail

namespace line_door_stages {

/// The frameless-glazed measurements of door `d`: d.casing_step (offsets from the head of
/// casing_offset_min..casing_offset_max times the door height, at least casing_min_px, in whole
/// pixels up to 128) and d.glazing (the smaller cover of LV and RV by the first source's
/// verticals `verticals` between glazing_offset_min and glazing_offset_max times the door width
/// inside the door); true when the rule drops it.
template <class Scalar>
inline bool frameless_glazed(const line_door_params& p, image_view<const std::uint8_t> gray,
                             const std::vector<segment<Scalar>>& verticals, line_door<Scalar>& d) {
  const double deg = constants<double>::deg_to_rad();
  const double h = static_cast<double>(d.height());
  const double w = static_cast<double>(
      ((d.corners[1] - d.corners[0]).norm() + (d.corners[2] - d.corners[3]).norm()) / Scalar(2));
  const double lo = std::min(128.0, std::max(p.casing_min_px, p.casing_offset_min * h));
  const double hi = std::min(128.0, std::max(lo + 1, p.casing_offset_max * h));
  d.casing_step = detail::casing_step(d.corners[0], d.corners[1], static_cast<int>(std::lround(lo)),
                                      static_cast<int>(std::lround(hi)), gray);
  const double ang = p.glazing_max_angle_deg * deg;
  const double glo = p.glazing_offset_min * w, ghi = p.glazing_offset_max * w;
  // The normal (-dy, dx) of a side run top to bottom points to -x: the inside of the door is
  // side -1 of TL -> BL and side +1 of TR -> BR.
  d.glazing =
      std::min(detail::parallel_cover(d.corners[0], d.corners[3], glo, ghi, verticals, ang, -1),
               detail::parallel_cover(d.corners[1], d.corners[2], glo, ghi, verticals, ang, 1));
  return d.casing_step < p.frameless_max_step && d.glazing >= p.glazing_min_cover &&
         d.glazing <= p.glazing_max_cover;
}

/// Applies the aspect and frameless-glazed rules to `doors` (out.doors, or the candidates before
/// the overlap filter when shape_rules_first; a width x height frame; the frameless rule only
/// when `gray` is given), moving the doors they drop to out.rejected.
template <class Scalar>
inline void apply_shape_rules(const line_door_params& p, int width, int height,
                              image_view<const std::uint8_t> gray,
                              const std::vector<segment<Scalar>>& verticals,
                              std::vector<line_door<Scalar>>& doors,
                              line_door_result<Scalar>& out) {
  const double deg = constants<double>::deg_to_rad();
  const bool aspect_rule = p.min_aspect > 0 || p.max_aspect > 0;
  const bool frameless_rule = p.frameless_max_step > 0 && !gray.empty();
  if (!aspect_rule && !frameless_rule) return;
  std::size_t keep = 0;
  for (std::size_t k = 0; k < doors.size(); ++k) {
    auto& d = doors[k];
    rejection why = rejection::none;
    if (aspect_rule) {
      d.aspect = detail::corrected_aspect(d.corners, width, height, p.aspect_hfov_deg * deg);
      if (d.aspect < p.min_aspect || (p.max_aspect > 0 && d.aspect > p.max_aspect))
        why = rejection::aspect;
    }
    if (why == rejection::none && frameless_rule && frameless_glazed(p, gray, verticals, d))
      why = rejection::frameless;
    if (why != rejection::none)
      detail::reject_door(out, d, why);
    else
      doors[keep++] = d;
  }
  doors.resize(keep);
}

/// The rules on out.doors (after the overlap filter, the default order).
template <class Scalar>
inline void apply_shape_rules(const line_door_params& p, int width, int height,
                              image_view<const std::uint8_t> gray,
                              const std::vector<segment<Scalar>>& verticals,
                              line_door_result<Scalar>& out) {
  apply_shape_rules(p, width, height, gray, verticals, out.doors, out);
}

}  // namespace line_door_stages
}  // namespace doorgeom
