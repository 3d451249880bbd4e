// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The image front end of the line-segment door detector (lsd-door-detection-indoor-vehicle,
/// §3.2-3.3): the 5x5 Gaussian low-pass, LSD on the smoothed image, the Canny edge image that
/// Algorithm 2 walks, and doorgeom's second LSD pass for the door edges.

#include <cmath>
#include <cstdint>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/line_door/params.hpp"
#include "doorgeom/detect/line_door/types.hpp"
#include "doorgeom/image/canny.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/image/lsd.hpp"
#include "doorgeom/segments/merge.hpp"

namespace doorgeom {
namespace detail {

/// line and `s` inside its extent (extended by `tol`) — `s` adds nothing to the pool.
template <class Scalar>
inline bool covered_by(const segment<Scalar>& s, const std::vector<segment<Scalar>>& pool,
                       double tol) {
  const Scalar d = static_cast<Scalar>(tol);
  for (const auto& t : pool) {
    if (is_degenerate(t)) continue;
    const vec2<Scalar> u = (t.b - t.a).normalized();
    const auto ts = projection_interval(t, u), ss = projection_interval(s, u);
    if (distance_to_line(s.a, t) <= d && distance_to_line(s.b, t) <= d && ss[0] >= ts[0] - d &&
        ss[1] <= ts[1] + d)
      return true;
  }
  return false;
}

}  // namespace detail

/// doorgeom's second LSD pass for the door edges (line_door_frontend_params::edge_quant): the
/// near-vertical segments of LSD at q = edge_quant on the smoothed frame that no segment of the
/// first pass (ws.segments, already filled) runs along, into ws.edge_verticals; empty when
/// edge_quant is 0.
inline void line_door_edge_pass(image_view<const std::uint8_t> smoothed,
                                const line_door_frontend_params& fp,
                                line_door_detector_workspace& ws) {
  fp.validate();
  ws.edge_verticals.clear();
  if (!(fp.edge_quant > 0) || smoothed.empty()) return;
  lsd_params second = fp.lsd;
  second.quant = fp.edge_quant;
  detect_line_segments(smoothed, second, ws.lsd_edges, ws.lsd_found);
  const is_near_vertical vertical{fp.edge_vertical_tolerance_deg};
  for (const auto& s : ws.lsd_found)
    if (vertical(s.segment) && !detail::covered_by(s.segment, ws.segments, fp.edge_dedup_px))
      ws.edge_verticals.push_back(s.segment);
}

/// Front end only (§3.2-3.3): smoothed image, LSD segments and the Canny edge map into `ws`, and
/// (doorgeom, `edge_quant` > 0) the second pass's door-edge verticals into ws.edge_verticals.
inline void line_door_frontend(image_view<const std::uint8_t> gray,
                               const line_door_frontend_params& fp,
                               line_door_detector_workspace& ws) {
  fp.validate();
  const int w = gray.width(), h = gray.height();
  if (ws.smoothed.width() != w || ws.smoothed.height() != h) {
    ws.smoothed.resize(w, h);
    ws.edges.resize(w, h);
  }
  ws.segments.clear();
  ws.edge_verticals.clear();
  if (gray.empty()) return;
  gaussian_blur(gray, ws.smoothed.view(), fp.blur, ws.blur);
  const image_view<const std::uint8_t> smoothed(ws.smoothed.view());
  detect_line_segments(smoothed, fp.lsd, ws.lsd, ws.lsd_found);
  for (const auto& s : ws.lsd_found) ws.segments.push_back(s.segment);
  canny(smoothed, ws.edges.view(), fp.canny, ws.canny);
  line_door_edge_pass(smoothed, fp, ws);
}

}  // namespace doorgeom
