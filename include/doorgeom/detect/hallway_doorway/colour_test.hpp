// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// hallway-doorway-depth-colour §4.7.4: dominant colours per region by k-means (k = 2, seeded)
/// and the doorway rule: a region deeper than its neighbouring regions AND of another colour is
/// a doorway candidate.
///
/// Rules chosen (the report gives no numbers):
/// - A region's colour is the centre of its larger k-means cluster over the covered panorama
///   pixels of its extent, `edge_trim` of the width left out at each side, every
///   `sample_step_px`-th pixel in x and y.
/// - Neighbours are the nearest regions to the left and to the right at least `min_neighbour_px`
///   wide (0: the immediate neighbours, the report). A region at the panorama's end has one.
/// - Depth: the region's line level (at its middle) minus each neighbour's must be >=
///   `min_depth_offset_m`, and the region's merged line model (§4.7.3) must differ from each
///   neighbour's (deeper line models are "of different depth beyond an acceptable threshold",
///   §5.6).
/// - Colour: the difference (RGB delta-E or CIEDE2000) to each neighbour must exceed `threshold`.
/// - A region that passes the depth rule but not the colour rule is reported in `rejected` with
///   the reason "same colour as its neighbours" (the report's failure case, §6.3.2).
#include <array>
#include <cmath>
#include <limits>

#include "doorgeom/cluster/kmeans.hpp"
#include "doorgeom/detect/hallway_doorway/params.hpp"
#include "doorgeom/detect/hallway_doorway/types.hpp"
#include "doorgeom/profile/colour.hpp"

namespace doorgeom::hallway {

/// Dominant colour of every region into `out.region_colours`.
inline void region_colours(const hallway_colour_params& p, hallway_doorway_workspace& ws,
                           hallway_doorway_result& out) {
  out.region_colours.clear();
  kmeans_params kp;
  kp.k = 2;
  kp.seed = p.seed;
  for (const column_interval& e : out.lines.extents) {
    const int trim = static_cast<int>(p.edge_trim * e.length());
    ws.scratch.clear();
    for (int y = 0; y < out.height; y += p.sample_step_px)
      for (int x = e.x0 + trim; x < e.x1 - trim; x += p.sample_step_px) {
        const std::size_t i = static_cast<std::size_t>(y) * out.width + x;
        if (!ws.covered[i]) continue;
        ws.scratch.push_back(out.panorama_rgb[i * 3]);
        ws.scratch.push_back(out.panorama_rgb[i * 3 + 1]);
        ws.scratch.push_back(out.panorama_rgb[i * 3 + 2]);
      }
    kmeans({ws.scratch.data(), ws.scratch.size() / 3, 3}, kp, ws.km, ws.km_out);
    const int c = ws.km_out.largest();
    for (int j = 0; j < 3; ++j)
      out.region_colours.push_back(
          c < 0 ? std::numeric_limits<float>::quiet_NaN()
                : ws.km_out.centres[static_cast<std::size_t>(c) * 3 + static_cast<std::size_t>(j)]);
  }
}

/// The colour difference of regions i and j by `metric`.
inline double region_delta_e(const hallway_doorway_result& out, std::size_t i, std::size_t j,
                             colour_metric metric) {
  const std::array<double, 3> a{out.region_colours[i * 3], out.region_colours[i * 3 + 1],
                                out.region_colours[i * 3 + 2]};
  const std::array<double, 3> b{out.region_colours[j * 3], out.region_colours[j * 3 + 1],
                                out.region_colours[j * 3 + 2]};
  return metric == colour_metric::rgb ? delta_e_rgb(a, b) : delta_e_2000_srgb(a, b);
}

/// The doorway rule on every region (file comment); fills doorways and rejected.
inline void classify_regions(const hallway_colour_params& p, double fx,
                             hallway_doorway_result& out) {
  const std::size_t n = out.lines.lines.size();
  const double m_per_px = fx > 0 ? out.wall_depth_m / fx : 0.0;
  auto level = [&](std::size_t i) {
    const column_interval& c = out.segmentation.regions[i].core;
    return out.lines.lines[i].at(0.5 * (c.x0 + c.x1 - 1));
  };
  for (std::size_t i = 0; i < n; ++i) {
    long nb[2] = {-1, -1};
    for (long j = static_cast<long>(i) - 1; j >= 0; --j)
      if (out.lines.extents[static_cast<std::size_t>(j)].length() >= p.min_neighbour_px) {
        nb[0] = j;
        break;
      }
    for (std::size_t j = i + 1; j < n; ++j)
      if (out.lines.extents[j].length() >= p.min_neighbour_px) {
        nb[1] = static_cast<long>(j);
        break;
      }
    if (nb[0] < 0 && nb[1] < 0) continue;
    double offset = std::numeric_limits<double>::infinity(), de = offset;
    bool deeper = true;
    for (long j : nb) {
      if (j < 0) continue;
      const std::size_t u = static_cast<std::size_t>(j);
      const double off = level(i) - level(u);
      deeper = deeper && out.lines.group[i] != out.lines.group[u] && off > 0 &&
               off >= p.min_depth_offset_m;
      offset = std::min(offset, off);
      de = std::min(de, region_delta_e(out, i, u, p.metric));
    }
    const column_interval& e = out.lines.extents[i];
    if (!deeper) continue;  // not a recess: no candidate at all
    if (!(de > p.threshold)) {
      out.rejected.push_back({e.x0, e.x1, offset, de, "same colour as its neighbours"});
      continue;
    }
    hallway_doorway d;
    d.x0_px = e.x0;
    d.x1_px = e.x1;
    d.x0_m = e.x0 * m_per_px;
    d.x1_m = e.x1 * m_per_px;
    d.depth_offset_m = offset;
    d.delta_e = de;
    d.region = static_cast<int>(i);
    out.doorways.push_back(d);
  }
}

}  // namespace doorgeom::hallway
