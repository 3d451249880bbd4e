// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD step 4, region growing (Grompone von Gioi et al., "LSD: a Line Segment Detector", IPOL
/// 2012, §4.4): from a seed, 8-connected unused pixels whose level-line angle is within τ of the
/// region angle θ_r join, θ_r being the direction of the sum S of the members' unit level-line
/// vectors, updated after each join. "Angle within t of θ_r" is tested without atan2 as
/// (u · S)^2 >= cos^2 t |S|^2 with the sign of u · S (the same test). Pixels are visited in
/// the order they joined; each one's neighbours in the order above-left, above, above-right,
/// left, right, below-left, below, below-right. Internal (namespace doorgeom::detail).

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "doorgeom/detail/lsd/common.hpp"

namespace doorgeom {

namespace detail {

/// Alignment of a Q14 vector u with the running sum s: angle <= t, c = cos t, d = u . s,
/// s2 = |s|^2, c2 = c^2 |u|^2.
inline bool lsd_aligned_sum(float d, float s2, float c, float c2) noexcept {
  if (c >= 0) return d > 0 && d * d >= c2 * s2;
  return d >= 0 || d * d <= c2 * s2;
}

/// Bit k set when the 8-neighbour at offset off[k] of grid pixel i is unused (bits in the order
/// of off: the row above left to right, left, right, the row below left to right).
inline unsigned lsd_unused_neighbours(const std::uint8_t* st, std::int32_t i, int F,
                                      const std::int32_t* off) noexcept {
#if defined(__SSE2__)
  // The three rows' first 4 bytes in one register (bytes 0-3 above, 4-7 the pixel's row, 8-11
  // below; the 4th byte of each is never used and stays inside the framed row), one byte compare
  // with 0, then the 8 neighbours' bits picked from the byte mask.
  (void)off;
  auto load4 = [&](std::int32_t j) {
    int w;
    std::memcpy(&w, st + j, 4);
    return _mm_cvtsi32_si128(w);
  };
  const __m128i rows =
      _mm_unpacklo_epi64(_mm_unpacklo_epi32(load4(i - F - 1), load4(i - 1)), load4(i + F - 1));
  const unsigned z =
      static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(rows, _mm_setzero_si128())));
  return (z & 7u) | ((z >> 1) & 8u) | ((z >> 2) & 16u) | ((z >> 3) & 0xe0u);
#elif defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__) && \
    __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  // Three 4-byte loads (the 4th byte is never used; it stays inside the framed row). Status bytes
  // are 0, 1 or 2, so adding 0x7f to a byte sets its bit 7 exactly when it is non-zero, without
  // carries into the next byte.
  (void)off;
  auto row3 = [&](std::int32_t j) {
    std::uint32_t w;
    std::memcpy(&w, st + j, 4);
    const std::uint32_t z = (~(w + 0x7f7f7f7fu) & 0x80808080u) >> 7;  // bit 8 b: byte b == 0
    return (z | (z >> 7) | (z >> 14)) & 7u;
  };
  const unsigned top = row3(i - F - 1), mid = row3(i - 1), bot = row3(i + F - 1);
  return top | ((mid & 1u) << 3) | ((mid & 4u) << 2) | (bot << 5);
#else
  (void)F;
  unsigned mask = 0;
  for (int k = 0; k < 8; ++k) mask |= static_cast<unsigned>(st[i + off[k]] == lsd_unused) << k;
  return mask;
#endif
}

/// Neighbour offsets of grid pixel i in the order of lsd_unused_neighbours' bits.
struct lsd_neighbourhood {
  std::int32_t off[8];
  static constexpr int ox[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
  static constexpr int oy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
  explicit lsd_neighbourhood(int F) noexcept : off{-F - 1, -F, -F + 1, -1, 1, F - 1, F, F + 1} {}
};

#if defined(__SSE2__)
/// grow_region for c >= 0 with SSE2: the eight neighbours' alignment tests at once with the
/// current sum S (four lanes per vector: the row above and the left neighbour, then the right
/// neighbour and the row below, in the order of lsd_unused_neighbours' bits). The lowest unused
/// neighbour that passes joins, S moves, and the neighbours after it are tested again with the
/// new S: the tests and joins of the scalar loop, in the same order, with the same float
/// operations (d = q_x S_x + q_y S_y; d > 0 and d^2 >= c2 |S|^2). Returns the region's size.
inline std::size_t grow_region_sse(lsd_grid& g, lsd_region_point* __restrict reg, float Sx,
                                   float Sy, float c2) {
  const int F = g.stride();
  const lsd_neighbourhood nb(F);
  std::uint8_t* __restrict st = g.status.data();
  const std::int16_t* __restrict u = g.dir.data();
  const __m128 zero = _mm_setzero_ps();
  std::size_t n = 1;
  for (std::size_t r = 0; r < n; ++r) {
    const lsd_region_point pt = reg[r];
    unsigned mask = lsd_unused_neighbours(st, pt.index, F, nb.off);
    if (mask == 0) continue;
    const std::int16_t* p = u + 2 * static_cast<std::ptrdiff_t>(pt.index);
    const __m128 top =
        _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p - 2 * (F + 1))));
    const __m128 mid = _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p - 2)));
    const __m128 bot =
        _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 2 * (F - 2))));
    // a = (top 0, top 1, top 2, mid 0), b = (mid 2, bot 1, bot 2, bot 3) as (x, y) int16 pairs.
    const __m128 t2m0 = _mm_shuffle_ps(top, mid, _MM_SHUFFLE(0, 0, 2, 2));
    const __m128i a = _mm_castps_si128(_mm_shuffle_ps(top, t2m0, _MM_SHUFFLE(2, 0, 1, 0)));
    const __m128i b =
        _mm_castps_si128(_mm_move_ss(bot, _mm_shuffle_ps(mid, mid, _MM_SHUFFLE(2, 2, 2, 2))));
    const __m128 ax = _mm_cvtepi32_ps(_mm_srai_epi32(_mm_slli_epi32(a, 16), 16));
    const __m128 ay = _mm_cvtepi32_ps(_mm_srai_epi32(a, 16));
    const __m128 bx = _mm_cvtepi32_ps(_mm_srai_epi32(_mm_slli_epi32(b, 16), 16));
    const __m128 by = _mm_cvtepi32_ps(_mm_srai_epi32(b, 16));
    for (;;) {
      const __m128 vsx = _mm_set1_ps(Sx), vsy = _mm_set1_ps(Sy);
      const __m128 thr = _mm_set1_ps(c2 * (Sx * Sx + Sy * Sy));
      const __m128 da = _mm_add_ps(_mm_mul_ps(ax, vsx), _mm_mul_ps(ay, vsy));
      const __m128 db = _mm_add_ps(_mm_mul_ps(bx, vsx), _mm_mul_ps(by, vsy));
      const __m128 oka = _mm_and_ps(_mm_cmpgt_ps(da, zero), _mm_cmpge_ps(_mm_mul_ps(da, da), thr));
      const __m128 okb = _mm_and_ps(_mm_cmpgt_ps(db, zero), _mm_cmpge_ps(_mm_mul_ps(db, db), thr));
      const unsigned pass = mask & (static_cast<unsigned>(_mm_movemask_ps(oka)) |
                                    (static_cast<unsigned>(_mm_movemask_ps(okb)) << 4));
      if (pass == 0) break;
      const int k = lsd_lowest_bit(pass);
      const std::int32_t q = pt.index + nb.off[k];
      st[q] = lsd_used;
      reg[n++] = {q, pt.x + lsd_neighbourhood::ox[k], pt.y + lsd_neighbourhood::oy[k]};
      Sx += static_cast<float>(u[2 * q]);
      Sy += static_cast<float>(u[2 * q + 1]);
      mask &= ~((2u << k) - 1u);  // the neighbours after k
    }
  }
  return n;
}
#endif

/// LSD §4.4: the region grown from grid pixel `seed` at (sx, sy) with tolerance t given as
/// c = cos t, into `region`; its pixels are marked used in g.status. The last row and column of
/// the grid have no angle (compute_gradient), so no region pixel is there and the neighbour
/// loads stay inside the framed arrays.
inline void grow_region(lsd_grid& g, lsd_region& region, std::int32_t seed, int sx, int sy,
                        float c) {
  const int F = g.stride();
  const float c2 = c * c * static_cast<float>(lsd_unit_q * lsd_unit_q);  // |u|^2 = unit_q^2
  const lsd_neighbourhood nb(F);
  lsd_region_point* __restrict reg = region.points.data();
  std::uint8_t* __restrict st = g.status.data();
  const std::int16_t* __restrict u = g.dir.data();
  std::size_t n = 0;
  reg[n++] = {seed, sx, sy};
  st[seed] = lsd_used;
  float Sx = u[2 * seed], Sy = u[2 * seed + 1];
#if defined(__SSE2__)
  if (c >= 0) {
    region.size = grow_region_sse(g, reg, Sx, Sy, c2);
    return;
  }
#endif
  for (std::size_t r = 0; r < n; ++r) {
    const lsd_region_point pt = reg[r];
    // Branch-free gather of the unused neighbours, then the (few) alignment tests.
    unsigned mask = lsd_unused_neighbours(st, pt.index, F, nb.off);
    while (mask != 0) {
      const int k = lsd_lowest_bit(mask);
      mask &= mask - 1;
      const std::int32_t q = pt.index + nb.off[k];
      const float qx = u[2 * q], qy = u[2 * q + 1];
      const float d = qx * Sx + qy * Sy;
      if (!lsd_aligned_sum(d, Sx * Sx + Sy * Sy, c, c2)) continue;
      st[q] = lsd_used;
      reg[n++] = {q, pt.x + lsd_neighbourhood::ox[k], pt.y + lsd_neighbourhood::oy[k]};
      Sx += qx;
      Sy += qy;
    }
  }
  region.size = n;
}

}  // namespace detail

}  // namespace doorgeom
