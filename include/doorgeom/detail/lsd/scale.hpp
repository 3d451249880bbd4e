// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD step 1, Gaussian sub-sampling (Grompone von Gioi et al., "LSD: a Line Segment Detector",
/// IPOL 2012, §4.1): the input is resampled by the scale S after a Gaussian of sigma = Σ / S
/// (truncated where it falls below 1e-3 of its peak, borders half-sample mirrored), separably: a
/// vertical pass over full input rows, then a horizontal pass with contiguous taps. S = 1 copies
/// the input. SSE2 paths compute the same operations in the same order as the scalar loops next
/// to them. Internal (namespace doorgeom::detail), used by image/lsd.hpp.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "doorgeom/core/image_view.hpp"

namespace doorgeom {

namespace detail {

/// Buffers and cached geometry of the sub-sampling.
struct lsd_scale {
  std::vector<float> kernel_x, kernel_y;   ///< taps of every output sample, [output][tap]
  std::vector<float> kernel_x4;            ///< kernel_x regrouped per 4 outputs: [group][tap][lane]
  std::vector<std::int32_t> tap_x, tap_y;  ///< mirrored source index of every tap
  std::vector<std::int32_t> start_x, start_y;  ///< unmirrored index of the first tap
  std::vector<float> vertical;                 ///< vertical pass, rows padded by mirrored samples
  std::vector<float> sub;                      ///< the sub-sampled image, sub_w x sub_h
  std::vector<float> row_cache;  ///< 8 input rows converted to float (7-tap vertical pass)
  int in_w = -1, in_h = -1, sub_w = 0, sub_h = 0, kernel_taps = 0;  ///< kernel_taps 0: S = 1
  bool x_phase_0134 = false;  ///< every group of 4 outputs starts at offsets 0, 1, 3, 4 (S = 0.8)
  double cached_scale = -1, cached_sigma_scale = -1;
};

/// Half-sample symmetric index: ... c b a | a b c ..., period 2 n.
inline int lsd_mirror(int j, int n) noexcept {
  const long period = 2L * n;
  long m = j % period;
  if (m < 0) m += period;
  if (m >= n) m = period - 1 - m;
  return static_cast<int>(m);
}

/// §4.1's kernel of every output sample i of one axis: the Gaussian of `sigma` centred on the
/// input coordinate i / S, 2 half + 1 taps normalised to sum 1. idx: the mirrored source index of
/// every tap; start: the first tap's unmirrored index.
inline void build_subsampling_kernel(int n_in, int n_out, double scale, double sigma, int half,
                                     std::vector<float>& k, std::vector<std::int32_t>& idx,
                                     std::vector<std::int32_t>& start) {
  const int taps = 2 * half + 1;
  k.resize(static_cast<std::size_t>(n_out) * static_cast<std::size_t>(taps));
  idx.resize(k.size());
  start.resize(static_cast<std::size_t>(n_out));
  for (int i = 0; i < n_out; ++i) {
    const double xs = i / scale;
    const double xc = std::floor(xs + 0.5);
    double sum = 0;
    for (int t = 0; t < taps; ++t) {
      const double d = (t - half) - (xs - xc);
      const double g = std::exp(-d * d / (2 * sigma * sigma));
      k[static_cast<std::size_t>(i) * taps + t] = static_cast<float>(g);
      sum += g;
      idx[static_cast<std::size_t>(i) * taps + t] =
          static_cast<std::int32_t>(lsd_mirror(static_cast<int>(xc) - half + t, n_in));
    }
    start[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(xc) - half;
    for (int t = 0; t < taps; ++t)
      k[static_cast<std::size_t>(i) * taps + t] =
          static_cast<float>(k[static_cast<std::size_t>(i) * taps + t] / sum);
  }
}

/// kernel_x regrouped per 4 outputs, and whether every group starts at offsets 0, 1, 3, 4.
inline void build_grouped_kernel(lsd_scale& s) {
  const int K = s.kernel_taps, groups = s.sub_w / 4;
  s.kernel_x4.resize(static_cast<std::size_t>(groups) * static_cast<std::size_t>(K) * 4);
  for (int g = 0; g < groups; ++g)
    for (int t = 0; t < K; ++t)
      for (int l = 0; l < 4; ++l)
        s.kernel_x4[(static_cast<std::size_t>(g) * K + t) * 4 + l] =
            s.kernel_x[static_cast<std::size_t>(4 * g + l) * K + t];
  bool ok = true;
  for (int g = 0; 4 * g + 3 < s.sub_w; ++g) {
    const std::int32_t* st = s.start_x.data() + 4 * g;
    ok = ok && st[1] - st[0] == 1 && st[2] - st[0] == 3 && st[3] - st[0] == 4;
  }
  s.x_phase_0134 = ok;
}

/// §4.1 geometry for a w x h input: the sub-sampled size ceil(w S) x ceil(h S) and the kernels
/// of sigma = Σ / S, half-width ceil(sigma sqrt(2 ln 1000)) (the Gaussian down to 1e-3 of its
/// peak). Cached: returns true when the geometry changed and the image is not empty, i.e. when
/// the buffers sized by the sub-sampled image must be sized again.
inline bool prepare_scale(lsd_scale& s, int w, int h, double scale, double sigma_scale) {
  if (s.in_w == w && s.in_h == h && s.cached_scale == scale && s.cached_sigma_scale == sigma_scale)
    return false;
  s.in_w = w;
  s.in_h = h;
  s.cached_scale = scale;
  s.cached_sigma_scale = sigma_scale;
  if (w == 0 || h == 0) {
    s.sub_w = s.sub_h = 0;
    return false;
  }
  if (scale < 1.0) {
    s.sub_w = static_cast<int>(std::ceil(w * scale));
    s.sub_h = static_cast<int>(std::ceil(h * scale));
    const double sigma = sigma_scale / scale;
    const int half = static_cast<int>(std::ceil(sigma * std::sqrt(2.0 * std::log(1000.0))));
    s.kernel_taps = 2 * half + 1;
    build_subsampling_kernel(w, s.sub_w, scale, sigma, half, s.kernel_x, s.tap_x, s.start_x);
    build_grouped_kernel(s);
    build_subsampling_kernel(h, s.sub_h, scale, sigma, half, s.kernel_y, s.tap_y, s.start_y);
    // + 8: the 4-output horizontal pass loads 8 samples per output (7 used).
    s.vertical.resize(
        static_cast<std::size_t>(s.sub_h) * static_cast<std::size_t>(w + 2 * half + 2) + 8);
    s.row_cache.resize(8 * static_cast<std::size_t>(w));
  } else {
    s.sub_w = w;
    s.sub_h = h;
    s.kernel_taps = 0;
  }
  s.sub.resize(static_cast<std::size_t>(s.sub_w) * static_cast<std::size_t>(s.sub_h));
  return true;
}

/// One row v[0..w) of §4.1's vertical pass: sum over taps t of ky[t] i(x, iy[t]), the taps
/// accumulated in order from 0. `row(t)` is the input row of tap t (of type R: converted to float
/// or not), called once per tap in tap order.
template <int KC, class R, class RowFn>
inline void vertical_row(float* __restrict v, int w, int K, const float* ky, RowFn row) {
  if constexpr (KC == 7) {
    // All taps in registers, one pass over x, the same operations in the same order as the
    // general loop below.
    const R* __restrict s0 = row(0);
    const R* __restrict s1 = row(1);
    const R* __restrict s2 = row(2);
    const R* __restrict s3 = row(3);
    const R* __restrict s4 = row(4);
    const R* __restrict s5 = row(5);
    const R* __restrict s6 = row(6);
    const float k0 = ky[0], k1 = ky[1], k2 = ky[2], k3 = ky[3], k4 = ky[4], k5 = ky[5], k6 = ky[6];
    for (int x = 0; x < w; ++x) {
      float a = k0 * static_cast<float>(s0[x]);
      a += k1 * static_cast<float>(s1[x]);
      a += k2 * static_cast<float>(s2[x]);
      a += k3 * static_cast<float>(s3[x]);
      a += k4 * static_cast<float>(s4[x]);
      a += k5 * static_cast<float>(s5[x]);
      a += k6 * static_cast<float>(s6[x]);
      v[x] = a;
    }
  } else {
    {
      const R* __restrict s = row(0);
      const float k0 = ky[0];
      for (int x = 0; x < w; ++x) v[x] = k0 * static_cast<float>(s[x]);
    }
    for (int t = 1; t < K; ++t) {
      const R* __restrict s = row(t);
      const float kt = ky[t];
      for (int x = 0; x < w; ++x) v[x] += kt * static_cast<float>(s[x]);
    }
  }
}

/// §4.1's vertical pass into s.vertical, each row padded by half + 1 mirrored samples per side.
/// Integer input, 7 taps: each input row is converted to float once, into slot (row mod 8) of a
/// row cache (the 7 taps of an output row are 7 distinct rows within a range of 7, so their slots
/// differ); float(i) is the same value either way.
template <class T>
inline void vertical_pass(image_view<const T> img, lsd_scale& s) {
  const int w = img.width(), K = s.kernel_taps, half = K / 2;
  const int pw = w + 2 * half + 2;  // one spare sample per side: x_c can reach w
  int tag[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
  constexpr bool cache_rows = !std::is_same<T, float>::value;
  auto float_row = [&](int r) -> const float* {
    float* slot =
        s.row_cache.data() + static_cast<std::size_t>(r & 7) * static_cast<std::size_t>(w);
    if (tag[r & 7] != r) {
      tag[r & 7] = r;
      const T* __restrict src = img.row(r);
      for (int x = 0; x < w; ++x) slot[x] = static_cast<float>(src[x]);
    }
    return slot;
  };
  for (int j = 0; j < s.sub_h; ++j) {
    float* __restrict v = s.vertical.data() + static_cast<std::size_t>(j) * pw + half + 1;
    const float* ky = s.kernel_y.data() + static_cast<std::size_t>(j) * K;
    const std::int32_t* iy = s.tap_y.data() + static_cast<std::size_t>(j) * K;
    auto input_row = [&](int t) { return img.row(iy[t]); };
    if (K == 7 && cache_rows)
      vertical_row<7, float>(v, w, K, ky, [&](int t) { return float_row(iy[t]); });
    else if (K == 7)
      vertical_row<7, T>(v, w, K, ky, input_row);
    else
      vertical_row<0, T>(v, w, K, ky, input_row);
    for (int i = 1; i <= half + 1; ++i) {  // half-sample symmetric, as the kernel indices
      v[-i] = v[lsd_mirror(-i, w)];
      v[w - 1 + i] = v[lsd_mirror(w - 1 + i, w)];
    }
  }
}

#if defined(__SSE2__)
/// Outputs [i, ...) of one row of §4.1's horizontal pass with 7 taps, four per step, SSE2. Scale
/// 0.8 (s.x_phase_0134): the four outputs of a group start at b, b + 1, b + 3, b + 4, so tap t's
/// samples are lanes 0, 1 of the load at b + t and lanes 0, 1 of the load at b + t + 3 (one shuffle
/// instead of a transpose). Otherwise each output's 8 consecutive samples are loaded and
/// transposed to tap-major order. Each lane performs the operations of the one-output loop of
/// horizontal_pass in the same order (0 + k0 s0 + k1 s1 + ...): the same result. Returns the
/// next output.
inline int horizontal_row_sse7(const lsd_scale& s, const float* v, float* d) {
  const int K = 7, Ws = s.sub_w;
  const std::int32_t* start = s.start_x.data();
  int i = 0;
  const float* __restrict k4 = s.kernel_x4.data();
  if (s.x_phase_0134) {
    for (; i + 4 <= Ws; i += 4, k4 += 4 * K) {
      const float* b = v + start[i];
      const __m128 l0 = _mm_loadu_ps(b), l1 = _mm_loadu_ps(b + 1), l2 = _mm_loadu_ps(b + 2);
      const __m128 l3 = _mm_loadu_ps(b + 3), l4 = _mm_loadu_ps(b + 4), l5 = _mm_loadu_ps(b + 5);
      const __m128 l6 = _mm_loadu_ps(b + 6), l7 = _mm_loadu_ps(b + 7), l8 = _mm_loadu_ps(b + 8);
      const __m128 l9 = _mm_loadu_ps(b + 9);
      constexpr int lo2 = _MM_SHUFFLE(1, 0, 1, 0);
      __m128 a = _mm_setzero_ps();
      a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4), _mm_shuffle_ps(l0, l3, lo2)));
      a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 4), _mm_shuffle_ps(l1, l4, lo2)));
      a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 8), _mm_shuffle_ps(l2, l5, lo2)));
      a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 12), _mm_shuffle_ps(l3, l6, lo2)));
      a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 16), _mm_shuffle_ps(l4, l7, lo2)));
      a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 20), _mm_shuffle_ps(l5, l8, lo2)));
      a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 24), _mm_shuffle_ps(l6, l9, lo2)));
      _mm_storeu_ps(d + i, a);
    }
  }
  for (; i + 4 <= Ws; i += 4, k4 += 4 * K) {
    const float* q0 = v + start[i];
    const float* q1 = v + start[i + 1];
    const float* q2 = v + start[i + 2];
    const float* q3 = v + start[i + 3];
    __m128 r0 = _mm_loadu_ps(q0), r1 = _mm_loadu_ps(q1), r2 = _mm_loadu_ps(q2),
           r3 = _mm_loadu_ps(q3);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    __m128 h0 = _mm_loadu_ps(q0 + 4), h1 = _mm_loadu_ps(q1 + 4), h2 = _mm_loadu_ps(q2 + 4),
           h3 = _mm_loadu_ps(q3 + 4);
    _MM_TRANSPOSE4_PS(h0, h1, h2, h3);
    __m128 a = _mm_setzero_ps();
    a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4), r0));
    a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 4), r1));
    a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 8), r2));
    a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 12), r3));
    a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 16), h0));
    a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 20), h1));
    a = _mm_add_ps(a, _mm_mul_ps(_mm_loadu_ps(k4 + 24), h2));
    (void)h3;
    _mm_storeu_ps(d + i, a);
  }
  return i;
}
#endif

/// §4.1's horizontal pass: output sample i of row j is sum over taps t of kx_i[t] v_j(start_i +
/// t), accumulated in order from t = 0, into s.sub.
template <int KC>
inline void horizontal_pass(lsd_scale& s, int w) {
  const int K = KC > 0 ? KC : s.kernel_taps, half = K / 2, Ws = s.sub_w, Hs = s.sub_h;
  const int pw = w + 2 * half + 2;
  for (int j = 0; j < Hs; ++j) {
    const float* __restrict v = s.vertical.data() + static_cast<std::size_t>(j) * pw + half + 1;
    float* __restrict d = s.sub.data() + static_cast<std::size_t>(j) * Ws;
    const float* __restrict kx = s.kernel_x.data();
    const std::int32_t* start = s.start_x.data();
    int i = 0;
#if defined(__SSE2__)
    if constexpr (KC == 7) {
      i = horizontal_row_sse7(s, v, d);
      kx += static_cast<std::size_t>(i) * K;
    }
#endif
    // Four outputs at a time: four independent accumulation chains (each in the order of the
    // one-output loop below, so the result is the same).
    for (; i + 4 <= Ws; i += 4, kx += 4 * K) {
      const float* __restrict q0 = v + start[i];
      const float* __restrict q1 = v + start[i + 1];
      const float* __restrict q2 = v + start[i + 2];
      const float* __restrict q3 = v + start[i + 3];
      const float* __restrict k0 = kx;
      const float* __restrict k1 = kx + K;
      const float* __restrict k2 = kx + 2 * K;
      const float* __restrict k3 = kx + 3 * K;
      float a0 = 0, a1 = 0, a2 = 0, a3 = 0;
      for (int t = 0; t < K; ++t) {
        a0 += k0[t] * q0[t];
        a1 += k1[t] * q1[t];
        a2 += k2[t] * q2[t];
        a3 += k3[t] * q3[t];
      }
      d[i] = a0;
      d[i + 1] = a1;
      d[i + 2] = a2;
      d[i + 3] = a3;
    }
    for (; i < Ws; ++i, kx += K) {
      const float* src = v + start[i];
      float acc = 0;
      for (int t = 0; t < K; ++t) acc += kx[t] * src[t];
      d[i] = acc;
    }
  }
}

/// LSD §4.1: the sub-sampled image s.sub (s.sub_w x s.sub_h) of `img`, after prepare_scale: the
/// Gaussian of sigma = Σ / S sampled at the input coordinates i / S, or the input as float when
/// S = 1.
template <class T>
inline void gaussian_subsample(image_view<const T> img, lsd_scale& s) {
  const int w = img.width(), Ws = s.sub_w, Hs = s.sub_h;
  float* sub = s.sub.data();
  if (s.kernel_taps == 0) {
    for (int y = 0; y < Hs; ++y) {
      const T* src = img.row(y);
      float* d = sub + static_cast<std::size_t>(y) * Ws;
      for (int x = 0; x < Ws; ++x) d[x] = static_cast<float>(src[x]);
    }
    return;
  }
  vertical_pass(img, s);
  if (s.kernel_taps == 7)
    horizontal_pass<7>(s, w);
  else
    horizontal_pass<0>(s, w);
}

}  // namespace detail

}  // namespace doorgeom
