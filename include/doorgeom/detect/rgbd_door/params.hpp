// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Parameters of the RGB + depth open-door detector (monocular-depth-door-detection-thesis,
/// chapter 4), one struct per step, gathered in `rgbd_door_params`.
///
/// The thesis prints few numbers: the angle ranges of §4.1 (vertical 80-90 degrees, horizontal
/// within 30 degrees of the image's horizontal axis), the 10 degree angle gate of its modified
/// DBSCAN (§4.2.4) and the 90 % overlap of the final filter (§4.4.6). Every other value (Canny
/// thresholds, sampling spacing and distance of the edge tests, thresholds, majorities, alpha and
/// beta, minimum sizes) is doorgeom's and is the same in `paper()` and in the defaults unless a
/// field says otherwise. `paper()` is the thesis' method with its rules only; the defaults add
/// doorgeom's extensions, each a field of its own (docs/rgbd.md says what each measured).
///
/// Lengths in pixels are for a 600 px wide image (the thesis resizes its photographs to 600x400 or
/// 400x600); the detector scales every `_px` field by max(width, height) / 600 (`px_scale`).
/// Depth differences are in units of the normalised depth (the valid depths min-max mapped to
/// [0, 1], §4.2.2), so metric and relative depth of any scale and offset behave alike.

#include <cmath>
#include <cstddef>

#include "doorgeom/core/check.hpp"
#include "doorgeom/image/canny.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/image/lsd.hpp"
#include "doorgeom/segments/angle_filter.hpp"
#include "doorgeom/segments/dbscan.hpp"
#include "doorgeom/segments/ransac_line.hpp"

namespace doorgeom {

namespace detail {
inline bool finite_in(double v, double lo, double hi) noexcept {
  return std::isfinite(v) && v >= lo && v <= hi;
}
}  // namespace detail

/// §4.2.2-4.2.5: gradient images, LSD, angle filter, modified DBSCAN, RANSAC prototypes, length
/// filter. Run on the colour image and on the normalised depth image.
struct rgbd_frontend_params {
  canny_params colour_canny{50.0, 150.0, 3, false};  ///< Canny of the grey image (§4.2.2)
  /// Canny of the 8-bit normalised depth (§4.2.2). A depth step blurred by a depth network has a
  /// far lower Sobel response than an intensity edge, hence the lower thresholds.
  canny_params depth_canny{10.0, 30.0, 3, false};
  /// doorgeom: Gaussian low-pass of the normalised depth before Canny and the edge tests (the
  /// non-maximum suppression of Canny wanders on the broad ramps of an estimated depth step).
  /// ksize 1 = none (paper: none).
  gaussian_params depth_smoothing{7, 2.0};
  lsd_params lsd{};                  ///< LSD on both gradient images (§4.2.3)
  angle_filter_params angles{};      ///< §4.1 assumptions 3-4, §4.2.4 pre-clustering filter
  double dbscan_eps_px = 6.0;        ///< eps of the modified segment DBSCAN (§4.2.4), px
  std::size_t dbscan_min_pts = 1;    ///< MinPts (1: a lone segment is a cluster of its own)
  double dbscan_max_angle_deg = 10;  ///< angle gate of the modified distance (§4.2.4: 10)
  double point_spacing_px = 2.0;     ///< RANSAC point interpolation spacing (§4.2.5), px
  double ransac_threshold_px = 1.5;  ///< RANSAC inlier distance (§4.2.5), px
  std::size_t ransac_max_iterations = 200;  ///< RANSAC iteration cap per cluster
  std::uint64_t seed = 0;                   ///< RANSAC seed (doorgeom::random_engine)
  double min_length_px = 15.0;              ///< length filter after prototyping (§4.2.5), px

  void validate() const {
    DOORGEOM_CHECK(detail::finite_in(colour_canny.low_threshold, 0, 1e6) &&
                       detail::finite_in(colour_canny.high_threshold, 0, 1e6) &&
                       colour_canny.aperture == 3,
                   "rgbd_frontend_params.colour_canny must have finite thresholds in [0, 1e6] "
                   "and aperture 3");
    DOORGEOM_CHECK(detail::finite_in(depth_canny.low_threshold, 0, 1e6) &&
                       detail::finite_in(depth_canny.high_threshold, 0, 1e6) &&
                       depth_canny.aperture == 3,
                   "rgbd_frontend_params.depth_canny must have finite thresholds in [0, 1e6] "
                   "and aperture 3");
    DOORGEOM_CHECK(depth_smoothing.ksize >= 1 && depth_smoothing.ksize <= 63 &&
                       depth_smoothing.ksize % 2 == 1 && std::isfinite(depth_smoothing.sigma),
                   "rgbd_frontend_params.depth_smoothing.ksize must be odd in [1, 63] and sigma "
                   "finite");
    lsd.validate();
    angles.validate();
    DOORGEOM_CHECK(detail::finite_in(dbscan_eps_px, 1e-3, 1e3),
                   "rgbd_frontend_params.dbscan_eps_px must be in [0.001, 1000]");
    DOORGEOM_CHECK(dbscan_min_pts >= 1 && dbscan_min_pts <= 1000,
                   "rgbd_frontend_params.dbscan_min_pts must be in [1, 1000]");
    DOORGEOM_CHECK(detail::finite_in(dbscan_max_angle_deg, 0, 90),
                   "rgbd_frontend_params.dbscan_max_angle_deg must be in [0, 90]");
    DOORGEOM_CHECK(detail::finite_in(point_spacing_px, 0.25, 1e3),
                   "rgbd_frontend_params.point_spacing_px must be in [0.25, 1000]");
    DOORGEOM_CHECK(detail::finite_in(ransac_threshold_px, 1e-3, 1e3),
                   "rgbd_frontend_params.ransac_threshold_px must be in [0.001, 1000]");
    DOORGEOM_CHECK(ransac_max_iterations >= 1 && ransac_max_iterations <= 100000,
                   "rgbd_frontend_params.ransac_max_iterations must be in [1, 100000]");
    DOORGEOM_CHECK(detail::finite_in(min_length_px, 0, 1e5),
                   "rgbd_frontend_params.min_length_px must be in [0, 1e5]");
  }
};

/// §4.3.1 (and §4.4.2): the depth-edge tests `is_horizontal_edge` / `is_vertical_edge`.
struct rgbd_edge_test_params {
  double spacing_px = 4.0;   ///< distance between the sample points along a line, px
  double distance_px = 9.0;  ///< depth is read this far on either side of a sample point, px
  double threshold = 0.04;   ///< depth difference (normalised depth) that flags a point
  double majority = 0.6;     ///< a line is an edge when more than this share of points agree

  void validate() const {
    DOORGEOM_CHECK(detail::finite_in(spacing_px, 0.5, 1e3),
                   "rgbd_edge_test_params.spacing_px must be in [0.5, 1000]");
    DOORGEOM_CHECK(detail::finite_in(distance_px, 0.5, 1e3),
                   "rgbd_edge_test_params.distance_px must be in [0.5, 1000]");
    DOORGEOM_CHECK(detail::finite_in(threshold, 0, 1),
                   "rgbd_edge_test_params.threshold must be in [0, 1]");
    DOORGEOM_CHECK(detail::finite_in(majority, 0, 1),
                   "rgbd_edge_test_params.majority must be in [0, 1]");
  }
};

/// §4.3.2: upper-edge search boundaries, doorway edges from the colour lines, corners.
struct rgbd_model_params {
  double alpha_px = 15.0;  ///< alpha: tolerance of the upper edge around the door's sides, px
  double beta_px = 200.0;  ///< beta (> alpha): how far a doorway may extend past a side, px
  double min_pair_gap_px = 20.0;  ///< the right edge lies at least this far right of the left
  double doorway_top_px = 12.0;   ///< a colour line this close to the door's top is the doorway's
  double doorway_side_px = 25.0;  ///< search radius for the doorway's side edge at its top
  double unique_px = 6.0;         ///< a depth line this close to a colour edge makes it not unique
  double bottom_diff_px = 10.0;   ///< bottoms of the two sides closer than this: one model
  /// doorgeom: a side's depth line is extended downwards along a collinear colour line (an
  /// estimated depth often loses the step where the floor runs through the doorway, so the depth
  /// line ends above the floor while the colour edge reaches it). Paper: false.
  bool extend_sides_with_colour = true;
  double extend_distance_px = 4.0;  ///< both ends of the colour line within this of the side's line
  double extend_gap_px = 30.0;  ///< the colour line starts at most this far below the side's end
  /// doorgeom: when the depth upper edge gives configuration 1, the doorway's colour upper edge
  /// (found as in configuration 2 / 3) is classified with the same bounds, and a configuration
  /// 2 / 3 it gives is used (an open leaf in front of the doorway's top hides its depth edge).
  /// Paper: false.
  bool doorway_from_colour_top = true;

  void validate() const {
    DOORGEOM_CHECK(detail::finite_in(alpha_px, 0, 1e4),
                   "rgbd_model_params.alpha_px must be in [0, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(beta_px, 0, 1e4) && beta_px > alpha_px,
                   "rgbd_model_params.beta_px must be in (alpha_px, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(min_pair_gap_px, 0, 1e4),
                   "rgbd_model_params.min_pair_gap_px must be in [0, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(doorway_top_px, 0, 1e4),
                   "rgbd_model_params.doorway_top_px must be in [0, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(doorway_side_px, 0, 1e4),
                   "rgbd_model_params.doorway_side_px must be in [0, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(unique_px, 0, 1e4),
                   "rgbd_model_params.unique_px must be in [0, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(bottom_diff_px, 0, 1e4),
                   "rgbd_model_params.bottom_diff_px must be in [0, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(extend_distance_px, 0, 1e4),
                   "rgbd_model_params.extend_distance_px must be in [0, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(extend_gap_px, 0, 1e4),
                   "rgbd_model_params.extend_gap_px must be in [0, 1e4]");
  }
};

/// §4.4: geometric, edge, bottom-edge and rectangle validation; §4.4.6 final filter.
struct rgbd_validation_params {
  double min_width_px = 40.0;      ///< §4.4.1 the width must exceed this (top, bottom sides), px
  double min_height_px = 100.0;    ///< §4.4.1 the height must exceed this (the two sides), px
  double reduced_majority = 0.4;   ///< §4.4.2 majority of the whole-side re-test
  double half_threshold = 0.02;    ///< §4.4.2 lowered threshold of the lower half-side test
  double bottom_threshold = 0.01;  ///< §4.4.2 small threshold: the floor must show (bottom flag)
  double window_majority = 0.3;    ///< §4.4.2 smaller majority of the window test (must fail)
  double near_px = 8.0;            ///< §4.4.3 lines this close to a side are that side's
  double comparable_ratio = 0.5;   ///< §4.4.3 "comparable in length": >= this x width / height
  double overlap = 0.9;            ///< §4.4.6 overlap share above which the smaller door goes
  /// doorgeom: a bottom side within this distance of the image's lower border (or below it) is
  /// out of view; its two bottom checks are skipped. Negative: off (the thesis' photographs show
  /// whole doors). Paper: off.
  double border_bottom_px = 6.0;
  /// doorgeom: the window test (the second bottom check) rejects only when, in addition, the
  /// depth just below the bottom side does not fall towards the camera like a floor (it is a
  /// wall under a window). Paper: false (its Fig. 5.2 failure: doors with a depth step at the
  /// bottom are taken for windows).
  bool floor_below_check = true;
  double floor_slope = 0.001;  ///< normalised depth per px a floor gains upwards (floor check)

  void validate() const {
    DOORGEOM_CHECK(detail::finite_in(min_width_px, 0, 1e5),
                   "rgbd_validation_params.min_width_px must be in [0, 1e5]");
    DOORGEOM_CHECK(detail::finite_in(min_height_px, 0, 1e5),
                   "rgbd_validation_params.min_height_px must be in [0, 1e5]");
    DOORGEOM_CHECK(detail::finite_in(reduced_majority, 0, 1),
                   "rgbd_validation_params.reduced_majority must be in [0, 1]");
    DOORGEOM_CHECK(detail::finite_in(half_threshold, 0, 1),
                   "rgbd_validation_params.half_threshold must be in [0, 1]");
    DOORGEOM_CHECK(detail::finite_in(bottom_threshold, 0, 1),
                   "rgbd_validation_params.bottom_threshold must be in [0, 1]");
    DOORGEOM_CHECK(detail::finite_in(window_majority, 0, 1),
                   "rgbd_validation_params.window_majority must be in [0, 1]");
    DOORGEOM_CHECK(detail::finite_in(near_px, 0, 1e4),
                   "rgbd_validation_params.near_px must be in [0, 1e4]");
    DOORGEOM_CHECK(detail::finite_in(comparable_ratio, 0, 10),
                   "rgbd_validation_params.comparable_ratio must be in [0, 10]");
    DOORGEOM_CHECK(detail::finite_in(overlap, 0, 1),
                   "rgbd_validation_params.overlap must be in [0, 1]");
    DOORGEOM_CHECK(detail::finite_in(border_bottom_px, -1e4, 1e4),
                   "rgbd_validation_params.border_bottom_px must be finite, |v| <= 1e4");
    DOORGEOM_CHECK(detail::finite_in(floor_slope, 0, 1),
                   "rgbd_validation_params.floor_slope must be in [0, 1]");
  }
};

/// All parameters of `detect_rgbd_doors`. Defaults: recommended; `paper()`: the thesis' rules.
struct rgbd_door_params {
  rgbd_frontend_params frontend{};
  rgbd_edge_test_params edges{};
  rgbd_model_params model{};
  rgbd_validation_params validation{};
  std::size_t max_models = 20000;  ///< cap on door models built per frame (bounded work)

  void validate() const {
    frontend.validate();
    edges.validate();
    model.validate();
    validation.validate();
    DOORGEOM_CHECK(max_models >= 1 && max_models <= 10000000,
                   "rgbd_door_params.max_models must be in [1, 1e7]");
  }

  /// The thesis' method: its printed constants and rules, doorgeom's extensions off.
  static rgbd_door_params paper() {
    rgbd_door_params p;
    p.frontend.lsd = lsd_params::paper();
    p.frontend.depth_smoothing = gaussian_params{1, 0.0};
    p.model.extend_sides_with_colour = false;
    p.model.doorway_from_colour_top = false;
    p.validation.border_bottom_px = -1.0;
    p.validation.floor_below_check = false;
    return p;
  }
};

}  // namespace doorgeom
