// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Internal: the fixed-width lane loops shared by the grid radius tests (cloud/neighbours.hpp)
/// and the fused normal moments (cloud/normals.hpp): lane count, GCC / Clang vector types, and
/// the one squared-distance evaluation order every radius test uses.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace doorgeom {

namespace detail {

/// Lanes of the fixed-width inner loops over structure-of-arrays candidates (one AVX register
/// of floats, or two SSE / NEON registers); the compiler vectorizes loops of this width. As with
/// Eigen, build every translation unit of one program with the same target flags (-mavx or not):
/// the lane count, and with it the padding of a cell_block, follows them.
#if defined(__AVX__)
inline constexpr std::size_t cloud_lanes = 8;
#else
inline constexpr std::size_t cloud_lanes = 4;
#endif

#if defined(__GNUC__) || defined(__clang__)
/// GCC / Clang vector extensions for the lane loops (any target: SSE, AVX, NEON, or scalar
/// code); other compilers run the same arithmetic lane by lane, in the same order.
#define DOORGEOM_CLOUD_VECTOR_EXTENSIONS 1
typedef float cloud_vf __attribute__((vector_size(cloud_lanes * sizeof(float))));
typedef std::int32_t cloud_vi __attribute__((vector_size(cloud_lanes * sizeof(float))));
inline cloud_vf cloud_load(const float* p) noexcept {
  cloud_vf v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
/// Lanes of v where mask is set, 0 elsewhere (bitwise, so NaN lanes outside the mask vanish).
inline cloud_vf cloud_select(cloud_vf v, cloud_vi mask) noexcept {
  return (cloud_vf)((cloud_vi)v & mask);
}
#endif

/// |d|^2 with one fixed evaluation order, shared by every radius test of this header so that
/// all of them (scalar or vectorized, d or -d) agree on which points are within a radius.
inline float squared_distance(float dx, float dy, float dz) noexcept {
  return (dx * dx + dy * dy) + dz * dz;
}

}  // namespace detail

}  // namespace doorgeom
