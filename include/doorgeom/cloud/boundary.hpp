// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Border points of a planar region and the two vertical frame lines
/// (door-leaf-detection-3d-sensor §III-C and §III-D).
///
/// The paper finds "outer border points, which are meant to represent the door frame and inner
/// border points around holes in the plane" from the normals of a small and a large neighbourhood.
/// doorgeom makes the same distinction exactly and without a second normal pass: the region's
/// points, already projected into their plane (2-D), are rasterised at `cell_size`; empty cells
/// reachable from the raster's rim (4-connected) are *outside*, the other empty cells are *holes*
/// (the handle's shadow or reflection, §III-D). A point is an outer border point when its cell
/// touches (8-neighbourhood) an outside cell, an inner border point when it touches a hole of at
/// least `min_hole_cells` cells (with `holes_within_hull`, empty cells inside the convex hull
/// count as holes too). `cell_size` must exceed the point spacing (with the full-
/// resolution refill of §III-C, 1 cm suits a 640x480 sensor out to 4 m).
///
/// `fit_vertical_lines`: "two vertical straight lines are again fitted with RANSAC into the point
/// cloud of outer border points" (§III-C). Lines are s = a + b t in the plane frame (t up), so a
/// vertical line has no singularity; a sample whose tilt exceeds `max_tilt` is rejected. The
/// second line is fitted to the points that are not inliers of the first, at least
/// `min_separation` away from it. Both are refined by least squares on their inliers.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/convex_hull.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/detail/polygon_kernels.hpp"
#include "doorgeom/robust/ransac.hpp"
#include "doorgeom/robust/vertical_line_model.hpp"

namespace doorgeom {

/// Parameters of find_borders.
struct boundary_params {
  float cell_size = 0.01f;         ///< raster cell edge in the plane, metres
  std::size_t min_hole_cells = 3;  ///< smaller holes (sensor dropouts) give no inner border
  /// Empty cells whose centres lie inside the points' convex hull (shrunk by one cell) count as
  /// holes even when they connect to the outside: a handle's shadow that reaches the leaf's edge
  /// (seen from an angle, or a handle close to the frame, Table I dframe = 0.02 m) is a notch,
  /// not a hole, and would otherwise give no inner border. false: holes are only the empty
  /// regions enclosed by points.
  bool holes_within_hull = true;

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(cell_size) && cell_size > 0.0f,
                   "boundary_params.cell_size must be finite and > 0");
  }
};

/// Border labels of a set of 2-D points.
struct boundary_result {
  std::vector<std::uint32_t> outer;  ///< indices of outer border points (frame, §III-C)
  std::vector<std::uint32_t> inner;  ///< indices of inner border points (holes, §III-D)
  std::size_t hole_count = 0;        ///< holes of at least min_hole_cells cells
  std::size_t hole_cells = 0;        ///< cells in those holes
  std::size_t occupied_cells = 0;    ///< cells holding at least one point
};

/// Scratch for find_borders.
struct boundary_workspace {
  std::vector<std::int32_t> cell_of_point;
  std::vector<std::int32_t> grid;  // -2 occupied, -1 unknown empty, 0 outside, k > 0 hole id
  std::vector<std::uint32_t> stack, hole_size;
  std::vector<Eigen::Vector2f> hull_pts, hull, hull_edges;
  std::vector<float> hull_thr;
};

namespace detail {

/// The border raster of find_borders: cell (x, y) covers [lo + (x - 1, y - 1) cell_size, +
/// cell_size) in the plane, with one empty cell of rim on every side; W x H cells.
struct border_raster {
  Eigen::Vector2f lo = Eigen::Vector2f::Zero();
  float inv = 1.0f;
  std::int64_t W = 0, H = 0;
};

/// Rasterise the finite points: ws.grid holds -2 for occupied and -1 for empty cells,
/// ws.cell_of_point each point's cell (-1 for non-finite points). False when no point is finite.
inline bool rasterize_points(const std::vector<Eigen::Vector2f>& pts, const boundary_params& params,
                             boundary_workspace& ws, border_raster& r, boundary_result& out) {
  Eigen::Vector2f lo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
  Eigen::Vector2f hi = -lo;
  std::size_t finite = 0;
  for (const auto& p : pts) {
    if (!std::isfinite(p.x() + p.y())) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    ++finite;
  }
  if (finite == 0) return false;
  r.lo = lo;
  r.inv = 1.0f / params.cell_size;
  const double wd = std::floor(double(hi.x() - lo.x()) * r.inv) + 3.0;
  const double hd = std::floor(double(hi.y() - lo.y()) * r.inv) + 3.0;
  DOORGEOM_CHECK(wd * hd < 1e8,
                 "find_borders: boundary_params.cell_size too small for the region's extent");
  r.W = static_cast<std::int64_t>(wd);
  r.H = static_cast<std::int64_t>(hd);
  ws.grid.assign(static_cast<std::size_t>(r.W * r.H), -1);
  ws.cell_of_point.assign(pts.size(), -1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    if (!std::isfinite(p.x() + p.y())) continue;
    const auto cx = static_cast<std::int64_t>((p.x() - lo.x()) * r.inv) + 1;
    const auto cy = static_cast<std::int64_t>((p.y() - lo.y()) * r.inv) + 1;
    const auto c = static_cast<std::int32_t>(std::min(cy, r.H - 2) * r.W + std::min(cx, r.W - 2));
    ws.cell_of_point[i] = c;
    if (ws.grid[static_cast<std::size_t>(c)] != -2) ++out.occupied_cells;
    ws.grid[static_cast<std::size_t>(c)] = -2;
  }
  return true;
}

/// Give `label` to the unknown empty cells (-1) 4-connected to `start`; returns their count.
inline std::uint32_t flood_cells(const border_raster& r, std::size_t start, std::int32_t label,
                                 boundary_workspace& ws) {
  std::uint32_t count = 0;
  ws.stack.clear();
  ws.stack.push_back(static_cast<std::uint32_t>(start));
  ws.grid[start] = label;
  while (!ws.stack.empty()) {
    const std::uint32_t c = ws.stack.back();
    ws.stack.pop_back();
    ++count;
    const std::int64_t x = c % r.W, y = c / r.W;
    const std::int64_t nb[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
    for (const auto& q : nb) {
      if (q[0] < 0 || q[1] < 0 || q[0] >= r.W || q[1] >= r.H) continue;
      const auto k = static_cast<std::size_t>(q[1] * r.W + q[0]);
      if (ws.grid[k] != -1) continue;
      ws.grid[k] = label;
      ws.stack.push_back(static_cast<std::uint32_t>(k));
    }
  }
  return count;
}

/// holes_within_hull: mark (-3) the empty cells whose centres lie inside the points' convex hull
/// shrunk by one cell, so that the outside flood cannot enter them.
inline void mark_hull_interior(const std::vector<Eigen::Vector2f>& pts,
                               const boundary_params& params, const border_raster& r,
                               boundary_workspace& ws) {
  ws.hull_pts.clear();
  for (const auto& p : pts)
    if (std::isfinite(p.x() + p.y())) ws.hull_pts.push_back(p);
  detail::drop_hull_interior(ws.hull_pts);  // cannot be hull vertices; speeds up the sort
  ws.hull.resize(ws.hull_pts.size() + 1);
  ws.hull.resize(detail::convex_hull_raw(ws.hull_pts.data(), ws.hull_pts.size(), ws.hull.data()));
  const std::size_t h = ws.hull.size();
  if (h < 3) return;
  const float inset = params.cell_size;
  const float no_edge = -std::numeric_limits<float>::infinity();
  // Edge vectors and thresholds once per hull (the same arithmetic as per cell).
  ws.hull_edges.clear();
  ws.hull_thr.clear();
  for (std::size_t e = 0; e < h; ++e) {
    const Eigen::Vector2f ab = ws.hull[(e + 1) % h] - ws.hull[e];
    const float len = ab.norm();
    ws.hull_edges.push_back(ab);
    ws.hull_thr.push_back(len > 0.0f ? inset * len : no_edge);
  }
  for (std::int64_t y = 0; y < r.H; ++y)
    for (std::int64_t x = 0; x < r.W; ++x) {
      const auto k = static_cast<std::size_t>(y * r.W + x);
      if (ws.grid[k] != -1) continue;
      const Eigen::Vector2f c(r.lo.x() + (static_cast<float>(x - 1) + 0.5f) * params.cell_size,
                              r.lo.y() + (static_cast<float>(y - 1) + 0.5f) * params.cell_size);
      bool inside = true;
      for (std::size_t e = 0; e < h && inside; ++e)
        inside = !(ws.hull_thr[e] > no_edge) ||
                 cross2<float>(ws.hull_edges[e], c - ws.hull[e]) >= ws.hull_thr[e];
      if (inside) ws.grid[k] = -3;  // inside: not reachable from the outside
    }
}

}  // namespace detail

/// Outer and inner border points of the 2-D points `pts` (§III-C/D); see the file comment.
/// Clears `out`; allocates only while the workspace and `out` grow.
inline void find_borders(const std::vector<Eigen::Vector2f>& pts, const boundary_params& params,
                         boundary_workspace& ws, boundary_result& out) {
  params.validate();
  out.outer.clear();
  out.inner.clear();
  out.hole_count = out.hole_cells = out.occupied_cells = 0;
  detail::border_raster r;
  if (!detail::rasterize_points(pts, params, ws, r, out)) return;
  // The outside is flooded from the rim, then the remaining empty regions are the holes.
  if (params.holes_within_hull) detail::mark_hull_interior(pts, params, r, ws);
  detail::flood_cells(r, 0, 0, ws);  // cell (0, 0) is on the empty rim
  for (auto& g : ws.grid)
    if (g == -3) g = -1;
  ws.hole_size.assign(1, 0);
  for (std::size_t k = 0; k < ws.grid.size(); ++k)
    if (ws.grid[k] == -1)
      ws.hole_size.push_back(
          detail::flood_cells(r, k, static_cast<std::int32_t>(ws.hole_size.size()), ws));
  for (std::size_t h = 1; h < ws.hole_size.size(); ++h)
    if (ws.hole_size[h] >= params.min_hole_cells) {
      ++out.hole_count;
      out.hole_cells += ws.hole_size[h];
    }
  // Outer border: touches (8-neighbourhood) the outside; inner border: touches a large hole.
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::int32_t c = ws.cell_of_point[i];
    if (c < 0) continue;
    const std::int64_t x = c % r.W, y = c / r.W;
    bool outer = false, inner = false;
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::int32_t g = ws.grid[static_cast<std::size_t>((y + dy) * r.W + x + dx)];
        if (g == 0)
          outer = true;
        else if (g > 0 && ws.hole_size[static_cast<std::size_t>(g)] >= params.min_hole_cells)
          inner = true;
      }
    if (outer) out.outer.push_back(static_cast<std::uint32_t>(i));
    if (inner) out.inner.push_back(static_cast<std::uint32_t>(i));
  }
}

/// Outer and inner border points, by value.
[[nodiscard]] inline boundary_result find_borders(const std::vector<Eigen::Vector2f>& pts,
                                                  const boundary_params& params = {}) {
  boundary_workspace ws;
  boundary_result out;
  find_borders(pts, params, ws, out);
  return out;
}

/// Parameters of fit_vertical_lines (§III-C).
struct vertical_lines_params {
  float inlier_threshold_m = 0.02f;  ///< max distance of an inlier from the line
  float max_tilt_rad = 0.1745f;      ///< max angle from the plane's vertical (10 deg); [0, 1.5)
  float min_separation_m = 0.3f;     ///< min distance between the two lines
  std::size_t min_inliers = 10;      ///< a line needs this many inliers
  std::size_t iterations = 200;      ///< RANSAC samples per line; in [1, 10^7]
  float max_gap_m = 0.1f;            ///< the extent is the longest run of inliers with gaps <= this
  std::uint64_t seed = 0;            ///< random_engine seed

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(inlier_threshold_m) && inlier_threshold_m > 0.0f,
                   "vertical_lines_params.inlier_threshold_m must be finite and > 0");
    DOORGEOM_CHECK(max_tilt_rad >= 0.0f && max_tilt_rad < 1.5f,
                   "vertical_lines_params.max_tilt_rad must be in [0, 1.5)");
    DOORGEOM_CHECK(std::isfinite(min_separation_m) && min_separation_m >= 0.0f,
                   "vertical_lines_params.min_separation_m must be finite and >= 0");
    DOORGEOM_CHECK(iterations >= 1 && iterations <= 10'000'000,
                   "vertical_lines_params.iterations must be in [1, 10^7]");
    DOORGEOM_CHECK(std::isfinite(max_gap_m) && max_gap_m >= 0.0f,
                   "vertical_lines_params.max_gap_m must be finite and >= 0");
  }
};

/// A near-vertical line s = a + b t in plane coordinates, with the t range of its inliers.
struct vertical_line {
  float a = 0, b = 0;          ///< s = a + b t
  float t_min = 0, t_max = 0;  ///< extent of the inliers along t
  std::size_t inliers = 0;
  float s_at(float t) const noexcept { return a + b * t; }
  /// Length of the inlier extent measured along the line.
  float length() const noexcept { return (t_max - t_min) * std::sqrt(1.0f + b * b); }
};

/// The left (smaller s) and right frame lines.
struct vertical_lines_result {
  bool found = false;
  vertical_line left, right;
};

/// Scratch for fit_vertical_lines.
struct vertical_lines_workspace {
  std::vector<std::uint32_t> pool, rest;
  std::vector<float> ts;
  ransac_workspace ransac;
  ransac_result<vertical_line_model> fit;
};

namespace detail {

// One frame line through pts[pool] by RANSAC (robust/ransac.hpp, vertical_line_estimator) with a
// fixed number of samples drawn from `rng`, two least-squares refits, and the extent of its
// longest run of inliers with gaps <= max_gap_m.
inline bool fit_one_vertical_line(const std::vector<Eigen::Vector2f>& pts,
                                  const std::vector<std::uint32_t>& pool,
                                  const vertical_lines_params& prm, random_engine& rng,
                                  const vertical_line* other, vertical_lines_workspace& ws,
                                  vertical_line& out) {
  if (pool.size() < std::max<std::size_t>(2, prm.min_inliers)) return false;
  vertical_line_model other_model;
  vertical_line_estimator est{pts.data(), pool.data(), pool.size(), std::tan(prm.max_tilt_rad)};
  if (other) {
    other_model = vertical_line_model{other->a, other->b};
    est.other = &other_model;
    est.other_mid_t = 0.5f * (other->t_min + other->t_max);
    est.min_separation = prm.min_separation_m;
  }
  ransac_params rp;
  rp.inlier_threshold = static_cast<double>(prm.inlier_threshold_m);
  rp.confidence = 1.0;  // the paper's loop: a fixed number of samples
  rp.max_iterations = prm.iterations;
  rp.refit_rounds = 2;
  ransac(est, rp, rng, ws.ransac, ws.fit);
  if (!ws.fit.found || ws.fit.sample_inliers < prm.min_inliers) return false;
  out = vertical_line{};
  out.a = ws.fit.model.a;
  out.b = ws.fit.model.b;
  auto& ts = ws.ts;
  ts.clear();
  for (const auto k : ws.fit.inliers) ts.push_back(pts[pool[k]].y());
  std::sort(ts.begin(), ts.end());
  // Longest run (by length along t) whose consecutive gaps are <= max_gap_m.
  std::size_t rb = 0, best_b = 0, best_e = 0;
  for (std::size_t k = 1; k <= ts.size(); ++k) {
    if (k == ts.size() || ts[k] - ts[k - 1] > prm.max_gap_m) {
      if (ts[k - 1] - ts[rb] > ts[best_e] - ts[best_b] || best_e == best_b) {
        best_b = rb;
        best_e = k - 1;
      }
      rb = k;
    }
  }
  out.t_min = ts[best_b];
  out.t_max = ts[best_e];
  out.inliers = best_e - best_b + 1;
  return out.inliers >= prm.min_inliers;
}

}  // namespace detail

/// Two near-vertical lines through the points `subset` of `pts` (plane coordinates: s right,
/// t up), §III-C: the first by RANSAC over all of them, the second over the points that are not
/// inliers of the first and at least min_separation_m away from it. `found` is false when either
/// line cannot be fitted. Clears `out`.
inline void fit_vertical_lines(const std::vector<Eigen::Vector2f>& pts,
                               const std::vector<std::uint32_t>& subset,
                               const vertical_lines_params& params, vertical_lines_workspace& ws,
                               vertical_lines_result& out) {
  params.validate();
  out = vertical_lines_result{};
  ws.pool.clear();
  for (const auto i : subset)
    if (i < pts.size() && std::isfinite(pts[i].x() + pts[i].y())) ws.pool.push_back(i);
  random_engine rng(params.seed);
  vertical_line first, second;
  if (!detail::fit_one_vertical_line(pts, ws.pool, params, rng, nullptr, ws, first)) return;
  ws.rest.clear();
  const double norm = std::sqrt(1.0 + double(first.b) * double(first.b));
  for (const auto i : ws.pool)
    if (double(std::abs(pts[i].x() - first.s_at(pts[i].y()))) / norm >
        double(params.inlier_threshold_m))
      ws.rest.push_back(i);
  if (!detail::fit_one_vertical_line(pts, ws.rest, params, rng, &first, ws, second)) return;
  const float tm = 0.5f * (first.t_min + first.t_max);
  if (first.s_at(tm) <= second.s_at(tm)) {
    out.left = first;
    out.right = second;
  } else {
    out.left = second;
    out.right = first;
  }
  out.found = true;
}

/// Two near-vertical lines, by value.
[[nodiscard]] inline vertical_lines_result fit_vertical_lines(
    const std::vector<Eigen::Vector2f>& pts, const std::vector<std::uint32_t>& subset,
    const vertical_lines_params& params = {}) {
  vertical_lines_workspace ws;
  vertical_lines_result out;
  fit_vertical_lines(pts, subset, params, ws, out);
  return out;
}

}  // namespace doorgeom
