// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD §4.6's NFA of several rectangles in one scan (Grompone von Gioi et al., "LSD: a Line
/// Segment Detector", IPOL 2012): the variants that §4.8's rectangle improvement tries share the
/// centre, direction and length of a base rectangle and have bands inside its band and their own
/// precisions, so one pass over the base's pixels counts every variant's n and k (a pixel counts
/// for variant j when its across-axis coordinate w lies in j's band). Branch-free row kernels,
/// SSE2 where it helps; the counts are exact, so the NFAs equal nfa.hpp's rect_log_nfa of each
/// variant. Internal (namespace doorgeom::detail).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "doorgeom/detail/lsd/common.hpp"
#include "doorgeom/detail/lsd/nfa.hpp"
#include "doorgeom/detail/lsd/rectangle.hpp"

namespace doorgeom {

namespace detail {

/// Calls f(std::integral_constant<int, m>) for m = 1..5 (the variants of one §4.8 stage), so
/// that the per-row counters stay in registers and the band tests are branch-free.
template <class Fn>
inline void lsd_batch_dispatch(int m, Fn&& f) {
  switch (m) {
    case 1:
      f(std::integral_constant<int, 1>{});
      break;
    case 2:
      f(std::integral_constant<int, 2>{});
      break;
    case 3:
      f(std::integral_constant<int, 3>{});
      break;
    case 4:
      f(std::integral_constant<int, 4>{});
      break;
    default:
      f(std::integral_constant<int, 5>{});
      break;
  }
}

/// One row of the finer-precision stage: one band [wlo, whi], M thresholds. Pixels outside the
/// band (or without angle) get a dot below every threshold.
template <int M>
inline void lsd_batch_row_thresholds(const std::int16_t* u, const std::uint8_t* st, int x0, int x1,
                                     double w0, double dy, std::int32_t idx, std::int32_t idy,
                                     const std::int32_t* icp, bool need_status, double wlo,
                                     double whi, std::int64_t* n, std::int64_t* k) noexcept {
  int nn = 0, kk[M] = {};
  std::int32_t t[M];
  for (int j = 0; j < M; ++j) t[j] = icp[j];
  for (int x = x0; x <= x1; ++x) {
    const double w = w0 - (x - x0) * dy;
    const bool in = (w >= wlo) & (w <= whi);
    const bool def = !need_status | (st[x] != lsd_notdef);
    nn += in ? 1 : 0;
    const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
    const std::int32_t d = (in & def) ? dot : std::numeric_limits<std::int32_t>::min();
    for (int j = 0; j < M; ++j) kk[j] += d >= t[j] ? 1 : 0;
  }
  n[0] += nn;
  for (int j = 0; j < M; ++j) k[j] += kk[j];
}

#if defined(__SSE2__)
/// lsd_batch_row_bands with SSE2: two bands per register (three registers; unused bands never
/// match), 64-bit lane counts.
template <int M>
inline void lsd_batch_row_bands_sse(const std::int16_t* u, const std::uint8_t* st, int x0, int x1,
                                    double w0, double dy, std::int32_t idx, std::int32_t idy,
                                    std::int32_t icp, bool need_status, const double* wlo,
                                    const double* whi, std::int64_t* n, std::int64_t* k) noexcept {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lo[6], hi[6];
  for (int j = 0; j < 6; ++j) {
    lo[j] = j < M ? wlo[j] : inf;
    hi[j] = j < M ? whi[j] : -inf;
  }
  const __m128d lo0 = _mm_loadu_pd(lo), lo1 = _mm_loadu_pd(lo + 2), lo2 = _mm_loadu_pd(lo + 4);
  const __m128d hi0 = _mm_loadu_pd(hi), hi1 = _mm_loadu_pd(hi + 2), hi2 = _mm_loadu_pd(hi + 4);
  __m128i n0 = _mm_setzero_si128(), n1 = n0, n2 = n0, k0 = n0, k1 = n0, k2 = n0;
  for (int x = x0; x <= x1; ++x) {
    const __m128d w = _mm_set1_pd(w0 - (x - x0) * dy);
    const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
    const bool ok = (!need_status | (st[x] != lsd_notdef)) & (dot >= icp);
    const __m128i okm = _mm_set1_epi32(-static_cast<int>(ok));
    const __m128i i0 = _mm_castpd_si128(_mm_and_pd(_mm_cmpge_pd(w, lo0), _mm_cmple_pd(w, hi0)));
    const __m128i i1 = _mm_castpd_si128(_mm_and_pd(_mm_cmpge_pd(w, lo1), _mm_cmple_pd(w, hi1)));
    const __m128i i2 = _mm_castpd_si128(_mm_and_pd(_mm_cmpge_pd(w, lo2), _mm_cmple_pd(w, hi2)));
    n0 = _mm_sub_epi64(n0, i0);
    n1 = _mm_sub_epi64(n1, i1);
    n2 = _mm_sub_epi64(n2, i2);
    k0 = _mm_sub_epi64(k0, _mm_and_si128(i0, okm));
    k1 = _mm_sub_epi64(k1, _mm_and_si128(i1, okm));
    k2 = _mm_sub_epi64(k2, _mm_and_si128(i2, okm));
  }
  std::int64_t nv[6], kv[6];
  _mm_storeu_si128(reinterpret_cast<__m128i*>(nv), n0);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(nv + 2), n1);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(nv + 4), n2);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(kv), k0);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(kv + 2), k1);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(kv + 4), k2);
  for (int j = 0; j < M; ++j) {
    n[j] += nv[j];
    k[j] += kv[j];
  }
}
#endif

/// One row of the width stages: one threshold, M bands.
template <int M>
inline void lsd_batch_row_bands(const std::int16_t* u, const std::uint8_t* st, int x0, int x1,
                                double w0, double dy, std::int32_t idx, std::int32_t idy,
                                std::int32_t icp, bool need_status, const double* wlo,
                                const double* whi, std::int64_t* n, std::int64_t* k) noexcept {
#if defined(__SSE2__)
  lsd_batch_row_bands_sse<M>(u, st, x0, x1, w0, dy, idx, idy, icp, need_status, wlo, whi, n, k);
#else
  int nn[M] = {}, kk[M] = {};
  double lo[M], hi[M];
  for (int j = 0; j < M; ++j) {
    lo[j] = wlo[j];
    hi[j] = whi[j];
  }
  for (int x = x0; x <= x1; ++x) {
    const double w = w0 - (x - x0) * dy;
    const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
    const int ok = static_cast<int>((!need_status | (st[x] != lsd_notdef)) & (dot >= icp));
    for (int j = 0; j < M; ++j) {
      const int in = static_cast<int>((w >= lo[j]) & (w <= hi[j]));
      nn[j] += in;
      kk[j] += in & ok;
    }
  }
  for (int j = 0; j < M; ++j) {
    n[j] += nn[j];
    k[j] += kk[j];
  }
#endif
}

/// Pixels [x0, x1] of row y of base's rows whose centres lie in base's length range and (with a
/// row_eps margin, a superset of every band) in its band; false when none.
inline bool lsd_batch_row_span(const lsd_rect& base, int y, int w, double eps, double row_eps,
                               int& x0, int& x1) noexcept {
  const double ry = y - base.cy;
  double xlo = -std::numeric_limits<double>::infinity(), xhi = -xlo;
  if (std::abs(base.dx) > 1e-12) {
    double a = base.cx + (base.lmin - ry * base.dy) / base.dx;
    double b = base.cx + (base.lmax - ry * base.dy) / base.dx;
    if (a > b) std::swap(a, b);
    xlo = std::max(xlo, a);
    xhi = std::min(xhi, b);
  } else {
    const double t = ry * base.dy;
    if (t < base.lmin - eps || t > base.lmax + eps) return false;
  }
  if (std::abs(base.dy) > 1e-12) {
    double a = base.cx - (base.wmin - ry * base.dx) / base.dy;
    double b = base.cx - (base.wmax - ry * base.dx) / base.dy;
    if (a > b) std::swap(a, b);
    xlo = std::max(xlo, a - row_eps);
    xhi = std::min(xhi, b + row_eps);
  }
  x0 = std::max(0, lsd_ceil_index(xlo - eps));
  x1 = std::min(w - 1, lsd_floor_index(xhi + eps));
  return x1 >= x0;
}

/// §4.6 -log10 NFA of each of m <= 5 variants `cand` of rectangle `base` (§4.8: same centre,
/// direction and length, bands inside base's band, own precisions) into out[0..m), counted in one
/// scan of base's pixels.
inline void rect_log_nfa_batch(const lsd_grid& g, lsd_nfa_tables& t, const lsd_rect& base, int m,
                               const lsd_rect* cand, double* out) {
  const int F = g.stride();
  constexpr double eps = 1e-4, row_eps = 1e-3;  // the row range is a superset of every band
  int y0, y1;
  lsd_rect_rows(base, base.lmin, base.lmax, row_eps, g.h, y0, y1);
  const std::int32_t idx = static_cast<std::int32_t>(std::lround(base.dx * lsd_unit_q));
  const std::int32_t idy = static_cast<std::int32_t>(std::lround(base.dy * lsd_unit_q));
  std::int32_t icp[8];
  double wlo[8], whi[8];
  std::int64_t n[8] = {0}, k[8] = {0};
  bool need_status = false, same_band = true, same_p = true;
  for (int j = 0; j < m; ++j) {
    icp[j] = t.threshold(cand[j].p);
    need_status |= !(icp[j] > 0);
    wlo[j] = cand[j].wmin - eps;
    whi[j] = cand[j].wmax + eps;
    same_band = same_band && wlo[j] == wlo[0] && whi[j] == whi[0];
    same_p = same_p && icp[j] == icp[0];
  }
  for (int y = y0; y <= y1; ++y) {
    int x0, x1;
    if (!lsd_batch_row_span(base, y, g.w, eps, row_eps, x0, x1)) continue;
    const double ry = y - base.cy;
    const std::size_t rb = static_cast<std::size_t>(y + 1) * F + 1;
    const std::int16_t* u = g.dir.data() + 2 * rb;
    const std::uint8_t* st = g.status.data() + rb;
    const double w0 = -(x0 - base.cx) * base.dy + ry * base.dx;
    if (same_band) {  // the finer-precision stage: one band, m thresholds
      lsd_batch_dispatch(m, [&](auto mc) {
        lsd_batch_row_thresholds<decltype(mc)::value>(u, st, x0, x1, w0, base.dy, idx, idy, icp,
                                                      need_status, wlo[0], whi[0], n, k);
      });
    } else if (same_p) {  // the width stages: one threshold, m bands
      lsd_batch_dispatch(m, [&](auto mc) {
        lsd_batch_row_bands<decltype(mc)::value>(u, st, x0, x1, w0, base.dy, idx, idy, icp[0],
                                                 need_status, wlo, whi, n, k);
      });
    } else {
      for (int x = x0; x <= x1; ++x) {
        const double w = w0 - (x - x0) * base.dy;
        const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
        const bool def = !need_status || st[x] != lsd_notdef;
        for (int j = 0; j < m; ++j) {
          const bool in = (w >= wlo[j]) & (w <= whi[j]);
          n[j] += in ? 1 : 0;
          k[j] += (in & def & (dot >= icp[j])) ? 1 : 0;
        }
      }
    }
  }
  if (same_band)
    for (int j = 1; j < m; ++j) n[j] = n[0];
  for (int j = 0; j < m; ++j) out[j] = t.minus_log_nfa(n[j], k[j], cand[j].p);
}

}  // namespace detail

}  // namespace doorgeom
