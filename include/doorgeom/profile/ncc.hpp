// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Normalized cross-correlation template matching over a search range: the error metric of
/// hallway-doorway-depth-colour §3.1.3 and §4.3.1 (translational alignment by the offset of
/// highest NCC) restricted to a window (§4.4).
///
/// For every template position u = (x, y) in the search range (x, y = the template's top-left
/// pixel in the image):
///
///   E_NCC(u) = sum_i [T(x_i) - mean T] [I(x_i + u) - mean I_u]
///              / sqrt(sum_i [T(x_i) - mean T]^2 * sum_i [I(x_i + u) - mean I_u]^2),
///
/// the means taken over the N template pixels and the window of I under them (§3.1.3). This is
/// OpenCV's `matchTemplate(..., TM_CCOEFF_NORMED)` (tested equal). Both the gain and the offset
/// of the image cancel, which is the paper's exposure normalization (zero-mean, unit-variance
/// patches).
///
/// Choices:
/// - NCC is undefined when either patch has zero variance (§3.1.3 notes it); such a position
///   gets NaN and is never the peak. A patch counts as flat when its variance is below
///   `min_variance` (grey levels squared). A flat template gives `found == false`.
/// - The peak is the largest finite score, the first in raster order (y, then x) on ties.
/// - `subpixel` adds a parabola through the peak and its two neighbours, separately in x and in y
///   (offset (s[-1] - s[+1]) / (2 (s[-1] - 2 s[0] + s[+1])), clamped to +-0.5; none at the
///   range's edge or where a neighbour is NaN). The paper works in whole pixels (§4.3.1).
/// - Sums of the image window come from double-precision integral images; the correlation is
///   accumulated in float, a row of positions at a time when a row has 32 or more positions, one
///   dot product per position (eight partial sums) otherwise; both vectorize.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom {

/// Search range and options of `ncc_match`.
struct ncc_params {
  int min_x = 0;         ///< smallest template x position (top-left column) searched, px
  int max_x = -1;        ///< largest x position searched, px; < 0: image width - template width
  int min_y = 0;         ///< smallest y position searched, px
  int max_y = -1;        ///< largest y position searched, px; < 0: image height - template height
  bool subpixel = true;  ///< parabola fit around the peak (paper: integer offsets, §4.3.1)
  double min_variance = 1e-6;  ///< a patch of lower variance is flat: NCC undefined (§3.1.3)
  std::size_t max_positions = std::size_t(1) << 24;  ///< bound on the positions searched
  void validate() const {
    DOORGEOM_CHECK(min_x >= 0, "ncc_params.min_x must be >= 0");
    DOORGEOM_CHECK(min_y >= 0, "ncc_params.min_y must be >= 0");
    DOORGEOM_CHECK(max_x < 0 || max_x >= min_x, "ncc_params.max_x must be >= min_x or < 0");
    DOORGEOM_CHECK(max_y < 0 || max_y >= min_y, "ncc_params.max_y must be >= min_y or < 0");
    DOORGEOM_CHECK(std::isfinite(min_variance) && min_variance >= 0,
                   "ncc_params.min_variance must be finite and >= 0");
    DOORGEOM_CHECK(max_positions >= 1 && max_positions <= (std::size_t(1) << 28),
                   "ncc_params.max_positions must be in [1, 2^28]");
  }
  static ncc_params paper() {
    ncc_params p;
    p.subpixel = false;
    return p;
  }
};

/// Result of `ncc_match`.
struct ncc_result {
  bool found = false;              ///< a finite score exists
  int x = 0, y = 0;                ///< integer peak: the template's top-left pixel in the image
  double sub_x = 0, sub_y = 0;     ///< peak with the sub-pixel parabola (== x, y without it)
  double score = 0;                ///< E_NCC at the peak, in [-1, 1]
  int origin_x = 0, origin_y = 0;  ///< the position of scores(0, 0)
  image<float> scores;             ///< E_NCC per searched position (NaN: undefined)
  void clear() {
    found = false;
    x = y = 0;
    sub_x = sub_y = 0;
    score = 0;
    origin_x = origin_y = 0;
    scores.resize(0, 0);
  }
};

/// Reusable buffers of `ncc_match`.
struct ncc_workspace {
  std::vector<double> sum, sum2;  ///< integral images of the searched part of the image
  std::vector<float> templ;       ///< zero-mean template
  std::vector<float> acc;         ///< one row of correlations
};

namespace detail {
inline double parabola_offset(double l, double c, double r) noexcept {
  const double den = l - 2 * c + r;
  if (!(std::isfinite(l) && std::isfinite(r)) || !(den < 0)) return 0.0;
  return std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
}
}  // namespace detail

/// NCC of `templ` at every position of the search range of `p` in `img` (file comment; §3.1.3,
/// §4.3.1). The range is clipped to the positions where the template fits; an empty range, an
/// empty template or a template larger than the image gives `found == false` and no scores.
/// Allocates nothing once `ws` and `out` have seen a problem of this size.
inline void ncc_match(image_view<const float> img, image_view<const float> templ,
                      const ncc_params& p, ncc_workspace& ws, ncc_result& out) {
  p.validate();
  out.found = false;
  out.x = out.y = 0;
  out.sub_x = out.sub_y = 0;
  out.score = 0;
  const int tw = templ.width(), th = templ.height();
  if (templ.empty() || img.empty() || tw > img.width() || th > img.height()) {
    out.scores.resize(0, 0);
    return;
  }
  const int x0 = p.min_x, y0 = p.min_y;
  const int x1 = std::min(p.max_x < 0 ? img.width() - tw : p.max_x, img.width() - tw);
  const int y1 = std::min(p.max_y < 0 ? img.height() - th : p.max_y, img.height() - th);
  if (x1 < x0 || y1 < y0) {
    out.scores.resize(0, 0);
    return;
  }
  const int nx = x1 - x0 + 1, ny = y1 - y0 + 1;
  DOORGEOM_CHECK(
      static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) <= p.max_positions,
      "ncc_match: the search range must have at most ncc_params.max_positions positions");
  out.origin_x = x0;
  out.origin_y = y0;
  out.scores.resize(nx, ny, std::numeric_limits<float>::quiet_NaN());
  // zero-mean template
  const std::size_t n = static_cast<std::size_t>(tw) * static_cast<std::size_t>(th);
  double tsum = 0;
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) tsum += templ(x, y);
  const double tmean = tsum / static_cast<double>(n);
  ws.templ.resize(n);
  double tvar = 0;
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) {
      const double d = templ(x, y) - tmean;
      ws.templ[static_cast<std::size_t>(y) * tw + x] = static_cast<float>(d);
      tvar += d * d;
    }
  if (!(tvar > p.min_variance * static_cast<double>(n))) return;  // flat template: undefined
  // integral images over the searched part of the image: columns [x0, x1 + tw), rows [y0, y1 + th)
  const int iw = nx + tw - 1, ih = ny + th - 1;
  const std::size_t istride = static_cast<std::size_t>(iw) + 1;
  ws.sum.assign(istride * (static_cast<std::size_t>(ih) + 1), 0.0);
  ws.sum2.assign(ws.sum.size(), 0.0);
  for (int y = 0; y < ih; ++y) {
    const float* row = img.row(y0 + y) + x0;
    double rs = 0, rs2 = 0;
    double* s = ws.sum.data() + (static_cast<std::size_t>(y) + 1) * istride;
    double* s2 = ws.sum2.data() + (static_cast<std::size_t>(y) + 1) * istride;
    const double* sp = s - istride;
    const double* sp2 = s2 - istride;
    for (int x = 0; x < iw; ++x) {
      rs += row[x];
      rs2 += static_cast<double>(row[x]) * row[x];
      s[x + 1] = sp[x + 1] + rs;
      s2[x + 1] = sp2[x + 1] + rs2;
    }
  }
  ws.acc.resize(static_cast<std::size_t>(nx));
  const double inv_n = 1.0 / static_cast<double>(n);
  for (int py = 0; py < ny; ++py) {
    std::fill(ws.acc.begin(), ws.acc.end(), 0.0f);
    float* acc = ws.acc.data();
    if (nx >= 32) {  // many positions: a row of positions at a time (vectorizes over x)
      for (int ty = 0; ty < th; ++ty) {
        const float* irow = img.row(y0 + py + ty) + x0;
        const float* trow = ws.templ.data() + static_cast<std::size_t>(ty) * tw;
        for (int tx = 0; tx < tw; ++tx) {
          const float t = trow[tx];
          const float* src = irow + tx;
          for (int px = 0; px < nx; ++px) acc[px] += t * src[px];
        }
      }
    } else {  // few positions: one dot product per template row, eight partial sums
      for (int px = 0; px < nx; ++px) {
        float part[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        for (int ty = 0; ty < th; ++ty) {
          const float* irow = img.row(y0 + py + ty) + x0 + px;
          const float* trow = ws.templ.data() + static_cast<std::size_t>(ty) * tw;
          int tx = 0;
          for (; tx + 8 <= tw; tx += 8)
            for (int j = 0; j < 8; ++j) part[j] += trow[tx + j] * irow[tx + j];
          for (; tx < tw; ++tx) part[0] += trow[tx] * irow[tx];
        }
        acc[px] = ((part[0] + part[1]) + (part[2] + part[3])) +
                  ((part[4] + part[5]) + (part[6] + part[7]));
      }
    }
    const double* a = ws.sum.data() + static_cast<std::size_t>(py) * istride;
    const double* b = ws.sum.data() + (static_cast<std::size_t>(py) + th) * istride;
    const double* a2 = ws.sum2.data() + static_cast<std::size_t>(py) * istride;
    const double* b2 = ws.sum2.data() + (static_cast<std::size_t>(py) + th) * istride;
    float* srow = out.scores.data() + static_cast<std::size_t>(py) * nx;
    for (int px = 0; px < nx; ++px) {
      const double s = b[px + tw] - b[px] - a[px + tw] + a[px];
      const double s2 = b2[px + tw] - b2[px] - a2[px + tw] + a2[px];
      const double var = s2 - s * s * inv_n;  // n * variance of the window
      if (!(var > p.min_variance * static_cast<double>(n))) continue;
      const double r = static_cast<double>(acc[px]) / std::sqrt(var * tvar);
      srow[px] = static_cast<float>(std::clamp(r, -1.0, 1.0));
    }
  }
  // peak
  float best = -std::numeric_limits<float>::infinity();
  int bx = -1, by = -1;
  for (int py = 0; py < ny; ++py) {
    const float* srow = out.scores.data() + static_cast<std::size_t>(py) * nx;
    for (int px = 0; px < nx; ++px)
      if (srow[px] > best) {
        best = srow[px];
        bx = px;
        by = py;
      }
  }
  if (bx < 0) return;
  out.found = true;
  out.x = x0 + bx;
  out.y = y0 + by;
  out.score = best;
  out.sub_x = out.x;
  out.sub_y = out.y;
  if (p.subpixel) {
    const auto& s = out.scores;
    if (bx > 0 && bx + 1 < nx)
      out.sub_x += detail::parabola_offset(s(bx - 1, by), best, s(bx + 1, by));
    if (by > 0 && by + 1 < ny)
      out.sub_y += detail::parabola_offset(s(bx, by - 1), best, s(bx, by + 1));
  }
}

/// Convenience: `ncc_match` by value.
[[nodiscard]] inline ncc_result ncc_match(image_view<const float> img,
                                          image_view<const float> templ, const ncc_params& p = {}) {
  ncc_workspace ws;
  ncc_result out;
  ncc_match(img, templ, p, ws, out);
  return out;
}

}  // namespace doorgeom
