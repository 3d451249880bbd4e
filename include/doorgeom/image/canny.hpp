// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Canny edges with hysteresis, with the semantics of OpenCV's `cv::Canny` (the implementation the
/// monocular-depth thesis uses, §4.2.2), and the thesis' depth variant: Canny on a depth image
/// normalised to 8 bits.
///
/// Steps (Canny 1986; OpenCV's conventions where Canny leaves a choice):
/// 1. 3x3 Sobel derivatives G_x, G_y (replicated border), see gradient.hpp.
/// 2. Magnitude |G_x| + |G_y| (L1, default) or G_x^2 + G_y^2 compared with squared thresholds (L2).
/// 3. Non-maximum suppression along the gradient direction quantised to 0, 45, 90, 135 degrees
///    (sector borders at tan 22.5 deg in 15-bit fixed point). A pixel survives when its magnitude
///    is above `low_threshold` and strictly greater than the neighbour "behind" it and >= the one
///    "ahead" (> both on diagonals): plateaus keep one pixel, as in OpenCV. Outside the image the
///    magnitude is 0.
/// 4. Hysteresis: survivors above `high_threshold` are edges; survivors above `low_threshold` are
///    edges when 8-connected to an edge. `low > high` is swapped (as OpenCV does).
/// Thresholds are in Sobel units (grey levels x 4 per pixel for L1). Only the 3x3 aperture is
/// implemented (`aperture` is checked).
///
/// Output: 255 on edges, 0 elsewhere. A 0x0 image gives a 0x0 map.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <type_traits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/image/gradient.hpp"

namespace doorgeom {

/// Canny parameters (OpenCV's argument semantics). The thesis gives no values; the defaults
/// (50, 150: Canny's recommended 1:3 ratio) are doorgeom's.
struct canny_params {
  double low_threshold = 50.0;    ///< hysteresis low threshold, Sobel units (not in the thesis)
  double high_threshold = 150.0;  ///< hysteresis high threshold, Sobel units (not in the thesis)
  int aperture = 3;               ///< Sobel aperture; only 3 is supported
  bool l2_gradient = false;       ///< true: L2 norm sqrt(Gx^2+Gy^2); false: L1 |Gx|+|Gy|
  /// Largest threshold accepted (the 3x3 Sobel magnitude never exceeds 2040 in L1, 1443 in L2).
  static constexpr double max_threshold = 1e6;
  /// Throws doorgeom::invalid_argument naming the field: thresholds finite and in [0, 1e6],
  /// aperture 3.
  void validate() const {
    DOORGEOM_CHECK(
        std::isfinite(low_threshold) && low_threshold >= 0.0 && low_threshold <= max_threshold,
        "canny_params.low_threshold must be finite and in [0, 1e6]");
    DOORGEOM_CHECK(
        std::isfinite(high_threshold) && high_threshold >= 0.0 && high_threshold <= max_threshold,
        "canny_params.high_threshold must be finite and in [0, 1e6]");
    DOORGEOM_CHECK(aperture == 3,
                   "canny_params.aperture must be 3 (only the 3x3 Sobel is implemented)");
  }
};

/// Reusable buffers: a call on a same-sized image allocates nothing.
struct canny_workspace {
  std::vector<std::int16_t> dx, dy;
  std::vector<std::int32_t> mag;  ///< (w+2) x (h+2), zero frame
  std::vector<std::uint8_t> map;  ///< (w+2) x (h+2): 0 weak, 1 none, 2 edge
  std::vector<std::int32_t> stack;
  std::vector<std::uint8_t> normalised;  ///< depth variant: the 8-bit depth image
  std::vector<std::uint8_t> invalid;     ///< depth variant: no-data mask
};

namespace detail {

/// The two thresholds as integers on the magnitude scale (L1, or squared L2), low <= high.
inline void canny_thresholds(const canny_params& p, std::int64_t& low, std::int64_t& high) {
  double lo = p.low_threshold, hi = p.high_threshold;
  if (lo > hi) std::swap(lo, hi);
  if (p.l2_gradient) {
    lo = std::min(32767.0, lo);
    hi = std::min(32767.0, hi);
    if (lo > 0) lo *= lo;
    if (hi > 0) hi *= hi;
  }
  low = static_cast<std::int64_t>(std::floor(lo));
  high = static_cast<std::int64_t>(std::floor(hi));
}

/// Gradient magnitudes of the Sobel derivatives ws.dx, ws.dy (w x h) into ws.mag, a framed
/// (w + 2) x (h + 2) grid with a zero border: |gx| + |gy|, or gx^2 + gy^2 with l2.
inline void canny_magnitude(int w, int h, bool l2, canny_workspace& ws) {
  const int W = w + 2;
  for (int y = 0; y < h; ++y) {
    const std::int16_t* gx = ws.dx.data() + static_cast<std::size_t>(y) * w;
    const std::int16_t* gy = ws.dy.data() + static_cast<std::size_t>(y) * w;
    std::int32_t* m = ws.mag.data() + static_cast<std::size_t>(y + 1) * W + 1;
    if (l2) {
      for (int x = 0; x < w; ++x) m[x] = int(gx[x]) * gx[x] + int(gy[x]) * gy[x];
    } else {
      for (int x = 0; x < w; ++x) m[x] = std::abs(int(gx[x])) + std::abs(int(gy[x]));
    }
  }
}

/// Non-maximum suppression along the gradient direction (quantised to 0, 45, 90, 135 degrees
/// with tan 22.5 in Q15): maxima above `high` become edges (2, pushed on ws.stack), maxima above
/// `low` weak (0); everything else stays 1.
inline void canny_nonmax(int w, int h, std::int64_t low, std::int64_t high, canny_workspace& ws) {
  const int W = w + 2;
  constexpr std::int32_t tg22 = 13573;  // tan(22.5 deg) * 2^15
  for (int y = 0; y < h; ++y) {
    const std::int16_t* gx = ws.dx.data() + static_cast<std::size_t>(y) * w;
    const std::int16_t* gy = ws.dy.data() + static_cast<std::size_t>(y) * w;
    const std::size_t base = static_cast<std::size_t>(y + 1) * W + 1;
    const std::int32_t* m = ws.mag.data() + base;
    const std::int32_t* up = m - W;
    const std::int32_t* dn = m + W;
    std::uint8_t* mp = ws.map.data() + base;
    for (int x = 0; x < w; ++x) {
      const std::int32_t v = m[x];
      if (v <= low) continue;
      const int ax = std::abs(int(gx[x])), ay = std::abs(int(gy[x]));
      const std::int32_t tg22x = ax * tg22;
      const std::int32_t y15 = ay << 15;
      bool keep;
      if (y15 < tg22x) {
        keep = v > m[x - 1] && v >= m[x + 1];
      } else {
        const std::int32_t tg67x = tg22x + (ax << 16);
        if (y15 > tg67x) {
          keep = v > up[x] && v >= dn[x];
        } else {
          const int s = (gx[x] ^ gy[x]) < 0 ? -1 : 1;
          keep = v > up[x - s] && v > dn[x + s];
        }
      }
      if (!keep) continue;
      if (v > high) {
        mp[x] = 2;
        ws.stack.push_back(static_cast<std::int32_t>(base + static_cast<std::size_t>(x)));
      } else {
        mp[x] = 0;
      }
    }
  }
}

/// Hysteresis: weak pixels 8-connected to an edge become edges (the frame of ws.map is 1, so
/// the flood never leaves the grid).
inline void canny_hysteresis(int w, canny_workspace& ws) {
  const int W = w + 2;
  std::uint8_t* map = ws.map.data();
  const int off[8] = {-W - 1, -W, -W + 1, -1, 1, W - 1, W, W + 1};
  while (!ws.stack.empty()) {
    const std::int32_t i = ws.stack.back();
    ws.stack.pop_back();
    for (int k = 0; k < 8; ++k) {
      const std::int32_t j = i + off[k];
      if (map[j] == 0) {
        map[j] = 2;
        ws.stack.push_back(j);
      }
    }
  }
}

/// Canny on an 8-bit image: Sobel, magnitude, non-maximum suppression, hysteresis; 255 on the
/// edges of `dst`, 0 elsewhere.
inline void canny_core(image_view<const std::uint8_t> src, image_view<std::uint8_t> dst,
                       const canny_params& p, canny_workspace& ws) {
  const int w = src.width(), h = src.height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  ws.dx.resize(n);
  ws.dy.resize(n);
  sobel<std::uint8_t>(src, image_view<std::int16_t>(ws.dx.data(), w, h),
                      image_view<std::int16_t>(ws.dy.data(), w, h));
  std::int64_t low = 0, high = 0;
  canny_thresholds(p, low, high);
  const int W = w + 2;
  const std::size_t N = static_cast<std::size_t>(W) * static_cast<std::size_t>(h + 2);
  ws.mag.assign(N, 0);
  ws.map.assign(N, 1);
  if (ws.stack.capacity() < n) ws.stack.reserve(n);
  ws.stack.clear();
  canny_magnitude(w, h, p.l2_gradient, ws);
  canny_nonmax(w, h, low, high, ws);
  canny_hysteresis(w, ws);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* mp = ws.map.data() + static_cast<std::size_t>(y + 1) * W + 1;
    std::uint8_t* d = dst.row(y);
    for (int x = 0; x < w; ++x) d[x] = mp[x] == 2 ? 255 : 0;
  }
}

}  // namespace detail

/// Canny edge map of an 8-bit image into `edges` (same size): 255 on edges, 0 elsewhere.
/// Semantics of `cv::Canny(src, edges, low, high, 3, l2_gradient)` (see the file comment).
inline void canny(image_view<const std::uint8_t> src, image_view<std::uint8_t> edges,
                  const canny_params& params, canny_workspace& ws) {
  params.validate();
  DOORGEOM_CHECK(edges.width() == src.width() && edges.height() == src.height(),
                 "canny: edges must have the size of src");
  if (src.empty()) return;
  detail::canny_core(src, edges, params, ws);
}

/// Convenience overload (allocates).
[[nodiscard]] inline image<std::uint8_t> canny(image_view<const std::uint8_t> src,
                                               const canny_params& params = {}) {
  image<std::uint8_t> out(src.width(), src.height());
  canny_workspace ws;
  canny(src, out.view(), params, ws);
  return out;
}

/// The thesis' depth variant (monocular-depth thesis §4.2.2: "normalisation of depth data is
/// performed to fit the applied Canny filter"): the valid depths are min-max normalised to
/// 0..255 (rounded), Canny runs on that 8-bit image, and edge pixels whose 3x3 neighbourhood
/// touches a no-data pixel are removed (the border of a hole is not a depth edge; doorgeom's
/// choice, the thesis' ZoeDepth images have no holes). No data: NaN or infinite for `float`,
/// 0 for `uint16_t`. A constant or all-invalid image has no edges.
template <class T>
inline void canny_depth(image_view<const T> depth, image_view<std::uint8_t> edges,
                        const canny_params& params, canny_workspace& ws) {
  static_assert(std::is_same<T, float>::value || std::is_same<T, std::uint16_t>::value,
                "doorgeom: canny_depth supports float and uint16_t depth");
  params.validate();
  DOORGEOM_CHECK(edges.width() == depth.width() && edges.height() == depth.height(),
                 "canny_depth: edges must have the size of depth");
  const int w = depth.width(), h = depth.height();
  if (depth.empty()) return;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  ws.normalised.resize(n);
  ws.invalid.resize(n);
  auto valid = [](T v) {
    if constexpr (std::is_same<T, float>::value)
      return std::isfinite(v);
    else
      return v != 0;
  };
  double lo = 0, hi = 0;
  bool any = false;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const T v = depth(x, y);
      if (!valid(v)) continue;
      const double d = static_cast<double>(v);
      if (!any) lo = hi = d;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      any = true;
    }
  const double scale = hi > lo ? 255.0 / (hi - lo) : 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const T v = depth(x, y);
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      const bool ok = valid(v);
      ws.invalid[i] = ok ? 0 : 1;
      ws.normalised[i] =
          ok ? static_cast<std::uint8_t>(std::lround((static_cast<double>(v) - lo) * scale)) : 0;
    }
  detail::canny_core(image_view<const std::uint8_t>(ws.normalised.data(), w, h), edges, params, ws);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!edges(x, y)) continue;
      bool near_hole = false;
      for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1) && !near_hole; ++yy)
        for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx)
          if (ws.invalid[static_cast<std::size_t>(yy) * static_cast<std::size_t>(w) +
                         static_cast<std::size_t>(xx)]) {
            near_hole = true;
            break;
          }
      if (near_hole) edges(x, y) = 0;
    }
}

/// Convenience overload of `canny_depth` (allocates).
template <class T>
[[nodiscard]] inline image<std::uint8_t> canny_depth(image_view<const T> depth,
                                                     const canny_params& params = {}) {
  image<std::uint8_t> out(depth.width(), depth.height());
  canny_workspace ws;
  canny_depth<T>(depth, out.view(), params, ws);
  return out;
}

}  // namespace doorgeom
