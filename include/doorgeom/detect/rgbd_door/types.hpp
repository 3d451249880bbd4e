// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Data types of the RGB + depth open-door detector (monocular-depth-door-detection-thesis,
/// chapter 4): the colour and depth lines of §4.2, the edge flags of §4.3.1, the four upper-edge
/// configurations of §4.3.2 and the detections of §4.4.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/segment.hpp"

namespace doorgeom {

/// Line prototypes of one gradient image after the length filter (§4.2.5), split by the angle
/// filter (§4.2.4). Vertical lines run top to bottom (a.y <= b.y), horizontal ones left to right
/// (a.x <= b.x).
struct rgbd_lines {
  std::vector<segment2f> vertical;
  std::vector<segment2f> horizontal;
  void clear() noexcept {
    vertical.clear();
    horizontal.clear();
  }
};

/// Outcome of `is_horizontal_edge` (§4.3.1): top = the depth below the line is larger (a door's
/// upper edge: wall above, opening below), bottom = the depth above is larger.
enum class horizontal_edge : std::uint8_t { none, top, bottom };
/// Outcome of `is_vertical_edge` (§4.3.1): left = the depth right of the line is larger (a door's
/// left edge), right = the depth left of it is larger.
enum class vertical_edge : std::uint8_t { none, left, right };

/// The control array of one edge test, summarised (§4.3.1).
struct edge_votes {
  std::size_t samples = 0;   ///< points interpolated along the line (the control array length)
  std::size_t positive = 0;  ///< flagged top (horizontal test) or left (vertical test)
  std::size_t negative = 0;  ///< flagged bottom or right
  double positive_share() const noexcept {
    return samples ? double(positive) / double(samples) : 0.0;
  }
  double negative_share() const noexcept {
    return samples ? double(negative) / double(samples) : 0.0;
  }
};

/// The upper-edge positions of §4.3.2 (Fig. 4.15), numbered as in the thesis.
enum class rgbd_door_config : std::uint8_t {
  door_equals_doorway = 1,    ///< within [x_alpha-left, x_alpha-right]
  door_right_of_doorway = 2,  ///< reaches past x_alpha-left (not past x_beta-left)
  door_left_of_doorway = 3,   ///< reaches past x_alpha-right (not past x_beta-right)
  too_wide = 4,               ///< covers both x_alpha: rejected
  unsuitable = 0              ///< none of the above (outside the beta interval, or too low)
};

inline const char* to_string(rgbd_door_config c) noexcept {
  switch (c) {
    case rgbd_door_config::door_equals_doorway:
      return "door_equals_doorway";
    case rgbd_door_config::door_right_of_doorway:
      return "door_right_of_doorway";
    case rgbd_door_config::door_left_of_doorway:
      return "door_left_of_doorway";
    case rgbd_door_config::too_wide:
      return "too_wide";
    case rgbd_door_config::unsuitable:
      break;
  }
  return "unsuitable";
}

namespace detail {
inline quad<float> zero_quad() noexcept {
  const vec2<float> z = vec2<float>::Zero();
  return {z, z, z, z};
}
}  // namespace detail

/// One door model (§4.3.2), and after validation one detection (§4.4).
struct rgbd_door {
  /// Door corners: top-left, top-right, bottom-right, bottom-left (px).
  quad<float> polygon = detail::zero_quad();
  bool has_doorway = false;  ///< §4.4.4-4.4.5: the doorway differs from the door
  /// Doorway corners in the same order (valid when has_doorway).
  quad<float> doorway = detail::zero_quad();
  rgbd_door_config config = rgbd_door_config::unsuitable;
  /// In [0, 1]: the mean agreeing share of the control arrays of the left, right and upper edge
  /// tests (§4.3.1), i.e. how much of the three depth edges shows the door's depth step.
  double score = 0;
  segment2f left, right, top;  ///< the depth lines used: left, right and upper edge
  /// The sides as the corners were computed from: the depth lines, each extended down along a
  /// collinear colour line when rgbd_model_params::extend_sides_with_colour is on.
  segment2f left_side, right_side;
  bool has_doorway_edges = false;       ///< config 2 / 3 with a unique colour side edge found
  segment2f doorway_top, doorway_side;  ///< the doorway's upper and side edge (colour lines)
  /// Kind for users: "doorway" when the door coincides with its doorway (config 1: an empty
  /// doorway or a fully open door), "open_door" otherwise.
  const char* kind() const noexcept {
    return config == rgbd_door_config::door_equals_doorway ? "doorway" : "open_door";
  }
};

/// How many models each rule removed (plain counters, so the result stays allocation-free).
struct rgbd_door_stats {
  std::size_t models = 0;              ///< door models built (§4.3.2)
  std::size_t rejected_geometry = 0;   ///< §4.4.1
  std::size_t rejected_sides = 0;      ///< §4.4.2 left / right re-validation
  std::size_t rejected_bottom = 0;     ///< §4.4.2 bottom-edge checks (floor, window)
  std::size_t rejected_rectangle = 0;  ///< §4.4.3
  std::size_t rejected_overlap = 0;    ///< §4.4.6
  void clear() noexcept { *this = rgbd_door_stats{}; }
};

/// Output of `detect_rgbd_doors`.
struct rgbd_door_result {
  std::vector<rgbd_door> doors;  ///< unique doors after the final filter (§4.4.6)
  rgbd_lines colour_lines;       ///< §4.2.5 colour lines
  rgbd_lines depth_lines;        ///< §4.2.5 depth lines
  /// §4.3.1 edge groups: indices into depth_lines.horizontal (top) and .vertical (left, right).
  std::vector<std::uint32_t> top_edges, left_edges, right_edges;
  rgbd_door_stats stats;
  void clear() noexcept {
    doors.clear();
    colour_lines.clear();
    depth_lines.clear();
    top_edges.clear();
    left_edges.clear();
    right_edges.clear();
    stats.clear();
  }
};

}  // namespace doorgeom
