// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Model construction of the RGB + depth open-door detector (monocular-depth-door-detection-thesis
/// §4.3.2): for every left edge and every right edge to its right,
///   1. the upper-edge search boundaries: x_alpha-left = min x(left) - alpha, x_beta-left =
///      min x(left) - beta, y_alpha-left = top y(left) + alpha, and mirrored on the right edge
///      (max x + alpha, max x + beta, its top y + alpha);
///   2. every top edge whose left and right endpoints lie above y_alpha-left and y_alpha-right is
///      classified by its x extent into the four configurations of Fig. 4.15 (1: within
///      [x_alpha-left, x_alpha-right]; 2: reaches past x_alpha-left only; 3: past x_alpha-right
///      only; 4: past both, rejected; anything reaching past an x_beta is unsuitable too);
///   3. configurations 2 and 3: the doorway's upper edge (a colour line close to the door's upper
///      edge, else the door's upper edge itself) and its left (2) or right (3) edge: the colour
///      line nearest below the doorway top's outer endpoint, kept only when no depth line is
///      similar to it (the uniqueness check);
///   4. the corners: intersections of the left, right and upper edges and of the bottom edge,
///      which mirrors the upper edge's direction (dx, dy) -> (dx, -dy) through the lowest bottom
///      endpoint of the two sides; when the two bottom endpoints differ by more than
///      `bottom_diff_px`, two models are built, one through each.
///
/// Choices where the thesis is loose (pinned by tests/test_detect_rgbd_model.cpp):
/// - "To the right": the right edge's smallest x exceeds the left edge's largest x by at least
///   min_pair_gap_px.
/// - "Close proximity" of the doorway's upper edge: a colour line within 10 degrees of the door's
///   upper edge, both endpoints within doorway_top_px of its line, sharing some x range with it;
///   the nearest (mean endpoint distance) wins.
/// - The doorway side edge: a vertical colour line passing within doorway_side_px of the anchor
///   (the doorway top's outer endpoint), reaching below it, lying beyond the door's side by more
///   than alpha; the nearest to the anchor wins. "Similar" depth line: within 10 degrees, its
///   midpoint within unique_px of the colour line's line, sharing some y range.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/rgbd_door/params.hpp"
#include "doorgeom/detect/rgbd_door/types.hpp"

namespace doorgeom {

/// The upper-edge search boundaries of §4.3.2 (Fig. 4.14), in pixels.
struct upper_edge_bounds {
  float x_alpha_left = 0, x_beta_left = 0, y_alpha_left = 0;
  float x_alpha_right = 0, x_beta_right = 0, y_alpha_right = 0;
};

/// §4.3.2 step 1 for a left and a right edge (vertical lines, a = top). alpha, beta in pixels.
inline upper_edge_bounds upper_edge_search_bounds(const segment2f& left, const segment2f& right,
                                                  double alpha, double beta) noexcept {
  upper_edge_bounds b;
  const double lx = std::min(left.a.x(), left.b.x()), rx = std::max(right.a.x(), right.b.x());
  const double ly = std::min(left.a.y(), left.b.y()), ry = std::min(right.a.y(), right.b.y());
  b.x_alpha_left = float(lx - alpha);
  b.x_beta_left = float(lx - beta);
  b.y_alpha_left = float(ly + alpha);
  b.x_alpha_right = float(rx + alpha);
  b.x_beta_right = float(rx + beta);
  b.y_alpha_right = float(ry + alpha);
  return b;
}

/// §4.3.2 step 2: the configuration of an upper edge (a horizontal line) for the bounds.
inline rgbd_door_config classify_upper_edge(const segment2f& top,
                                            const upper_edge_bounds& b) noexcept {
  const vec2<float>& l = top.a.x() <= top.b.x() ? top.a : top.b;
  const vec2<float>& r = top.a.x() <= top.b.x() ? top.b : top.a;
  if (!(l.y() < b.y_alpha_left && r.y() < b.y_alpha_right)) return rgbd_door_config::unsuitable;
  if (l.x() < b.x_beta_left || r.x() > b.x_beta_right) return rgbd_door_config::unsuitable;
  const bool past_left = l.x()<b.x_alpha_left, past_right = r.x()> b.x_alpha_right;
  if (past_left && past_right) return rgbd_door_config::too_wide;
  if (past_left) return rgbd_door_config::door_right_of_doorway;
  if (past_right) return rgbd_door_config::door_left_of_doorway;
  return rgbd_door_config::door_equals_doorway;
}

namespace detail {

inline bool x_overlap(const segment2f& s, const segment2f& t) noexcept {
  return std::min(std::max(s.a.x(), s.b.x()), std::max(t.a.x(), t.b.x())) >
         std::max(std::min(s.a.x(), s.b.x()), std::min(t.a.x(), t.b.x()));
}
inline bool y_overlap(const segment2f& s, const segment2f& t) noexcept {
  return std::min(std::max(s.a.y(), s.b.y()), std::max(t.a.y(), t.b.y())) >
         std::max(std::min(s.a.y(), s.b.y()), std::min(t.a.y(), t.b.y()));
}
inline bool within_deg(const segment2f& s, const segment2f& t, double deg) noexcept {
  return double(angle_between(s, t)) <= deg2rad(deg);
}

}  // namespace detail

/// §4.3.2 step 3, the doorway's upper edge: the nearest colour line in close proximity to the
/// door's upper edge (file comment), else the door's upper edge itself.
inline segment2f find_doorway_top(const segment2f& door_top, const rgbd_lines& colour,
                                  double near_px) noexcept {
  segment2f best = door_top;
  double best_d = std::numeric_limits<double>::infinity();
  for (const segment2f& h : colour.horizontal) {
    if (!detail::within_deg(h, door_top, 10.0) || !detail::x_overlap(h, door_top)) continue;
    const double da = distance_to_line(h.a, door_top), db = distance_to_line(h.b, door_top);
    if (!(da <= near_px && db <= near_px)) continue;
    if (da + db < best_d) best_d = da + db, best = h;
  }
  return best;
}

/// §4.3.2 step 3, the doorway's side edge for configuration 2 (`left_side` true: the doorway's
/// left edge, left of the door's left edge `door_side`) or 3 (its right edge), with the
/// uniqueness check against the vertical depth lines. Empty when none is found or it is not unique.
inline std::optional<segment2f> find_doorway_side(const segment2f& doorway_top,
                                                  const segment2f& door_side, bool left_side,
                                                  const rgbd_lines& colour, const rgbd_lines& depth,
                                                  const rgbd_model_params& p,
                                                  double px_scale) noexcept {
  const vec2<float> anchor =
      (doorway_top.a.x() <= doorway_top.b.x()) == left_side ? doorway_top.a : doorway_top.b;
  const double radius = p.doorway_side_px * px_scale, alpha = p.alpha_px * px_scale;
  const double side_x = 0.5 * double(door_side.a.x() + door_side.b.x());
  std::optional<segment2f> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const segment2f& v : colour.vertical) {
    const double d = distance_to_segment(anchor, v);
    if (!(d <= radius) || !(double(v.b.y()) > double(anchor.y()) + radius)) continue;
    const double mx = 0.5 * double(v.a.x() + v.b.x());
    if (left_side ? !(mx < side_x - alpha) : !(mx > side_x + alpha)) continue;
    if (d < best_d) best_d = d, best = v;
  }
  if (!best) return std::nullopt;
  for (const segment2f& dl : depth.vertical)
    if (detail::within_deg(dl, *best, 10.0) && detail::y_overlap(dl, *best) &&
        distance_to_line(midpoint(dl), *best) <= p.unique_px * px_scale)
      return std::nullopt;  // a similar depth line: not unique (§4.3.2)
  return best;
}

/// doorgeom's side extension (rgbd_model_params::extend_sides_with_colour): the side (a vertical
/// depth line, a = top) with its bottom moved down to the lowest bottom of the colour lines
/// collinear with it (both ends within extend_distance_px of its line, starting at most
/// extend_gap_px below its bottom) that reach farther down; the direction stays the depth line's.
inline segment2f extend_side(const segment2f& side, const rgbd_lines& colour,
                             const rgbd_model_params& p, double px_scale) noexcept {
  const double near = p.extend_distance_px * px_scale, gap = p.extend_gap_px * px_scale;
  double bottom = double(side.b.y());
  for (const segment2f& v : colour.vertical) {
    if (!(distance_to_line(v.a, side) <= near && distance_to_line(v.b, side) <= near)) continue;
    if (!(double(v.a.y()) <= double(side.b.y()) + gap)) continue;
    bottom = std::max(bottom, double(v.b.y()));
  }
  if (!(bottom > double(side.b.y()))) return side;
  const vec2<float> d = side.b - side.a;
  if (!(std::abs(d.y()) > 0)) return side;
  const float t = float((bottom - double(side.a.y())) / double(d.y()));
  return segment2f(side.a, side.a + t * d);
}

/// The line through `through` with the mirrored direction of the upper edge (§4.3.2 step 4).
inline line2f mirrored_bottom(const segment2f& top, const vec2<float>& through) noexcept {
  const vec2<float> d = top.b - top.a;
  return line2f(through, vec2<float>(d.x(), -d.y()));
}

/// §4.3.2 step 4: corners top-left, top-right, bottom-right, bottom-left of the lines; false when
/// two of them are parallel.
inline bool door_corners(const segment2f& left, const segment2f& right, const segment2f& top,
                         const line2f& bottom, quad<float>& q) noexcept {
  const line2f L = line2f::through(left), R = line2f::through(right), T = line2f::through(top);
  const auto tl = intersect(T, L), tr = intersect(T, R), br = intersect(bottom, R),
             bl = intersect(bottom, L);
  if (!tl || !tr || !br || !bl) return false;
  q = {*tl, *tr, *br, *bl};
  return true;
}

/// §4.3.2 steps 3-4 for one (left, right, upper edge) triple of configuration 1-3: appends one or
/// two door models to `out`.
inline void assemble_models(const segment2f& left, const segment2f& right, const segment2f& top,
                            rgbd_door_config config, const rgbd_lines& colour,
                            const rgbd_lines& depth, const rgbd_model_params& p, double px_scale,
                            std::vector<rgbd_door>& out) {
  rgbd_door m;
  m.left = left;
  m.right = right;
  m.top = top;
  m.config = config;
  m.left_side = p.extend_sides_with_colour ? extend_side(left, colour, p, px_scale) : left;
  m.right_side = p.extend_sides_with_colour ? extend_side(right, colour, p, px_scale) : right;
  m.doorway_top = find_doorway_top(top, colour, p.doorway_top_px * px_scale);
  if (config == rgbd_door_config::door_equals_doorway && p.doorway_from_colour_top) {
    const rgbd_door_config c = classify_upper_edge(
        m.doorway_top,
        upper_edge_search_bounds(left, right, p.alpha_px * px_scale, p.beta_px * px_scale));
    if (c == rgbd_door_config::door_right_of_doorway || c == rgbd_door_config::door_left_of_doorway)
      m.config = config = c;
  }
  if (config == rgbd_door_config::door_right_of_doorway ||
      config == rgbd_door_config::door_left_of_doorway) {
    const bool left_side = config == rgbd_door_config::door_right_of_doorway;
    const auto side = find_doorway_side(m.doorway_top, left_side ? left : right, left_side, colour,
                                        depth, p, px_scale);
    if (side) {
      m.has_doorway_edges = true;
      m.doorway_side = *side;
    }
  }
  // Vertical lines run top to bottom: b is the bottom endpoint.
  const vec2<float>& lb = m.left_side.b;
  const vec2<float>& rb = m.right_side.b;
  if (std::abs(double(lb.y()) - double(rb.y())) <= p.bottom_diff_px * px_scale) {
    if (door_corners(m.left_side, m.right_side, top,
                     mirrored_bottom(top, lb.y() >= rb.y() ? lb : rb), m.polygon))
      out.push_back(m);
    return;
  }
  for (const vec2<float>* through : {&lb, &rb})
    if (door_corners(m.left_side, m.right_side, top, mirrored_bottom(top, *through), m.polygon))
      out.push_back(m);
}

/// §4.3.2: every door model of the edge groups (indices into depth.vertical / .horizontal), at
/// most `max_models` (the cap bounds the work on cluttered images). `out` is cleared first.
inline void construct_models(const rgbd_lines& depth, const rgbd_lines& colour,
                             const std::vector<std::uint32_t>& top_edges,
                             const std::vector<std::uint32_t>& left_edges,
                             const std::vector<std::uint32_t>& right_edges,
                             const rgbd_model_params& p, double px_scale, std::size_t max_models,
                             std::vector<rgbd_door>& out) {
  out.clear();
  const double alpha = p.alpha_px * px_scale, beta = p.beta_px * px_scale;
  for (const std::uint32_t li : left_edges) {
    const segment2f& L = depth.vertical[li];
    const double lx = std::max(L.a.x(), L.b.x());
    for (const std::uint32_t ri : right_edges) {
      const segment2f& R = depth.vertical[ri];
      if (!(std::min(R.a.x(), R.b.x()) > lx + p.min_pair_gap_px * px_scale)) continue;
      const upper_edge_bounds b = upper_edge_search_bounds(L, R, alpha, beta);
      for (const std::uint32_t ti : top_edges) {
        const rgbd_door_config c = classify_upper_edge(depth.horizontal[ti], b);
        if (c == rgbd_door_config::unsuitable || c == rgbd_door_config::too_wide) continue;
        if (out.size() + 2 > max_models) return;
        assemble_models(L, R, depth.horizontal[ti], c, colour, depth, p, px_scale, out);
      }
    }
  }
}

}  // namespace doorgeom
