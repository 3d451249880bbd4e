// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Model validation of the RGB + depth open-door detector (monocular-depth-door-detection-thesis
/// §4.4.1-4.4.3):
///   §4.4.1 geometry: each upper corner above its lower corner, left corners left of the right
///          ones, a convex quadrilateral, width and height above the minimum;
///   §4.4.2 edges: each side (the model's corner-to-corner line) still a left (right) edge under
///          the reduced majority; its lower half (midpoint to bottom corner) still one under the
///          default majority with the lowered threshold; the bottom side a bottom edge under the
///          small threshold (the floor's own slope) and no edge under the default threshold with
///          the smaller majority (else it is a window's lower edge);
///   §4.4.3 rectangle: no top / left / right edge inside the model comparable in length to its
///          width / height, and none that starts inside it and crosses its outline, lines close to
///          the model's sides being that side's own prototypes and disregarded.
///
/// Choices where the thesis is loose (pinned by tests/test_detect_rgbd_validation.cpp):
/// - The half-line of §4.4.2 joins the side's midpoint to the model's bottom corner.
/// - The sides are clipped to the image rows before their re-test (a sample outside the image
///   cannot vote).
/// - Width = the shorter of the top and bottom sides, height = the shorter of the two sides; both
///   must exceed the minimum (the thesis: "exceed minimum length requirements"), so a model exactly
///   min_width_px wide is rejected.
/// - "Inside": the segment's midpoint lies in the model; "comparable": length >= comparable_ratio
///   x the model's width (top edges) or height (side edges); "crosses out": one endpoint inside
///   the model, the other outside it; "close to a side": both endpoints within near_px of that
///   side's line.
/// - doorgeom extensions (off in paper()): a bottom side out of view (within border_bottom_px of
///   the image's lower border, or below it) skips the two bottom checks; `floor_below_check`
///   keeps a model whose bottom side fails the window test when the depth below it falls towards
///   the camera like a floor (a wall under a window does not).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/rgbd_door/edge_grouping.hpp"
#include "doorgeom/detect/rgbd_door/params.hpp"
#include "doorgeom/detect/rgbd_door/types.hpp"

namespace doorgeom {

/// §4.4.1: the geometric checks (see the file comment).
inline bool geometric_validation(const quad<float>& q, const rgbd_validation_params& p,
                                 double px_scale) noexcept {
  const vec2<float>&tl = q[0], &tr = q[1], &br = q[2], &bl = q[3];
  for (const vec2<float>& c : q)
    if (!all_finite(c)) return false;
  if (!(tl.y() < bl.y() && tr.y() < br.y() && tl.x() < tr.x() && bl.x() < br.x())) return false;
  // Convex: every turn has one sign (for four vertices that also rules out a bow-tie).
  int pos = 0, neg = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const float c =
        cross2(vec2<float>(q[(i + 1) % 4] - q[i]), vec2<float>(q[(i + 2) % 4] - q[(i + 1) % 4]));
    pos += c > 0;
    neg += c < 0;
  }
  if (!(pos == 4 || neg == 4)) return false;
  const double width = std::min((tr - tl).norm(), (br - bl).norm());
  const double height = std::min((bl - tl).norm(), (br - tr).norm());
  return width > p.min_width_px * px_scale && height > p.min_height_px * px_scale;
}

namespace detail {
/// The part of a top-to-bottom side within rows [0, rows - 1]; degenerate when none is.
inline segment2f clip_rows(const segment2f& s, int rows) noexcept {
  const double y0 = double(s.a.y()), y1 = double(s.b.y()), last = double(rows - 1);
  const double dy = y1 - y0;
  if (!(dy > 0)) return s;
  const double t0 = std::clamp((0.0 - y0) / dy, 0.0, 1.0),
               t1 = std::clamp((last - y0) / dy, 0.0, 1.0);
  const vec2<float> d = s.b - s.a;
  return segment2f(s.a + float(t0) * d, s.a + float(t1) * d);
}
}  // namespace detail

/// §4.4.2 for one side: the whole side under the reduced majority and its lower half under the
/// lowered threshold must both show the expected flag (left for the left side).
inline bool side_validation(image_view<const float> depth, const segment2f& side, bool left_side,
                            const rgbd_edge_test_params& ep, const rgbd_validation_params& vp,
                            double px_scale) noexcept {
  const segment2f s = detail::clip_rows(side, depth.height());
  if (is_degenerate(s)) return false;
  const vertical_edge want = left_side ? vertical_edge::left : vertical_edge::right;
  if (is_vertical_edge(depth, s, ep, px_scale, ep.threshold, vp.reduced_majority) != want)
    return false;
  const segment2f half(midpoint(s), s.b);
  return is_vertical_edge(depth, half, ep, px_scale, vp.half_threshold, ep.majority) == want;
}

/// doorgeom's floor test below a bottom side: the depth `distance` below it exceeds the depth
/// three times as far below by floor_slope per pixel, at more than the default majority of the
/// points (a floor recedes upwards; a wall under a window does not).
inline bool floor_below(image_view<const float> depth, const segment2f& bottom,
                        const rgbd_edge_test_params& ep, const rgbd_validation_params& vp,
                        double px_scale) noexcept {
  const double d = ep.distance_px * px_scale;
  const segment2f lower(bottom.a + vec2<float>(0, float(2 * d)),
                        bottom.b + vec2<float>(0, float(2 * d)));
  // The vertical test at `lower` compares depth d above and d below it: floor = above farther.
  const edge_votes v =
      depth_edge_votes(depth, lower, true, ep.spacing_px * px_scale, d, vp.floor_slope * 2 * d);
  return v.negative_share() > ep.majority;
}

/// §4.4.2 for the bottom side (bottom-left to bottom-right): the floor check and the window test,
/// with doorgeom's border and floor rules where enabled (file comment).
inline bool bottom_validation(image_view<const float> depth, const quad<float>& q,
                              const rgbd_edge_test_params& ep, const rgbd_validation_params& vp,
                              double px_scale) noexcept {
  const segment2f bottom(q[3], q[2]);
  if (vp.border_bottom_px >= 0 && double(std::max(q[2].y(), q[3].y())) >=
                                      double(depth.height() - 1) - vp.border_bottom_px * px_scale)
    return true;  // out of view: nothing to test
  if (is_horizontal_edge(depth, bottom, ep, px_scale, vp.bottom_threshold, ep.majority) !=
      horizontal_edge::bottom)
    return false;
  if (is_horizontal_edge(depth, bottom, ep, px_scale, ep.threshold, vp.window_majority) ==
      horizontal_edge::none)
    return true;
  return vp.floor_below_check && floor_below(depth, bottom, ep, vp, px_scale);
}

namespace detail {
/// The model side from `top` to `bottom`, ending instead at row `last_y` when that is above.
inline segment2f side_until(const vec2<float>& top, const vec2<float>& bottom,
                            double last_y) noexcept {
  const double dy = double(bottom.y()) - double(top.y());
  if (!(dy > 0) || !(last_y < double(bottom.y()))) return segment2f(top, bottom);
  const double t = std::clamp((last_y - double(top.y())) / dy, 0.0, 1.0);
  return segment2f(top, top + float(t) * (bottom - top));
}
}  // namespace detail

/// §4.4.2: both sides and the bottom of model `m`. With `depth_part_only` (doorgeom's side
/// extension) a side is re-tested only down to the bottom of its depth line: below it lies the
/// part taken from the colour line, which has no depth step to show.
inline bool edge_validation(image_view<const float> depth, const rgbd_door& m,
                            const rgbd_edge_test_params& ep, const rgbd_validation_params& vp,
                            double px_scale, bool depth_part_only,
                            bool* sides_failed = nullptr) noexcept {
  const quad<float>& q = m.polygon;
  const double inf = std::numeric_limits<double>::infinity();
  const segment2f left =
      detail::side_until(q[0], q[3], depth_part_only ? double(m.left.b.y()) : inf);
  const segment2f right =
      detail::side_until(q[1], q[2], depth_part_only ? double(m.right.b.y()) : inf);
  const bool sides = side_validation(depth, left, true, ep, vp, px_scale) &&
                     side_validation(depth, right, false, ep, vp, px_scale);
  if (sides_failed) *sides_failed = !sides;
  return sides && bottom_validation(depth, q, ep, vp, px_scale);
}

namespace detail {
inline bool point_in_quad(const quad<float>& q, const vec2<float>& p) noexcept {
  // Convex, in order: the point is on one side of every edge.
  int pos = 0, neg = 0;
  for (int i = 0; i < 4; ++i) {
    const vec2<float>& a = q[static_cast<std::size_t>(i)];
    const vec2<float>& b = q[static_cast<std::size_t>((i + 1) % 4)];
    const float c = cross2(vec2<float>(b - a), vec2<float>(p - a));
    if (c > 0) ++pos;
    if (c < 0) ++neg;
  }
  return pos == 0 || neg == 0;
}
inline bool near_a_side(const quad<float>& q, const segment2f& s, double near) noexcept {
  for (int i = 0; i < 4; ++i) {
    const segment2f side(q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>((i + 1) % 4)]);
    if (distance_to_line(s.a, side) <= near && distance_to_line(s.b, side) <= near) return true;
  }
  return false;
}
/// One edge line against the model (§4.4.3): true when it breaks the rectangle.
inline bool breaks_rectangle(const quad<float>& q, const segment2f& s, double comparable,
                             double near) noexcept {
  if (near_a_side(q, s, near)) return false;
  const bool ia = point_in_quad(q, s.a), ib = point_in_quad(q, s.b);
  if (ia != ib) return true;  // starts inside, crosses out
  return point_in_quad(q, midpoint(s)) && double(length(s)) >= comparable;
}
}  // namespace detail

/// §4.4.3: no top, left or right edge inside the model comparable to its width / height and none
/// crossing out of it (file comment). The model's own three lines are disregarded by nearness.
inline bool rectangle_validation(const quad<float>& q, const rgbd_lines& depth,
                                 const std::vector<std::uint32_t>& top_edges,
                                 const std::vector<std::uint32_t>& left_edges,
                                 const std::vector<std::uint32_t>& right_edges,
                                 const rgbd_validation_params& p, double px_scale) noexcept {
  const double width = std::min((q[1] - q[0]).norm(), (q[2] - q[3]).norm());
  const double height = std::min((q[3] - q[0]).norm(), (q[2] - q[1]).norm());
  const double near = p.near_px * px_scale;
  for (const std::uint32_t i : top_edges)
    if (detail::breaks_rectangle(q, depth.horizontal[i], p.comparable_ratio * width, near))
      return false;
  for (const auto* group : {&left_edges, &right_edges})
    for (const std::uint32_t i : *group)
      if (detail::breaks_rectangle(q, depth.vertical[i], p.comparable_ratio * height, near))
        return false;
  return true;
}

}  // namespace doorgeom
