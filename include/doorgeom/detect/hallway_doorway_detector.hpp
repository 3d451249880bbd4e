// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Doorways in a hallway sweep of colour + depth frames: hallway-doorway-depth-colour §4. A
/// robot drives along a hallway with an RGB-D camera facing one wall; the frames are registered
/// and stitched into colour and depth panoramas, and a doorway is a stretch of wall that is
/// recessed AND of another colour.
///
/// `detect_hallway_doorways` runs the report's steps in order, one stage function each:
/// 1. §4.2 preprocessing (hallway_doorway/preprocess.hpp): 13x13 Gaussian blur of the colour,
///    3x3 median of the depth, depth brought to the colour resolution.
/// 2. §4.3-4.6 registration (hallway_doorway/registration.hpp): NCC over a window of each
///    consecutive pair, the direction of travel decided on the first pair from depth and colour
///    agreement and kept.
/// 3. §4.3 / §5.5 stitching (hallway_doorway/stitching.hpp) into colour and depth panoramas.
/// 4. §4.7.2-4.7.3 depth graph, deviation windows, regions, line models
///    (hallway_doorway/profile_segmentation.hpp).
/// 5. §4.7.4 dominant colours and the doorway rule (hallway_doorway/colour_test.hpp).
///
/// Input checks (doorgeom::invalid_argument): colour frames of different sizes or without 3
/// channels, depth frames of different sizes, more than `max_frames` frames. Degenerate data is
/// not an error: no frames give an empty result; one frame gives a one-frame panorama; frames
/// whose NCC is undefined (uniform colour) are placed at offset 0 with a NaN score; all-missing
/// depth gives no regions and no doorway.
#include <cmath>
#include <limits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/detect/hallway_doorway/colour_test.hpp"
#include "doorgeom/detect/hallway_doorway/params.hpp"
#include "doorgeom/detect/hallway_doorway/preprocess.hpp"
#include "doorgeom/detect/hallway_doorway/profile_segmentation.hpp"
#include "doorgeom/detect/hallway_doorway/registration.hpp"
#include "doorgeom/detect/hallway_doorway/stitching.hpp"
#include "doorgeom/detect/hallway_doorway/types.hpp"

namespace doorgeom {

namespace hallway {

/// Throws for inputs of inconsistent shape (file comment).
inline void check_sweep(const hallway_sweep& s, const hallway_doorway_params& p) {
  DOORGEOM_CHECK(s.frames.size() <= static_cast<std::size_t>(p.max_frames),
                 "detect_hallway_doorways: at most hallway_doorway_params.max_frames frames");
  if (s.frames.empty()) return;
  const hallway_frame& f0 = s.frames.front();
  for (const hallway_frame& f : s.frames) {
    DOORGEOM_CHECK(f.colour.width() == f0.colour.width() && f.colour.height() == f0.colour.height(),
                   "detect_hallway_doorways: all colour frames must have the same size");
    DOORGEOM_CHECK(f.colour.channels() >= 3 || f.colour.empty(),
                   "detect_hallway_doorways: colour frames must have 3 channels");
    DOORGEOM_CHECK(f.depth.width() == f0.depth.width() && f.depth.height() == f0.depth.height(),
                   "detect_hallway_doorways: all depth frames must have the same size");
  }
  if (s.calibration) s.calibration->depth_camera.validate();
  s.colour_camera.validate();
}

/// Step 1 (§4.2) for every frame.
inline void preprocess_frames(const hallway_sweep& s, const hallway_doorway_params& p,
                              hallway_doorway_workspace& ws) {
  const std::size_t n = s.frames.size();
  ws.grey.resize(n);
  ws.coarse.resize(n);
  ws.depth.resize(n);
  ws.colour.resize(n);
  const int w = s.frames[0].colour.width(), h = s.frames[0].colour.height();
  for (std::size_t k = 0; k < n; ++k) {
    preprocess_colour(s.frames[k], p.preprocess, ws, ws.colour[k], ws.grey[k]);
    preprocess_depth(s.frames[k], w, h, s.calibration, s.colour_camera, p.preprocess, ws,
                     ws.depth[k]);
    if (p.registration.pyramid_factor > 1)
      reduce_image(ws.grey[k], p.registration.pyramid_factor, ws.coarse[k]);
  }
}

/// The sweep's reference depth: the median of the registered depth of all frames (every 8th
/// pixel); 0 when there is none.
inline double reference_depth(hallway_doorway_workspace& ws) {
  ws.scratch.clear();
  for (const image<float>& d : ws.depth)
    for (std::size_t i = 0; i < d.pixels().size(); i += 8)
      if (std::isfinite(d.pixels()[i])) ws.scratch.push_back(d.pixels()[i]);
  if (ws.scratch.empty()) return 0;
  std::nth_element(ws.scratch.begin(),
                   ws.scratch.begin() + static_cast<long>(ws.scratch.size() / 2), ws.scratch.end());
  return ws.scratch[ws.scratch.size() / 2];
}

/// Ambiguous pairs take the median of the unambiguous offsets (registration.hpp); none when all
/// are ambiguous.
inline void replace_ambiguous(hallway_doorway_workspace& ws, hallway_doorway_result& out) {
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double>& off = axis == 0 ? out.offsets_px : out.offsets_y_px;
    ws.scratch.clear();
    for (std::size_t k = 0; k < off.size(); ++k)
      if (!out.ambiguous[k]) ws.scratch.push_back(static_cast<float>(off[k]));
    if (ws.scratch.empty()) return;
    std::nth_element(ws.scratch.begin(),
                     ws.scratch.begin() + static_cast<long>(ws.scratch.size() / 2),
                     ws.scratch.end());
    const double med = ws.scratch[ws.scratch.size() / 2];
    for (std::size_t k = 0; k < off.size(); ++k)
      if (out.ambiguous[k]) off[k] = med;
  }
}

/// Step 2 (§4.3-4.6) for every consecutive pair.
inline void register_frames(const hallway_sweep& s, const hallway_doorway_params& p,
                            hallway_doorway_workspace& ws, hallway_doorway_result& out) {
  const std::size_t n = s.frames.size();
  out.gains.assign(n, 1.0);
  const double z_ref = reference_depth(ws);
  int dir = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const pair_registration r = register_pair(k, dir, s.frames[k].markers, p.registration, ws);
    const double scale = p.registration.depth_scaled && std::isfinite(r.depth_m) && z_ref > 0
                             ? r.depth_m / z_ref
                             : 1.0;
    out.offsets_px.push_back(r.found ? r.dx * scale : 0.0);
    out.offsets_y_px.push_back(r.found ? r.dy * scale : 0.0);
    out.scores.push_back(r.found ? r.score : std::numeric_limits<double>::quiet_NaN());
    out.peak_widths_px.push_back(r.peak_width_px);
    out.ambiguous.push_back(!r.found || (p.registration.max_peak_width_px > 0 &&
                                         r.peak_width_px > p.registration.max_peak_width_px));
    const double g = p.registration.compensate_exposure && r.found ? r.gain : 1.0;
    out.gains[k + 1] = out.gains[k] * std::clamp(g, 0.25, 4.0);
  }
  out.direction = dir;
  if (p.registration.max_peak_width_px > 0) replace_ambiguous(ws, out);
}

}  // namespace hallway

/// Doorways of a sweep (file comment): steps 1-5 of hallway-doorway-depth-colour §4. Clears
/// `out`; allocates nothing once `ws` and `out` have seen a sweep of this size.
inline void detect_hallway_doorways(const hallway_sweep& sweep, const hallway_doorway_params& p,
                                    hallway_doorway_workspace& ws, hallway_doorway_result& out) {
  p.validate();
  hallway::check_sweep(sweep, p);
  out.clear();
  if (sweep.frames.empty() || sweep.frames[0].colour.empty()) return;
  const int w = sweep.frames[0].colour.width(), h = sweep.frames[0].colour.height();
  hallway::preprocess_frames(sweep, p, ws);                          // §4.2
  hallway::register_frames(sweep, p, ws, out);                       // §4.3-4.6
  hallway::stitch(w, h, p, ws, out);                                 // §4.3, §5.5
  hallway::segment_panorama(p, ws, out);                             // §4.7.1-4.7.3
  hallway::region_colours(p.colour, ws, out);                        // §4.7.4
  hallway::classify_regions(p.colour, sweep.colour_camera.fx, out);  // §4.7.4
}

/// Convenience: `detect_hallway_doorways` by value.
[[nodiscard]] inline hallway_doorway_result detect_hallway_doorways(
    const hallway_sweep& sweep, const hallway_doorway_params& p = {}) {
  hallway_doorway_workspace ws;
  hallway_doorway_result out;
  detect_hallway_doorways(sweep, p, ws, out);
  return out;
}

}  // namespace doorgeom
