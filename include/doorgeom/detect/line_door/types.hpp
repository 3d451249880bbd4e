// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Types of the line-segment door detector (lsd-door-detection-indoor-vehicle, §3): one door
/// (the model of §3.1: LV, RV, HL, SL, SR and the scores of §3.6), the result, the workspaces,
/// and the helpers every stage shares.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/image/canny.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/image/lsd.hpp"
#include "doorgeom/segments/merge.hpp"

namespace doorgeom {

/// One detected door.
template <class Scalar>
struct line_door {
  /// Corners clockwise on screen from the top-left: TL, TR, BR, BL (pixels).
  quad<Scalar> corners;
  segment<Scalar> left, right, head;              ///< LV, RV (top to bottom) and HL as detected
  std::optional<segment<Scalar>> skirting_left;   ///< SL
  std::optional<segment<Scalar>> skirting_right;  ///< SR
  double fill_ratio = 0;                          ///< FR of the extended head line
  double delta = 0;                               ///< Delta = 1 - max(d_l, d_r) / w
  double lambda = 0;                              ///< lambda = cos angle(lv, rv)
  double basic = 0;                               ///< s_b
  double extra = 0;                               ///< s_e
  double score = 0;                               ///< s_b + s_e
  double confidence = 0;                          ///< score / (S_b + S_e), in [0, 1]
  // doorgeom's shape and frame measurements (0 unless the rule that needs them is on)
  double aspect = 0;       ///< perspective-corrected height / width (min_aspect, max_aspect)
  double casing_step = 0;  ///< strongest second edge beside the head, grey levels per 2 px
  double glazing = 0;      ///< smaller share of LV / RV covered by inner parallel verticals
  /// Mean length of the left and right edges of the door quadrilateral.
  Scalar height() const {
    return ((corners[3] - corners[0]).norm() + (corners[2] - corners[1]).norm()) / Scalar(2);
  }
};

/// Why a candidate was dropped, for overlays and debugging.
enum class rejection { none, overlap, height, confidence, aspect, frameless };

/// The rule's name as the tools write it ("overlap", "height", ...; "none" for none).
inline const char* to_string(rejection r) noexcept {
  switch (r) {
    case rejection::overlap:
      return "overlap";
    case rejection::height:
      return "height";
    case rejection::confidence:
      return "confidence";
    case rejection::aspect:
      return "aspect";
    case rejection::frameless:
      return "frameless";
    case rejection::none:
      break;
  }
  return "none";
}

template <class Scalar>
struct line_door_result {
  std::vector<line_door<Scalar>> doors;     ///< kept, by decreasing score
  std::vector<line_door<Scalar>> rejected;  ///< candidates dropped by the filters
  std::vector<rejection> rejected_by;       ///< reason per rejected candidate
  std::size_t vertical_segments = 0;        ///< after merging
  std::size_t vertical_pairs = 0;           ///< pairs passing §3.4.1
  std::size_t candidates = 0;               ///< pairs with a head line
};

/// Reusable buffers: after the first frame, a frame with no more segments allocates nothing.
template <class Scalar>
struct line_door_workspace {
  std::vector<segment<Scalar>> verticals_raw, verticals, others_raw, others;
  std::vector<std::size_t> others_by_x;
  merge_workspace merge;
  std::vector<line_door<Scalar>> candidates;
  std::vector<std::size_t> order;
  chain_workspace chain;
  std::vector<segment<Scalar>> chains;
  std::vector<segment<Scalar>> verticals_pool, edge_merged;  ///< the door-edge verticals
};

/// Everything a frame needs, reused from frame to frame: after the first frame, a frame of the
/// same size allocates nothing.
struct line_door_detector_workspace {
  gaussian_workspace blur;
  lsd_workspace lsd;
  std::vector<lsd_segment> lsd_found;  ///< LSD's output of the current pass
  canny_workspace canny;
  image<std::uint8_t> smoothed, edges;
  std::vector<segment2f> segments;
  lsd_workspace lsd_edges;                ///< second LSD pass (edge_quant)
  std::vector<segment2f> edge_verticals;  ///< its verticals the first pass lacks
  line_door_workspace<float> doors;
};

namespace detail {

/// True when p lies in the closed rectangle [x0, x1] x [y0, y1] (the search rectangles of
/// §3.4.2 and §3.5).
template <class Scalar>
inline bool in_rect(const vec2<Scalar>& p, double x0, double x1, double y0, double y1) noexcept {
  const double x = static_cast<double>(p.x()), y = static_cast<double>(p.y());
  return x >= x0 && x <= x1 && y >= y0 && y <= y1;
}

/// Moves door `d` to the result's rejected list with the rule that dropped it.
template <class Scalar>
inline void reject_door(line_door_result<Scalar>& out, const line_door<Scalar>& d, rejection why) {
  out.rejected.push_back(d);
  out.rejected_by.push_back(why);
}

}  // namespace detail

}  // namespace doorgeom
