// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// hallway-doorway-depth-colour §4.3-4.6: translational registration of consecutive frames by
/// normalized cross-correlation (profile/ncc.hpp) over a window, the window picked from depth and
/// colour evidence, and the direction of travel fixed by the first pair.
///
/// Rules (the report describes them in words only):
/// - Motion model: a pure 2-D translation (§4.2.1). dx > 0 when frame k+1 shows the wall further
///   to the right (the camera travels left to right).
/// - Template (§4.4): for travel to the right, a strip of frame k near its right edge
///   (`strip_width_px` wide, at least `margin_px` from the edge, `max_dy_px` from top and
///   bottom), searched in frame k+1 for every dx >= `min_shift_px`; mirrored for travel to the
///   left. §4.4 asks for the window "at the ideal area": with `window_search_px` > 0 the strip is
///   the one of most horizontal texture (sum of |grey(x + 1) - grey(x)|) among those within
///   `window_search_px` of the edge, nearer ones preferred unless 5 % more textured (the report:
///   at the edge, 0). When the user
///   passes marker regions (§4.5), the template is instead the marker nearest to that edge, grown
///   by `marker_margin_px`. Nothing depends on SIFT.
/// - Direction (§4.5-4.6, §5.5): on the first pair both directions are tried. A direction's match
///   "agrees" when the mean depth of the template and of its match differ by at most
///   `depth_agreement` (relative; §5.5: 40 %) and their dominant colours (k-means, k = 2, the
///   larger cluster) by at most `colour_agreement` (RGB delta-E). The agreeing direction with the
///   higher NCC wins; when none or both agree, the higher NCC. Later pairs keep the direction.
/// - Search: with `pyramid_factor` f > 1 the whole range is searched on images reduced by f (box
///   average), then refined at full resolution within f + 1 px of the coarse peak; f = 1 searches
///   exhaustively at full resolution (the report).
/// - Parallax (doorgeom's extension): a window on a recessed door leaf moves less than the wall
///   (shift = f T / z). Strips of one depth (standard deviation <= `depth_spread_m`) are preferred
///   as templates, and with `depth_scaled` the offset is rescaled to the sweep's reference depth
///   (the median of all registered depth: the wall), dx_wall = dx z_template / z_ref, when the
///   template is of one depth (spread <= `depth_spread_m`); a template across a depth edge keeps
///   its pixel offset (its edges, at the opening, lie on the wall plane).
/// - Ambiguity (doorgeom's extension): on a wall without texture (a uniform door leaf or poster
///   filling the strip) NCC has a broad ridge rather than a peak. A pair whose peak is wider than
///   `max_peak_width_px` (positions along x within `ambiguity_drop` of the best score, counted on
///   the level searched first) is ambiguous; its offset becomes the median of the sweep's
///   unambiguous offsets (a steady robot). The report takes every peak as found.
/// - Exposure (doorgeom's extension): the gain of frame k+1 relative to frame k is the ratio of
///   the template's mean grey to its match's; gains multiply along the sweep.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "doorgeom/cluster/kmeans.hpp"
#include "doorgeom/detect/hallway_doorway/params.hpp"
#include "doorgeom/detect/hallway_doorway/types.hpp"
#include "doorgeom/profile/colour.hpp"
#include "doorgeom/profile/ncc.hpp"

namespace doorgeom::hallway {

/// The registration of one pair.
struct pair_registration {
  bool found = false;
  double dx = 0, dy = 0;  ///< offset, px
  double score = std::numeric_limits<double>::quiet_NaN();
  pixel_box templ;  ///< template window in frame k
  pixel_box match;  ///< its match in frame k+1 (integer peak)
  double gain = 1;  ///< mean grey of the template / of the match
  double depth_m = std::numeric_limits<double>::quiet_NaN();  ///< template depth (NaN: mixed)
  double peak_width_px = 0;  ///< positions along x within ambiguity_drop of the peak, px
};

/// Box-average reduction of `src` by `f` into `dst`.
inline void reduce_image(const image<float>& src, int f, image<float>& dst) {
  const int w = src.width() / f, h = src.height() / f;
  dst.resize(w, h);
  const float inv = 1.0f / static_cast<float>(f * f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0;
      for (int j = 0; j < f; ++j) {
        const float* r = src.data() + static_cast<std::size_t>(y * f + j) * src.width() + x * f;
        for (int i = 0; i < f; ++i) s += r[i];
      }
      dst(x, y) = s * inv;
    }
}

namespace detail {

inline void copy_box(const image<float>& src, const pixel_box& b, image<float>& dst) {
  dst.resize(b.x1 - b.x0, b.y1 - b.y0);
  for (int y = b.y0; y < b.y1; ++y)
    std::copy(src.data() + static_cast<std::size_t>(y) * src.width() + b.x0,
              src.data() + static_cast<std::size_t>(y) * src.width() + b.x1,
              dst.data() + static_cast<std::size_t>(y - b.y0) * dst.width());
}

/// Contiguous positions along the peak's row whose score is within `drop` of the peak.
inline int peak_width(const ncc_result& m, double drop) {
  const int y = m.y - m.origin_y, x = m.x - m.origin_x;
  const float lim = static_cast<float>(m.score - drop);
  int n = 1;
  for (int i = x - 1; i >= 0 && m.scores(i, y) >= lim; --i) ++n;
  for (int i = x + 1; i < m.scores.width() && m.scores(i, y) >= lim; ++i) ++n;
  return n;
}

/// Standard deviation of the valid depth inside `b` grown by 8 px left and right (every 4th
/// pixel; the depth's edges may lie a few pixels off the colour's); 0 when none is valid.
inline double box_depth_spread(const image<float>& d, pixel_box b) {
  b.x0 = std::max(0, b.x0 - 8);
  b.x1 = std::min(d.width(), b.x1 + 8);
  double s = 0, s2 = 0;
  std::size_t n = 0;
  for (int y = b.y0; y < b.y1; y += 4)
    for (int x = b.x0; x < b.x1; x += 4) {
      const float v = d(x, y);
      if (std::isfinite(v) && v > 0) {
        s += v;
        s2 += static_cast<double>(v) * v;
        ++n;
      }
    }
  if (n < 2) return 0;
  const double m = s / static_cast<double>(n);
  return std::sqrt(std::max(0.0, s2 / static_cast<double>(n) - m * m));
}

inline double box_mean(const image<float>& im, const pixel_box& b) {
  double s = 0;
  std::size_t n = 0;
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) {
      const float v = im(x, y);
      if (std::isfinite(v) && v > 0) {
        s += v;
        ++n;
      }
    }
  return n > 0 ? s / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

/// Dominant colour (larger k-means cluster, k = 2) of an RGB frame inside `b`.
inline std::array<double, 3> dominant_colour(const std::vector<std::uint8_t>& rgb, int w,
                                             const pixel_box& b, int step,
                                             hallway_doorway_workspace& ws) {
  ws.scratch.clear();
  for (int y = b.y0; y < b.y1; y += step)
    for (int x = b.x0; x < b.x1; x += step) {
      const std::uint8_t* p = rgb.data() + (static_cast<std::size_t>(y) * w + x) * 3;
      ws.scratch.push_back(p[0]);
      ws.scratch.push_back(p[1]);
      ws.scratch.push_back(p[2]);
    }
  kmeans({ws.scratch.data(), ws.scratch.size() / 3, 3}, kmeans_params{}, ws.km, ws.km_out);
  const int c = ws.km_out.largest();
  if (c < 0) return {0, 0, 0};
  const float* m = ws.km_out.centres.data() + static_cast<std::size_t>(c) * 3;
  return {m[0], m[1], m[2]};
}

}  // namespace detail

/// Horizontal texture of columns [x0, x1) of `g`: the sum of |g(x + 1, y) - g(x, y)|.
inline double horizontal_texture(const image<float>& g, int x0, int x1, int y0, int y1) {
  double s = 0;
  for (int y = y0; y < y1; ++y) {
    const float* r = g.data() + static_cast<std::size_t>(y) * g.width();
    for (int x = x0; x + 1 < x1; ++x) s += std::fabs(r[x + 1] - r[x]);
  }
  return s;
}

/// The template window of frame k for travel `dir` (+1 right, -1 left); file comment. `g` is
/// frame k's grey image at `scale` (1, or the coarse level reduced by pyramid_factor).
inline pixel_box template_window(const image<float>& g, int scale, const image<float>& depth, int w,
                                 int h, int dir, const std::vector<pixel_box>& markers,
                                 const hallway_registration_params& p) {
  const int tw = std::min(p.strip_width_px, std::max(1, w - 2 * p.margin_px - p.min_shift_px));
  const int edge = dir > 0 ? w - p.margin_px - tw : p.margin_px;
  pixel_box b{edge, p.max_dy_px, edge + tw, h - p.max_dy_px};
  if (p.window_search_px > 0) {  // the most textured strip within window_search_px of the edge
    double best = -1;
    bool best_flat = false;
    const int step = std::max(1, scale);
    for (int off = 0; off <= p.window_search_px; off += 4 * step) {
      const int x0 = dir > 0 ? edge - off : edge + off;
      if (x0 < 0 || x0 + tw > w) break;
      const double t =
          horizontal_texture(g, x0 / scale, (x0 + tw) / scale, b.y0 / scale, b.y1 / scale);
      const bool flat =
          detail::box_depth_spread(depth, {x0, b.y0, x0 + tw, b.y1}) <= p.depth_spread_m;
      // one depth first (parallax), then the strip nearest the edge unless clearly more textured
      if ((flat && !best_flat) || (flat == best_flat && t > best * 1.05)) {
        best_flat = flat;
        best = t;
        b.x0 = x0;
        b.x1 = x0 + tw;
      }
    }
  }
  b.x0 = std::clamp(b.x0, 0, std::max(0, w - tw));
  b.x1 = b.x0 + tw;
  if (markers.empty()) return b;
  const pixel_box* best = nullptr;
  for (const pixel_box& m : markers) {
    if (m.x1 <= m.x0 || m.y1 <= m.y0) continue;
    if (!best || (dir > 0 ? m.x1 > best->x1 : m.x0 < best->x0)) best = &m;
  }
  if (!best) return b;
  pixel_box g2{best->x0 - p.marker_margin_px, best->y0 - p.marker_margin_px,
               best->x1 + p.marker_margin_px, best->y1 + p.marker_margin_px};
  g2.x0 = std::max(g2.x0, 0);
  g2.x1 = std::min(g2.x1, w);
  g2.y0 = std::max(g2.y0, p.max_dy_px);
  g2.y1 = std::min(g2.y1, h - p.max_dy_px);
  if (g2.x1 - g2.x0 < 8 || g2.y1 - g2.y0 < 8) return b;
  return g2;
}

/// NCC registration of frame a onto frame b for travel `dir` (file comment).
inline pair_registration register_direction(std::size_t a, std::size_t b, int dir,
                                            const std::vector<pixel_box>& markers,
                                            const hallway_registration_params& p,
                                            hallway_doorway_workspace& ws) {
  pair_registration r;
  const image<float>& ga = ws.grey[a];
  const image<float>& gb = ws.grey[b];
  const int w = ga.width(), h = ga.height();
  if (h <= 2 * p.max_dy_px + 4 || w <= 2 * p.margin_px + p.min_shift_px + 8) return r;
  const bool coarse = p.pyramid_factor > 1;
  const pixel_box t = template_window(coarse ? ws.coarse[a] : ga, coarse ? p.pyramid_factor : 1,
                                      ws.depth[a], w, h, dir, markers, p);
  r.templ = t;
  const int tw = t.x1 - t.x0, th = t.y1 - t.y0;
  // positions of the template's top-left in frame b
  int xlo = dir > 0 ? 0 : t.x0 + p.min_shift_px, xhi = dir > 0 ? t.x0 - p.min_shift_px : w - tw;
  const int ylo = std::max(0, t.y0 - p.max_dy_px), yhi = std::min(h - th, t.y0 + p.max_dy_px);
  xlo = std::max(xlo, 0);
  xhi = std::min(xhi, w - tw);
  if (xhi < xlo || yhi < ylo) return r;
  ncc_params np;
  np.subpixel = p.subpixel;
  int fx_lo = xlo, fx_hi = xhi, fy_lo = ylo, fy_hi = yhi;
  const int f = p.pyramid_factor;
  if (f > 1 && tw / f >= 4 && th / f >= 4) {
    const pixel_box tc{t.x0 / f, t.y0 / f, t.x0 / f + tw / f, t.y0 / f + th / f};
    detail::copy_box(ws.coarse[a], tc, ws.templ);
    ncc_params cp;
    cp.subpixel = false;
    cp.min_x = (xlo + f - 1) / f;
    cp.max_x = std::max(cp.min_x, xhi / f);
    cp.min_y = (ylo + f - 1) / f;
    cp.max_y = std::max(cp.min_y, yhi / f);
    ncc_match(ws.coarse[b].view(), ws.templ.view(), cp, ws.ncc, ws.match2);
    if (!ws.match2.found) return r;
    r.peak_width_px = f * detail::peak_width(ws.match2, p.ambiguity_drop);
    const int gx = ws.match2.x * f + (t.x0 - tc.x0 * f), gy = ws.match2.y * f + (t.y0 - tc.y0 * f);
    fx_lo = std::max(xlo, gx - f - 1);
    fx_hi = std::min(xhi, gx + f + 1);
    fy_lo = std::max(ylo, gy - f - 1);
    fy_hi = std::min(yhi, gy + f + 1);
    if (fx_hi < fx_lo || fy_hi < fy_lo) return r;
  }
  detail::copy_box(ga, t, ws.templ);
  np.min_x = fx_lo;
  np.max_x = fx_hi;
  np.min_y = fy_lo;
  np.max_y = fy_hi;
  ncc_match(gb.view(), ws.templ.view(), np, ws.ncc, ws.match);
  if (!ws.match.found) return r;
  if (!(f > 1 && tw / f >= 4 && th / f >= 4))
    r.peak_width_px = detail::peak_width(ws.match, p.ambiguity_drop);
  r.found = true;
  r.dx = t.x0 - ws.match.sub_x;
  r.dy = t.y0 - ws.match.sub_y;
  r.score = ws.match.score;
  r.match = {ws.match.x, ws.match.y, ws.match.x + tw, ws.match.y + th};
  const double ma = detail::box_mean(ga, t), mb = detail::box_mean(gb, r.match);
  if (detail::box_depth_spread(ws.depth[a], t) <= p.depth_spread_m)
    r.depth_m = detail::box_mean(ws.depth[a], t);
  r.gain = (std::isfinite(ma) && std::isfinite(mb) && mb > 1e-6) ? ma / mb : 1.0;
  return r;
}

/// Whether a match agrees in depth and dominant colour (§4.6, §4.6.1, §5.5).
inline bool match_agrees(std::size_t a, std::size_t b, const pair_registration& r,
                         const hallway_registration_params& p, hallway_doorway_workspace& ws) {
  const double da = detail::box_mean(ws.depth[a], r.templ),
               db = detail::box_mean(ws.depth[b], r.match);
  const bool depth_ok = !(std::isfinite(da) && std::isfinite(db)) ||
                        std::fabs(da - db) <= p.depth_agreement * std::max(da, db);
  const int w = ws.grey[a].width();
  const auto ca = detail::dominant_colour(ws.colour[a], w, r.templ, p.colour_sample_step_px, ws);
  const auto cb = detail::dominant_colour(ws.colour[b], w, r.match, p.colour_sample_step_px, ws);
  return depth_ok && delta_e_rgb(ca, cb) <= p.colour_agreement;
}

/// Registration of frames a -> a + 1; `dir` 0 decides the direction (first pair) and sets it.
inline pair_registration register_pair(std::size_t a, int& dir,
                                       const std::vector<pixel_box>& markers,
                                       const hallway_registration_params& p,
                                       hallway_doorway_workspace& ws) {
  if (dir != 0) return register_direction(a, a + 1, dir, markers, p, ws);
  const pair_registration right = register_direction(a, a + 1, +1, markers, p, ws);
  const pair_registration left = register_direction(a, a + 1, -1, markers, p, ws);
  if (!right.found && !left.found) return right;
  if (!left.found || !right.found) {
    dir = right.found ? +1 : -1;
    return right.found ? right : left;
  }
  const bool ar = match_agrees(a, a + 1, right, p, ws), al = match_agrees(a, a + 1, left, p, ws);
  if (ar != al)
    dir = ar ? +1 : -1;
  else
    dir = right.score >= left.score ? +1 : -1;
  return dir > 0 ? right : left;
}

}  // namespace doorgeom::hallway
