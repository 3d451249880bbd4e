// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD step 6, the number of false alarms of a rectangle (Grompone von Gioi et al., "LSD: a Line
/// Segment Detector", IPOL 2012, §4.6): with n pixels whose centres lie in the rectangle (1e-4 px
/// slack), k of them aligned with its direction up to p π, NFA = N_T · B(n, k, p), B the binomial
/// tail and N_T = 11 (N M)^{5/2} for an N x M (sub-sampled) image; returned as -log10 NFA. The
/// alignment test u · d >= cos(p π) is exact in Q14 x Q14 = Q28 integers. The binomial tail is
/// summed in log space from its first term until the remaining terms are below 1e-6 of the sum.
/// Internal (namespace doorgeom::detail).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "doorgeom/core/constants.hpp"
#include "doorgeom/detail/lsd/common.hpp"
#include "doorgeom/detail/lsd/rectangle.hpp"

namespace doorgeom {

namespace detail {

/// log10 of the binomial tail B(n, k, p) = sum_{i=k}^{n} C(n,i) p^i (1-p)^{n-i}, 0 < p < 1,
/// 0 <= k <= n (§4.6). `log_fact`, when given, holds ln(i!) for i = 0..n; `log_p`, when given,
/// holds ln p and ln(1 - p) (as std::log(p) and std::log1p(-p)).
inline double log10_binomial_tail(std::int64_t n, std::int64_t k, double p,
                                  const double* log_fact = nullptr,
                                  const double* log_p = nullptr) noexcept {
  if (k <= 0) return 0.0;
  if (k > n) return -std::numeric_limits<double>::infinity();
  const double dn = static_cast<double>(n), dk = static_cast<double>(k);
  const double log_choose =
      log_fact ? log_fact[n] - log_fact[k] - log_fact[n - k]
               : std::lgamma(dn + 1) - std::lgamma(dk + 1) - std::lgamma(dn - dk + 1);
  const double lp = log_p ? log_p[0] : std::log(p), lq = log_p ? log_p[1] : std::log1p(-p);
  const double log_first = log_choose + dk * lp + (dn - dk) * lq;
  const double q = p / (1.0 - p);
  double term = 1.0, sum = 1.0;
  for (std::int64_t i = k; i < n; ++i) {
    const double r = static_cast<double>(n - i) / static_cast<double>(i + 1) * q;
    term *= r;
    sum += term;
    // Ratios decrease with i, so once r < 1 the rest is below term * r / (1 - r).
    if (r < 1.0 && term * r / (1.0 - r) < 1e-6 * sum) break;
  }
  return (log_first + std::log(sum)) / std::log(10.0);
}

/// ceil(cos(p π) unit_q^2): the Q28 alignment threshold of precision p.
inline std::int32_t lsd_align_threshold(double p) {
  const double cp = std::cos(p * constants<double>::pi());
  return static_cast<std::int32_t>(std::ceil(cp * lsd_unit_q * lsd_unit_q));
}

/// Constants of the NFA of one image: log10 N_T, and the precisions in use, p0 2^-j (halved
/// exactly by §4.8), with their thresholds and logarithms tabulated once per detection.
struct lsd_nfa_tables {
  static constexpr int n_thresholds = 12;  ///< p0 .. p0 / 2^11 (§4.8 halves p at most 10 times)
  double log_nt = 0;                       ///< log10 N_T = log10 11 + 5/2 log10 (N M)
  double p[n_thresholds] = {};
  std::int32_t icp[n_thresholds] = {};
  double logs[n_thresholds][2] = {};  ///< ln p, ln(1 - p)
  std::vector<double> log_factorial;  ///< ln(i!), grown on demand within its reserved capacity

  /// The Q28 threshold of precision pk (tabulated or computed).
  std::int32_t threshold(double pk) const {
    for (int i = 0; i < n_thresholds; ++i)
      if (p[i] == pk) return icp[i];
    return lsd_align_threshold(pk);
  }
  /// ln p and ln(1 - p) of a tabulated precision, or nullptr.
  const double* precision_logs(double pk) const noexcept {
    for (int i = 0; i < n_thresholds; ++i)
      if (p[i] == pk) return logs[i];
    return nullptr;
  }
  /// ln(i!) for i = 0..n (the table extended within its reserved capacity), or nullptr beyond
  /// it (log-gamma is used then).
  const double* log_factorials(std::int64_t n) {
    auto& t = log_factorial;
    if (n >= static_cast<std::int64_t>(t.capacity())) return nullptr;
    if (t.empty()) t.push_back(0.0);
    while (static_cast<std::int64_t>(t.size()) <= n)
      t.push_back(t.back() + std::log(static_cast<double>(t.size())));
    return t.data();
  }
  /// -log10 NFA = -(log10 N_T + log10 B(n, k, p)); -log10 N_T when n = 0.
  double minus_log_nfa(std::int64_t n, std::int64_t k, double pk) {
    if (n == 0) return -log_nt;
    return -(log_nt + log10_binomial_tail(n, k, pk, log_factorials(n), precision_logs(pk)));
  }
};

/// §4.6 constants of a w x h (sub-sampled) image with initial precision p0.
inline void prepare_nfa(lsd_nfa_tables& t, int w, int h, double p0) {
  t.log_nt = 2.5 * (std::log10(static_cast<double>(w)) + std::log10(static_cast<double>(h))) +
             std::log10(11.0);
  double pk = p0;
  for (int i = 0; i < lsd_nfa_tables::n_thresholds; ++i, pk *= 0.5) {
    t.p[i] = pk;
    t.icp[i] = lsd_align_threshold(pk);
    t.logs[i][0] = std::log(pk);
    t.logs[i][1] = std::log1p(-pk);
  }
}

/// Number of x in [x0, x1] with u(x) . (idx, idy) >= icp (Q14 x Q14 integers; exact).
inline int lsd_count_aligned(const std::int16_t* u, int x0, int x1, std::int32_t idx,
                             std::int32_t idy, std::int32_t icp) noexcept {
  int kk = 0;
  int x = x0;
#if defined(__SSE2__)
  // u . d for four pixels with one multiply-add of the interleaved Q14 pairs.
  {
    const __m128i dd = _mm_set1_epi32(
        static_cast<int>((static_cast<std::uint32_t>(static_cast<std::uint16_t>(idy)) << 16) |
                         static_cast<std::uint16_t>(idx)));
    const __m128i thr = _mm_set1_epi32(icp - 1);
    __m128i cnt = _mm_setzero_si128();
    for (; x + 3 <= x1; x += 4) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(u + 2 * x));
      cnt = _mm_sub_epi32(cnt, _mm_cmpgt_epi32(_mm_madd_epi16(v, dd), thr));
    }
    alignas(16) std::int32_t lanes[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), cnt);
    kk += lanes[0] + lanes[1] + lanes[2] + lanes[3];
  }
#endif
  for (; x <= x1; ++x) kk += (u[2 * x] * idx + u[2 * x + 1] * idy >= icp) ? 1 : 0;
  return kk;
}

/// The rows [y0, y1] of the (sub-sampled) image that rectangle r's corners span, widened by eps.
inline void lsd_rect_rows(const lsd_rect& r, double l0, double l1, double eps, int h, int& y0,
                          int& y1) noexcept {
  double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
  for (double l : {l0, l1})
    for (double w : {r.wmin, r.wmax}) {
      const double y = r.cy + l * r.dy + w * r.dx;
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
    }
  y0 = std::max(0, lsd_ceil_index(ylo - eps));
  y1 = std::min(h - 1, lsd_floor_index(yhi + eps));
}

/// Pixels [x0, x1] of row y whose centres lie in rectangle r (1e-4 px slack); false when none.
inline bool lsd_rect_row_span(const lsd_rect& r, int y, int w, int& x0, int& x1) noexcept {
  constexpr double eps = 1e-4;
  const double ry = y - r.cy;
  double xlo = -std::numeric_limits<double>::infinity(), xhi = -xlo;
  // Along the direction: (x - cx) dx + ry dy in [lmin, lmax].
  if (std::abs(r.dx) > 1e-12) {
    double a = r.cx + (r.lmin - ry * r.dy) / r.dx, b = r.cx + (r.lmax - ry * r.dy) / r.dx;
    if (a > b) std::swap(a, b);
    xlo = std::max(xlo, a);
    xhi = std::min(xhi, b);
  } else {
    const double t = ry * r.dy;
    if (t < r.lmin - eps || t > r.lmax + eps) return false;
  }
  // Across: -(x - cx) dy + ry dx in [wmin, wmax].
  if (std::abs(r.dy) > 1e-12) {
    double a = r.cx - (r.wmin - ry * r.dx) / r.dy, b = r.cx - (r.wmax - ry * r.dx) / r.dy;
    if (a > b) std::swap(a, b);
    xlo = std::max(xlo, a);
    xhi = std::min(xhi, b);
  } else {
    const double t = ry * r.dx;
    if (t < r.wmin - eps || t > r.wmax + eps) return false;
  }
  x0 = std::max(0, lsd_ceil_index(xlo - eps));
  x1 = std::min(w - 1, lsd_floor_index(xhi + eps));
  return x1 >= x0;
}

/// LSD §4.6: -log10 NFA of rectangle r on grid g: n = the pixels with centres inside r, k = those
/// of them with an angle aligned with r's direction up to r.p π.
inline double rect_log_nfa(const lsd_grid& g, lsd_nfa_tables& t, const lsd_rect& r) {
  const int F = g.stride();
  int y0, y1;
  lsd_rect_rows(r, r.lmin, r.lmax, 1e-4, g.h, y0, y1);
  // Aligned: u . d >= cos(p pi), in Q14 x Q14 = Q28 integers.
  const std::int32_t idx = static_cast<std::int32_t>(std::lround(r.dx * lsd_unit_q));
  const std::int32_t idy = static_cast<std::int32_t>(std::lround(r.dy * lsd_unit_q));
  const std::int32_t icp = t.threshold(r.p);
  const bool need_status = !(icp > 0);  // no-angle pixels (u = 0) pass a threshold <= 0
  std::int64_t n = 0, k = 0;
  for (int y = y0; y <= y1; ++y) {
    int x0, x1;
    if (!lsd_rect_row_span(r, y, g.w, x0, x1)) continue;
    n += x1 - x0 + 1;
    const std::size_t base = static_cast<std::size_t>(y + 1) * F + 1;
    const std::int16_t* u = g.dir.data() + 2 * base;
    int kk = 0;
    if (!need_status) {
      kk = lsd_count_aligned(u, x0, x1, idx, idy, icp);
    } else {
      const std::uint8_t* st = g.status.data() + base;
      for (int x = x0; x <= x1; ++x)
        kk += (st[x] != lsd_notdef && u[2 * x] * idx + u[2 * x + 1] * idy >= icp) ? 1 : 0;
    }
    k += kk;
  }
  return t.minus_log_nfa(n, k, r.p);
}

}  // namespace detail

}  // namespace doorgeom
