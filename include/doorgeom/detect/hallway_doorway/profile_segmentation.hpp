// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// hallway-doorway-depth-colour §4.7.1-4.7.3 on the depth panorama: the 1-D depth graph (column
/// means), its deviation windows and regions, one line model per region and their merging
/// (profile/depth_profile.hpp, profile/line_models.hpp), and the wall depth (median of the graph)
/// that converts columns to metres.
#include <algorithm>
#include <cmath>

#include "doorgeom/detect/hallway_doorway/params.hpp"
#include "doorgeom/detect/hallway_doorway/types.hpp"
#include "doorgeom/profile/depth_profile.hpp"
#include "doorgeom/profile/line_models.hpp"

namespace doorgeom::hallway {

/// Depth graph, segmentation, line models and the wall depth of `out.panorama_depth`.
inline void segment_panorama(const hallway_doorway_params& p, hallway_doorway_workspace& ws,
                             hallway_doorway_result& out) {
  column_profile(out.panorama_depth.view(), out.profile);
  segment_profile(out.profile.mean_m, p.segmentation, out.segmentation);
  line_models(out.profile.mean_m, out.segmentation, p.lines, ws.lines, out.lines);
  ws.scratch.clear();
  for (float v : out.profile.mean_m)
    if (std::isfinite(v)) ws.scratch.push_back(v);
  out.wall_depth_m = 0;
  if (ws.scratch.empty()) return;
  std::nth_element(ws.scratch.begin(),
                   ws.scratch.begin() + static_cast<long>(ws.scratch.size() / 2), ws.scratch.end());
  out.wall_depth_m = ws.scratch[ws.scratch.size() / 2];
}

}  // namespace doorgeom::hallway
