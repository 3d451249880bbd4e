// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Internal: float-to-cell conversions shared by voxel_grid and grid_index. Every conversion of
/// a coordinate divided by a cell size to an integer goes through these guards, so that no
/// float-to-int conversion or cell difference can overflow.

#include <cmath>
#include <cstdint>

namespace doorgeom {
namespace detail {

/// floor(v) as an integer for |v| < 2^62 (the same value as std::floor, without the library
/// call that a baseline x86-64 build makes for it).
inline std::int64_t floor_to_int(float v) noexcept {
  const auto t = static_cast<std::int64_t>(v);
  return t - (static_cast<float>(t) > v ? 1 : 0);
}

/// True when v is finite and |v| < 2^61, so floor(v) converts to int64 and differences of two
/// such values do not overflow (the guard of every float-to-cell conversion).
inline bool fits_cell_range(double v) noexcept {
  constexpr double limit = 2305843009213693952.0;  // 2^61
  return v > -limit && v < limit;
}

/// floor(v) as int64 for any v: NaN gives 0, values beyond +-2^61 are clamped to +-2^61 (for
/// query coordinates, which are clamped to the grid anyway).
inline std::int64_t floor_clamped(double v) noexcept {
  constexpr double limit = 2305843009213693952.0;  // 2^61
  if (!(v > -limit)) return v != v ? 0 : -static_cast<std::int64_t>(limit);
  if (!(v < limit)) return static_cast<std::int64_t>(limit);
  return static_cast<std::int64_t>(std::floor(v));
}

}  // namespace detail
}  // namespace doorgeom
