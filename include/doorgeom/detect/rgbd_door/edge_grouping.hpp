// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Edge grouping of the RGB + depth open-door detector (monocular-depth-door-detection-thesis
/// §4.3.1): the depth-edge tests `is_horizontal_edge` and `is_vertical_edge` and the top, left and
/// right edge groups built from the depth lines.
///
/// The test: points are interpolated along the line every `spacing_px` (k = max(1,
/// ceil(length / spacing)) intervals, k + 1 points with both ends); at each point the normalised
/// depth is read `distance_px` above and below it (horizontal test) or left and right of it
/// (vertical test), along the image axes, at the nearest pixel. With diff = below - above (right -
/// left), the point is flagged top (left) when diff > threshold, bottom (right) when diff <
/// -threshold, and no edge otherwise; a point whose two depths are not both readable (outside the
/// image or missing) is no edge. The line is a top (left) edge when the top (left) flags are more
/// than `majority` of the control array, a bottom (right) edge when those are, else no edge.
///
/// Why these readings: the thesis says "above and below" and "left and right", so the offsets are
/// along the image axes, not the line normal (the same for the near-axis lines of §4.1). A door's
/// upper edge has the wall above and the opening, farther away, below: depth increases downwards,
/// hence top = positive diff; a left door edge has the opening on its right.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/rgbd_door/params.hpp"
#include "doorgeom/detect/rgbd_door/types.hpp"

namespace doorgeom {

/// Normalised depth at the nearest pixel of (x, y); NaN outside the image or where missing.
inline float depth_at(image_view<const float> depth, double x, double y) noexcept {
  const double rx = std::floor(x + 0.5), ry = std::floor(y + 0.5);
  if (!(rx >= 0 && ry >= 0 && rx < depth.width() && ry < depth.height()))
    return std::numeric_limits<float>::quiet_NaN();
  return depth(static_cast<int>(rx), static_cast<int>(ry));
}

/// The control array of one edge test (§4.3.1), see the file comment. `horizontal` selects the
/// above / below test, else left / right. Lengths here are in pixels (already scaled).
inline edge_votes depth_edge_votes(image_view<const float> depth, const segment2f& line,
                                   bool horizontal, double spacing_px, double distance_px,
                                   double threshold) noexcept {
  edge_votes v;
  if (!all_finite(line.a) || !all_finite(line.b)) return v;
  const double len = static_cast<double>(length(line));
  const double k = std::min(1e5, std::max(1.0, std::ceil(len / spacing_px)));
  const auto steps = static_cast<std::size_t>(k);
  for (std::size_t j = 0; j <= steps; ++j) {
    const double t = double(j) / double(steps);
    const double x = double(line.a.x()) + t * double(line.b.x() - line.a.x());
    const double y = double(line.a.y()) + t * double(line.b.y() - line.a.y());
    const float before =
        horizontal ? depth_at(depth, x, y - distance_px) : depth_at(depth, x - distance_px, y);
    const float after =
        horizontal ? depth_at(depth, x, y + distance_px) : depth_at(depth, x + distance_px, y);
    ++v.samples;
    if (std::isnan(before) || std::isnan(after)) continue;
    const double diff = double(after) - double(before);
    if (diff > threshold)
      ++v.positive;
    else if (diff < -threshold)
      ++v.negative;
  }
  return v;
}

namespace detail {
inline int majority_flag(const edge_votes& v, double majority) noexcept {
  if (v.positive_share() > majority) return 1;
  if (v.negative_share() > majority) return -1;
  return 0;
}
}  // namespace detail

/// `is_horizontal_edge` (§4.3.1): top, bottom or no edge. Lengths in `p` are multiplied by
/// `px_scale`; `threshold` and `majority` override p's (the validation of §4.4.2 re-runs the test
/// with other values).
inline horizontal_edge is_horizontal_edge(image_view<const float> depth, const segment2f& line,
                                          const rgbd_edge_test_params& p, double px_scale,
                                          double threshold, double majority,
                                          edge_votes* votes = nullptr) noexcept {
  const edge_votes v = depth_edge_votes(depth, line, true, p.spacing_px * px_scale,
                                        p.distance_px * px_scale, threshold);
  if (votes) *votes = v;
  const int f = detail::majority_flag(v, majority);
  return f > 0 ? horizontal_edge::top : (f < 0 ? horizontal_edge::bottom : horizontal_edge::none);
}

/// `is_vertical_edge` (§4.3.1): left, right or no edge; see is_horizontal_edge.
inline vertical_edge is_vertical_edge(image_view<const float> depth, const segment2f& line,
                                      const rgbd_edge_test_params& p, double px_scale,
                                      double threshold, double majority,
                                      edge_votes* votes = nullptr) noexcept {
  const edge_votes v = depth_edge_votes(depth, line, false, p.spacing_px * px_scale,
                                        p.distance_px * px_scale, threshold);
  if (votes) *votes = v;
  const int f = detail::majority_flag(v, majority);
  return f > 0 ? vertical_edge::left : (f < 0 ? vertical_edge::right : vertical_edge::none);
}

/// §4.3.1: the top edges among the horizontal depth lines and the left and right edges among the
/// vertical ones, as indices into `lines` (cleared first), with the default threshold and
/// majority of `p`.
inline void group_edges(image_view<const float> depth, const rgbd_lines& lines,
                        const rgbd_edge_test_params& p, double px_scale,
                        std::vector<std::uint32_t>& top, std::vector<std::uint32_t>& left,
                        std::vector<std::uint32_t>& right) {
  top.clear();
  left.clear();
  right.clear();
  for (std::size_t i = 0; i < lines.horizontal.size(); ++i)
    if (is_horizontal_edge(depth, lines.horizontal[i], p, px_scale, p.threshold, p.majority) ==
        horizontal_edge::top)
      top.push_back(static_cast<std::uint32_t>(i));
  for (std::size_t i = 0; i < lines.vertical.size(); ++i) {
    const vertical_edge e =
        is_vertical_edge(depth, lines.vertical[i], p, px_scale, p.threshold, p.majority);
    if (e == vertical_edge::left) left.push_back(static_cast<std::uint32_t>(i));
    if (e == vertical_edge::right) right.push_back(static_cast<std::uint32_t>(i));
  }
}

}  // namespace doorgeom
