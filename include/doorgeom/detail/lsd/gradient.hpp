// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD step 2, the image gradient and level-line field (Grompone von Gioi et al., "LSD: a Line
/// Segment Detector", IPOL 2012, §4.2), on 2x2 windows of the sub-sampled image:
/// g_x = (B + D - A - C) / 2, g_y = (C + D - A - B) / 2 for A = i(x, y), B = i(x+1, y),
/// C = i(x, y+1), D = i(x+1, y+1). The level-line angle is atan2(g_x, -g_y), kept as its unit
/// vector (-g_y, g_x) / |g| in Q14; pixels with |g| <= ρ = q / sin τ are "no angle". SSE2 path:
/// the same arithmetic as the scalar loop. Internal (namespace doorgeom::detail).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "doorgeom/core/constants.hpp"
#include "doorgeom/detail/lsd/common.hpp"

namespace doorgeom {

namespace detail {

#if defined(__SSE2__)
/// lsd_compact_lanes[b]: the set bits of the 4-bit mask b in increasing order (then zeros), and in
/// entry 4 their number.
alignas(16) inline constexpr std::int32_t lsd_compact_lanes[16][8] = {
    {0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}, {1, 0, 0, 0, 1}, {0, 1, 0, 0, 2},
    {2, 0, 0, 0, 1}, {0, 2, 0, 0, 2}, {1, 2, 0, 0, 2}, {0, 1, 2, 0, 3},
    {3, 0, 0, 0, 1}, {0, 3, 0, 0, 2}, {1, 3, 0, 0, 2}, {0, 1, 3, 0, 3},
    {2, 3, 0, 0, 2}, {0, 2, 3, 0, 3}, {1, 2, 3, 0, 3}, {0, 1, 2, 3, 4}};
#endif

/// Pixels [x, n) of one grid row (base = grid index of pixel 0 of the row) from the sub-sampled
/// rows r0 (y) and r1 (y + 1): |g|, the Q14 level-line vector, the status, the candidate list.
/// SSE2 four pixels at a time, then the scalar loop; both the same float operations.
inline void gradient_row(const float* __restrict r0, const float* __restrict r1, int n,
                         std::size_t base, float rho2, lsd_grid& g, std::size_t& n_cand,
                         float& max_mag) {
  std::size_t nc = n_cand;  // locals: the compiler keeps them in registers
  float maxm = max_mag;
  const float unit = static_cast<float>(lsd_unit_q);
  std::int16_t* __restrict u = g.dir.data() + 2 * base;
  float* __restrict mg = g.mag.data() + base;
  std::uint8_t* __restrict st = g.status.data() + base;
  std::int32_t* cand = g.candidates.data();
  int x = 0;
#if defined(__SSE2__)
  {
    const __m128 half = _mm_set1_ps(0.5f), vr2 = _mm_set1_ps(rho2), vu = _mm_set1_ps(unit);
    const __m128 one = _mm_set1_ps(1.0f);
    const __m128i two = _mm_set1_epi8(2);
    __m128 vmax = _mm_setzero_ps();
    for (; x + 4 <= n; x += 4) {
      const __m128 a0 = _mm_loadu_ps(r0 + x), b0 = _mm_loadu_ps(r0 + x + 1);
      const __m128 a1 = _mm_loadu_ps(r1 + x), b1 = _mm_loadu_ps(r1 + x + 1);
      const __m128 c1 = _mm_sub_ps(b1, a0), c2 = _mm_sub_ps(b0, a1);
      const __m128 gx = _mm_mul_ps(half, _mm_add_ps(c1, c2));
      const __m128 gy = _mm_mul_ps(half, _mm_sub_ps(c1, c2));
      const __m128 m2 = _mm_add_ps(_mm_mul_ps(gx, gx), _mm_mul_ps(gy, gy));
      const __m128 def = _mm_cmpgt_ps(m2, vr2);
      const __m128 m = _mm_sqrt_ps(_mm_or_ps(_mm_and_ps(def, m2), _mm_andnot_ps(def, one)));
      const __m128 inv = _mm_div_ps(vu, m);
      const __m128 vx = _mm_and_ps(def, _mm_mul_ps(_mm_sub_ps(_mm_setzero_ps(), gy), inv));
      const __m128 vy = _mm_and_ps(def, _mm_mul_ps(gx, inv));
      const __m128 mm = _mm_and_ps(def, m);
      vmax = _mm_max_ps(vmax, mm);
      _mm_storeu_ps(mg + x, mm);
      const __m128i ix = _mm_cvtps_epi32(vx), iy = _mm_cvtps_epi32(vy);
      const __m128i packed =
          _mm_packs_epi32(_mm_unpacklo_epi32(ix, iy), _mm_unpackhi_epi32(ix, iy));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(u + 2 * x), packed);
      const __m128i d16 = _mm_packs_epi32(_mm_castps_si128(def), _mm_castps_si128(def));
      const __m128i d8 = _mm_packs_epi16(d16, d16);
      const int word = _mm_cvtsi128_si32(_mm_andnot_si128(d8, two));
      std::memcpy(st + x, &word, 4);
      // Branch-free compaction: the defined lanes' indices in lane order, then nc moves on by
      // their number (the buffer has 3 spare entries for the unused tail of a store).
      const int bits = _mm_movemask_ps(def);
      const __m128i lanes =
          _mm_load_si128(reinterpret_cast<const __m128i*>(lsd_compact_lanes[bits]));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(cand + nc),
                       _mm_add_epi32(lanes, _mm_set1_epi32(static_cast<int>(base) + x)));
      nc += static_cast<std::size_t>(lsd_compact_lanes[bits][4]);
    }
    float lanes[4];
    _mm_storeu_ps(lanes, vmax);
    for (float l : lanes) maxm = std::max(maxm, l);
  }
#endif
  for (; x < n; ++x) {
    const float c1 = r1[x + 1] - r0[x], c2 = r0[x + 1] - r1[x];
    const float gx = 0.5f * (c1 + c2), gy = 0.5f * (c1 - c2);
    const float m2 = gx * gx + gy * gy;
    const bool def = m2 > rho2;
    const float m = std::sqrt(def ? m2 : 1.0f);
    const float inv = unit / m;
    // Level-line direction (cos, sin) of atan2(gx, -gy), rounded to Q14.
    const float vx = def ? -gy * inv : 0.0f, vy = def ? gx * inv : 0.0f;
    u[2 * x] = static_cast<std::int16_t>(std::lrint(vx));
    u[2 * x + 1] = static_cast<std::int16_t>(std::lrint(vy));
    mg[x] = def ? m : 0.0f;
    st[x] = def ? lsd_unused : lsd_notdef;
    maxm = std::max(maxm, mg[x]);
    if (def) cand[nc++] = static_cast<std::int32_t>(base + static_cast<std::size_t>(x));
  }
  n_cand = nc;
  max_mag = maxm;
}

/// LSD §4.2 over the sub-sampled image `sub` (g.w x g.h, after prepare_grid): for every pixel
/// with x < w - 1 and y < h - 1, |g|, the level-line unit vector and whether it has an angle
/// (|g| > ρ = quant / sin τ, τ = angle_tolerance_deg); g.candidates lists the pixels with an
/// angle in raster order, g.max_mag is the largest |g|. The frame, the last row and the last
/// column keep the "no angle" that prepare_grid gave them.
inline void compute_gradient(const float* sub, double quant, double angle_tolerance_deg,
                             lsd_grid& g) {
  const int Ws = g.w, Hs = g.h, F = Ws + 2;
  const double tau = angle_tolerance_deg * constants<double>::deg_to_rad();
  const float rho = static_cast<float>(quant / std::sin(tau));
  const float rho2 = rho * rho;
  float maxm = 0;
  std::size_t nc = 0;
  for (int y = 0; y + 1 < Hs; ++y) {
    const float* r0 = sub + static_cast<std::size_t>(y) * Ws;
    const float* r1 = r0 + Ws;
    const std::size_t base = static_cast<std::size_t>(y + 1) * F + 1;
    gradient_row(r0, r1, Ws - 1, base, rho2, g, nc, maxm);
  }
  g.max_mag = maxm;
  g.n_defined = nc;
}

}  // namespace detail

}  // namespace doorgeom
