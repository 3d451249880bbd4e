// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Hand-made LSD grids for the tests of LSD's steps (include/doorgeom/detail/lsd/): a w x h grid of
// "no angle" pixels in which single pixels get a level-line angle and a gradient magnitude.

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <doorgeom/detail/lsd/common.hpp>

namespace doorgeom::test_lsd {

/// A w x h grid with every pixel "no angle" (detail::prepare_grid).
inline detail::lsd_grid empty_grid(int w, int h) {
  detail::lsd_grid g;
  detail::prepare_grid(g, w, h);
  return g;
}

/// Pixel (x, y) gets the level-line angle `angle_rad` (its Q14 unit vector), |g| = mag and the
/// status "unused". As after the gradient (§4.2), the last row and column keep "no angle": the
/// region growing's neighbour loads rely on it.
inline void set_pixel(detail::lsd_grid& g, int x, int y, double angle_rad, float mag = 1.0f) {
  if (x < 0 || y < 0 || x >= g.w - 1 || y >= g.h - 1)
    throw std::logic_error("lsd_grid_fixture: pixel outside the gradient's pixels");
  const std::size_t i = g.index(x, y);
  g.dir[2 * i] = static_cast<std::int16_t>(std::lrint(std::cos(angle_rad) * detail::lsd_unit_q));
  g.dir[2 * i + 1] =
      static_cast<std::int16_t>(std::lrint(std::sin(angle_rad) * detail::lsd_unit_q));
  g.mag[i] = mag;
  g.status[i] = detail::lsd_unused;
}

/// Grid index of pixel (x, y) as the region code stores it.
inline std::int32_t at(const detail::lsd_grid& g, int x, int y) {
  return static_cast<std::int32_t>(g.index(x, y));
}

}  // namespace doorgeom::test_lsd
