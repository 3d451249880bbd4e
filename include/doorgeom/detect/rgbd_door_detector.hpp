// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// RGB + depth detector of open doors and empty doorways (monocular-depth-door-detection-thesis,
/// "Door Detection on Monocular Camera Data", chapter 4). One colour image and one depth image of
/// the same size (measured, or estimated by a monocular network such as ZoeDepth as the thesis
/// does; metric or relative, any scale; float or 16-bit millimetres; NaN / 0 = missing) give the
/// doors and doorways a robot or drone can pass through.
///
/// The steps, in the thesis' order (each a function below, each stage in detect/rgbd_door/):
///   §4.2   detect_lines        colour and depth gradient images, LSD, angle filter, modified
///                              DBSCAN, RANSAC prototypes, length filter     (front_end.hpp)
///   §4.3.1 group_edge_lines    top, left and right depth-edge groups         (edge_grouping.hpp)
///   §4.3.2 build_models        search bounds, configurations 1-4, doorway edges, corners, one or
///                              two models per triple (model_construction.hpp)
///   §4.4.1-4.4.3 validate_models  geometry, edge re-validation, bottom-edge (window) checks,
///                              rectangle validation                         (validation.hpp)
///   §4.4.4-4.4.5 integrate_doorways  doorway of configurations 2 and 3      (assembly.hpp)
///   §4.4.6 filter_doors        of doors overlapping by more than 90 % the largest stays
///
/// Lengths in the parameters are for 600 px images and scale with max(width, height) / 600.
/// Presets: `rgbd_door_params{}` (recommended) and `rgbd_door_params::paper()`; docs/rgbd.md lists
/// the rules, the choices where the thesis is loose and the measured figures of both.
///
/// A caller-owned `rgbd_door_workspace` makes repeated calls on same-sized frames allocate nothing
/// once warm. Degenerate input (empty or 1x1 images, constant colour, constant, all-missing or
/// non-finite depth) gives no door; colour and depth of different sizes, or a colour image with
/// other than 1, 3 or 4 channels, throw doorgeom::invalid_argument.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/detect/rgbd_door/assembly.hpp"
#include "doorgeom/detect/rgbd_door/edge_grouping.hpp"
#include "doorgeom/detect/rgbd_door/front_end.hpp"
#include "doorgeom/detect/rgbd_door/model_construction.hpp"
#include "doorgeom/detect/rgbd_door/params.hpp"
#include "doorgeom/detect/rgbd_door/types.hpp"
#include "doorgeom/detect/rgbd_door/validation.hpp"

namespace doorgeom {

/// Reusable buffers of detect_rgbd_doors (one per thread).
struct rgbd_door_workspace {
  rgbd_frontend_workspace frontend;
  std::vector<rgbd_door> models;
  std::vector<double> area;
};

/// The factor applied to every `_px` parameter: max(width, height) / 600.
inline double rgbd_px_scale(int width, int height) noexcept {
  return double(std::max(width, height)) / 600.0;
}

namespace detail {

/// §4.2: colour lines and depth lines into out.colour_lines / out.depth_lines.
template <class T>
inline void detect_lines(interleaved_view<const std::uint8_t> rgb, image_view<const T> depth,
                         const rgbd_door_params& p, double s, rgbd_door_workspace& ws,
                         rgbd_door_result& out) {
  rgbd_front_end<T>(rgb, depth, p.frontend, s, ws.frontend, out.colour_lines, out.depth_lines);
}

/// §4.3.1: the top, left and right edge groups of the depth lines.
inline void group_edge_lines(const rgbd_door_params& p, double s, rgbd_door_workspace& ws,
                             rgbd_door_result& out) {
  group_edges(ws.frontend.depth.view(), out.depth_lines, p.edges, s, out.top_edges, out.left_edges,
              out.right_edges);
}

/// §4.3.2: every door model of the groups into ws.models.
inline void build_models(const rgbd_door_params& p, double s, rgbd_door_workspace& ws,
                         rgbd_door_result& out) {
  construct_models(out.depth_lines, out.colour_lines, out.top_edges, out.left_edges,
                   out.right_edges, p.model, s, p.max_models, ws.models);
  out.stats.models = ws.models.size();
}

/// Score in [0, 1]: the mean agreeing share of the left, right and upper edge tests.
inline double door_score(image_view<const float> depth, const rgbd_door& m,
                         const rgbd_edge_test_params& ep, double s) noexcept {
  edge_votes l, r, t;
  is_vertical_edge(depth, m.left, ep, s, ep.threshold, ep.majority, &l);
  is_vertical_edge(depth, m.right, ep, s, ep.threshold, ep.majority, &r);
  is_horizontal_edge(depth, m.top, ep, s, ep.threshold, ep.majority, &t);
  return (l.positive_share() + r.negative_share() + t.positive_share()) / 3.0;
}

/// §4.4.1-4.4.3: the models that pass every check go to out.doors, with their score.
inline void validate_models(const rgbd_door_params& p, double s, rgbd_door_workspace& ws,
                            rgbd_door_result& out) {
  const image_view<const float> depth = ws.frontend.depth.view();
  for (rgbd_door& m : ws.models) {
    if (!geometric_validation(m.polygon, p.validation, s)) {
      ++out.stats.rejected_geometry;
      continue;
    }
    bool sides_failed = false;
    if (!edge_validation(depth, m, p.edges, p.validation, s, p.model.extend_sides_with_colour,
                         &sides_failed)) {
      ++(sides_failed ? out.stats.rejected_sides : out.stats.rejected_bottom);
      continue;
    }
    if (!rectangle_validation(m.polygon, out.depth_lines, out.top_edges, out.left_edges,
                              out.right_edges, p.validation, s)) {
      ++out.stats.rejected_rectangle;
      continue;
    }
    m.score = door_score(depth, m, p.edges, s);
    out.doors.push_back(m);
  }
}

/// §4.4.4-4.4.5: the doorway of each door of configuration 2 or 3 with its doorway edges.
inline void integrate_doorways(rgbd_door_result& out) noexcept {
  for (rgbd_door& d : out.doors) assemble_doorway(d);
}

/// §4.4.6: unique doors.
inline void filter_doors(const rgbd_door_params& p, rgbd_door_workspace& ws,
                         rgbd_door_result& out) {
  out.stats.rejected_overlap = filter_overlapping(out.doors, p.validation.overlap, ws.area);
}

}  // namespace detail

/// The detector (file comment): colour image `rgb` (interleaved 8-bit, 1, 3 or 4 channels) and
/// depth image `depth` (float, any unit, NaN / inf / <= 0 missing; or uint16_t millimetres, 0
/// missing) of the same size. `out` is cleared first.
template <class T>
inline void detect_rgbd_doors(interleaved_view<const std::uint8_t> rgb, image_view<const T> depth,
                              const rgbd_door_params& p, rgbd_door_workspace& ws,
                              rgbd_door_result& out) {
  p.validate();
  DOORGEOM_CHECK(rgb.width() == depth.width() && rgb.height() == depth.height(),
                 "detect_rgbd_doors: the colour and depth images must have the same size");
  DOORGEOM_CHECK(rgb.channels() == 1 || rgb.channels() == 3 || rgb.channels() == 4,
                 "detect_rgbd_doors: the colour image must have 1, 3 or 4 channels");
  out.clear();
  ws.models.clear();
  if (rgb.empty()) return;
  const double s = rgbd_px_scale(rgb.width(), rgb.height());
  detail::detect_lines<T>(rgb, depth, p, s, ws, out);
  detail::group_edge_lines(p, s, ws, out);
  detail::build_models(p, s, ws, out);
  detail::validate_models(p, s, ws, out);
  detail::integrate_doorways(out);
  detail::filter_doors(p, ws, out);
}

/// Convenience overload (allocates its own workspace and result).
template <class T>
[[nodiscard]] inline rgbd_door_result detect_rgbd_doors(interleaved_view<const std::uint8_t> rgb,
                                                        image_view<const T> depth,
                                                        const rgbd_door_params& p = {}) {
  rgbd_door_workspace ws;
  rgbd_door_result out;
  detect_rgbd_doors<T>(rgb, depth, p, ws, out);
  return out;
}

}  // namespace doorgeom
