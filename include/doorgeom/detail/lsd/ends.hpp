// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Segment ends of a validated rectangle (doorgeom's extension of Grompone von Gioi et al., "LSD:
/// a Line Segment Detector", IPOL 2012, whose §4.5 rectangle ends at the extreme pixels'
/// centres): the gradient component normal to the rectangle, summed across its band per pixel
/// step along its axis, is the edge's profile; the segment ends where the profile falls to half
/// its median over the rectangle (linear interpolation between steps), at the extreme pixel's
/// outer edge when that step is still above half, and never past the middle. Only the output
/// endpoints move; NFA, width and validation are the rectangle's. Internal (namespace
/// doorgeom::detail).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "doorgeom/detail/lsd/common.hpp"
#include "doorgeom/detail/lsd/nfa.hpp"
#include "doorgeom/detail/lsd/rectangle.hpp"

namespace doorgeom {

namespace detail {

/// Buffers of the ends: the profile and a copy for its median.
struct lsd_profile {
  std::vector<double> bins, sorted;
};

/// Sizes the buffers for a w x h sub-sampled image: a rectangle is at most its diagonal long, one
/// bin per pixel of it.
inline void prepare_profile(lsd_profile& pr, int w, int h) {
  pr.bins.resize(static_cast<std::size_t>(w) + static_cast<std::size_t>(h) + 4);
  pr.sorted.resize(pr.bins.size());
}

/// The along-axis profile S[0..J) of rectangle r: bin j holds the pixels of r's band whose axis
/// coordinate l has round(l - lmin) = j, and sums |g| (u · d) over them (u · d <= 0 counts 0; u
/// the Q14 level-line vector, d r's Q14 direction, so the level line's component along the axis
/// is the gradient's component normal to it).
inline void lsd_edge_profile(const lsd_grid& g, const lsd_rect& r, int J, double* S) {
  const int F = g.stride();
  std::fill(S, S + J, 0.0);
  constexpr double eps = 1e-4;
  const double l0 = r.lmin - 0.5, l1 = r.lmin + J - 0.5;  // the bins' extent along the axis
  int y0, y1;
  lsd_rect_rows(r, l0, l1, eps, g.h, y0, y1);
  const std::int32_t idx = static_cast<std::int32_t>(std::lround(r.dx * lsd_unit_q));
  const std::int32_t idy = static_cast<std::int32_t>(std::lround(r.dy * lsd_unit_q));
  const bool has_dx = std::abs(r.dx) > 1e-12, has_dy = std::abs(r.dy) > 1e-12;
  const double inv_dx = has_dx ? 1.0 / r.dx : 0.0, inv_dy = has_dy ? 1.0 / r.dy : 0.0;
  for (int y = y0; y <= y1; ++y) {
    const double ry = y - r.cy;
    double xlo = -std::numeric_limits<double>::infinity(), xhi = -xlo;
    if (has_dx) {
      double a = r.cx + (l0 - ry * r.dy) * inv_dx, b = r.cx + (l1 - ry * r.dy) * inv_dx;
      if (a > b) std::swap(a, b);
      xlo = std::max(xlo, a);
      xhi = std::min(xhi, b);
    }
    if (has_dy) {
      double a = r.cx - (r.wmin - ry * r.dx) * inv_dy, b = r.cx - (r.wmax - ry * r.dx) * inv_dy;
      if (a > b) std::swap(a, b);
      xlo = std::max(xlo, a);
      xhi = std::min(xhi, b);
    } else {
      const double t = ry * r.dx;
      if (t < r.wmin - eps || t > r.wmax + eps) continue;
    }
    const int x0 = std::max(0, lsd_ceil_index(xlo - eps));
    const int x1 = std::min(g.w - 1, lsd_floor_index(xhi + eps));
    if (x1 < x0) continue;
    const std::size_t base = static_cast<std::size_t>(y + 1) * F + 1;
    const std::int16_t* u = g.dir.data() + 2 * base;
    const float* mg = g.mag.data() + base;
    // l - l0 at x; the x range keeps it in [-eps, J + eps], so truncation and a clamp give the
    // bin (no-angle pixels have u = 0 and add nothing). Runs of pixels in the same bin are summed
    // in a register first.
    const double lrow = (x0 - r.cx) * r.dx + ry * r.dy - l0;
    int jrun = std::min(J - 1, std::max(0, static_cast<int>(lrow)));
    float run = 0;
    for (int x = x0; x <= x1; ++x) {
      const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
      const int j = std::min(J - 1, std::max(0, static_cast<int>(lrow + (x - x0) * r.dx)));
      if (j != jrun) {
        S[jrun] += run;
        run = 0;
        jrun = j;
      }
      run += mg[x] * static_cast<float>(std::max(dot, std::int32_t(0)));
    }
    S[jrun] += run;
  }
}

/// The crossings of h = S's half median: lo = the first crossing from below walking in from bin
/// 0 (r.lmin - 0.5 when bin 0 is at least h), hi the same from bin J - 1 (r.lmax + 0.5), linearly
/// interpolated between bin centres lmin + j, clamped to the middle (lmin + lmax) / 2. Unchanged
/// when h is not positive.
inline void lsd_half_maximum_crossings(const lsd_rect& r, const double* S, double* sorted, int J,
                                       double& lo, double& hi) {
  std::copy(S, S + J, sorted);
  std::nth_element(sorted, sorted + J / 2, sorted + J);
  const double h = 0.5 * sorted[J / 2];
  if (!(h > 0)) return;
  const double mid = 0.5 * (r.lmin + r.lmax);
  if (S[0] >= h) {
    lo = r.lmin - 0.5;
  } else {
    int j = 1;
    while (j < J && S[j] < h) ++j;
    lo = j < J ? r.lmin + (j - 1) + (h - S[j - 1]) / (S[j] - S[j - 1]) : r.lmin;
    lo = std::min(lo, mid);
  }
  if (S[J - 1] >= h) {
    hi = r.lmax + 0.5;
  } else {
    int j = J - 2;
    while (j >= 0 && S[j] < h) --j;
    hi = j >= 0 ? r.lmin + (j + 1) - (h - S[j + 1]) / (S[j] - S[j + 1]) : r.lmax;
    hi = std::max(hi, mid);
  }
}

/// The half-maximum ends [lo, hi] (axis coordinates from r's centre) of rectangle r: lo and hi
/// are left as given (the extreme pixels' centres, r.lmin and r.lmax) when the rectangle is
/// shorter than 3 profile bins or its profile has no positive median.
inline void half_maximum_ends(const lsd_grid& g, const lsd_rect& r, lsd_profile& pr, double& lo,
                              double& hi) {
  const int J = static_cast<int>(std::floor(r.length() + 0.5)) + 1;
  if (J < 3 || static_cast<std::size_t>(J) > pr.bins.size()) return;
  lsd_edge_profile(g, r, J, pr.bins.data());
  lsd_half_maximum_crossings(r, pr.bins.data(), pr.sorted.data(), J, lo, hi);
}

}  // namespace detail

}  // namespace doorgeom
