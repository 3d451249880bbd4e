// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Head-line fill ratio (lsd-door-detection-indoor-vehicle §3.4.2, Algorithm 2; after Yang and
/// Tian's fill-ratio).
///
/// A suspect head line ls_i is extended along its own line l_i until it meets the lines of both
/// vertical segments LV and RV (p_l = l_i x LV, p_r = l_i x RV). The pixels PT of the extended
/// segment p_l p_r are walked on the edge image; a pixel counts as filled when it, or one of its
/// neighbours within `vertical_reach` rows above or below it (the paper's "pixels near pt_i in y
/// coordinate"), is an edge pixel. FR = count / length.
///
/// Choices where the paper is silent: PT are the pixels of a DDA walk along the dominant axis of
/// p_l p_r, one per column for a near-horizontal head line (so the count can never exceed the
/// length); "length" is the number of walked pixels; pixels outside the image are walked but
/// never filled; an edge pixel is any non-zero value. A degenerate head line, a head line parallel
/// to LV or RV, or non-finite corners give FR = 0 and `valid = false`.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/segment.hpp"

namespace doorgeom {

struct fill_ratio_params {
  int vertical_reach = 1;  ///< rows above and below pt_i that also count (Alg. 2, line 8), px
  /// Largest vertical_reach accepted: far beyond any image's height (the walk never looks outside
  /// the image, so the work per pixel is also bounded by the image size).
  static constexpr int max_vertical_reach = 100000;
  void validate() const {
    DOORGEOM_CHECK(vertical_reach >= 0 && vertical_reach <= max_vertical_reach,
                   "fill_ratio_params.vertical_reach must be in [0, 100000]");
  }
};

template <class Scalar>
struct fill_ratio_result {
  double ratio = 0;          ///< FR in [0, 1]
  segment<Scalar> extended;  ///< p_l -> p_r
  std::size_t filled = 0;    ///< ed_ij: walked pixels counted as edge
  std::size_t length = 0;    ///< len_ij: walked pixels
  bool valid = false;        ///< false when the extension does not exist
};

namespace detail {
/// floor(v + 0.5) without a libm call (v is finite and far inside the long range here).
inline long round_half_up(double v) noexcept {
  const double u = v + 0.5;
  long r = static_cast<long>(u);
  return r - (u < static_cast<double>(r));
}
}  // namespace detail

/// Fill ratio of the pixel walk from p to q on `edges` (the inner loop of Algorithm 2).
/// With `stop_below` > 0 the walk stops as soon as FR >= stop_below has become impossible
/// (then `valid` stays true, `ratio` is below stop_below, and `filled` counts only what was
/// walked); the pipeline uses this to reject weak head lines early.
template <class Scalar, class T>
inline fill_ratio_result<Scalar> fill_ratio_of(const vec2<Scalar>& p, const vec2<Scalar>& q,
                                               image_view<const T> edges,
                                               const fill_ratio_params& params = {},
                                               double stop_below = 0) {
  params.validate();
  fill_ratio_result<Scalar> r;
  r.extended = segment<Scalar>(p, q);
  if (!all_finite(p) || !all_finite(q)) return r;
  const double px = static_cast<double>(p.x()), py = static_cast<double>(p.y());
  const double dx = static_cast<double>(q.x()) - px, dy = static_cast<double>(q.y()) - py;
  const double steps_d = std::max(std::abs(dx), std::abs(dy));
  if (!(steps_d <= 1e7)) return r;  // absurd extensions (nearly parallel lines) are not walked
  const long steps = std::max(1L, detail::round_half_up(steps_d));
  const long n = steps + 1;
  const bool horizontal = std::abs(dx) >= std::abs(dy);
  const int reach = params.vertical_reach;
  const long w = edges.width(), h = edges.height();
  // Across-walk neighbours: in y for a near-horizontal walk (the paper), in x otherwise.
  const long ox = horizontal ? 0 : 1, oy = horizontal ? 1 : 0;
  const double sx = dx / double(steps), sy = dy / double(steps);
  const long need =
      stop_below > 0 ? static_cast<long>(std::ceil(stop_below * double(n) - 1e-9)) : 0;
  long filled = 0;
  for (long k = 0; k < n; ++k) {
    const long x = detail::round_half_up(px + double(k) * sx);
    const long y = detail::round_half_up(py + double(k) * sy);
    bool hit = false;
    // Only the offsets that stay inside the image are looked at: at most one image column or
    // row per walked pixel, whatever the reach.
    const long c = horizontal ? y : x, extent = horizontal ? h : w;
    const long o0 = std::max<long>(-reach, -c), o1 = std::min<long>(reach, extent - 1 - c);
    for (long o = o0; o <= o1 && !hit; ++o) {
      const long xx = x + o * ox, yy = y + o * oy;
      if (xx >= 0 && yy >= 0 && xx < w && yy < h)
        hit = edges(static_cast<int>(xx), static_cast<int>(yy)) != T(0);
    }
    filled += hit;
    if (filled + (n - 1 - k) < need) break;  // FR >= stop_below can no longer be reached
  }
  r.filled = static_cast<std::size_t>(filled);
  r.length = static_cast<std::size_t>(n);
  r.ratio = double(filled) / double(n);
  r.valid = true;
  return r;
}

/// Algorithm 2: extend `head` to the lines of `left` and `right` and measure its fill ratio.
template <class Scalar, class T>
inline fill_ratio_result<Scalar> fill_ratio(const segment<Scalar>& head,
                                            const segment<Scalar>& left,
                                            const segment<Scalar>& right, image_view<const T> edges,
                                            const fill_ratio_params& params = {},
                                            double stop_below = 0) {
  params.validate();
  fill_ratio_result<Scalar> r;
  if (is_degenerate(head) || is_degenerate(left) || is_degenerate(right)) return r;
  const auto l = line<Scalar>::through(head);
  const auto pl = intersect(l, line<Scalar>::through(left));
  const auto pr = intersect(l, line<Scalar>::through(right));
  if (!pl || !pr) return r;
  return fill_ratio_of(*pl, *pr, edges, params, stop_below);
}

}  // namespace doorgeom
