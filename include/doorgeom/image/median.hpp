// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// 3x3 median filter of a float depth image: the depth de-noising of
/// hallway-doorway-depth-colour §4.2.2.2 ("a median blur is applied to all depth data frames ...
/// The kernel size applied is 3").
///
/// Choices (the paper gives the kernel size only; its implementation is OpenCV's `medianBlur`):
/// - Borders replicate the edge pixel (OpenCV's `medianBlur` border).
/// - Missing depth (NaN, or a value that is not > 0) is either left out of the window
///   (`skip_missing`, the default: the median of the valid neighbours, NaN when none is valid) or,
///   as `medianBlur` does on a raw depth frame whose undefined values are 0, counted as 0
///   (`paper()`); a median of 0 is written as NaN (missing).
/// - With an even number of valid neighbours the lower median is taken (no averaging), so the
///   output is always one of the input values.
#include <algorithm>
#include <cmath>
#include <limits>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom {

/// Parameters of the 3x3 depth median.
struct median_params {
  bool skip_missing = true;  ///< leave missing pixels out of the window (paper: count them as 0)
  void validate() const {}   ///< every field is a bool: nothing to check
  static median_params paper() {
    median_params p;
    p.skip_missing = false;
    return p;
  }
};

namespace detail {
inline bool depth_valid(float z) noexcept {
  return std::isfinite(z) && z > 0.0f;
}
}  // namespace detail

/// 3x3 median of `src` into `dst` (same size, may not alias `src`), hallway paper §4.2.2.2.
/// Throws when the sizes differ. A 0x0 image is a no-op. Allocates nothing.
inline void median_3x3(image_view<const float> src, image_view<float> dst,
                       const median_params& p = {}) {
  p.validate();
  DOORGEOM_CHECK(src.width() == dst.width() && src.height() == dst.height(),
                 "median_3x3: src and dst must have the same size");
  const int w = src.width(), h = src.height();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < h; ++y) {
    const float* rows[3] = {src.row(std::max(0, y - 1)), src.row(y),
                            src.row(std::min(h - 1, y + 1))};
    float* out = dst.row(y);
    for (int x = 0; x < w; ++x) {
      const int xs[3] = {std::max(0, x - 1), x, std::min(w - 1, x + 1)};
      float v[9];
      int n = 0;
      for (const float* r : rows)
        for (int xi : xs) {
          const float z = r[xi];
          if (detail::depth_valid(z))
            v[n++] = z;
          else if (!p.skip_missing)
            v[n++] = 0.0f;
        }
      if (n == 0) {
        out[x] = nan;
        continue;
      }
      std::nth_element(v, v + (n - 1) / 2, v + n);
      const float m = v[(n - 1) / 2];
      out[x] = m > 0.0f ? m : nan;
    }
  }
}

/// Convenience: the median of `src` as a new image.
[[nodiscard]] inline image<float> median_3x3(image_view<const float> src,
                                             const median_params& p = {}) {
  image<float> out(src.width(), src.height());
  median_3x3(src, out.view(), p);
  return out;
}

}  // namespace doorgeom
