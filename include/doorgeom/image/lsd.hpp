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
///   docs/image.md, "Accuracy against OpenCV LSD"):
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
/// A caller-owned `lsd_workspace` and result vector make a detection on an image of the same size
/// allocate nothing: the first call sizes every buffer for the worst case of that image size.
///
/// Each step is a function over the workspace in include/doorgeom/detail/lsd/ (scale.hpp §4.1,
/// gradient.hpp §4.2, pseudo_order.hpp §4.3, region.hpp §4.4, rectangle.hpp §4.5, nfa.hpp and
/// nfa_batch.hpp §4.6, refine.hpp §4.7, improve.hpp §4.8, ends.hpp the half-maximum ends); this
/// header holds the parameters, the workspace, the public API and the orchestrator.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detail/lsd/common.hpp"
#include "doorgeom/detail/lsd/ends.hpp"
#include "doorgeom/detail/lsd/gradient.hpp"
#include "doorgeom/detail/lsd/improve.hpp"
#include "doorgeom/detail/lsd/nfa.hpp"
#include "doorgeom/detail/lsd/pseudo_order.hpp"
#include "doorgeom/detail/lsd/rectangle.hpp"
#include "doorgeom/detail/lsd/refine.hpp"
#include "doorgeom/detail/lsd/region.hpp"
#include "doorgeom/detail/lsd/scale.hpp"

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

/// Reusable buffers of `detect_line_segments`, one part per step. Not thread-safe: one per thread.
struct lsd_workspace {
  detail::lsd_scale scale;        ///< §4.1 kernels and the sub-sampled image
  detail::lsd_grid grid;          ///< §4.2 per-pixel |g|, level-line vectors, status
  detail::lsd_ordering ordering;  ///< §4.3 seeds by decreasing |g|
  detail::lsd_region region;      ///< §4.4 the current region
  detail::lsd_nfa_tables nfa;     ///< §4.6 log10 N_T, precision tables, ln(i!)
  detail::lsd_profile profile;    ///< profile of the half-maximum ends
};

namespace detail {

/// Sizes every buffer of `ws` for a w x h input with `p`'s scale (only when the geometry
/// changed), for the worst case of that size: later calls never grow a buffer. Also reserves
/// `out` for the worst case: one segment per two sub-sampled pixels (a segment's region keeps
/// at least two pixels of its own).
inline void lsd_prepare(lsd_workspace& ws, int w, int h, const lsd_params& p,
                        std::vector<lsd_segment>& out) {
  if (prepare_scale(ws.scale, w, h, p.scale, p.sigma_scale)) {
    const int Ws = ws.scale.sub_w, Hs = ws.scale.sub_h;
    const std::size_t ns = static_cast<std::size_t>(Ws) * static_cast<std::size_t>(Hs);
    prepare_grid(ws.grid, Ws, Hs);
    prepare_ordering(ws.ordering, ns);
    ws.region.points.resize(ns);
    ws.nfa.log_factorial.reserve(std::min<std::size_t>(4 * ns + 1024, std::size_t(1) << 20));
    prepare_profile(ws.profile, Ws, Hs);
  }
  const std::size_t ns =
      static_cast<std::size_t>(ws.scale.sub_w) * static_cast<std::size_t>(ws.scale.sub_h);
  out.reserve(ns / 2 + 1);
}

/// The output segment of validated rectangle `rec` with -log10 NFA `lnfa`: its axis from lo to hi
/// (the extreme pixels' centres, or the half-maximum ends), extended by endpoint_extension,
/// moved by the rectangle's offset and by the gradient's half-pixel position (the 2x2 gradient of
/// pixel (x, y) sits at (x + 0.5, y + 0.5)), scaled back to input pixels.
inline lsd_segment lsd_output_segment(lsd_workspace& ws, const lsd_params& p, const lsd_rect& rec,
                                      double lnfa) {
  const double inv = p.scale < 1.0 ? 1.0 / p.scale : 1.0;
  const double nx = -rec.dy, ny = rec.dx, e = p.endpoint_extension;
  double lo = rec.lmin, hi = rec.lmax;
  if (p.half_maximum_ends) half_maximum_ends(ws.grid, rec, ws.profile, lo, hi);
  lo -= e;
  hi += e;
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
  return s;
}

/// Fetches a later seed's neighbourhood ahead of time (seeds jump around the image).
inline void lsd_prefetch_seed(const lsd_grid& g, std::int32_t seed) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  const int F = g.stride();
  __builtin_prefetch(g.status.data() + seed - F);
  __builtin_prefetch(g.status.data() + seed);
  __builtin_prefetch(g.status.data() + seed + F);
  __builtin_prefetch(g.dir.data() + 2 * (seed - F));
  __builtin_prefetch(g.dir.data() + 2 * seed);
  __builtin_prefetch(g.dir.data() + 2 * (seed + F));
#else
  (void)g;
  (void)seed;
#endif
}

/// LSD §4.4-4.8 for every seed in pseudo-order: grow a region (§4.4), drop it below the minimal
/// size -log10 N_T / log10 p (§4.7), approximate it by a rectangle (§4.5), refine it (§4.7),
/// compute and improve its NFA (§4.6, §4.8), and output it when -log10 NFA > log_eps.
inline void lsd_search(lsd_workspace& ws, const lsd_params& p, std::vector<lsd_segment>& out) {
  lsd_grid& g = ws.grid;
  const int F = g.stride();
  const double tau = p.angle_tolerance_deg * constants<double>::deg_to_rad();
  const double prob = p.angle_tolerance_deg / 180.0;
  prepare_nfa(ws.nfa, g.w, g.h, prob);
  const std::size_t min_size = static_cast<std::size_t>(-ws.nfa.log_nt / std::log10(prob));
  const float cos_tau = static_cast<float>(std::cos(tau));
  for (std::size_t o = 0; o < g.n_defined; ++o) {
    const std::int32_t seed = ws.ordering.order[o];
    if (o + 8 < g.n_defined) lsd_prefetch_seed(g, ws.ordering.order[o + 8]);
    if (g.status[static_cast<std::size_t>(seed)] != lsd_unused) continue;
    grow_region(g, ws.region, seed, seed % F - 1, seed / F - 1, cos_tau);
    if (ws.region.size < min_size) continue;
    lsd_rect rec = region_to_rect(g, ws.region, prob, p.squared_magnitude_moments);
    if (p.refine &&
        !refine_region(g, ws.region, rec, p.density_threshold, p.squared_magnitude_moments))
      continue;
    const double lnfa = improve_rect(g, ws.nfa, rec, p.log_eps);
    if (!(lnfa > p.log_eps)) continue;
    out.push_back(lsd_output_segment(ws, p, rec, lnfa));
  }
}

}  // namespace detail

/// Detect line segments in `img` (LSD, see the file comment) into `out` (cleared first). A call
/// on an image of the size of the previous one with the same workspace, and an `out` that has
/// seen a call of that size, allocates nothing. A 0x0, 1x1 or constant image gives no segment.
/// Throws doorgeom::invalid_argument for invalid `params`.
template <class T>
inline void detect_line_segments(image_view<const T> img, const lsd_params& params,
                                 lsd_workspace& ws, std::vector<lsd_segment>& out) {
  static_assert(std::is_same<T, std::uint8_t>::value || std::is_same<T, std::uint16_t>::value ||
                    std::is_same<T, float>::value,
                "doorgeom: detect_line_segments supports uint8_t, uint16_t and float");
  params.validate();
  out.clear();
  detail::lsd_prepare(ws, img.width(), img.height(), params, out);
  if (ws.scale.sub_w < 2 || ws.scale.sub_h < 2) return;
  detail::gaussian_subsample(img, ws.scale);                   // §4.1
  detail::compute_gradient(ws.scale.sub.data(), params.quant,  // §4.2
                           params.angle_tolerance_deg, ws.grid);
  if (ws.grid.n_defined == 0) return;
  detail::pseudo_order(ws.grid, params.n_bins, ws.ordering);  // §4.3
  detail::lsd_search(ws, params, out);                        // §4.4-4.8
}

/// Convenience overload: its own workspace; the result is sized to the segments found.
template <class T>
[[nodiscard]] inline std::vector<lsd_segment> detect_line_segments(image_view<const T> img,
                                                                   const lsd_params& params = {}) {
  lsd_workspace ws;
  std::vector<lsd_segment> out;
  detect_line_segments<T>(img, params, ws, out);
  return std::vector<lsd_segment>(out.begin(), out.end());
}

}  // namespace doorgeom
