// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD step 5, rectangle approximation of a region (Grompone von Gioi et al., "LSD: a Line
/// Segment Detector", IPOL 2012, §4.5): centre = the |g|-weighted centroid of the region's
/// pixels, direction = the principal axis of the weighted second moments, oriented along the
/// region's level-line sum; length and width are the pixels' extent along and across it (the
/// band [w_min, w_max] is the exact extent, at least 1 px). doorgeom option: weights |g|^2 (the
/// structure tensor's) instead of |g|. Also the density of §4.7. SSE2 paths compute the same sums
/// in the same order as the scalar loops. Internal (namespace doorgeom::detail).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "doorgeom/detail/lsd/common.hpp"

namespace doorgeom {

namespace detail {

/// A rectangle of §4.5, in sub-sampled pixel coordinates.
struct lsd_rect {
  double cx = 0, cy = 0;      ///< centroid
  double dx = 1, dy = 0;      ///< unit direction
  double lmin = 0, lmax = 0;  ///< extent along (dx, dy) from the centroid
  double wmin = 0, wmax = 0;  ///< band along the normal (-dy, dx)
  double offset = 0;          ///< output line offset along the normal (§4.8 side moves)
  double p = 0;               ///< precision p; angle tolerance p * pi
  double length() const noexcept { return lmax - lmin; }
  double width() const noexcept { return wmax - wmin; }
};

/// §4.5 centre and axis: r.cx, r.cy = sum m_i x_i / sum m_i (m_i = |g_i| or |g_i|^2), r.dx, r.dy
/// = the direction θ = atan2(2 sxy, sxx - syy) / 2 of the weighted second moments, flipped to
/// point along the region's level-line sum.
inline void rect_centre_and_axis(const lsd_grid& g, const lsd_region& reg, bool squared,
                                 lsd_rect& r) {
  const float* mg = g.mag.data();
  auto mass = [&](std::int32_t i) {
    return squared ? static_cast<double>(mg[i]) * mg[i] : static_cast<double>(mg[i]);
  };
  double sw = 0, Ux = 0, Uy = 0, sxx, syy, sxy;
#if defined(__SSE2__)
  // The scalar loops in (x, y) lane pairs: every lane is its own sum in the same order, with the
  // same operations (so the same values).
  auto xy = [](const lsd_region_point& pt) {
    return _mm_cvtepi32_pd(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&pt.x)));
  };
  __m128d s1 = _mm_setzero_pd();
  for (const auto& pt : reg) {
    const double m = mass(pt.index);
    sw += m;
    s1 = _mm_add_pd(s1, _mm_mul_pd(_mm_set1_pd(m), xy(pt)));
    Ux += g.dir[2 * static_cast<std::size_t>(pt.index)];
    Uy += g.dir[2 * static_cast<std::size_t>(pt.index) + 1];
  }
  double sxy_[2];
  _mm_storeu_pd(sxy_, s1);
  r.cx = sxy_[0] / sw;
  r.cy = sxy_[1] / sw;
  const __m128d c = _mm_set_pd(r.cy, r.cx);
  __m128d s2 = _mm_setzero_pd(), s3 = _mm_setzero_pd();
  for (const auto& pt : reg) {
    const __m128d e = _mm_sub_pd(xy(pt), c);                       // (ex, ey)
    const __m128d t = _mm_mul_pd(_mm_set1_pd(mass(pt.index)), e);  // (m ex, m ey)
    s2 = _mm_add_pd(s2, _mm_mul_pd(t, e));                         // (sxx, syy)
    s3 = _mm_add_pd(s3, _mm_mul_pd(t, _mm_shuffle_pd(e, e, 1)));   // lane 0: sxy
  }
  double m2[2], m3[2];
  _mm_storeu_pd(m2, s2);
  _mm_storeu_pd(m3, s3);
  sxx = m2[0];
  syy = m2[1];
  sxy = m3[0];
#else
  double sx = 0, sy = 0;
  for (const auto& pt : reg) {
    const double m = mass(pt.index);
    sw += m;
    sx += m * pt.x;
    sy += m * pt.y;
    Ux += g.dir[2 * static_cast<std::size_t>(pt.index)];
    Uy += g.dir[2 * static_cast<std::size_t>(pt.index) + 1];
  }
  r.cx = sx / sw;
  r.cy = sy / sw;
  sxx = syy = sxy = 0;
  for (const auto& pt : reg) {
    const double m = mass(pt.index);
    const double ex = pt.x - r.cx, ey = pt.y - r.cy;
    sxx += m * ex * ex;
    syy += m * ey * ey;
    sxy += m * ex * ey;
  }
#endif
  const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  r.dx = std::cos(theta);
  r.dy = std::sin(theta);
  if (r.dx * Ux + r.dy * Uy < 0) {
    r.dx = -r.dx;
    r.dy = -r.dy;
  }
}

/// §4.5 extent: r.lmin, r.lmax = the range of l = (x - c) · d and r.wmin, r.wmax the range of
/// w = (x - c) · (-dy, dx) over the region (both include 0, the centroid); a band narrower than
/// 1 px is widened to 1 px around its middle.
inline void rect_extent(const lsd_region& reg, lsd_rect& r) {
  r.lmin = r.lmax = r.wmin = r.wmax = 0;
#if defined(__SSE2__)
  // min / max with std::min / std::max's operand order.
  const __m128d c = _mm_set_pd(r.cy, r.cx);
  const __m128d dxy = _mm_set_pd(r.dy, r.dx), dyx = _mm_set_pd(r.dx, r.dy);
  __m128d lo = _mm_setzero_pd(), hi = _mm_setzero_pd();  // (l, w) extremes
  for (const auto& pt : reg) {
    const __m128d e =
        _mm_sub_pd(_mm_cvtepi32_pd(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&pt.x))), c);
    const __m128d a = _mm_mul_pd(e, dxy);  // (ex dx, ey dy)
    const __m128d b = _mm_mul_pd(e, dyx);  // (ex dy, ey dx)
    const __m128d pa = _mm_unpacklo_pd(a, b), pb = _mm_unpackhi_pd(a, b);
    // l = ex dx + ey dy, w = -ex dy + ey dx (= ey dx - ex dy exactly).
    const __m128d lw = _mm_move_sd(_mm_sub_pd(pb, pa), _mm_add_pd(pa, pb));
    lo = _mm_min_pd(lw, lo);  // lw < lo ? lw : lo, as std::min(lo, lw)
    hi = _mm_max_pd(lw, hi);  // lw > hi ? lw : hi, as std::max(hi, lw)
  }
  double l2[2], h2[2];
  _mm_storeu_pd(l2, lo);
  _mm_storeu_pd(h2, hi);
  r.lmin = l2[0];
  r.wmin = l2[1];
  r.lmax = h2[0];
  r.wmax = h2[1];
#else
  for (const auto& pt : reg) {
    const double ex = pt.x - r.cx, ey = pt.y - r.cy;
    const double l = ex * r.dx + ey * r.dy, w = -ex * r.dy + ey * r.dx;
    r.lmin = std::min(r.lmin, l);
    r.lmax = std::max(r.lmax, l);
    r.wmin = std::min(r.wmin, w);
    r.wmax = std::max(r.wmax, w);
  }
#endif
  if (r.width() < 1.0) {
    const double mid = 0.5 * (r.wmin + r.wmax);
    r.wmin = mid - 0.5;
    r.wmax = mid + 0.5;
  }
}

/// LSD §4.5: the rectangle of region `reg` (at least one pixel) with precision p, weights |g|^2
/// when `squared` (doorgeom) and |g| otherwise (paper).
inline lsd_rect region_to_rect(const lsd_grid& g, const lsd_region& reg, double p, bool squared) {
  lsd_rect r;
  rect_centre_and_axis(g, reg, squared, r);
  rect_extent(reg, r);
  r.p = p;
  return r;
}

/// §4.7 density of a region of n pixels in rectangle r: n / (length · width) (infinite for an
/// empty rectangle).
inline double rect_density(const lsd_rect& r, std::size_t n) noexcept {
  const double a = r.length() * r.width();
  return a > 0 ? static_cast<double>(n) / a : std::numeric_limits<double>::infinity();
}

}  // namespace detail

}  // namespace doorgeom
