// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Nearest-neighbour resampling of an image to another size: the depth-to-colour scaling of
/// hallway-doorway-depth-colour §4.2.1.1 ("The resampling of depth data is done by OpenCV
/// resize() function which uses nearest neighbour algorithm for interpolation").
///
/// Rule (OpenCV's `INTER_NEAREST`): destination pixel x reads source column
/// min(floor(x * src_width / dst_width), src_width - 1), likewise for rows. No value is
/// interpolated, so NaN (missing depth) stays NaN and never spreads.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom {

/// Nearest-neighbour resampling of `src` into `dst` (any size). Throws when `src` is empty and
/// `dst` is not. Allocates nothing.
template <class S, class T>
inline void resize_nearest(image_view<S> src, image_view<T> dst) {
  static_assert(std::is_same<std::remove_const_t<S>, T>::value,
                "resize_nearest: src and dst must hold the same pixel type");
  if (dst.empty()) return;
  DOORGEOM_CHECK(!src.empty(), "resize_nearest: src must not be empty when dst is not");
  const double sx = static_cast<double>(src.width()) / dst.width();
  const double sy = static_cast<double>(src.height()) / dst.height();
  for (int y = 0; y < dst.height(); ++y) {
    const int ys = std::min(static_cast<int>(std::floor(y * sy)), src.height() - 1);
    const S* in = src.row(ys);
    T* out = dst.row(y);
    for (int x = 0; x < dst.width(); ++x)
      out[x] = in[std::min(static_cast<int>(std::floor(x * sx)), src.width() - 1)];
  }
}

/// Convenience: `src` resampled to width x height.
template <class S>
[[nodiscard]] inline image<std::remove_const_t<S>> resize_nearest(image_view<S> src, int width,
                                                                  int height) {
  image<std::remove_const_t<S>> out(width, height);
  resize_nearest(src, out.view());
  return out;
}

}  // namespace doorgeom
