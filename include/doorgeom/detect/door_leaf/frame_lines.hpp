// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The frame lines of a door leaf and what Table I measures along them
/// (door-leaf-detection-3d-sensor, §III-C, Table I): each side's extent from the leaf points
/// along its line, the floor level, the leaf's widths, heights and corners, and its visible
/// extent ("cloud-height") and height discrepancy.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/boundary.hpp"
#include "doorgeom/detect/door_leaf/params.hpp"
#include "doorgeom/detect/door_leaf/types.hpp"

namespace doorgeom {
namespace door_leaf_stages {

/// Each side's extent [t_min, t_max] along its frame line: the longest run (gaps <=
/// lines.max_gap_m) of the leaf points ws.leaf_2d within edge_band inside the line (and
/// lines.inlier_threshold_m outside it); robust to a far leaf's sparse border and to rounded
/// corners (Fig. 9a).
inline void side_heights(const door_leaf_params& prm, door_leaf_workspace& ws, vertical_line& L,
                         vertical_line& R) {
  for (int side = 0; side < 2; ++side) {
    vertical_line& ln = side == 0 ? L : R;
    ws.edge_t.clear();
    for (const auto& q : ws.leaf_2d) {
      const float ds = side == 0 ? q.x() - ln.s_at(q.y()) : ln.s_at(q.y()) - q.x();
      if (ds >= -prm.lines.inlier_threshold_m && ds <= prm.edge_band) ws.edge_t.push_back(q.y());
    }
    if (ws.edge_t.empty()) continue;
    std::sort(ws.edge_t.begin(), ws.edge_t.end());
    std::size_t rb = 0, bb = 0, be = 0;
    for (std::size_t k = 1; k <= ws.edge_t.size(); ++k)
      if (k == ws.edge_t.size() || ws.edge_t[k] - ws.edge_t[k - 1] > prm.lines.max_gap_m) {
        if (ws.edge_t[k - 1] - ws.edge_t[rb] > ws.edge_t[be] - ws.edge_t[bb]) {
          bb = rb;
          be = k - 1;
        }
        rb = k;
      }
    ln.t_min = ws.edge_t[bb];
    ln.t_max = ws.edge_t[be];
  }
}

/// The floor level d.floor_t along the leaf's v axis (file comment of door_leaf_detector.hpp):
/// the highest horizontal region (`floors`: heights along `up`) just below the leaf's bottom;
/// else, when the bottom is out of view (no downsampled point of `points` lower inside the frame
/// lines), the plane sensor_height below the sensor; else the leaf's bottom. Then (floor_snap) a
/// side ending within floor_snap above the floor is taken to reach it.
inline void floor_level(const door_leaf_params& prm, const Eigen::Vector3f& up,
                        const std::vector<double>& floors,
                        const std::vector<Eigen::Vector3f>& points, vertical_line& L,
                        vertical_line& R, door_leaf& d) {
  const double up_v = up.dot(d.frame.v), up_o = up.dot(d.frame.origin);
  const double leaf_bottom = std::min(L.t_min, R.t_min);
  bool floor_known = false, bottom_out_of_view = false;
  d.floor_t = leaf_bottom;
  if (up_v > 0.5) {
    double best_floor = std::numeric_limits<double>::quiet_NaN();
    for (const double h : floors) {  // the highest horizontal region just below the leaf
      const double t = (h - up_o) / up_v;
      if (t <= leaf_bottom + 0.05 && t >= leaf_bottom - static_cast<double>(prm.floor_snap) - 0.1 &&
          !(t <= best_floor))
        best_floor = t;
    }
    float vis_min = std::numeric_limits<float>::max();
    for (const auto& p : points) {
      if (!(std::abs(d.frame.height(p)) <= prm.visible_band)) continue;
      const Eigen::Vector2f st = d.frame.to_2d(p);
      if (st.x() >= L.s_at(st.y()) && st.x() <= R.s_at(st.y())) vis_min = std::min(vis_min, st.y());
    }
    const bool bottom_cut = leaf_bottom - static_cast<double>(vis_min) < 0.05;
    if (std::isfinite(best_floor)) {
      d.floor_t = best_floor;
      floor_known = true;
    } else if (bottom_cut && std::isfinite(prm.sensor_height)) {
      // The leaf's bottom is out of view: the floor from the sensor height, no snapping.
      d.floor_t = (-static_cast<double>(prm.sensor_height) - up_o) / up_v;
      bottom_out_of_view = true;
    }
  }
  const double snap_to = floor_known ? d.floor_t : leaf_bottom;
  if (!bottom_out_of_view && prm.floor_snap > 0.0f)
    for (vertical_line* ln : {&L, &R})
      if (ln->t_min - snap_to <= prm.floor_snap) ln->t_min = static_cast<float>(snap_to);
}

/// The leaf's widths at the bottom and top of the shorter side, heights of the two sides, their
/// means, and its corners (bottom-left, bottom-right, top-right, top-left) in 3-D.
inline void leaf_measures(const vertical_line& L, const vertical_line& R, door_leaf& d) {
  const float tb = std::max(L.t_min, R.t_min), tt = std::min(L.t_max, R.t_max);
  d.width_bottom = R.s_at(tb) - L.s_at(tb);
  d.width_top = R.s_at(tt) - L.s_at(tt);
  d.width = 0.5 * (d.width_bottom + d.width_top);
  d.height_left = L.length();
  d.height_right = R.length();
  d.height = 0.5 * (d.height_left + d.height_right);
  d.corners = {d.frame.to_3d({L.s_at(L.t_min), L.t_min}), d.frame.to_3d({R.s_at(R.t_min), R.t_min}),
               d.frame.to_3d({R.s_at(R.t_max), R.t_max}),
               d.frame.to_3d({L.s_at(L.t_max), L.t_max})};
}

/// Table I's "cloud-height": the mean over both sides of the vertical extent of the downsampled
/// `points` within visible_band of the leaf plane and edge_band inside the side's line; and
/// heightDis, compared where the view does not cut the sides (view_cut_tolerance).
inline void visible_extent(const door_leaf_params& prm, const std::vector<Eigen::Vector3f>& points,
                           const vertical_line& L, const vertical_line& R, door_leaf& d) {
  // Visible extent ("cloud-height") along each frame line: the downsampled points within
  // visible_band of the leaf plane and edge_band inside the line. A side whose end reaches the
  // visible limit (within view_cut_tolerance) is cut by the field of view there.
  float vis_lo[2], vis_hi[2];
  for (int side = 0; side < 2; ++side) {
    const vertical_line& ln = side == 0 ? L : R;
    vis_lo[side] = std::numeric_limits<float>::max();
    vis_hi[side] = -vis_lo[side];
    for (const auto& p : points) {
      if (!(std::abs(d.frame.height(p)) <= prm.visible_band)) continue;
      const Eigen::Vector2f st = d.frame.to_2d(p);
      const float ds = side == 0 ? st.x() - ln.s_at(st.y()) : ln.s_at(st.y()) - st.x();
      if (ds < -prm.lines.inlier_threshold_m || ds > prm.edge_band) continue;
      vis_lo[side] = std::min(vis_lo[side], st.y());
      vis_hi[side] = std::max(vis_hi[side], st.y());
    }
    if (vis_hi[side] < vis_lo[side]) vis_lo[side] = vis_hi[side] = 0.5f * (ln.t_min + ln.t_max);
  }
  d.visible_height = 0.5 * (double(vis_hi[0] - vis_lo[0]) + double(vis_hi[1] - vis_lo[1]));
  {
    const float tol = prm.view_cut_tolerance;
    const bool top_cut = L.t_max >= vis_hi[0] - tol && R.t_max >= vis_hi[1] - tol;
    const bool bottom_cut = L.t_min <= vis_lo[0] + tol && R.t_min <= vis_lo[1] + tol;
    // heightDis compares the sides where the view does not cut them (both ends cut: 0).
    if (top_cut && bottom_cut) {
      d.height_discrepancy = 0.0;
    } else if (top_cut) {
      d.height_discrepancy = std::abs(double(L.t_min) - double(R.t_min));
    } else if (bottom_cut) {
      d.height_discrepancy = std::abs(double(L.t_max) - double(R.t_max));
    } else {
      d.height_discrepancy = std::abs(d.height_left - d.height_right);
    }
  }
}

/// The elevation of point `p` seen from the sensor at the origin: the angle of its ray above the
/// plane normal to `up` (unit), rad.
inline float elevation(const Eigen::Vector3f& p, const Eigen::Vector3f& up) {
  const float h = up.dot(p);
  return std::atan2(h, (p - h * up).norm());
}

/// The view's vertical limits: the lowest and highest elevation among `points` (0, 0 when empty).
inline void view_limits(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& up,
                        float& lo, float& hi) {
  lo = std::numeric_limits<float>::max();
  hi = -lo;
  for (const auto& p : points) {
    const float e = elevation(p, up);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  if (hi < lo) lo = hi = 0.0f;
}

/// Table I's "if the camera cannot see the whole height of the door because of the low vertical
/// aperture angle" (§III-E): d.height_cut when a top corner of the leaf (d.corners) reaches the
/// view's highest elevation `hi` within view_cut_tolerance at the corner's range. Only the top
/// counts: the aperture cuts a leaf's top above a sensor mounted low (§IV-A: 0.74 m), while a
/// bottom at the view's lower edge is most often a free-standing object's foot with the floor
/// line just in view (the stacked boxes of door_leaf_3d at 1.7 m: 4 cm of floor in front of
/// them).
inline void height_cut_by_view(const door_leaf_params& prm, const Eigen::Vector3f& up, float hi,
                               door_leaf& d) {
  const auto tol = [&](const Eigen::Vector3f& c) {
    const float range = std::max((c - up.dot(c) * up).norm(), 1e-3f);
    return prm.view_cut_tolerance / range;
  };
  bool cut = false;
  for (int k : {2, 3}) cut = cut || elevation(d.corners[k], up) >= hi - tol(d.corners[k]);
  d.height_cut = cut;
}

}  // namespace door_leaf_stages
}  // namespace doorgeom
