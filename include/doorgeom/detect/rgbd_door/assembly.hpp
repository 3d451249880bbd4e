// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Doorway integration, doorway assembly and the final filter of the RGB + depth open-door
/// detector (monocular-depth-door-detection-thesis §4.4.4-4.4.6):
///   §4.4.4 a validated model of configuration 2 or 3 whose doorway side edge was found gets a
///          doorway; every other model is a door on its own;
///   §4.4.5 configuration 3: the doorway's upper corners are the intersections of the doorway's
///          upper edge with the door's left line and with the doorway's right edge; its bottom edge
///          mirrors the doorway's upper edge through the lowest of the doorway right edge's bottom
///          endpoint, the door's bottom-left corner and the door's original left edge's bottom
///          endpoint; its lower corners are that bottom's intersections with the same two lines.
///          Configuration 2 is the mirror image (doorway left edge, door's right line);
///   §4.4.6 of two doors overlapping by more than `overlap` the larger is kept.
///
/// Choices: "overlaps by more than 90 %" is read as intersection area / the smaller door's area
/// (the door polygons, not the doorways); doors are visited by decreasing area, so the largest of
/// a group of nested doors is the one kept.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "doorgeom/core/line.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/detect/rgbd_door/model_construction.hpp"
#include "doorgeom/detect/rgbd_door/types.hpp"

namespace doorgeom {

/// §4.4.4-4.4.5: fills m.doorway (and sets has_doorway) for a model of configuration 2 or 3 with
/// its doorway edges; returns has_doorway.
inline bool assemble_doorway(rgbd_door& m) noexcept {
  m.has_doorway = false;
  if (!m.has_doorway_edges) return false;
  const bool config3 = m.config == rgbd_door_config::door_left_of_doorway;
  if (!config3 && m.config != rgbd_door_config::door_right_of_doorway) return false;
  const segment2f& door_line = config3 ? m.left_side : m.right_side;
  const vec2<float>& corner = config3 ? m.polygon[3] : m.polygon[2];
  // The lowest (largest y) of the three points of §4.4.5.
  vec2<float> low = m.doorway_side.b;
  for (const vec2<float>& p : {corner, door_line.b})
    if (p.y() > low.y()) low = p;
  const line2f bottom = mirrored_bottom(m.doorway_top, low);
  quad<float> q = detail::zero_quad();
  const segment2f& left = config3 ? door_line : m.doorway_side;
  const segment2f& right = config3 ? m.doorway_side : door_line;
  if (!door_corners(left, right, m.doorway_top, bottom, q)) return false;
  m.doorway = q;
  m.has_doorway = true;
  return true;
}

namespace detail {
/// Intersection area of two convex quads from their IoU: I = IoU (A + B) / (1 + IoU).
inline double quad_intersection_area(const quad<float>& p, const quad<float>& q, double ap,
                                     double aq) noexcept {
  const double u = double(iou(p, q));
  return u > 0 ? u * (ap + aq) / (1.0 + u) : 0.0;
}
}  // namespace detail

/// §4.4.6: keeps the largest of doors that overlap by more than `overlap` (file comment), in
/// place; `area` is scratch. Returns the number removed.
inline std::size_t filter_overlapping(std::vector<rgbd_door>& doors, double overlap,
                                      std::vector<double>& area) {
  std::sort(doors.begin(), doors.end(), [](const rgbd_door& a, const rgbd_door& b) {
    const double aa = double(doorgeom::area(a.polygon)), ab = double(doorgeom::area(b.polygon));
    if (aa != ab) return aa > ab;
    return a.score > b.score;
  });
  area.clear();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < doors.size(); ++i) {
    const double a = double(doorgeom::area(doors[i].polygon));
    bool keep = a > 0;
    for (std::size_t j = 0; j < kept && keep; ++j) {
      const double inter =
          detail::quad_intersection_area(doors[i].polygon, doors[j].polygon, a, area[j]);
      if (inter > overlap * std::min(a, area[j])) keep = false;
    }
    if (!keep) continue;
    if (kept != i) doors[kept] = doors[i];
    area.push_back(a);
    ++kept;
  }
  const std::size_t removed = doors.size() - kept;
  doors.resize(kept);
  return removed;
}

}  // namespace doorgeom
