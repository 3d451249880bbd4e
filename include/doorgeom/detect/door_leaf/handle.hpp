// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The handle of a door leaf (door-leaf-detection-3d-sensor, §III-D): the inner border points
/// (holes in the leaf: a handle's shadow or reflection) clustered by Euclidean distance, each
/// cluster's box rated by size (kwidth, kheight) and position (dfloor, dframe); the best is kept.
/// doorgeom (handle_split_deviations): a handle joined to a larger hole (a glass inlay) is also
/// looked for in the hole's handle-sized columns or rows; (min_handle_cells) a box below that many
/// raster cells is a dropout slit, no handle.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/boundary.hpp"
#include "doorgeom/cloud/euclidean_cluster.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/detect/door_leaf/params.hpp"
#include "doorgeom/detect/door_leaf/types.hpp"
#include "doorgeom/rating/gaussian_rating.hpp"

namespace doorgeom {
namespace door_leaf_stages {

/// Rate the box [blo, bhi] (leaf-plane coordinates) as the handle of leaf `d` (§III-D): boxes
/// outside the frame lines L and R (a shadow may touch a line: tolerance 2 inlier thresholds) or
/// below min_handle_cells raster cells across are skipped; otherwise the uniform combination of
/// kwidth, kheight, dfloor and dframe. The best-rated box so far (`best`) sets d's handle.
inline void rate_handle_box(const Eigen::Vector2f& blo, const Eigen::Vector2f& bhi,
                            const vertical_line& L, const vertical_line& R, float cell_size,
                            const door_leaf_params& prm, door_leaf& d, double& best) {
  const float tc = 0.5f * (blo.y() + bhi.y());
  const float slack = 2.0f * prm.lines.inlier_threshold_m;
  if (blo.x() < L.s_at(tc) - slack || bhi.x() > R.s_at(tc) + slack) return;
  const double kw = bhi.x() - blo.x(), kh = bhi.y() - blo.y();
  const double min_extent = double(prm.min_handle_cells) * double(cell_size);
  if (kw < min_extent || kh < min_extent) return;
  const double dfl = tc - d.floor_t;
  const double dfr = std::max(0.0, double(std::min(blo.x() - L.s_at(tc), R.s_at(tc) - bhi.x())));
  const double r4[4] = {
      gaussian_rate(prm.measures.handle_width, kw), gaussian_rate(prm.measures.handle_height, kh),
      gaussian_rate(prm.measures.handle_floor, dfl), gaussian_rate(prm.measures.handle_frame, dfr)};
  const double score = combine_ratings(r4, r4 + 4);
  if (!(score > best)) return;
  best = score;
  d.has_handle = true;
  d.handle_width = kw;
  d.handle_height = kh;
  d.handle_floor = dfl;
  d.handle_frame = dfr;
  d.handle_corners = {d.frame.to_3d({blo.x(), blo.y()}), d.frame.to_3d({bhi.x(), blo.y()}),
                      d.frame.to_3d({bhi.x(), bhi.y()}), d.frame.to_3d({blo.x(), bhi.y()})};
}

/// doorgeom (handle_split_deviations): a handle's shadow joined to a larger hole (a glass inlay
/// next to the handle). Along `axis` (0: columns, 1: rows), the runs of raster bins of cluster c
/// (bounding box [blo, bhi]) whose extent across is at most `across_max` are the handle's part;
/// each run that does not span the whole hole is rated with rate_handle_box.
inline void rate_handle_parts(std::size_t c, int axis, const Eigen::Vector2f& blo,
                              const Eigen::Vector2f& bhi, double across_max, const vertical_line& L,
                              const vertical_line& R, float cell, const door_leaf_params& prm,
                              door_leaf_workspace& ws, door_leaf& d, double& best) {
  const euclidean_cluster_result& cl = ws.handle_clusters;
  const int other = 1 - axis;
  const double nb = std::floor(double(bhi[axis] - blo[axis]) / cell) + 1.0;
  if (!(nb >= 1.0 && nb < 1e5)) return;
  const auto nbins = static_cast<std::size_t>(nb);
  const float big = std::numeric_limits<float>::max();
  ws.split_lo.assign(nbins, big);
  ws.split_hi.assign(nbins, -big);
  for (std::uint32_t k = cl.offsets[c]; k < cl.offsets[c + 1]; ++k) {
    const Eigen::Vector2f q = ws.inner_pts[cl.indices[k]].head<2>();
    const auto bin = std::min(nbins - 1, static_cast<std::size_t>((q[axis] - blo[axis]) / cell));
    ws.split_lo[bin] = std::min(ws.split_lo[bin], q[other]);
    ws.split_hi[bin] = std::max(ws.split_hi[bin], q[other]);
  }
  const auto small = [&](std::size_t k) {
    return ws.split_hi[k] >= ws.split_lo[k] &&
           double(ws.split_hi[k] - ws.split_lo[k]) <= across_max;
  };
  for (std::size_t r0 = 0; r0 < nbins;) {
    if (!small(r0)) {
      ++r0;
      continue;
    }
    std::size_t r1 = r0;
    Eigen::Vector2f slo(big, big), shi(-big, -big);
    while (r1 < nbins && small(r1)) {
      slo[other] = std::min(slo[other], ws.split_lo[r1]);
      shi[other] = std::max(shi[other], ws.split_hi[r1]);
      ++r1;
    }
    slo[axis] = blo[axis] + float(r0) * cell;
    shi[axis] = std::min(bhi[axis], blo[axis] + float(r1) * cell);
    // A run that spans the whole hole is not a part of it.
    if (r0 > 0 || r1 < nbins) rate_handle_box(slo, shi, L, R, cell, prm, d, best);
    r0 = r1;
  }
}

/// §III-D on leaf `d` (its frame and floor_t set): the handle candidates of the inner border
/// points br.inner of ws.leaf_2d between the frame lines L and R; the best-rated one sets
/// d.has_handle, the handle box and its four measures. `cell_size` is the border raster's cell.
inline void find_handle(const boundary_result& br, const vertical_line& L, const vertical_line& R,
                        float cell_size, const door_leaf_params& prm, door_leaf_workspace& ws,
                        door_leaf& d) {
  ws.inner_pts.clear();
  for (const auto i : br.inner)
    ws.inner_pts.emplace_back(ws.leaf_2d[i].x(), ws.leaf_2d[i].y(), 0.0f);
  euclidean_cluster(make_cloud_view(ws.inner_pts), prm.handle_cluster, ws.clusters,
                    ws.handle_clusters);
  const euclidean_cluster_result& cl = ws.handle_clusters;
  double best = -1;
  const double kw_max = prm.measures.handle_width.ideals[0] +
                        prm.handle_split_deviations * prm.measures.handle_width.deviation;
  const double kh_max = prm.measures.handle_height.ideals[0] +
                        prm.handle_split_deviations * prm.measures.handle_height.deviation;
  for (std::size_t c = 0; c < cl.clusters(); ++c) {
    Eigen::Vector2f blo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()),
        bhi = -blo;
    for (std::uint32_t k = cl.offsets[c]; k < cl.offsets[c + 1]; ++k) {
      const Eigen::Vector2f q = ws.inner_pts[cl.indices[k]].head<2>();
      blo = blo.cwiseMin(q);
      bhi = bhi.cwiseMax(q);
    }
    rate_handle_box(blo, bhi, L, R, cell_size, prm, d, best);
    if (!(prm.handle_split_deviations > 0.0f) ||
        (bhi.x() - blo.x() <= kw_max && bhi.y() - blo.y() <= kh_max))
      continue;
    for (int axis = 0; axis < 2; ++axis)
      rate_handle_parts(c, axis, blo, bhi, axis == 0 ? kh_max : kw_max, L, R, cell_size, prm, ws, d,
                        best);
  }
}

}  // namespace door_leaf_stages
}  // namespace doorgeom
