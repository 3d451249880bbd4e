// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Parameters of the hallway doorway detector (hallway-doorway-depth-colour §4). Defaults are the
/// recommended values; `paper()` is the report's method (its printed constants and rules, the
/// doorgeom extensions off). The report prints few numbers (13x13 blur, 3x3 median, k = 2, 40 %
/// depth agreement); the others are chosen on hallway_cases seed 1 (docs/hallway.md).
#include <cmath>
#include <cstdint>

#include "doorgeom/core/check.hpp"
#include "doorgeom/profile/depth_profile.hpp"
#include "doorgeom/profile/line_models.hpp"

namespace doorgeom {

/// §4.2 preprocessing.
struct hallway_preprocess_params {
  int blur_ksize = 13;  ///< Gaussian kernel of the colour frame, px (§4.2.2.1: 13x13); 1 = none
  bool blur_colour = false;     ///< blur the RGB frame itself (paper: true); false: only the grey
                                ///< image that registration correlates is blurred
  bool median_depth = true;     ///< 3x3 median of the depth (§4.2.2.2)
  bool use_calibration = true;  ///< register depth by the depth camera's calibration when given
                                ///< (paper: false, nearest-neighbour scaling, §4.2.1.1)
  void validate() const {
    DOORGEOM_CHECK(blur_ksize >= 1 && blur_ksize % 2 == 1 && blur_ksize <= 63,
                   "hallway_preprocess_params.blur_ksize must be odd and in [1, 63]");
  }
};

/// §4.3-4.6 registration of consecutive frames.
struct hallway_registration_params {
  int strip_width_px = 128;      ///< width of the template strip at the side of travel, px (§4.4)
  int margin_px = 8;             ///< the strip keeps this far from the frame's edge, px
  int window_search_px = 160;    ///< the strip may move this far inwards to more texture (paper: 0)
  double depth_spread_m = 0.01;  ///< strips of less depth spread are preferred as templates, m
  double ambiguity_drop = 0.001;  ///< score drop that bounds a peak's width
  int max_peak_width_px = 72;     ///< wider peaks are ambiguous; 0: never (paper: 0)
  bool depth_scaled = true;       ///< offsets rescaled to the wall's depth (paper: false)
  int max_dy_px = 8;              ///< vertical search, +- px
  int min_shift_px = 16;          ///< smallest |dx| searched, px
  int marker_margin_px = 24;      ///< a marker's template window grows by this, px (§4.5)
  int pyramid_factor = 4;  ///< coarse search on images reduced by this, then refined (paper: 1)
  bool subpixel = true;    ///< sub-pixel parabola (paper: false, §4.3.1)
  double depth_agreement = 0.4;    ///< relative depth difference counted as agreeing (§5.5: 40 %)
  double colour_agreement = 30.0;  ///< RGB delta-E of dominant colours counted as agreeing (§4.6.1)
  int colour_sample_step_px = 4;   ///< k-means samples every n-th pixel of a window
  bool compensate_exposure = true;  ///< gain per frame from the overlap (paper: false)
  void validate() const {
    DOORGEOM_CHECK(strip_width_px >= 8 && strip_width_px <= 4096,
                   "hallway_registration_params.strip_width_px must be in [8, 4096]");
    DOORGEOM_CHECK(margin_px >= 0 && margin_px <= 1024,
                   "hallway_registration_params.margin_px must be in [0, 1024]");
    DOORGEOM_CHECK(window_search_px >= 0 && window_search_px <= 4096,
                   "hallway_registration_params.window_search_px must be in [0, 4096]");
    DOORGEOM_CHECK(std::isfinite(depth_spread_m) && depth_spread_m >= 0,
                   "hallway_registration_params.depth_spread_m must be finite and >= 0");
    DOORGEOM_CHECK(std::isfinite(ambiguity_drop) && ambiguity_drop > 0 && ambiguity_drop < 2,
                   "hallway_registration_params.ambiguity_drop must be in (0, 2)");
    DOORGEOM_CHECK(max_peak_width_px >= 0,
                   "hallway_registration_params.max_peak_width_px must be >= 0");
    DOORGEOM_CHECK(max_dy_px >= 0 && max_dy_px <= 256,
                   "hallway_registration_params.max_dy_px must be in [0, 256]");
    DOORGEOM_CHECK(min_shift_px >= 0 && min_shift_px <= 4096,
                   "hallway_registration_params.min_shift_px must be in [0, 4096]");
    DOORGEOM_CHECK(marker_margin_px >= 0 && marker_margin_px <= 1024,
                   "hallway_registration_params.marker_margin_px must be in [0, 1024]");
    DOORGEOM_CHECK(pyramid_factor >= 1 && pyramid_factor <= 16,
                   "hallway_registration_params.pyramid_factor must be in [1, 16]");
    DOORGEOM_CHECK(std::isfinite(depth_agreement) && depth_agreement >= 0,
                   "hallway_registration_params.depth_agreement must be finite and >= 0");
    DOORGEOM_CHECK(std::isfinite(colour_agreement) && colour_agreement >= 0,
                   "hallway_registration_params.colour_agreement must be finite and >= 0");
    DOORGEOM_CHECK(colour_sample_step_px >= 1 && colour_sample_step_px <= 64,
                   "hallway_registration_params.colour_sample_step_px must be in [1, 64]");
  }
};

/// Colour metric of the doorway test (§4.7.4).
enum class colour_metric : std::uint8_t {
  rgb,        ///< Euclidean RGB delta-E (§3.3.2, the report)
  ciede2000,  ///< CIEDE2000 in CIELAB (doorgeom's improvement)
};

/// §4.7.4 doorway test.
struct hallway_colour_params {
  colour_metric metric = colour_metric::ciede2000;  ///< paper: rgb
  double threshold = 10.0;  ///< a colour difference above this is "perceivable" (paper rgb: 40)
  double min_depth_offset_m = 0.03;  ///< deeper than a neighbour by at least this (paper: 0, any
                                     ///< unmerged deeper line)
  int min_neighbour_px = 100;        ///< narrower neighbours (casings) are skipped (paper: 0)
  int sample_step_px = 4;            ///< k-means samples every n-th pixel of a region
  double edge_trim = 0.1;            ///< share of a region's width left out at each side
  std::uint64_t seed = 0;            ///< k-means seed
  void validate() const {
    DOORGEOM_CHECK(metric == colour_metric::rgb || metric == colour_metric::ciede2000,
                   "hallway_colour_params.metric must be rgb or ciede2000");
    DOORGEOM_CHECK(std::isfinite(threshold) && threshold >= 0,
                   "hallway_colour_params.threshold must be finite and >= 0");
    DOORGEOM_CHECK(std::isfinite(min_depth_offset_m) && min_depth_offset_m >= 0,
                   "hallway_colour_params.min_depth_offset_m must be finite and >= 0");
    DOORGEOM_CHECK(min_neighbour_px >= 0, "hallway_colour_params.min_neighbour_px must be >= 0");
    DOORGEOM_CHECK(sample_step_px >= 1 && sample_step_px <= 64,
                   "hallway_colour_params.sample_step_px must be in [1, 64]");
    DOORGEOM_CHECK(std::isfinite(edge_trim) && edge_trim >= 0 && edge_trim < 0.5,
                   "hallway_colour_params.edge_trim must be in [0, 0.5)");
  }
};

/// All parameters of `detect_hallway_doorways`.
struct hallway_doorway_params {
  hallway_preprocess_params preprocess;
  hallway_registration_params registration;
  profile_segmentation_params segmentation;
  line_model_params lines;
  hallway_colour_params colour;
  int max_frames = 256;               ///< frames accepted at most
  int max_panorama_width_px = 65536;  ///< bound on the stitched width
  void validate() const {
    preprocess.validate();
    registration.validate();
    segmentation.validate();
    lines.validate();
    colour.validate();
    DOORGEOM_CHECK(max_frames >= 1 && max_frames <= 4096,
                   "hallway_doorway_params.max_frames must be in [1, 4096]");
    DOORGEOM_CHECK(max_panorama_width_px >= 1 && max_panorama_width_px <= (1 << 20),
                   "hallway_doorway_params.max_panorama_width_px must be in [1, 2^20]");
  }
  /// The report's method: RGB delta-E, intercept merging, window-middle breaks, blurred colour,
  /// nearest-neighbour depth scaling, whole-pixel exhaustive NCC, no exposure compensation.
  static hallway_doorway_params paper() {
    hallway_doorway_params p;
    p.preprocess.blur_colour = true;
    p.preprocess.use_calibration = false;
    p.registration.pyramid_factor = 1;
    p.registration.window_search_px = 0;
    p.registration.depth_scaled = false;
    p.registration.max_peak_width_px = 0;
    p.registration.subpixel = false;
    p.registration.compensate_exposure = false;
    p.lines = line_model_params::paper();
    p.colour.metric = colour_metric::rgb;
    p.colour.threshold = 40.0;
    p.colour.min_depth_offset_m = 0.0;
    p.colour.min_neighbour_px = 0;
    return p;
  }
};

}  // namespace doorgeom
