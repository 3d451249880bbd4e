// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// doorgeom's leaf edges from the frame's depth step (not in door-leaf-detection-3d-sensor; off
/// in `door_leaf_params::paper()`, see leaf_edge_step in docs/door_leaf.md): a closed leaf lies
/// behind its frame, so walking outwards from the grown region, the leaf ends before the first
/// raster column that stands proud of the leaf's level (the casing, the jamb, the stop) or is
/// nearly empty (the shadow gap). Applied between §III-C's RANSAC plane and its border points.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/plane.hpp"
#include "doorgeom/detect/door_leaf/params.hpp"
#include "doorgeom/detect/door_leaf/types.hpp"

namespace doorgeom {
namespace detail {

/// The leaf's edges along `axis` (frame.u: left and right; frame.v: bottom and top) from the
/// frame's depth step (see door_leaf_params::leaf_edge_step). `region` holds the grown region's
/// points; `cell` is the column width, `step` the raised-offset threshold in metres. An edge
/// stays infinite when no column ends the leaf on that side.
inline void leaf_edges_from_frame_step(
    const cloud_view& cloud, const std::vector<std::uint32_t>& refill, const plane_frame& frame,
    const Eigen::Vector3f& axis, const std::vector<Eigen::Vector3f>& region, float cell, float step,
    float min_fill, door_leaf_workspace& ws, float& edge_lo, float& edge_hi,
    std::vector<std::pair<float, float>>* runs = nullptr, float min_run = 0.0f) {
  if (runs) runs->clear();
  if (region.empty() || refill.empty() || !(cell > 0.0f)) return;
  // Offsets are measured towards the sensor (at the origin of the sensor frame).
  const float sign = frame.height(Eigen::Vector3f::Zero()) >= 0.0f ? 1.0f : -1.0f;
  float s0 = std::numeric_limits<float>::max(), s1 = -s0;
  for (const auto i : refill) {
    const float s = axis.dot(cloud[i] - frame.origin);
    s0 = std::min(s0, s);
    s1 = std::max(s1, s);
  }
  const double ncol = std::floor(double(s1 - s0) / cell) + 1.0;
  if (!(ncol >= 1.0 && ncol < 1e6)) return;
  const auto n = static_cast<std::size_t>(ncol);
  ws.col_sum.assign(n, 0.0);
  ws.col_cnt.assign(n, 0u);
  const auto col_of = [&](float s) {
    return std::min(n - 1, static_cast<std::size_t>(std::max(0.0f, (s - s0) / cell)));
  };
  for (const auto i : refill) {
    const Eigen::Vector3f x = cloud[i];
    const std::size_t c = col_of(axis.dot(x - frame.origin));
    ws.col_sum[c] += double(sign * frame.height(x));
    ++ws.col_cnt[c];
  }
  float r0 = std::numeric_limits<float>::max(), r1 = -r0;
  for (const auto& p : region) {
    const float s = axis.dot(p - frame.origin);
    r0 = std::min(r0, s);
    r1 = std::max(r1, s);
  }
  const std::size_t c0 = col_of(r0), c1 = col_of(r1);
  // The leaf's level: a least-squares line offset(s) through the central half of the region's
  // columns (the RANSAC plane may be tilted within its slab), weighted by the column counts.
  const std::size_t q = (c1 - c0) / 4, m0 = c0 + q, m1 = c1 - q;
  double w = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  ws.col_tmp.clear();
  for (std::size_t c = m0; c <= m1; ++c) {
    if (ws.col_cnt[c] == 0) continue;
    const double x = double(c), y = ws.col_sum[c] / double(ws.col_cnt[c]),
                 wc = double(ws.col_cnt[c]);
    w += wc;
    sx += wc * x;
    sy += wc * y;
    sxx += wc * x * x;
    sxy += wc * x * y;
    ws.col_tmp.push_back(ws.col_cnt[c]);
  }
  if (ws.col_tmp.empty()) return;
  const double den = w * sxx - sx * sx;
  const double slope = std::abs(den) > 1e-9 ? (w * sxy - sx * sy) / den : 0.0;
  const double icpt = (sy - slope * sx) / w;
  std::nth_element(ws.col_tmp.begin(),
                   ws.col_tmp.begin() + static_cast<std::ptrdiff_t>(ws.col_tmp.size() / 2),
                   ws.col_tmp.end());
  const double min_cnt = double(min_fill) * double(ws.col_tmp[ws.col_tmp.size() / 2]);
  const auto ends_leaf = [&](std::size_t c) {
    return double(ws.col_cnt[c]) < min_cnt ||
           ws.col_sum[c] / double(ws.col_cnt[c]) - (icpt + slope * double(c)) > double(step);
  };
  const std::size_t mid = (m0 + m1) / 2;
  for (std::size_t c = mid; c-- > 0;)
    if (ends_leaf(c)) {
      edge_lo = s0 + float(c + 1) * cell;
      break;
    }
  for (std::size_t c = mid + 1; c < n; ++c)
    if (ends_leaf(c)) {
      edge_hi = s0 + float(c) * cell;
      break;
    }
  // Every run of columns between frame steps that overlaps the region and is at least min_run
  // wide: a region grown across a flush leaf's casing into the wall holds the leaf as one run.
  if (runs)
    for (std::size_t c = 0; c < n;) {
      if (ends_leaf(c)) {
        ++c;
        continue;
      }
      std::size_t e = c;
      while (e < n && !ends_leaf(e)) ++e;
      const float lo = c == 0 ? -std::numeric_limits<float>::infinity() : s0 + float(c) * cell;
      const float hi = e == n ? std::numeric_limits<float>::infinity() : s0 + float(e) * cell;
      if (e > c0 && c <= c1 && float(e - c) * cell >= min_run) runs->emplace_back(lo, hi);
      c = e;
    }
}

}  // namespace detail

namespace door_leaf_stages {

/// The leaf's extent in frame0's (u, v): edge_lo, edge_hi from the frame step along u and v (a
/// strip pair, split > 0: the left edge from the left strip, the right one from the right), and
/// in ws.segments the runs of columns between raised or empty ones that are each rated as a leaf
/// (a region grown across a casing). Nothing changes when leaf_edge_step is 0. `cell_size` is the
/// border raster's cell, `depth_tol` the region's c z^2.
inline void leaf_edges(const cloud_view& cloud, const door_leaf_params& prm,
                       const plane_frame& frame0, float depth_tol, std::size_t split,
                       float cell_size, door_leaf_workspace& ws, Eigen::Vector2f& edge_lo,
                       Eigen::Vector2f& edge_hi) {
  const float inf = std::numeric_limits<float>::infinity();
  ws.segments.clear();
  if (prm.leaf_edge_step > 0.0f) {
    const float step = prm.leaf_edge_step * (prm.refill_depth_margin + depth_tol);
    for (int axis = 0; axis < 2; ++axis) {
      if (axis == 1 || split == 0) {
        detail::leaf_edges_from_frame_step(
            cloud, ws.refill, frame0, axis == 0 ? frame0.u : frame0.v, ws.region_pts, cell_size,
            step, prm.edge_min_fill, ws, edge_lo[axis], edge_hi[axis],
            axis == 0 && split == 0 ? &ws.segments : nullptr, prm.min_region_width);
        continue;
      }
      // A strip pair: the left edge from the left strip, the right edge from the right one.
      double mean[2] = {0, 0};
      for (std::size_t k = 0; k < ws.region_pts.size(); ++k)
        mean[k < split ? 0 : 1] += double(frame0.to_2d(ws.region_pts[k]).x());
      mean[0] /= double(split);
      mean[1] /= double(ws.region_pts.size() - split);
      for (int side = 0; side < 2; ++side) {
        const bool first = (side == 0) == (mean[0] <= mean[1]);
        ws.part_pts.assign(first ? ws.region_pts.begin()
                                 : ws.region_pts.begin() + static_cast<std::ptrdiff_t>(split),
                           first ? ws.region_pts.begin() + static_cast<std::ptrdiff_t>(split)
                                 : ws.region_pts.end());
        float part_lo = -inf, part_hi = inf;
        detail::leaf_edges_from_frame_step(cloud, ws.refill, frame0, frame0.u, ws.part_pts,
                                           cell_size, step, prm.edge_min_fill, ws, part_lo,
                                           part_hi);
        (side == 0 ? edge_lo.x() : edge_hi.x()) = side == 0 ? part_lo : part_hi;
      }
    }
  }
}

}  // namespace door_leaf_stages
}  // namespace doorgeom
