// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Shared internals of LSD's stages (include/doorgeom/image/lsd.hpp; Grompone von Gioi,
/// Jakubowicz, Morel, Randall, "LSD: a Line Segment Detector", IPOL 2 (2012), sections as cited
/// there): the framed per-pixel grid that the gradient (§4.2) writes and every later stage reads,
/// its status codes, the Q14 unit of the level-line vectors, a region's points, and the integer
/// rounding helpers of the pixel scans. Internal (namespace doorgeom::detail).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace doorgeom {

namespace detail {

/// Status of a grid pixel: free to join a region, in a region, or without level-line angle.
constexpr std::uint8_t lsd_unused = 0, lsd_used = 1, lsd_notdef = 2;
/// Level-line unit vectors are stored as int16 multiples of 1 / lsd_unit_q (Q14).
constexpr double lsd_unit_q = 16384.0;

/// Per-pixel arrays of the sub-sampled image (w x h), framed by one "no angle" pixel on every side:
/// pixel (x, y) is at index (y + 1) * stride() + x + 1.
struct lsd_grid {
  int w = 0, h = 0;                      ///< sub-sampled image size
  std::vector<std::uint8_t> status;      ///< lsd_unused, lsd_used or lsd_notdef
  std::vector<std::int16_t> dir;         ///< unit level-line vectors, interleaved (x, y), Q14
  std::vector<float> mag;                ///< gradient magnitude |g| (0 where no angle)
  std::vector<std::int32_t> candidates;  ///< indices of the pixels with an angle, raster order
  std::size_t n_defined = 0;             ///< number of candidates of the current image
  float max_mag = 0;                     ///< max |g| of the current image
  int stride() const noexcept { return w + 2; }
  std::size_t index(int x, int y) const noexcept {
    return static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(stride()) +
           static_cast<std::size_t>(x + 1);
  }
};

/// Sizes `g` for a w x h sub-sampled image and marks every pixel "no angle" (the frame, the last
/// row and the last column stay so; the gradient writes all the others).
inline void prepare_grid(lsd_grid& g, int w, int h) {
  g.w = w;
  g.h = h;
  const std::size_t ns = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const std::size_t nf = static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2);
  g.status.resize(nf);
  g.dir.resize(2 * nf);
  g.mag.resize(nf);
  std::fill(g.status.begin(), g.status.end(), lsd_notdef);
  std::fill(g.dir.begin(), g.dir.end(), std::int16_t(0));
  std::fill(g.mag.begin(), g.mag.end(), 0.0f);
  g.candidates.resize(ns + 4);  // + 3: the gradient's 4-wide compaction stores
  g.n_defined = 0;
  g.max_mag = 0;
}

/// One pixel of a region: its grid index and sub-sampled coordinates.
struct lsd_region_point {
  std::int32_t index;  ///< index in the framed grid arrays
  std::int32_t x, y;   ///< sub-sampled pixel coordinates
};

/// A region (§4.4): `size` points in `points` (sized once for the worst case, every pixel).
struct lsd_region {
  std::vector<lsd_region_point> points;
  std::size_t size = 0;
  lsd_region_point* begin() noexcept { return points.data(); }
  lsd_region_point* end() noexcept { return points.data() + size; }
  const lsd_region_point* begin() const noexcept { return points.data(); }
  const lsd_region_point* end() const noexcept { return points.data() + size; }
  lsd_region_point& operator[](std::size_t i) noexcept { return points[i]; }
  const lsd_region_point& operator[](std::size_t i) const noexcept { return points[i]; }
};

/// static_cast<int>(std::ceil(v)) and (floor) for the pixel-range bounds, without the libm
/// sequence of baseline x86-64: exact for |v| <= 1e9, and v is clamped there first (the callers
/// clamp the result to the image anyway).
inline int lsd_ceil_index(double v) noexcept {
  v = std::min(std::max(v, -1e9), 1e9);
  const int t = static_cast<int>(v);
  return t + (static_cast<double>(t) < v ? 1 : 0);
}
inline int lsd_floor_index(double v) noexcept {
  v = std::min(std::max(v, -1e9), 1e9);
  const int t = static_cast<int>(v);
  return t - (static_cast<double>(t) > v ? 1 : 0);
}

/// Index of the lowest set bit of m != 0.
inline int lsd_lowest_bit(unsigned m) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctz(m);
#else
  int k = 0;
  while (!(m & 1u)) {
    m >>= 1;
    ++k;
  }
  return k;
#endif
}

}  // namespace detail

}  // namespace doorgeom
