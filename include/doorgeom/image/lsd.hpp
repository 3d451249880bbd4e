// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD, a line segment detector with a false-detection control (von Gioi, Jakubowicz, Morel and
/// Randall, "LSD: A Fast Line Segment Detector with a False Detection Control", IEEE TPAMI 32(4),
/// 2010, and "LSD: a Line Segment Detector", IPOL 2 (2012) 35-55), the detector of
/// lsd-door-detection-indoor-vehicle §3.2-3.3. Written for doorgeom from the published algorithm.
///
/// The algorithm (section numbers of the IPOL description):
/// 1. Gaussian sub-sampling (§4.1): the image is resampled by `scale` S = 0.8 after a Gaussian
///    of sigma = Σ / S, Σ = `sigma_scale` = 0.6 (kernel truncated where it falls below 1e-3 of its
///    peak; borders mirrored). S = 1 skips the filter.
/// 2. Gradient (§4.2) on 2x2 windows: g_x = (B + D - A - C) / 2, g_y = (C + D - A - B) / 2 for
///    A = i(x, y), B = i(x+1, y), C = i(x, y+1), D = i(x+1, y+1), located at (x + 0.5, y + 0.5).
///    The level-line angle is atan2(g_x, -g_y). Pixels with |g| <= ρ = q / sin τ (q = `quant` =
///    2, τ = `angle_tolerance_deg` = 22.5°) are "no angle" (NOTDEF), as are the last row and
///    column.
/// 3. Pseudo-ordering (§4.3): pixels are visited by decreasing |g| in `n_bins` = 1024 bins over
///    [0, max |g|] (raster order within a bin).
/// 4. Region growing (§4.4): from each unused seed, 8-connected unused pixels whose level-line
///    angle is within τ of the region angle θ_r join; θ_r is the direction of the sum of the
///    members' unit level-line vectors, updated after each join.
/// 5. Rectangle approximation (§4.5): centre = |g|-weighted centroid, direction = principal axis
///    of the |g|-weighted second moments, oriented along θ_r; length and width cover the pixels.
/// 6. NFA (§4.6): with n pixels in the rectangle, k of them aligned with its direction up to
///    p π, NFA = N_T · B(n, k, p), B the binomial tail, N_T = 11 (N M)^{5/2} for an N x M
///    (sub-sampled) image. The region is kept when -log10 NFA > `log_eps` = 0 (ε = 1).
/// 7. Refinement (§4.7): when the density k_region / (length · width) < D = 0.7, the region is
///    regrown from its seed with τ' = 2 x the standard deviation of the angles near the seed,
///    then, while the density is still below D, shrunk to a radius 0.75 x smaller around the
///    seed. Regions with fewer than -log10 N_T / log10 p pixels are dropped before step 5.
/// 8. Rectangle improvement (§4.8) when NFA is not yet below ε: finer precisions p/2, ..., p/32,
///    thinner rectangles (-0.5 px), each side moved in by 0.5 px, finer precisions again.
///
/// doorgeom's engineering choices (results as the algorithm above; documented and tested):
/// - Angles are never computed per pixel: each pixel keeps its unit level-line vector u, and
///   "angle within t of θ" is tested as u · v >= cos t (v the unit direction, or the region's
///   running sum s via (u · s)^2 >= cos^2 t |s|^2), which is the same test without atan2.
/// - SSE2 paths (x86-64; any other target uses the scalar loops next to them) for the
///   sub-sampling, the gradient, the neighbour tests of region growing (all eight neighbours
///   against the current sum, the lowest passing one joins, the later ones are tested again),
///   the rectangle moments and the NFA counts: each computes the same operations in the same
///   order as its scalar loop, so the output does not depend on the path
///   (tests/test_image_lsd_golden.cpp pins it).
/// - Float arithmetic for pixels, double for the rectangle and NFA; the binomial tail is summed
///   in log space from the first term (log-gamma) until the remaining terms are below 1e-6 of
///   the sum.
/// - The rectangle's band is [w_min, w_max] around the centroid line (the region's exact extent,
///   at least 1 px), and the output line is the centroid line moved with the band's sides in
///   step 8 (IPOL keeps the band symmetric around the centroid).
/// - Coordinates: integer coordinates are pixel centres of the *input* image (x right, y down);
///   a sub-sampled pixel i sits at i / S in the input. A pixel counts in a rectangle when its
///   centre lies inside (1e-4 px slack).
/// - Two departures from the paper, on by default, off in `lsd_params::paper()` (measured in
///   bench/README.md, section "Image front end"):
///   * Rectangle moments (§4.5) weighted by |g|^2 instead of |g|: the weight of the gradient
///     structure tensor, proportional to the inverse variance of a pixel's gradient direction under
///     additive noise. The low-gradient flank pixels of an edge, whose membership in the region
///     noise decides (threshold ρ, tolerance τ), then move the centre line and its direction less.
///   * Half-maximum ends: the paper ends a segment at the extreme pixels' centres, which places
///     the end by the threshold ρ, i.e. by the contrast (a strong blurred edge's gradient tail
///     passes ρ beyond the true end, a weak one stops short). doorgeom sums the gradient component
///     normal to the rectangle across its band, per pixel step along its axis, and ends the
///     segment where that profile falls to half its median over the rectangle (linear
///     interpolation between steps), the end of a blurred step edge whatever its contrast; at the
///     extreme pixel's outer edge when that step is still above half; never past the middle.
///     NFA, width and validation are those of the rectangle; only the output endpoints move.
/// - Input types `uint8_t`, `uint16_t`, `float`. Intensities are used as they are (q is in
///   input units). `float` NaN is no data: it spreads over the sub-sampling kernel and makes
///   those gradients NOTDEF.
///
/// Output: segments a -> b along the level-line direction (on screen, with y down, the brighter
/// side is on the left of a -> b), their width and -log10(NFA) (larger is
/// more meaningful).
///
/// A caller-owned `lsd_workspace` makes a detection on an image of the same size allocate
/// nothing: the first call sizes every buffer for the worst case of that image size.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/segment.hpp"

namespace doorgeom {

/// LSD parameters. Defaults are the recommended values: the published ones (IPOL 2012 §4, TPAMI
/// 2010 §4) with doorgeom's |g|^2 moments and half-maximum ends (file comment); `paper()` is the
/// published method exactly.
struct lsd_params {
  double scale = 0.8;        ///< S: sub-sampling scale in [0.05, 1], 1 = none (IPOL §4.1)
  double sigma_scale = 0.6;  ///< Σ: Gaussian sigma = Σ / S, in sub-sampled pixels (§4.1)
  double quant = 2.0;        ///< q: gradient quantisation error bound, grey levels (§4.2)
  double angle_tolerance_deg = 22.5;  ///< τ: region-growing angle tolerance (§4.4); p = τ/180
  double log_eps = 0.0;               ///< -log10 ε: detection threshold on -log10 NFA (§4.6)
  double density_threshold = 0.7;  ///< D: minimal density of aligned points in the rectangle (§4.7)
  int n_bins = 1024;               ///< number of bins of the gradient pseudo-ordering (§4.3)
  bool refine = true;              ///< density check and region refinement of §4.7
  bool squared_magnitude_moments = true;  ///< §4.5 moments weighted by |g|^2 (doorgeom; paper: |g|)
  bool half_maximum_ends = true;  ///< ends at the edge profile's half maximum (doorgeom; paper: no)
  double endpoint_extension = 0.0;  ///< added to both ends, sub-sampled pixels (paper: 0)

  /// Exactly the published parameters (IPOL 2012, TPAMI 2010): |g| moments, endpoints at the
  /// extreme pixels' centres.
  static lsd_params paper() noexcept {
    lsd_params p;
    p.squared_magnitude_moments = false;
    p.half_maximum_ends = false;
    p.endpoint_extension = 0.0;
    return p;
  }

  /// Throws doorgeom::invalid_argument naming the field. The bounds on `scale`, `sigma_scale` and
  /// `n_bins` bound the work and memory: the sub-sampling kernel has at most 2 * ceil(3.72 *
  /// sigma_scale / scale) + 1 <= 745 taps, the pseudo-ordering at most 2^20 bins.
  void validate() const {
    DOORGEOM_CHECK(scale >= 0.05 && scale <= 1, "lsd_params.scale must be in [0.05, 1]");
    DOORGEOM_CHECK(sigma_scale > 0 && sigma_scale <= 5, "lsd_params.sigma_scale must be in (0, 5]");
    DOORGEOM_CHECK(quant >= 0 && std::isfinite(quant), "lsd_params.quant must be finite and >= 0");
    DOORGEOM_CHECK(angle_tolerance_deg > 0 && angle_tolerance_deg < 180,
                   "lsd_params.angle_tolerance_deg must be in (0, 180)");
    DOORGEOM_CHECK(std::isfinite(log_eps), "lsd_params.log_eps must be finite");
    DOORGEOM_CHECK(density_threshold >= 0 && density_threshold <= 1,
                   "lsd_params.density_threshold must be in [0, 1]");
    DOORGEOM_CHECK(n_bins >= 1 && n_bins <= (1 << 20), "lsd_params.n_bins must be in [1, 2^20]");
    DOORGEOM_CHECK(endpoint_extension >= 0 && endpoint_extension <= 1e4,
                   "lsd_params.endpoint_extension must be in [0, 1e4]");
  }
};

/// One detected segment.
struct lsd_segment {
  segment2f segment;    ///< endpoints in input pixels (pixel centres at integers)
  float width = 0;      ///< rectangle width, input pixels
  float log_nfa = 0;    ///< -log10(NFA) of the validated rectangle (> log_eps)
  float precision = 0;  ///< p: the angle tolerance / pi that validated it
};

/// Reusable buffers of `detect_line_segments`. Not thread-safe: one per thread.
struct lsd_workspace {
  struct region_point {
    std::int32_t index;  ///< index in the framed arrays
    std::int32_t x, y;   ///< sub-sampled pixel coordinates
  };
  // Sub-sampling.
  std::vector<float> kernel_x, kernel_y;
  std::vector<float> kernel_x4;            ///< kernel_x regrouped per 4 outputs: [group][tap][lane]
  std::vector<std::int32_t> tap_x, tap_y;  ///< mirrored source index of every tap
  std::vector<std::int32_t> start_x, start_y;  ///< unmirrored index of the first tap
  std::vector<float> vertical, sub;
  std::vector<float> row_cache;  ///< 8 input rows converted to float (7-tap vertical pass)
  // Framed per-pixel arrays, stride (Ws + 2), (Hs + 2) rows.
  std::vector<std::uint8_t> status;  ///< 0 unused, 1 used, 2 no angle
  std::vector<std::int16_t> dir;     ///< unit level-line vectors, interleaved (x, y), Q14
  std::vector<float> mag;
  // Ordering.
  std::vector<std::int32_t> candidates, order, histogram;
  std::vector<std::int32_t> candidate_bins;  ///< reversed bin of each candidate (pseudo-ordering)
  // Regions and output.
  std::vector<region_point> region;
  std::vector<lsd_segment> segments;
  std::vector<double> log_factorial;            ///< ln(i!) table of the NFA, grown on demand
  std::vector<double> profile, profile_sorted;  ///< along-axis profile of the half-maximum ends
  // Cached geometry.
  int in_w = -1, in_h = -1, sub_w = 0, sub_h = 0, kernel_taps = 0;
  bool x_phase_0134 = false;  ///< every group of 4 outputs starts at offsets 0, 1, 3, 4 (S = 0.8)
  double cached_scale = -1, cached_sigma_scale = -1;
};

namespace detail {

struct lsd_rect {
  double cx = 0, cy = 0;      // centroid (sub-sampled pixels)
  double dx = 1, dy = 0;      // unit direction
  double lmin = 0, lmax = 0;  // extent along (dx, dy) from the centroid
  double wmin = 0, wmax = 0;  // band along the normal (-dy, dx)
  double offset = 0;          // output line offset along the normal
  double p = 0;               // precision p; angle tolerance p * pi
  double length() const noexcept { return lmax - lmin; }
  double width() const noexcept { return wmax - wmin; }
};

// log10 of the binomial tail sum_{i=k}^{n} C(n,i) p^i (1-p)^{n-i}, 0 < p < 1, 0 <= k <= n.
// `log_fact`, when given, holds ln(i!) for i = 0..n; `log_p`, when given, holds ln p and
// ln(1 - p) (as std::log(p) and std::log1p(-p)).
inline double log10_binomial_tail(std::int64_t n, std::int64_t k, double p,
                                  const double* log_fact = nullptr,
                                  const double* log_p = nullptr) noexcept {
  if (k <= 0) return 0.0;
  if (k > n) return -std::numeric_limits<double>::infinity();
  const double dn = static_cast<double>(n), dk = static_cast<double>(k);
  const double log_choose =
      log_fact ? log_fact[n] - log_fact[k] - log_fact[n - k]
               : std::lgamma(dn + 1) - std::lgamma(dk + 1) - std::lgamma(dn - dk + 1);
  const double lp = log_p ? log_p[0] : std::log(p), lq = log_p ? log_p[1] : std::log1p(-p);
  const double log_first = log_choose + dk * lp + (dn - dk) * lq;
  const double q = p / (1.0 - p);
  double term = 1.0, sum = 1.0;
  for (std::int64_t i = k; i < n; ++i) {
    const double r = static_cast<double>(n - i) / static_cast<double>(i + 1) * q;
    term *= r;
    sum += term;
    // Ratios decrease with i, so once r < 1 the rest is below term * r / (1 - r).
    if (r < 1.0 && term * r / (1.0 - r) < 1e-6 * sum) break;
  }
  return (log_first + std::log(sum)) / std::log(10.0);
}

class lsd_engine {
 public:
  lsd_engine(lsd_workspace& ws, const lsd_params& p) : ws_(ws), p_(p) {}

  template <class T>
  void run(image_view<const T> img) {
    ws_.segments.clear();
    const int w = img.width(), h = img.height();
    prepare(w, h);
    if (ws_.sub_w < 2 || ws_.sub_h < 2) return;
    subsample(img);
    gradient();
    if (n_defined_ == 0) return;
    pseudo_order();
    search();
  }

 private:
  static constexpr std::uint8_t unused = 0, used = 1, notdef = 2;
  static constexpr double unit_q = 16384.0;  // Q14 unit vectors

  void prepare(int w, int h) {
    const double S = p_.scale;
    if (ws_.in_w == w && ws_.in_h == h && ws_.cached_scale == S &&
        ws_.cached_sigma_scale == p_.sigma_scale)
      return;
    ws_.in_w = w;
    ws_.in_h = h;
    ws_.cached_scale = S;
    ws_.cached_sigma_scale = p_.sigma_scale;
    if (w == 0 || h == 0) {
      ws_.sub_w = ws_.sub_h = 0;
      return;
    }
    if (S < 1.0) {
      ws_.sub_w = static_cast<int>(std::ceil(w * S));
      ws_.sub_h = static_cast<int>(std::ceil(h * S));
      const double sigma = p_.sigma_scale / S;
      const int half = static_cast<int>(std::ceil(sigma * std::sqrt(2.0 * std::log(1000.0))));
      ws_.kernel_taps = 2 * half + 1;
      build_kernel(w, ws_.sub_w, sigma, half, ws_.kernel_x, ws_.tap_x, ws_.start_x);
      {
        const int K = ws_.kernel_taps, groups = ws_.sub_w / 4;
        ws_.kernel_x4.resize(static_cast<std::size_t>(groups) * static_cast<std::size_t>(K) * 4);
        for (int g = 0; g < groups; ++g)
          for (int t = 0; t < K; ++t)
            for (int l = 0; l < 4; ++l)
              ws_.kernel_x4[(static_cast<std::size_t>(g) * K + t) * 4 + l] =
                  ws_.kernel_x[static_cast<std::size_t>(4 * g + l) * K + t];
      }
      {
        bool ok = true;
        for (int g = 0; 4 * g + 3 < ws_.sub_w; ++g) {
          const std::int32_t* st = ws_.start_x.data() + 4 * g;
          ok = ok && st[1] - st[0] == 1 && st[2] - st[0] == 3 && st[3] - st[0] == 4;
        }
        ws_.x_phase_0134 = ok;
      }
      build_kernel(h, ws_.sub_h, sigma, half, ws_.kernel_y, ws_.tap_y, ws_.start_y);
      // + 8: the 4-output horizontal pass loads 8 samples per output (7 used).
      ws_.vertical.resize(
          static_cast<std::size_t>(ws_.sub_h) * static_cast<std::size_t>(w + 2 * half + 2) + 8);
      ws_.row_cache.resize(8 * static_cast<std::size_t>(w));
    } else {
      ws_.sub_w = w;
      ws_.sub_h = h;
      ws_.kernel_taps = 0;
    }
    const std::size_t ns =
        static_cast<std::size_t>(ws_.sub_w) * static_cast<std::size_t>(ws_.sub_h);
    ws_.sub.resize(ns);
    const std::size_t nf =
        static_cast<std::size_t>(ws_.sub_w + 2) * static_cast<std::size_t>(ws_.sub_h + 2);
    ws_.status.resize(nf);
    ws_.dir.resize(2 * nf);
    ws_.mag.resize(nf);
    std::fill(ws_.status.begin(), ws_.status.end(), notdef);
    std::fill(ws_.dir.begin(), ws_.dir.end(), std::int16_t(0));
    std::fill(ws_.mag.begin(), ws_.mag.end(), 0.0f);
    // Worst cases for this size, so that later calls never grow a buffer.
    ws_.candidates.resize(ns + 4);  // + 3: gradient()'s 4-wide compaction stores
    ws_.order.resize(ns);
    ws_.candidate_bins.resize(ns);
    ws_.region.resize(ns);
    ws_.segments.reserve(ns / 2 + 1);
    ws_.log_factorial.reserve(std::min<std::size_t>(4 * ns + 1024, std::size_t(1) << 20));
    // A rectangle is at most the sub-sampled image's diagonal long: one bin per pixel of it.
    ws_.profile.resize(static_cast<std::size_t>(ws_.sub_w) + static_cast<std::size_t>(ws_.sub_h) +
                       4);
    ws_.profile_sorted.resize(ws_.profile.size());
  }

  // Sub-sampling kernel of output sample i: a Gaussian centred on x_in = i / S.
  // idx: the mirrored source index of every tap; start: the first tap's unmirrored index.
  void build_kernel(int n_in, int n_out, double sigma, int half, std::vector<float>& k,
                    std::vector<std::int32_t>& idx, std::vector<std::int32_t>& start) const {
    const int taps = 2 * half + 1;
    k.resize(static_cast<std::size_t>(n_out) * static_cast<std::size_t>(taps));
    idx.resize(k.size());
    start.resize(static_cast<std::size_t>(n_out));
    for (int i = 0; i < n_out; ++i) {
      const double xs = i / p_.scale;
      const double xc = std::floor(xs + 0.5);
      double sum = 0;
      for (int t = 0; t < taps; ++t) {
        const double d = (t - half) - (xs - xc);
        const double g = std::exp(-d * d / (2 * sigma * sigma));
        k[static_cast<std::size_t>(i) * taps + t] = static_cast<float>(g);
        sum += g;
        // Half-sample symmetric border: ... c b a | a b c ..., period 2 n_in.
        idx[static_cast<std::size_t>(i) * taps + t] =
            static_cast<std::int32_t>(mirror(static_cast<int>(xc) - half + t, n_in));
      }
      start[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(xc) - half;
      for (int t = 0; t < taps; ++t)
        k[static_cast<std::size_t>(i) * taps + t] =
            static_cast<float>(k[static_cast<std::size_t>(i) * taps + t] / sum);
    }
  }
  template <class T>
  void subsample(image_view<const T> img) {
    const int w = img.width(), Ws = ws_.sub_w, Hs = ws_.sub_h;
    float* sub = ws_.sub.data();
    if (ws_.kernel_taps == 0) {
      for (int y = 0; y < Hs; ++y) {
        const T* s = img.row(y);
        float* d = sub + static_cast<std::size_t>(y) * Ws;
        for (int x = 0; x < Ws; ++x) d[x] = static_cast<float>(s[x]);
      }
      return;
    }
    const int K = ws_.kernel_taps, half = K / 2;
    // Vertical pass over full input rows (vectorises across x) into a row padded by `half`
    // mirrored samples on each side, then the horizontal pass with contiguous taps.
    const int pw = w + 2 * half + 2;  // one spare sample per side: x_c can reach w
    // Integer input, 7 taps: each input row is converted to float once, into slot (row mod 8) of
    // a row cache (the 7 taps of an output row are 7 consecutive rows mirrored, i.e. distinct
    // rows within a range of 7, so their slots differ). float(s[x]) is the same value either way.
    int tag[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    constexpr bool cache_rows = !std::is_same<T, float>::value;
    auto float_row = [&](int r) -> const float* {
      float* slot =
          ws_.row_cache.data() + static_cast<std::size_t>(r & 7) * static_cast<std::size_t>(w);
      if (tag[r & 7] != r) {
        tag[r & 7] = r;
        const T* __restrict s = img.row(r);
        for (int x = 0; x < w; ++x) slot[x] = static_cast<float>(s[x]);
      }
      return slot;
    };
    for (int j = 0; j < Hs; ++j) {
      float* __restrict v = ws_.vertical.data() + static_cast<std::size_t>(j) * pw + half + 1;
      const float* ky = ws_.kernel_y.data() + static_cast<std::size_t>(j) * K;
      const std::int32_t* iy = ws_.tap_y.data() + static_cast<std::size_t>(j) * K;
      if (K == 7 && cache_rows) {
        const float* __restrict s0 = float_row(iy[0]);
        const float* __restrict s1 = float_row(iy[1]);
        const float* __restrict s2 = float_row(iy[2]);
        const float* __restrict s3 = float_row(iy[3]);
        const float* __restrict s4 = float_row(iy[4]);
        const float* __restrict s5 = float_row(iy[5]);
        const float* __restrict s6 = float_row(iy[6]);
        const float k0 = ky[0], k1 = ky[1], k2 = ky[2], k3 = ky[3], k4 = ky[4], k5 = ky[5],
                    k6 = ky[6];
        for (int x = 0; x < w; ++x) {
          float a = k0 * s0[x];
          a += k1 * s1[x];
          a += k2 * s2[x];
          a += k3 * s3[x];
          a += k4 * s4[x];
          a += k5 * s5[x];
          a += k6 * s6[x];
          v[x] = a;
        }
      } else if (K == 7) {
        // The published parameters (sigma = 0.75): all taps in registers, one pass over x,
        // the same operations in the same order as the general loop below.
        const T* __restrict s0 = img.row(iy[0]);
        const T* __restrict s1 = img.row(iy[1]);
        const T* __restrict s2 = img.row(iy[2]);
        const T* __restrict s3 = img.row(iy[3]);
        const T* __restrict s4 = img.row(iy[4]);
        const T* __restrict s5 = img.row(iy[5]);
        const T* __restrict s6 = img.row(iy[6]);
        const float k0 = ky[0], k1 = ky[1], k2 = ky[2], k3 = ky[3], k4 = ky[4], k5 = ky[5],
                    k6 = ky[6];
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
          const T* __restrict s = img.row(iy[0]);
          const float k0 = ky[0];
          for (int x = 0; x < w; ++x) v[x] = k0 * static_cast<float>(s[x]);
        }
        for (int t = 1; t < K; ++t) {
          const T* __restrict s = img.row(iy[t]);
          const float kt = ky[t];
          for (int x = 0; x < w; ++x) v[x] += kt * static_cast<float>(s[x]);
        }
      }
      for (int i = 1; i <= half + 1; ++i) {  // half-sample symmetric, as the kernel indices
        v[-i] = v[mirror(-i, w)];
        v[w - 1 + i] = v[mirror(w - 1 + i, w)];
      }
    }
    if (K == 7)
      horizontal<7>(w);
    else
      horizontal<0>(w);
  }

  static int mirror(int j, int n) noexcept {
    const long period = 2L * n;
    long m = j % period;
    if (m < 0) m += period;
    if (m >= n) m = period - 1 - m;
    return static_cast<int>(m);
  }

  template <int KC>
  void horizontal(int w) {
    const int K = KC > 0 ? KC : ws_.kernel_taps, half = K / 2, Ws = ws_.sub_w, Hs = ws_.sub_h;
    const int pw = w + 2 * half + 2;
    for (int j = 0; j < Hs; ++j) {
      const float* __restrict v = ws_.vertical.data() + static_cast<std::size_t>(j) * pw + half + 1;
      float* __restrict d = ws_.sub.data() + static_cast<std::size_t>(j) * Ws;
      const float* __restrict kx = ws_.kernel_x.data();
      const std::int32_t* start = ws_.start_x.data();
      int i = 0;
#if defined(__SSE2__)
      if constexpr (KC == 7) {
        if (ws_.x_phase_0134) {
          // Scale 0.8: the four outputs of a group start at b, b + 1, b + 3, b + 4, so tap t's
          // samples are lanes 0, 1 of the load at b + t and lanes 0, 1 of the load at b + t + 3
          // (one shuffle instead of a transpose). Same operations in the same order per lane.
          const float* __restrict k4 = ws_.kernel_x4.data();
          for (; i + 4 <= Ws; i += 4, kx += 4 * K, k4 += 4 * K) {
            const float* b = v + start[i];
            const __m128 l0 = _mm_loadu_ps(b), l1 = _mm_loadu_ps(b + 1), l2 = _mm_loadu_ps(b + 2);
            const __m128 l3 = _mm_loadu_ps(b + 3), l4 = _mm_loadu_ps(b + 4),
                         l5 = _mm_loadu_ps(b + 5);
            const __m128 l6 = _mm_loadu_ps(b + 6), l7 = _mm_loadu_ps(b + 7),
                         l8 = _mm_loadu_ps(b + 8);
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
        // Four outputs per step, one per lane: load each output's 8 consecutive samples, transpose
        // to tap-major order, then accumulate tap by tap. Each lane performs the operations of the
        // one-output loop below in the same order (0 + k0 s0 + k1 s1 + ...): the same result.
        const float* __restrict k4 = ws_.kernel_x4.data();
        for (; i + 4 <= Ws; i += 4, kx += 4 * K, k4 += 4 * K) {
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

  // §4.2. Writes every interior pixel (x < Ws - 1, y < Hs - 1); the frame, the last row and the
  // last column were set to "no angle" once by prepare() and are never written.
  void gradient() {
    const int Ws = ws_.sub_w, Hs = ws_.sub_h, F = Ws + 2;
    const double tau = p_.angle_tolerance_deg * constants<double>::deg_to_rad();
    const float rho = static_cast<float>(p_.quant / std::sin(tau));
    const float rho2 = rho * rho;
    const float unit = static_cast<float>(unit_q);
    float maxm = 0;
    std::size_t nc = 0;
    std::int32_t* cand = ws_.candidates.data();
    for (int y = 0; y + 1 < Hs; ++y) {
      const float* __restrict r0 = ws_.sub.data() + static_cast<std::size_t>(y) * Ws;
      const float* __restrict r1 = r0 + Ws;
      const std::size_t base = static_cast<std::size_t>(y + 1) * F + 1;
      std::int16_t* __restrict u = ws_.dir.data() + 2 * base;
      float* __restrict mg = ws_.mag.data() + base;
      std::uint8_t* __restrict st = ws_.status.data() + base;
      const int n = Ws - 1;
      int x = 0;
#if defined(__SSE2__)
      // Four pixels at a time; the same arithmetic as the scalar loop below.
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
          // Branch-free compaction: the defined lanes' indices in lane order, then nc moves on
          // by their number (the buffer has 3 spare entries for the unused tail of a store).
          const int bits = _mm_movemask_ps(def);
          const __m128i lanes =
              _mm_load_si128(reinterpret_cast<const __m128i*>(compact_lanes[bits]));
          _mm_storeu_si128(reinterpret_cast<__m128i*>(cand + nc),
                           _mm_add_epi32(lanes, _mm_set1_epi32(static_cast<int>(base) + x)));
          nc += static_cast<std::size_t>(compact_lanes[bits][4]);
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
        st[x] = def ? unused : notdef;
        maxm = std::max(maxm, mg[x]);
        if (def) cand[nc++] = static_cast<std::int32_t>(base + static_cast<std::size_t>(x));
      }
    }
    max_mag_ = maxm;
    n_defined_ = nc;
  }

#if defined(__SSE2__)
  // compact_lanes[b]: the set bits of the 4-bit mask b in increasing order (then zeros), and in
  // entry 4 their number.
  alignas(16) static constexpr std::int32_t compact_lanes[16][8] = {
      {0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}, {1, 0, 0, 0, 1}, {0, 1, 0, 0, 2},
      {2, 0, 0, 0, 1}, {0, 2, 0, 0, 2}, {1, 2, 0, 0, 2}, {0, 1, 2, 0, 3},
      {3, 0, 0, 0, 1}, {0, 3, 0, 0, 2}, {1, 3, 0, 0, 2}, {0, 1, 3, 0, 3},
      {2, 3, 0, 0, 2}, {0, 2, 3, 0, 3}, {1, 2, 3, 0, 3}, {0, 1, 2, 3, 4}};
#endif

  void pseudo_order() {
    const int nb = p_.n_bins;
    ws_.histogram.assign(static_cast<std::size_t>(nb) + 1, 0);
    const float f = static_cast<float>(nb) / max_mag_;
    auto bin = [&](std::int32_t i) {
      int b = static_cast<int>(ws_.mag[static_cast<std::size_t>(i)] * f);
      return b >= nb ? nb - 1 : b;
    };
    const std::int32_t* cand = ws_.candidates.data();
    std::int32_t* rb = ws_.candidate_bins.data();  // bins computed once, read back sequentially
    std::int32_t* hist = ws_.histogram.data();
    for (std::size_t c = 0; c < n_defined_; ++c) {
      rb[c] = nb - 1 - bin(cand[c]);
      ++hist[rb[c] + 1];
    }
    for (int b = 0; b < nb; ++b) hist[b + 1] += hist[b];
    std::int32_t* order = ws_.order.data();
    for (std::size_t c = 0; c < n_defined_; ++c) order[hist[rb[c]]++] = cand[c];
  }

  // Alignment of a Q14 vector u with the running sum s: angle <= t, c = cos t,
  // d = u . s, s2 = |s|^2, c2 = c^2 |u|^2.
  static bool aligned_sum(float d, float s2, float c, float c2) noexcept {
    if (c >= 0) return d > 0 && d * d >= c2 * s2;
    return d >= 0 || d * d <= c2 * s2;
  }

  // Bit k set when the 8-neighbour at offset off[k] of pixel i is unused (bits in the order of
  // off: the row above left to right, left, right, the row below left to right).
  static unsigned unused_neighbours(const std::uint8_t* st, std::int32_t i, int F,
                                    const std::int32_t* off) noexcept {
#if defined(__SSE2__)
    // The three rows' first 4 bytes in one register (bytes 0-3 above, 4-7 the pixel's row,
    // 8-11 below; the 4th byte of each is never used and stays inside the framed row), one byte
    // compare with 0, then the 8 neighbours' bits picked from the byte mask.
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
    // Three 4-byte loads (the 4th byte is never used; it stays inside the framed row). Status
    // bytes are 0, 1 or 2, so adding 0x7f to a byte sets its bit 7 exactly when it is non-zero,
    // without carries into the next byte.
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
    for (int k = 0; k < 8; ++k) mask |= static_cast<unsigned>(st[i + off[k]] == unused) << k;
    return mask;
#endif
  }

  // §4.4 region growing from `seed` with tolerance t, given as c = cos t.
  void grow(std::int32_t seed, int sx, int sy, float c) {
    const int F = ws_.sub_w + 2;
    const float c2 = c * c * static_cast<float>(unit_q * unit_q);  // |u|^2 = unit_q^2
    const std::int32_t off[8] = {-F - 1, -F, -F + 1, -1, 1, F - 1, F, F + 1};
    static constexpr int ox[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
    static constexpr int oy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
    lsd_workspace::region_point* __restrict reg = ws_.region.data();
    std::uint8_t* __restrict st = ws_.status.data();
    const std::int16_t* __restrict u = ws_.dir.data();
    std::size_t n = 0;
    reg[n++] = {seed, sx, sy};
    st[seed] = used;
    float Sx = u[2 * seed], Sy = u[2 * seed + 1];
#if defined(__SSE2__)
    if (c >= 0) {
      // The eight neighbours' alignment tests at once with the current sum s (four lanes per
      // vector: the row above and the left neighbour, then the right neighbour and the row
      // below, in the order of unused_neighbours' bits). The lowest unused neighbour that
      // passes joins, s moves, and the neighbours after it are tested again with the new s:
      // the tests and joins of the one-at-a-time loop below, in the same order, with the same
      // float operations (d = q_x s_x + q_y s_y; d > 0 and d^2 >= c2 |s|^2).
      const __m128 zero = _mm_setzero_ps();
      for (std::size_t r = 0; r < n; ++r) {
        const lsd_workspace::region_point pt = reg[r];
        unsigned mask = unused_neighbours(st, pt.index, F, off);
        if (mask == 0) continue;
        const std::int16_t* p = u + 2 * static_cast<std::ptrdiff_t>(pt.index);
        const __m128 top =
            _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p - 2 * (F + 1))));
        const __m128 mid =
            _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p - 2)));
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
          const __m128 oka =
              _mm_and_ps(_mm_cmpgt_ps(da, zero), _mm_cmpge_ps(_mm_mul_ps(da, da), thr));
          const __m128 okb =
              _mm_and_ps(_mm_cmpgt_ps(db, zero), _mm_cmpge_ps(_mm_mul_ps(db, db), thr));
          const unsigned pass = mask & (static_cast<unsigned>(_mm_movemask_ps(oka)) |
                                        (static_cast<unsigned>(_mm_movemask_ps(okb)) << 4));
          if (pass == 0) break;
          const int k = lowest_bit(pass);
          const std::int32_t q = pt.index + off[k];
          st[q] = used;
          reg[n++] = {q, pt.x + ox[k], pt.y + oy[k]};
          Sx += static_cast<float>(u[2 * q]);
          Sy += static_cast<float>(u[2 * q + 1]);
          mask &= ~((2u << k) - 1u);  // the neighbours after k
        }
      }
      reg_n_ = n;
      return;
    }
#endif
    for (std::size_t r = 0; r < n; ++r) {
      const lsd_workspace::region_point pt = reg[r];
      // Branch-free gather of the unused neighbours, then the (few) alignment tests.
      unsigned mask = unused_neighbours(st, pt.index, F, off);
      while (mask != 0) {
        const int k = lowest_bit(mask);
        mask &= mask - 1;
        const std::int32_t q = pt.index + off[k];
        const float qx = u[2 * q], qy = u[2 * q + 1];
        const float d = qx * Sx + qy * Sy;
        if (!aligned_sum(d, Sx * Sx + Sy * Sy, c, c2)) continue;
        st[q] = used;
        reg[n++] = {q, pt.x + ox[k], pt.y + oy[k]};
        Sx += qx;
        Sy += qy;
      }
    }
    reg_n_ = n;
  }

  struct region_span {
    lsd_workspace::region_point* first;
    std::size_t n;
    lsd_workspace::region_point* begin() const noexcept { return first; }
    lsd_workspace::region_point* end() const noexcept { return first + n; }
    std::size_t size() const noexcept { return n; }
    lsd_workspace::region_point& operator[](std::size_t i) const noexcept { return first[i]; }
  };
  region_span region() const noexcept {
    return {ws_.region.data(), reg_n_};
  }

  // static_cast<int>(std::ceil(v)) and (floor) for the pixel-range bounds, without the libm
  // sequence of baseline x86-64: exact for |v| <= 1e9, and v is clamped there first (the callers
  // clamp the result to the image anyway).
  static int ceil_index(double v) noexcept {
    v = std::min(std::max(v, -1e9), 1e9);
    const int t = static_cast<int>(v);
    return t + (static_cast<double>(t) < v ? 1 : 0);
  }
  static int floor_index(double v) noexcept {
    v = std::min(std::max(v, -1e9), 1e9);
    const int t = static_cast<int>(v);
    return t - (static_cast<double>(t) > v ? 1 : 0);
  }

  // ceil(cos(p pi) unit_q^2): the Q28 alignment threshold of precision p. The precisions in use
  // are p0 2^-k (halved exactly), tabulated once per detection; others are computed.
  std::int32_t align_threshold(double p) const {
    for (int i = 0; i < n_thresholds; ++i)
      if (threshold_p_[i] == p) return threshold_icp_[i];
    return compute_threshold(p);
  }
  // ln p and ln(1 - p) of a tabulated precision, or nullptr.
  const double* precision_logs(double p) const noexcept {
    for (int i = 0; i < n_thresholds; ++i)
      if (threshold_p_[i] == p) return threshold_logs_[i];
    return nullptr;
  }
  static std::int32_t compute_threshold(double p) {
    const double cp = std::cos(p * constants<double>::pi());
    return static_cast<std::int32_t>(std::ceil(cp * unit_q * unit_q));
  }

  static int lowest_bit(unsigned m) noexcept {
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

  lsd_rect region_to_rect(double p) const {
    const region_span reg = region();
    const float* mg = ws_.mag.data();
    const bool sq = p_.squared_magnitude_moments;
    auto mass = [&](std::int32_t i) {
      return sq ? static_cast<double>(mg[i]) * mg[i] : static_cast<double>(mg[i]);
    };
    lsd_rect r;
#if defined(__SSE2__)
    // The loops below in (x, y) lane pairs: every lane is its own sum in the same order, with
    // the same operations (so the same values), and min / max with std::min / std::max's
    // operand order.
    auto xy = [](const lsd_workspace::region_point& pt) {
      return _mm_cvtepi32_pd(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&pt.x)));
    };
    double sw = 0, Ux = 0, Uy = 0;
    __m128d s1 = _mm_setzero_pd();
    for (const auto& pt : reg) {
      const double m = mass(pt.index);
      sw += m;
      s1 = _mm_add_pd(s1, _mm_mul_pd(_mm_set1_pd(m), xy(pt)));
      Ux += ws_.dir[2 * static_cast<std::size_t>(pt.index)];
      Uy += ws_.dir[2 * static_cast<std::size_t>(pt.index) + 1];
    }
    double sxy_[2];
    _mm_storeu_pd(sxy_, s1);
    r.cx = sxy_[0] / sw;
    r.cy = sxy_[1] / sw;
    const __m128d c = _mm_set_pd(r.cy, r.cx);
    __m128d s2 = _mm_setzero_pd(), s3 = _mm_setzero_pd();
    for (const auto& pt : reg) {
      const __m128d e = _mm_sub_pd(xy(pt), c);                       // (ex, ey)
      const __m128d t = _mm_mul_pd(_mm_set1_pd(mass(pt.index)), e);  // (m ex, m ey)
      s2 = _mm_add_pd(s2, _mm_mul_pd(t, e));                         // (sxx, syy)
      s3 = _mm_add_pd(s3, _mm_mul_pd(t, _mm_shuffle_pd(e, e, 1)));   // lane 0: sxy
    }
    double m2[2], m3[2];
    _mm_storeu_pd(m2, s2);
    _mm_storeu_pd(m3, s3);
    const double sxx = m2[0], syy = m2[1], sxy = m3[0];
#else
    double sw = 0, sx = 0, sy = 0, Ux = 0, Uy = 0;
    for (const auto& pt : reg) {
      const double m = mass(pt.index);
      sw += m;
      sx += m * pt.x;
      sy += m * pt.y;
      Ux += ws_.dir[2 * static_cast<std::size_t>(pt.index)];
      Uy += ws_.dir[2 * static_cast<std::size_t>(pt.index) + 1];
    }
    r.cx = sx / sw;
    r.cy = sy / sw;
    double sxx = 0, syy = 0, sxy = 0;
    for (const auto& pt : reg) {
      const double m = mass(pt.index);
      const double ex = pt.x - r.cx, ey = pt.y - r.cy;
      sxx += m * ex * ex;
      syy += m * ey * ey;
      sxy += m * ex * ey;
    }
#endif
    const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
    r.dx = std::cos(theta);
    r.dy = std::sin(theta);
    if (r.dx * Ux + r.dy * Uy < 0) {
      r.dx = -r.dx;
      r.dy = -r.dy;
    }
    r.lmin = r.lmax = r.wmin = r.wmax = 0;
#if defined(__SSE2__)
    {
      const __m128d dxy = _mm_set_pd(r.dy, r.dx), dyx = _mm_set_pd(r.dx, r.dy);
      __m128d lo = _mm_setzero_pd(), hi = _mm_setzero_pd();  // (l, w) extremes
      for (const auto& pt : reg) {
        const __m128d e = _mm_sub_pd(xy(pt), c);
        const __m128d a = _mm_mul_pd(e, dxy);  // (ex dx, ey dy)
        const __m128d b = _mm_mul_pd(e, dyx);  // (ex dy, ey dx)
        const __m128d pa = _mm_unpacklo_pd(a, b), pb = _mm_unpackhi_pd(a, b);
        // l = ex dx + ey dy, w = -ex dy + ey dx (= ey dx - ex dy exactly).
        const __m128d lw = _mm_move_sd(_mm_sub_pd(pb, pa), _mm_add_pd(pa, pb));
        lo = _mm_min_pd(lw, lo);  // lw < lo ? lw : lo, as std::min(lo, lw)
        hi = _mm_max_pd(lw, hi);  // lw > hi ? lw : hi, as std::max(hi, lw)
      }
      double l2[2], h2[2];
      _mm_storeu_pd(l2, lo);
      _mm_storeu_pd(h2, hi);
      r.lmin = l2[0];
      r.wmin = l2[1];
      r.lmax = h2[0];
      r.wmax = h2[1];
    }
#else
    for (const auto& pt : reg) {
      const double ex = pt.x - r.cx, ey = pt.y - r.cy;
      const double l = ex * r.dx + ey * r.dy, w = -ex * r.dy + ey * r.dx;
      r.lmin = std::min(r.lmin, l);
      r.lmax = std::max(r.lmax, l);
      r.wmin = std::min(r.wmin, w);
      r.wmax = std::max(r.wmax, w);
    }
#endif
    if (r.width() < 1.0) {
      const double mid = 0.5 * (r.wmin + r.wmax);
      r.wmin = mid - 0.5;
      r.wmax = mid + 0.5;
    }
    r.p = p;
    return r;
  }

  double density(const lsd_rect& r) const noexcept {
    const double a = r.length() * r.width();
    return a > 0 ? static_cast<double>(reg_n_) / a : std::numeric_limits<double>::infinity();
  }

  // Number of x in [x0, x1] with u(x) . (idx, idy) >= icp (Q14 x Q14 integers; exact).
  static int count_aligned(const std::int16_t* u, int x0, int x1, std::int32_t idx,
                           std::int32_t idy, std::int32_t icp) noexcept {
    int kk = 0;
    int x = x0;
#if defined(__SSE2__)
    // u . d for four pixels with one multiply-add of the interleaved Q14 pairs.
    {
      const __m128i dd = _mm_set1_epi32(
          static_cast<int>((static_cast<std::uint32_t>(static_cast<std::uint16_t>(idy)) << 16) |
                           static_cast<std::uint16_t>(idx)));
      const __m128i thr = _mm_set1_epi32(icp - 1);
      __m128i cnt = _mm_setzero_si128();
      for (; x + 3 <= x1; x += 4) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(u + 2 * x));
        cnt = _mm_sub_epi32(cnt, _mm_cmpgt_epi32(_mm_madd_epi16(v, dd), thr));
      }
      alignas(16) std::int32_t lanes[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(lanes), cnt);
      kk += lanes[0] + lanes[1] + lanes[2] + lanes[3];
    }
#endif
    for (; x <= x1; ++x) kk += (u[2 * x] * idx + u[2 * x + 1] * idy >= icp) ? 1 : 0;
    return kk;
  }

  // -log10 NFA of rectangle r: count the pixels with centres inside and those aligned.
  double rect_log_nfa(const lsd_rect& r) const {
    const int Ws = ws_.sub_w, Hs = ws_.sub_h, F = Ws + 2;
    constexpr double eps = 1e-4;
    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
    for (double l : {r.lmin, r.lmax})
      for (double w : {r.wmin, r.wmax}) {
        const double y = r.cy + l * r.dy + w * r.dx;
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y);
      }
    const int y0 = std::max(0, ceil_index(ylo - eps));
    const int y1 = std::min(Hs - 1, floor_index(yhi + eps));
    // Aligned: u . d >= cos(p pi), in Q14 x Q14 = Q28 integers.
    const std::int32_t idx = static_cast<std::int32_t>(std::lround(r.dx * unit_q));
    const std::int32_t idy = static_cast<std::int32_t>(std::lround(r.dy * unit_q));
    const std::int32_t icp = align_threshold(r.p);
    const bool need_status = !(icp > 0);
    std::int64_t n = 0, k = 0;
    for (int y = y0; y <= y1; ++y) {
      const double ry = y - r.cy;
      double xlo = -std::numeric_limits<double>::infinity(), xhi = -xlo;
      // Along the direction: (x - cx) dx + ry dy in [lmin, lmax].
      if (std::abs(r.dx) > 1e-12) {
        double a = r.cx + (r.lmin - ry * r.dy) / r.dx, b = r.cx + (r.lmax - ry * r.dy) / r.dx;
        if (a > b) std::swap(a, b);
        xlo = std::max(xlo, a);
        xhi = std::min(xhi, b);
      } else {
        const double t = ry * r.dy;
        if (t < r.lmin - eps || t > r.lmax + eps) continue;
      }
      // Across: -(x - cx) dy + ry dx in [wmin, wmax].
      if (std::abs(r.dy) > 1e-12) {
        double a = r.cx - (r.wmin - ry * r.dx) / r.dy, b = r.cx - (r.wmax - ry * r.dx) / r.dy;
        if (a > b) std::swap(a, b);
        xlo = std::max(xlo, a);
        xhi = std::min(xhi, b);
      } else {
        const double t = ry * r.dx;
        if (t < r.wmin - eps || t > r.wmax + eps) continue;
      }
      const int x0 = std::max(0, ceil_index(xlo - eps));
      const int x1 = std::min(Ws - 1, floor_index(xhi + eps));
      if (x1 < x0) continue;
      n += x1 - x0 + 1;
      const std::size_t base = static_cast<std::size_t>(y + 1) * F + 1;
      const std::int16_t* u = ws_.dir.data() + 2 * base;
      int kk = 0;
      if (!need_status) {
        kk = count_aligned(u, x0, x1, idx, idy, icp);
      } else {
        const std::uint8_t* st = ws_.status.data() + base;
        for (int x = x0; x <= x1; ++x)
          kk += (st[x] != notdef && u[2 * x] * idx + u[2 * x + 1] * idy >= icp) ? 1 : 0;
      }
      k += kk;
    }
    if (n == 0) return -log_nt_;
    return -(log_nt_ + log10_binomial_tail(n, k, r.p, log_factorials(n), precision_logs(r.p)));
  }

  // ln(i!) for i = 0..n from the workspace's table (extended on demand within its reserved
  // capacity), or nullptr beyond it (log-gamma is used then).
  const double* log_factorials(std::int64_t n) const {
    auto& t = ws_.log_factorial;
    if (n >= static_cast<std::int64_t>(t.capacity())) return nullptr;
    if (t.empty()) t.push_back(0.0);
    while (static_cast<std::int64_t>(t.size()) <= n)
      t.push_back(t.back() + std::log(static_cast<double>(t.size())));
    return t.data();
  }

  // Calls f(std::integral_constant<int, m>) for m = 1..5 (the candidates of one §4.8 stage), so
  // that the per-row counters of rect_log_nfa_batch stay in registers and the band tests are
  // branch-free.
  template <class Fn>
  static void batch_dispatch(int m, Fn&& f) {
    switch (m) {
      case 1:
        f(std::integral_constant<int, 1>{});
        break;
      case 2:
        f(std::integral_constant<int, 2>{});
        break;
      case 3:
        f(std::integral_constant<int, 3>{});
        break;
      case 4:
        f(std::integral_constant<int, 4>{});
        break;
      default:
        f(std::integral_constant<int, 5>{});
        break;
    }
  }

  // One row of rect_log_nfa_batch's finer-precision stage: one band [wlo, whi], M thresholds.
  // Pixels outside the band (or without angle) get a dot below every threshold.
  template <int M>
  static void batch_row_thresholds(const std::int16_t* u, const std::uint8_t* st, int x0, int x1,
                                   double w0, double dy, std::int32_t idx, std::int32_t idy,
                                   const std::int32_t* icp, bool need_status, double wlo,
                                   double whi, std::int64_t* n, std::int64_t* k) noexcept {
    int nn = 0, kk[M] = {};
    std::int32_t t[M];
    for (int j = 0; j < M; ++j) t[j] = icp[j];
    for (int x = x0; x <= x1; ++x) {
      const double w = w0 - (x - x0) * dy;
      const bool in = (w >= wlo) & (w <= whi);
      const bool def = !need_status | (st[x] != notdef);
      nn += in ? 1 : 0;
      const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
      const std::int32_t d = (in & def) ? dot : std::numeric_limits<std::int32_t>::min();
      for (int j = 0; j < M; ++j) kk[j] += d >= t[j] ? 1 : 0;
    }
    n[0] += nn;
    for (int j = 0; j < M; ++j) k[j] += kk[j];
  }

  // One row of rect_log_nfa_batch's width stages: one threshold, M bands.
  template <int M>
  static void batch_row_bands(const std::int16_t* u, const std::uint8_t* st, int x0, int x1,
                              double w0, double dy, std::int32_t idx, std::int32_t idy,
                              std::int32_t icp, bool need_status, const double* wlo,
                              const double* whi, std::int64_t* n, std::int64_t* k) noexcept {
#if defined(__SSE2__)
    // Two bands per register (three registers; unused bands never match), 64-bit lane counts.
    {
      constexpr double inf = std::numeric_limits<double>::infinity();
      double lo[6], hi[6];
      for (int j = 0; j < 6; ++j) {
        lo[j] = j < M ? wlo[j] : inf;
        hi[j] = j < M ? whi[j] : -inf;
      }
      const __m128d lo0 = _mm_loadu_pd(lo), lo1 = _mm_loadu_pd(lo + 2), lo2 = _mm_loadu_pd(lo + 4);
      const __m128d hi0 = _mm_loadu_pd(hi), hi1 = _mm_loadu_pd(hi + 2), hi2 = _mm_loadu_pd(hi + 4);
      __m128i n0 = _mm_setzero_si128(), n1 = n0, n2 = n0, k0 = n0, k1 = n0, k2 = n0;
      for (int x = x0; x <= x1; ++x) {
        const __m128d w = _mm_set1_pd(w0 - (x - x0) * dy);
        const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
        const bool ok = (!need_status | (st[x] != notdef)) & (dot >= icp);
        const __m128i okm = _mm_set1_epi32(-static_cast<int>(ok));
        const __m128i i0 = _mm_castpd_si128(_mm_and_pd(_mm_cmpge_pd(w, lo0), _mm_cmple_pd(w, hi0)));
        const __m128i i1 = _mm_castpd_si128(_mm_and_pd(_mm_cmpge_pd(w, lo1), _mm_cmple_pd(w, hi1)));
        const __m128i i2 = _mm_castpd_si128(_mm_and_pd(_mm_cmpge_pd(w, lo2), _mm_cmple_pd(w, hi2)));
        n0 = _mm_sub_epi64(n0, i0);
        n1 = _mm_sub_epi64(n1, i1);
        n2 = _mm_sub_epi64(n2, i2);
        k0 = _mm_sub_epi64(k0, _mm_and_si128(i0, okm));
        k1 = _mm_sub_epi64(k1, _mm_and_si128(i1, okm));
        k2 = _mm_sub_epi64(k2, _mm_and_si128(i2, okm));
      }
      std::int64_t nv[6], kv[6];
      _mm_storeu_si128(reinterpret_cast<__m128i*>(nv), n0);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(nv + 2), n1);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(nv + 4), n2);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(kv), k0);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(kv + 2), k1);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(kv + 4), k2);
      for (int j = 0; j < M; ++j) {
        n[j] += nv[j];
        k[j] += kv[j];
      }
      return;
    }
#endif
    int nn[M] = {}, kk[M] = {};
    double lo[M], hi[M];
    for (int j = 0; j < M; ++j) {
      lo[j] = wlo[j];
      hi[j] = whi[j];
    }
    for (int x = x0; x <= x1; ++x) {
      const double w = w0 - (x - x0) * dy;
      const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
      const int ok = static_cast<int>((!need_status | (st[x] != notdef)) & (dot >= icp));
      for (int j = 0; j < M; ++j) {
        const int in = static_cast<int>((w >= lo[j]) & (w <= hi[j]));
        nn[j] += in;
        kk[j] += in & ok;
      }
    }
    for (int j = 0; j < M; ++j) {
      n[j] += nn[j];
      k[j] += kk[j];
    }
  }

  // §4.8: try to lower the NFA (raise -log10 NFA) by finer precision and thinner rectangles.
  // -log10 NFA of each of m candidate rectangles sharing `base`'s centre, direction and length,
  // with bands inside base's band and their own precisions (§4.8's variations), in one scan of
  // base's pixels: candidate j counts the pixels whose w lies in its band.
  void rect_log_nfa_batch(const lsd_rect& base, int m, const lsd_rect* cand, double* out) const {
    const int Ws = ws_.sub_w, Hs = ws_.sub_h, F = Ws + 2;
    constexpr double eps = 1e-4, row_eps = 1e-3;  // the row range is a superset of every band
    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
    for (double l : {base.lmin, base.lmax})
      for (double w : {base.wmin, base.wmax}) {
        const double y = base.cy + l * base.dy + w * base.dx;
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y);
      }
    const int y0 = std::max(0, ceil_index(ylo - row_eps));
    const int y1 = std::min(Hs - 1, floor_index(yhi + row_eps));
    const std::int32_t idx = static_cast<std::int32_t>(std::lround(base.dx * unit_q));
    const std::int32_t idy = static_cast<std::int32_t>(std::lround(base.dy * unit_q));
    std::int32_t icp[8];
    double wlo[8], whi[8];
    std::int64_t n[8] = {0}, k[8] = {0};
    bool need_status = false;
    bool same_band = true, same_p = true;
    for (int j = 0; j < m; ++j) {
      icp[j] = align_threshold(cand[j].p);
      need_status |= !(icp[j] > 0);
      wlo[j] = cand[j].wmin - eps;
      whi[j] = cand[j].wmax + eps;
      same_band = same_band && wlo[j] == wlo[0] && whi[j] == whi[0];
      same_p = same_p && icp[j] == icp[0];
    }
    for (int y = y0; y <= y1; ++y) {
      const double ry = y - base.cy;
      double xlo = -std::numeric_limits<double>::infinity(), xhi = -xlo;
      if (std::abs(base.dx) > 1e-12) {
        double a = base.cx + (base.lmin - ry * base.dy) / base.dx;
        double b = base.cx + (base.lmax - ry * base.dy) / base.dx;
        if (a > b) std::swap(a, b);
        xlo = std::max(xlo, a);
        xhi = std::min(xhi, b);
      } else {
        const double t = ry * base.dy;
        if (t < base.lmin - eps || t > base.lmax + eps) continue;
      }
      if (std::abs(base.dy) > 1e-12) {
        double a = base.cx - (base.wmin - ry * base.dx) / base.dy;
        double b = base.cx - (base.wmax - ry * base.dx) / base.dy;
        if (a > b) std::swap(a, b);
        xlo = std::max(xlo, a - row_eps);
        xhi = std::min(xhi, b + row_eps);
      }
      const int x0 = std::max(0, ceil_index(xlo - eps));
      const int x1 = std::min(Ws - 1, floor_index(xhi + eps));
      if (x1 < x0) continue;
      const std::size_t rb = static_cast<std::size_t>(y + 1) * F + 1;
      const std::int16_t* u = ws_.dir.data() + 2 * rb;
      const std::uint8_t* st = ws_.status.data() + rb;
      const double w0 = -(x0 - base.cx) * base.dy + ry * base.dx;
      if (same_band) {
        // The finer-precision stage: one band, m thresholds.
        // Branch-free: pixels outside the band (or without angle) get a dot below every
        // threshold.
        batch_dispatch(m, [&](auto mc) {
          batch_row_thresholds<decltype(mc)::value>(u, st, x0, x1, w0, base.dy, idx, idy, icp,
                                                    need_status, wlo[0], whi[0], n, k);
        });
      } else if (same_p) {
        // The width stages: one threshold, m bands.
        batch_dispatch(m, [&](auto mc) {
          batch_row_bands<decltype(mc)::value>(u, st, x0, x1, w0, base.dy, idx, idy, icp[0],
                                               need_status, wlo, whi, n, k);
        });
      } else {
        for (int x = x0; x <= x1; ++x) {
          const double w = w0 - (x - x0) * base.dy;
          const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
          const bool def = !need_status || st[x] != notdef;
          for (int j = 0; j < m; ++j) {
            const bool in = (w >= wlo[j]) & (w <= whi[j]);
            n[j] += in ? 1 : 0;
            k[j] += (in & def & (dot >= icp[j])) ? 1 : 0;
          }
        }
      }
    }
    if (same_band)
      for (int j = 1; j < m; ++j) n[j] = n[0];
    for (int j = 0; j < m; ++j)
      out[j] = n[j] == 0
                   ? -log_nt_
                   : -(log_nt_ + log10_binomial_tail(n[j], k[j], cand[j].p, log_factorials(n[j]),
                                                     precision_logs(cand[j].p)));
  }

  // §4.8: when the rectangle is not yet meaningful, try finer precisions, a thinner rectangle and
  // each side moved in; each stage's five variants are counted in one scan.
  double improve(lsd_rect& rec) const {
    double best = rect_log_nfa(rec);
    if (best > p_.log_eps) return best;
    lsd_rect cand[5];
    double v[5];
    auto stage = [&](auto step) {
      int m = 0;
      lsd_rect r = rec;
      for (int i = 0; i < 5; ++i) {
        if (!step(r)) break;
        cand[m++] = r;
      }
      if (m == 0) return;
      const lsd_rect base = rec;
      rect_log_nfa_batch(base, m, cand, v);
      for (int j = 0; j < m; ++j)
        if (v[j] > best) {
          best = v[j];
          rec = cand[j];
        }
    };
    auto finer = [](lsd_rect& r) {
      r.p *= 0.5;
      return true;
    };
    stage(finer);
    if (best > p_.log_eps) return best;
    stage([](lsd_rect& r) {
      if (r.width() - 0.5 < 0.5) return false;
      r.wmin += 0.25;
      r.wmax -= 0.25;
      return true;
    });
    if (best > p_.log_eps) return best;
    stage([](lsd_rect& r) {
      if (r.width() - 0.5 < 0.5) return false;
      r.wmin += 0.5;
      r.offset += 0.25;
      return true;
    });
    if (best > p_.log_eps) return best;
    stage([](lsd_rect& r) {
      if (r.width() - 0.5 < 0.5) return false;
      r.wmax -= 0.5;
      r.offset -= 0.25;
      return true;
    });
    if (best > p_.log_eps) return best;
    stage(finer);
    return best;
  }

  // §4.7. Returns false when the region is rejected.
  bool refine(lsd_rect& rec, double tau) {
    if (density(rec) >= p_.density_threshold) return true;
    region_span reg = region();
    const lsd_workspace::region_point seed = reg[0];
    const float su = ws_.dir[2 * static_cast<std::size_t>(seed.index)];
    const float sv = ws_.dir[2 * static_cast<std::size_t>(seed.index) + 1];
    const double radius = rec.width();
    double sum = 0, sum2 = 0;
    int n = 0;
    for (const auto& pt : reg) {
      ws_.status[static_cast<std::size_t>(pt.index)] = unused;
      const double ddx = pt.x - seed.x, ddy = pt.y - seed.y;
      if (ddx * ddx + ddy * ddy < radius * radius) {
        const float u = ws_.dir[2 * static_cast<std::size_t>(pt.index)];
        const float v = ws_.dir[2 * static_cast<std::size_t>(pt.index) + 1];
        const double a =
            std::atan2(static_cast<double>(su * v - sv * u), static_cast<double>(su * u + sv * v));
        sum += a;
        sum2 += a * a;
        ++n;
      }
    }
    const double mean = n > 0 ? sum / n : 0.0;
    const double var = n > 0 ? std::max(0.0, sum2 / n - mean * mean) : 0.0;
    const double tau2 = 2.0 * std::sqrt(var);
    grow(seed.index, seed.x, seed.y, static_cast<float>(std::cos(tau2)));
    reg = region();
    if (reg.size() < 2) return false;
    rec = region_to_rect(rec.p);
    if (density(rec) >= p_.density_threshold) return true;
    // Shrink the region around the seed.
    const double e1x = rec.cx + rec.lmin * rec.dx, e1y = rec.cy + rec.lmin * rec.dy;
    const double e2x = rec.cx + rec.lmax * rec.dx, e2y = rec.cy + rec.lmax * rec.dy;
    double rad =
        std::max(std::hypot(e1x - seed.x, e1y - seed.y), std::hypot(e2x - seed.x, e2y - seed.y));
    (void)tau;
    while (density(rec) < p_.density_threshold) {
      rad *= 0.75;
      std::size_t keep = 0;
      for (std::size_t i = 0; i < reg.size(); ++i) {
        const double ddx = reg[i].x - seed.x, ddy = reg[i].y - seed.y;
        if (ddx * ddx + ddy * ddy <= rad * rad)
          reg[keep++] = reg[i];
        else
          ws_.status[static_cast<std::size_t>(reg[i].index)] = unused;
      }
      reg.n = reg_n_ = keep;
      if (reg.size() < 2) return false;
      rec = region_to_rect(rec.p);
    }
    return true;
  }

  // Segment ends at the half maximum of the along-axis profile (lsd_params::half_maximum_ends).
  // Bin j of the profile holds the pixels of r's band whose axis coordinate l has
  // round(l - lmin) = j, j = 0..J-1, and sums |g| cos(angle to the normal) = mag (u . d) over them
  // (u . d <= 0 counts 0). Reference height: half the median bin.
  void half_maximum_ends(const lsd_rect& r, double& lo, double& hi) const {
    const int Ws = ws_.sub_w, Hs = ws_.sub_h, F = Ws + 2;
    const int J = static_cast<int>(std::floor(r.length() + 0.5)) + 1;
    if (J < 3 || static_cast<std::size_t>(J) > ws_.profile.size()) return;
    double* S = ws_.profile.data();
    std::fill(S, S + J, 0.0);
    constexpr double eps = 1e-4;
    const double l0 = r.lmin - 0.5, l1 = r.lmin + J - 0.5;  // the bins' extent along the axis
    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
    for (double l : {l0, l1})
      for (double w : {r.wmin, r.wmax}) {
        const double y = r.cy + l * r.dy + w * r.dx;
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y);
      }
    const int y0 = std::max(0, ceil_index(ylo - eps));
    const int y1 = std::min(Hs - 1, floor_index(yhi + eps));
    const std::int32_t idx = static_cast<std::int32_t>(std::lround(r.dx * unit_q));
    const std::int32_t idy = static_cast<std::int32_t>(std::lround(r.dy * unit_q));
    const bool has_dx = std::abs(r.dx) > 1e-12, has_dy = std::abs(r.dy) > 1e-12;
    const double inv_dx = has_dx ? 1.0 / r.dx : 0.0, inv_dy = has_dy ? 1.0 / r.dy : 0.0;
    for (int y = y0; y <= y1; ++y) {
      const double ry = y - r.cy;
      double xlo = -std::numeric_limits<double>::infinity(), xhi = -xlo;
      if (has_dx) {
        double a = r.cx + (l0 - ry * r.dy) * inv_dx, b = r.cx + (l1 - ry * r.dy) * inv_dx;
        if (a > b) std::swap(a, b);
        xlo = std::max(xlo, a);
        xhi = std::min(xhi, b);
      }
      if (has_dy) {
        double a = r.cx - (r.wmin - ry * r.dx) * inv_dy, b = r.cx - (r.wmax - ry * r.dx) * inv_dy;
        if (a > b) std::swap(a, b);
        xlo = std::max(xlo, a);
        xhi = std::min(xhi, b);
      } else {
        const double t = ry * r.dx;
        if (t < r.wmin - eps || t > r.wmax + eps) continue;
      }
      const int x0 = std::max(0, ceil_index(xlo - eps));
      const int x1 = std::min(Ws - 1, floor_index(xhi + eps));
      if (x1 < x0) continue;
      const std::size_t base = static_cast<std::size_t>(y + 1) * F + 1;
      const std::int16_t* u = ws_.dir.data() + 2 * base;
      const float* mg = ws_.mag.data() + base;
      // l - l0 at x; the x range keeps it in [-eps, J + eps], so truncation and a clamp give
      // the bin (no-angle pixels have u = 0 and add nothing).
      // Runs of pixels in the same bin are summed in a register first.
      const double lrow = (x0 - r.cx) * r.dx + ry * r.dy - l0;
      int jrun = std::min(J - 1, std::max(0, static_cast<int>(lrow)));
      float run = 0;
      for (int x = x0; x <= x1; ++x) {
        const std::int32_t dot = u[2 * x] * idx + u[2 * x + 1] * idy;
        const int j = std::min(J - 1, std::max(0, static_cast<int>(lrow + (x - x0) * r.dx)));
        if (j != jrun) {
          S[jrun] += run;
          run = 0;
          jrun = j;
        }
        run += mg[x] * static_cast<float>(std::max(dot, std::int32_t(0)));
      }
      S[jrun] += run;
    }
    double* sorted = ws_.profile_sorted.data();
    std::copy(S, S + J, sorted);
    std::nth_element(sorted, sorted + J / 2, sorted + J);
    const double h = 0.5 * sorted[J / 2];
    if (!(h > 0)) return;
    const double mid = 0.5 * (r.lmin + r.lmax);
    // Start end: the first crossing of h from below, walking in from bin 0.
    if (S[0] >= h) {
      lo = r.lmin - 0.5;
    } else {
      int j = 1;
      while (j < J && S[j] < h) ++j;
      lo = j < J ? r.lmin + (j - 1) + (h - S[j - 1]) / (S[j] - S[j - 1]) : r.lmin;
      lo = std::min(lo, mid);
    }
    if (S[J - 1] >= h) {
      hi = r.lmax + 0.5;
    } else {
      int j = J - 2;
      while (j >= 0 && S[j] < h) --j;
      hi = j >= 0 ? r.lmin + (j + 1) - (h - S[j + 1]) / (S[j] - S[j + 1]) : r.lmax;
      hi = std::max(hi, mid);
    }
  }

  void search() {
    const double tau = p_.angle_tolerance_deg * constants<double>::deg_to_rad();
    const double prob = p_.angle_tolerance_deg / 180.0;
    const int Ws = ws_.sub_w, Hs = ws_.sub_h, F = Ws + 2;
    log_nt_ = 2.5 * (std::log10(static_cast<double>(Ws)) + std::log10(static_cast<double>(Hs))) +
              std::log10(11.0);
    const std::size_t min_size = static_cast<std::size_t>(-log_nt_ / std::log10(prob));
    const double inv = p_.scale < 1.0 ? 1.0 / p_.scale : 1.0;
    const float cos_tau = static_cast<float>(std::cos(tau));
    {
      double pk = prob;
      for (int i = 0; i < n_thresholds; ++i, pk *= 0.5) {
        threshold_p_[i] = pk;
        threshold_icp_[i] = compute_threshold(pk);
        threshold_logs_[i][0] = std::log(pk);
        threshold_logs_[i][1] = std::log1p(-pk);
      }
    }
    for (std::size_t o = 0; o < n_defined_; ++o) {
      const std::int32_t seed = ws_.order[o];
#if defined(__GNUC__) || defined(__clang__)
      // Seeds jump around the image: fetch a later seed's neighbourhood ahead of time.
      if (o + 8 < n_defined_) {
        const std::int32_t ahead = ws_.order[o + 8];
        __builtin_prefetch(ws_.status.data() + ahead - F);
        __builtin_prefetch(ws_.status.data() + ahead);
        __builtin_prefetch(ws_.status.data() + ahead + F);
        __builtin_prefetch(ws_.dir.data() + 2 * (ahead - F));
        __builtin_prefetch(ws_.dir.data() + 2 * ahead);
        __builtin_prefetch(ws_.dir.data() + 2 * (ahead + F));
      }
#endif
      if (ws_.status[static_cast<std::size_t>(seed)] != unused) continue;
      const int sy = seed / F - 1, sx = seed % F - 1;
      grow(seed, sx, sy, cos_tau);
      if (reg_n_ < min_size) continue;
      lsd_rect rec = region_to_rect(prob);
      if (p_.refine && !refine(rec, tau)) continue;
      const double lnfa = improve(rec);
      if (!(lnfa > p_.log_eps)) continue;
      const double nx = -rec.dy, ny = rec.dx, e = p_.endpoint_extension;
      double lo = rec.lmin, hi = rec.lmax;
      if (p_.half_maximum_ends) half_maximum_ends(rec, lo, hi);
      lo -= e;
      hi += e;
      // +0.5: the 2x2 gradient of pixel (x, y) sits at (x + 0.5, y + 0.5).
      const double ax = rec.cx + lo * rec.dx + rec.offset * nx + 0.5;
      const double ay = rec.cy + lo * rec.dy + rec.offset * ny + 0.5;
      const double bx = rec.cx + hi * rec.dx + rec.offset * nx + 0.5;
      const double by = rec.cy + hi * rec.dy + rec.offset * ny + 0.5;
      lsd_segment s;
      s.segment = segment2f(static_cast<float>(ax * inv), static_cast<float>(ay * inv),
                            static_cast<float>(bx * inv), static_cast<float>(by * inv));
      s.width = static_cast<float>(rec.width() * inv);
      s.log_nfa = static_cast<float>(lnfa);
      s.precision = static_cast<float>(rec.p);
      ws_.segments.push_back(s);
    }
  }

  lsd_workspace& ws_;
  const lsd_params& p_;
  float max_mag_ = 0;
  std::size_t n_defined_ = 0;
  std::size_t reg_n_ = 0;  // size of the current region in ws_.region
  double log_nt_ = 0;
  static constexpr int n_thresholds = 12;  // p0 .. p0 / 2^11 (§4.8 halves p at most 10 times)
  double threshold_p_[n_thresholds] = {};
  std::int32_t threshold_icp_[n_thresholds] = {};
  double threshold_logs_[n_thresholds][2] = {};  // ln p, ln(1 - p)
};

}  // namespace detail

/// Detect line segments in `img` (LSD, see the file comment). The result lives in `ws` and stays
/// valid until the next call with the same workspace; a call on an image of the size of the
/// previous one allocates nothing. A 0x0, 1x1 or constant image gives no segment.
template <class T>
inline const std::vector<lsd_segment>& detect_line_segments(image_view<const T> img,
                                                            const lsd_params& params,
                                                            lsd_workspace& ws) {
  static_assert(std::is_same<T, std::uint8_t>::value || std::is_same<T, std::uint16_t>::value ||
                    std::is_same<T, float>::value,
                "doorgeom: detect_line_segments supports uint8_t, uint16_t and float");
  params.validate();
  detail::lsd_engine(ws, params).run<T>(img);
  return ws.segments;
}

/// Convenience overload: its own workspace, returns a copy (allocates).
template <class T>
[[nodiscard]] inline std::vector<lsd_segment> detect_line_segments(image_view<const T> img,
                                                                   const lsd_params& params = {}) {
  lsd_workspace ws;
  return detect_line_segments<T>(img, params, ws);
}

}  // namespace doorgeom
