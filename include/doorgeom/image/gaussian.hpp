// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Separable Gaussian smoothing: the 5x5 low-pass that lsd-door-detection-indoor-vehicle §3.2
/// applies before LSD ("we use a 5x5 Gaussian low-pass filter to smooth the image"), for any odd
/// kernel size and sigma, on `image_view` of `uint8_t`, `uint16_t` and `float`.
///
/// Choices (the paper gives the size only):
/// - sigma <= 0 follows what OpenCV documents for `getGaussianKernel`, since the paper's
///   implementation is OpenCV's `GaussianBlur(5x5, sigma 0)`: sizes 3, 5 and 7 use the fixed
///   kernels [1 2 1]/4, [1 4 6 4 1]/16 and [1 3.5 7 9 7 3.5 1]/32 (5x5: binomial, sigma ~ 1);
///   other sizes use sigma = 0.3 ((ksize - 1) / 2 - 1) + 0.8.
/// - Borders are mirrored without repeating the edge pixel (... c b | a b c d ...), OpenCV's
///   default border.
/// - `uint8_t` is filtered in 16-bit integer arithmetic. The fixed 3- and 5-tap kernels (the
///   paper's 5x5) take an exact path: integer taps [1 2 1] / [1 4 6 4 1], both passes exact in
///   uint16, one rounding (half up) at the end, which is bit-identical to `cv::GaussianBlur`
///   (tested) and vectorises on plain SSE2. Other kernels are quantised to 8 fractional bits
///   (exact for the fixed 7-tap kernel; vertical pass first, horizontal tap products truncated),
///   which agrees with `cv::GaussianBlur` to +-1 grey level. `uint16_t` and `float` are filtered
///   in `float` and rounded / stored.
/// - Kernels of more than 64 taps are rejected for `uint8_t` (ksize <= 63).
/// - `float` NaN means "no data": a NaN pixel stays NaN, a valid pixel becomes the Gaussian
///   average of its *valid* neighbours (normalised convolution; exact, since numerator and
///   denominator are both separable).
///
/// `gaussian_blur(src, dst, params, workspace)` writes into a caller-owned view of the same size
/// and allocates nothing once the workspace has seen an image of that width.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom {

/// Parameters of the separable Gaussian low-pass.
struct gaussian_params {
  int ksize = 5;  ///< kernel size in pixels, odd >= 1 (5x5: lsd-door-detection §3.2)
  double sigma =
      0.0;  ///< standard deviation in pixels; <= 0: OpenCV's rule (file comment; not in the paper)

  /// Throws doorgeom::invalid_argument naming the first field out of range. The kernel is
  /// bounded (ksize <= 255, sigma <= 1000 px) so that no parameter asks for unbounded work.
  void validate() const {
    DOORGEOM_CHECK(ksize >= 1 && ksize <= 255 && ksize % 2 == 1,
                   "gaussian_params.ksize must be odd and in [1, 255]");
    DOORGEOM_CHECK(std::isfinite(sigma) && sigma <= 1000,
                   "gaussian_params.sigma must be finite and <= 1000");
  }
};

/// The sigma of the sampled Gaussian for `p` when it is not one of the fixed kernels.
inline double effective_sigma(const gaussian_params& p) noexcept {
  return p.sigma > 0 ? p.sigma : 0.3 * ((p.ksize - 1) * 0.5 - 1.0) + 0.8;
}

/// Normalised 1-D Gaussian kernel of `ksize` taps (odd): g_i ∝ exp(-(i - r)^2 / (2 sigma^2)),
/// r = (ksize - 1) / 2, sum 1; sigma <= 0 as in the file comment (fixed kernels for 3, 5, 7).
/// Throws when ksize is even or < 1.
inline std::vector<double> gaussian_kernel(int ksize, double sigma) {
  DOORGEOM_CHECK(ksize >= 1 && ksize % 2 == 1, "gaussian_kernel: ksize must be odd and >= 1");
  if (!(sigma > 0) && ksize <= 7) {
    switch (ksize) {
      case 1:
        return {1.0};
      case 3:
        return {0.25, 0.5, 0.25};
      case 5:
        return {0.0625, 0.25, 0.375, 0.25, 0.0625};
      default:
        return {0.03125, 0.109375, 0.21875, 0.28125, 0.21875, 0.109375, 0.03125};
    }
  }
  gaussian_params p{ksize, sigma};
  const double s = effective_sigma(p);
  DOORGEOM_CHECK(s > 0 && std::isfinite(s), "gaussian_kernel: sigma must be finite");
  std::vector<double> k(static_cast<std::size_t>(ksize));
  const int r = ksize / 2;
  double sum = 0;
  for (int i = 0; i < ksize; ++i) {
    const double d = i - r;
    k[static_cast<std::size_t>(i)] = std::exp(-d * d / (2 * s * s));
    sum += k[static_cast<std::size_t>(i)];
  }
  for (double& v : k) v /= sum;
  return k;
}

/// Reusable buffers of `gaussian_blur`.
struct gaussian_workspace {
  std::vector<float> kernel_f;
  std::vector<std::uint32_t> kernel_q;  ///< Q8 kernel for uint8 input
  std::vector<float> row_f, acc_f, num_f, den_f;
  std::vector<std::uint16_t> row_q, acc_q;
  std::vector<float> tmp_f, tmp_w;  ///< horizontal pass, float paths
  int cached_ksize = -1;
  double cached_sigma = -1;
};

namespace detail {

/// Mirror an index into [0, n) without repeating the edge (reflect-101); n >= 1.
inline int reflect101(int i, int n) noexcept {
  if (n == 1) return 0;
  while (i < 0 || i >= n) {
    if (i < 0) i = -i;
    if (i >= n) i = 2 * n - 2 - i;
  }
  return i;
}

inline void prepare_gaussian_kernel(const gaussian_params& p, gaussian_workspace& ws) {
  if (ws.cached_ksize == p.ksize && ws.cached_sigma == p.sigma) return;
  const std::vector<double> k = gaussian_kernel(p.ksize, p.sigma);
  ws.kernel_f.assign(k.begin(), k.end());
  // Quantise to Q8 (sum 256): round each tap, then put the remainder on the centre tap.
  ws.kernel_q.resize(k.size());
  std::int64_t sum = 0;
  for (std::size_t i = 0; i < k.size(); ++i) {
    ws.kernel_q[i] = static_cast<std::uint32_t>(std::llround(k[i] * 256.0));
    sum += ws.kernel_q[i];
  }
  ws.kernel_q[k.size() / 2] = static_cast<std::uint32_t>(
      static_cast<std::int64_t>(ws.kernel_q[k.size() / 2]) + (256 - sum));
  ws.cached_ksize = p.ksize;
  ws.cached_sigma = p.sigma;
}

template <class T>
inline void fill_padded_row(const T* src, int w, int r, T* pad) noexcept {
  for (int x = 0; x < w; ++x) pad[x + r] = src[x];
  for (int i = 1; i <= r; ++i) {
    pad[r - i] = src[reflect101(-i, w)];
    pad[r + w - 1 + i] = src[reflect101(w - 1 + i, w)];
  }
}

// uint8 in 16-bit fixed point (8 lanes per SSE2 register): kernel in Q8 (taps sum to 256; the
// fixed kernels of sizes 3, 5, 7 are exact in Q8). Vertical pass: sum of Q8 x 8-bit in uint16
// (max 255 * 256 < 2^16). Horizontal pass over a mirrored row: sum of the high halves of
// Q8-value x Q16-tap products (one unsigned high multiply per tap, truncation < 1/256 level per
// tap), then rounded to 8 bits.
inline void gaussian_u8(image_view<const std::uint8_t> src, image_view<std::uint8_t> dst,
                        gaussian_workspace& ws) {
  const int w = src.width(), h = src.height(), K = static_cast<int>(ws.kernel_q.size()), r = K / 2;
  std::uint16_t kq8[64], kq16[64];
  for (int k = 0; k < K; ++k) {
    kq8[k] = static_cast<std::uint16_t>(ws.kernel_q[static_cast<std::size_t>(k)]);
    kq16[k] = static_cast<std::uint16_t>(
        std::min<std::uint32_t>(65535u, ws.kernel_q[static_cast<std::size_t>(k)] << 8));
  }
  ws.row_q.resize(static_cast<std::size_t>(w + 2 * r));
  ws.acc_q.resize(static_cast<std::size_t>(w));
  std::uint16_t* __restrict pad = ws.row_q.data();
  std::uint16_t* __restrict acc = ws.acc_q.data();
  for (int y = 0; y < h; ++y) {
    std::uint16_t* __restrict v = pad + r;
    {
      const std::uint8_t* __restrict s = src.row(reflect101(y - r, h));
      const std::uint16_t k0 = kq8[0];
      for (int x = 0; x < w; ++x) v[x] = static_cast<std::uint16_t>(k0 * s[x]);
    }
    for (int k = 1; k < K; ++k) {
      const std::uint8_t* __restrict s = src.row(reflect101(y - r + k, h));
      const std::uint16_t kk = kq8[k];
      for (int x = 0; x < w; ++x) v[x] = static_cast<std::uint16_t>(v[x] + kk * s[x]);
    }
    for (int i = 1; i <= r; ++i) {
      pad[r - i] = v[reflect101(-i, w)];
      pad[r + w - 1 + i] = v[reflect101(w - 1 + i, w)];
    }
    for (int x = 0; x < w; ++x) acc[x] = 128;
    for (int k = 0; k < K; ++k) {
      const std::uint16_t* __restrict a = pad + k;
      const std::uint32_t kk = kq16[k];
      for (int x = 0; x < w; ++x)
        acc[x] =
            static_cast<std::uint16_t>(acc[x] + ((static_cast<std::uint32_t>(a[x]) * kk) >> 16));
    }
    std::uint8_t* __restrict d = dst.row(y);
    for (int x = 0; x < w; ++x) d[x] = static_cast<std::uint8_t>(acc[x] >> 8);
  }
}

// uint8, exact small-integer path: taps t_k = kernel_q[k] / 2^(8 - b) are integers summing to
// S = 2^b with S <= 16 (the fixed 3- and 5-tap kernels: [1 2 1]/4, [1 4 6 4 1]/16). Both passes are
// exact in uint16 (vertical: <= 255 S; horizontal: <= 255 S^2 + S^2 / 2 < 2^16), and the result is
// the exactly rounded (half up) value sum_ij t_i t_j p_ij / S^2, which is what cv::GaussianBlur's
// bit-exact fixed-point path computes for these kernels. Symmetric taps, contiguous rows, no
// branches in the inner loops: GCC -O3 vectorises both passes on plain SSE2.
template <int R>
inline void gaussian_u8_small(image_view<const std::uint8_t> src, image_view<std::uint8_t> dst,
                              gaussian_workspace& ws, const std::uint16_t* taps, int shift) {
  constexpr int K = 2 * R + 1;
  const int w = src.width(), h = src.height();
  std::uint16_t t[K];
  for (int k = 0; k < K; ++k) t[k] = taps[k];
  const std::uint16_t half = static_cast<std::uint16_t>(1u << (shift - 1));
  ws.row_q.resize(static_cast<std::size_t>(w + 2 * R));
  std::uint16_t* __restrict pad = ws.row_q.data();
  std::uint16_t* __restrict v = pad + R;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* rows[K];
    for (int k = 0; k < K; ++k) rows[k] = src.row(reflect101(y - R + k, h));
    {
      const std::uint8_t* __restrict c = rows[R];
      const std::uint16_t tc = t[R];
      for (int x = 0; x < w; ++x) v[x] = static_cast<std::uint16_t>(tc * c[x]);
    }
    for (int k = 0; k < R; ++k) {
      const std::uint8_t* __restrict a = rows[k];
      const std::uint8_t* __restrict b = rows[K - 1 - k];
      const std::uint16_t tk = t[k];
      for (int x = 0; x < w; ++x)
        v[x] = static_cast<std::uint16_t>(v[x] + tk * static_cast<std::uint16_t>(a[x] + b[x]));
    }
    for (int i = 1; i <= R; ++i) {
      pad[R - i] = v[reflect101(-i, w)];
      pad[R + w - 1 + i] = v[reflect101(w - 1 + i, w)];
    }
    std::uint8_t* __restrict d = dst.row(y);
    if constexpr (R == 1) {
      const std::uint16_t t0 = t[0], t1 = t[1];
      for (int x = 0; x < w; ++x)
        d[x] = static_cast<std::uint8_t>(
            static_cast<std::uint16_t>(t1 * v[x] + t0 * (pad[x] + pad[x + 2]) + half) >> shift);
    } else {
      const std::uint16_t t0 = t[0], t1 = t[1], t2 = t[2];
      for (int x = 0; x < w; ++x)
        d[x] = static_cast<std::uint8_t>(
            static_cast<std::uint16_t>(t2 * v[x] + t1 * (pad[x + 1] + pad[x + 3]) +
                                       t0 * (pad[x] + pad[x + 4]) + half) >>
            shift);
    }
  }
}

/// The exact small-integer form of the Q8 kernel when it exists (file comment of
/// gaussian_u8_small): taps out, returns the final shift 2b, or 0 when not applicable.
inline int small_integer_kernel(const gaussian_workspace& ws, std::uint16_t* taps) noexcept {
  const int K = static_cast<int>(ws.kernel_q.size());
  if (K != 3 && K != 5) return 0;
  for (int b = 1; b <= 4; ++b) {
    const std::uint32_t unit = 1u << (8 - b);
    bool ok = true;
    for (int k = 0; k < K && ok; ++k)
      ok = ws.kernel_q[static_cast<std::size_t>(k)] % unit == 0 &&
           ws.kernel_q[static_cast<std::size_t>(k)] ==
               ws.kernel_q[static_cast<std::size_t>(K - 1 - k)];
    if (!ok) continue;
    for (int k = 0; k < K; ++k)
      taps[k] = static_cast<std::uint16_t>(ws.kernel_q[static_cast<std::size_t>(k)] / unit);
    return 2 * b;
  }
  return 0;
}

template <class T>
inline T store_pixel(float v) noexcept {
  if constexpr (std::is_same<T, float>::value) {
    return v;
  } else {
    return static_cast<T>(std::min(65535.0f, std::max(0.0f, v + 0.5f)));
  }
}

// uint16 and NaN-free float: float arithmetic, same structure as the uint8 path.
template <class T>
inline void gaussian_float(image_view<const T> src, image_view<T> dst, gaussian_workspace& ws) {
  const int w = src.width(), h = src.height(), K = static_cast<int>(ws.kernel_f.size()), r = K / 2;
  const float* kf = ws.kernel_f.data();
  ws.row_f.resize(static_cast<std::size_t>(w + 2 * r));
  ws.tmp_f.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  ws.acc_f.resize(static_cast<std::size_t>(w));
  float* pad = ws.row_f.data();
  for (int y = 0; y < h; ++y) {
    const T* s = src.row(y);
    for (int x = 0; x < w; ++x) pad[x + r] = static_cast<float>(s[x]);
    for (int i = 1; i <= r; ++i) {
      pad[r - i] = static_cast<float>(s[reflect101(-i, w)]);
      pad[r + w - 1 + i] = static_cast<float>(s[reflect101(w - 1 + i, w)]);
    }
    float* t = ws.tmp_f.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) t[x] = kf[r] * pad[x + r];
    for (int k = 0; k < r; ++k) {
      const float kk = kf[k];
      const float* a = pad + k;
      const float* b = pad + (K - 1 - k);
      for (int x = 0; x < w; ++x) t[x] += kk * (a[x] + b[x]);
    }
  }
  float* acc = ws.acc_f.data();
  for (int y = 0; y < h; ++y) {
    const float* c = ws.tmp_f.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) acc[x] = kf[r] * c[x];
    for (int k = 0; k < r; ++k) {
      const float* a = ws.tmp_f.data() + static_cast<std::size_t>(reflect101(y - r + k, h)) *
                                             static_cast<std::size_t>(w);
      const float* b = ws.tmp_f.data() + static_cast<std::size_t>(reflect101(y + r - k, h)) *
                                             static_cast<std::size_t>(w);
      const float kk = kf[k];
      for (int x = 0; x < w; ++x) acc[x] += kk * (a[x] + b[x]);
    }
    T* d = dst.row(y);
    for (int x = 0; x < w; ++x) d[x] = store_pixel<T>(acc[x]);
  }
}

// float with NaN: normalised convolution over the valid pixels; NaN inputs stay NaN.
inline void gaussian_float_nan(image_view<const float> src, image_view<float> dst,
                               gaussian_workspace& ws) {
  const int w = src.width(), h = src.height(), K = static_cast<int>(ws.kernel_f.size()), r = K / 2;
  const float* kf = ws.kernel_f.data();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  ws.tmp_f.resize(n);
  ws.tmp_w.resize(n);
  ws.num_f.resize(static_cast<std::size_t>(w));
  ws.den_f.resize(static_cast<std::size_t>(w));
  for (int y = 0; y < h; ++y) {
    const float* s = src.row(y);
    float* t = ws.tmp_f.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    float* tw = ws.tmp_w.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) {
      float num = 0, den = 0;
      for (int k = 0; k < K; ++k) {
        const float v = s[reflect101(x - r + k, w)];
        if (!std::isnan(v)) {
          num += kf[k] * v;
          den += kf[k];
        }
      }
      t[x] = num;
      tw[x] = den;
    }
  }
  for (int y = 0; y < h; ++y) {
    float* num = ws.num_f.data();
    float* den = ws.den_f.data();
    std::fill(num, num + w, 0.0f);
    std::fill(den, den + w, 0.0f);
    for (int k = 0; k < K; ++k) {
      const std::size_t off =
          static_cast<std::size_t>(reflect101(y - r + k, h)) * static_cast<std::size_t>(w);
      const float* a = ws.tmp_f.data() + off;
      const float* b = ws.tmp_w.data() + off;
      for (int x = 0; x < w; ++x) {
        num[x] += kf[k] * a[x];
        den[x] += kf[k] * b[x];
      }
    }
    const float* s = src.row(y);
    float* d = dst.row(y);
    for (int x = 0; x < w; ++x)
      d[x] = (std::isnan(s[x]) || !(den[x] > 0)) ? std::numeric_limits<float>::quiet_NaN()
                                                 : num[x] / den[x];
  }
}

}  // namespace detail

/// Gaussian low-pass of `src` into `dst` (same size; may not alias `src`), separable with the
/// kernel of `gaussian_kernel(params.ksize, params.sigma)` (lsd-door-detection §3.2).
/// Types: `uint8_t`, `uint16_t`, `float` (NaN = no data, see the file comment).
/// Throws when the sizes differ or ksize is even or < 1. A 0x0 image is a no-op.
template <class T>
inline void gaussian_blur(image_view<const T> src, image_view<T> dst, const gaussian_params& params,
                          gaussian_workspace& ws) {
  static_assert(std::is_same<T, std::uint8_t>::value || std::is_same<T, std::uint16_t>::value ||
                    std::is_same<T, float>::value,
                "doorgeom: gaussian_blur supports uint8_t, uint16_t and float");
  params.validate();
  DOORGEOM_CHECK(src.width() == dst.width() && src.height() == dst.height(),
                 "gaussian_blur: dst must have the size of src");
  DOORGEOM_CHECK((!std::is_same<T, std::uint8_t>::value || params.ksize <= 63),
                 "gaussian_blur: params.ksize must be <= 63 for uint8_t images");
  detail::prepare_gaussian_kernel(params, ws);
  if (src.empty()) return;
  if constexpr (std::is_same<T, std::uint8_t>::value) {
    std::uint16_t taps[5];
    const int shift = detail::small_integer_kernel(ws, taps);
    if (shift > 0 && params.ksize == 3)
      detail::gaussian_u8_small<1>(src, dst, ws, taps, shift);
    else if (shift > 0)
      detail::gaussian_u8_small<2>(src, dst, ws, taps, shift);
    else
      detail::gaussian_u8(src, dst, ws);
  } else if constexpr (std::is_same<T, float>::value) {
    bool has_nan = false;
    for (int y = 0; y < src.height() && !has_nan; ++y) {
      const float* s = src.row(y);
      for (int x = 0; x < src.width(); ++x) has_nan |= std::isnan(s[x]);
    }
    if (has_nan)
      detail::gaussian_float_nan(src, dst, ws);
    else
      detail::gaussian_float<float>(src, dst, ws);
  } else {
    detail::gaussian_float<T>(src, dst, ws);
  }
}

/// Convenience overload: returns a new image (allocates).
template <class T>
[[nodiscard]] inline image<T> gaussian_blur(image_view<const T> src,
                                            const gaussian_params& params = {}) {
  image<T> out(src.width(), src.height());
  gaussian_workspace ws;
  gaussian_blur<T>(src, out.view(), params, ws);
  return out;
}

}  // namespace doorgeom
