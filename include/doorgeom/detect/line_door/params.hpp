// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Parameters of the line-segment door detector (lsd-door-detection-indoor-vehicle, §3): the
/// detector's `line_door_params` and the image front end's `line_door_frontend_params`. Defaults
/// are the recommended values, `paper()` the paper's; docs/line_door.md says why they differ.

#include <cmath>

#include "doorgeom/core/check.hpp"
#include "doorgeom/image/canny.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/image/lsd.hpp"
#include "doorgeom/segments/fill_ratio.hpp"
#include "doorgeom/segments/merge.hpp"

namespace doorgeom {

/// Which Delta of §3.6 scores the head line (file comment of line_door_detector.hpp).
enum class delta_formula {
  complement,  ///< Delta = 1 - max(d_l, d_r) / w, clamped to [0, 1] (doorgeom's reading)
  printed,     ///< Delta = max(d_l, d_r) / w, as §3.6 prints it (for comparison)
};

/// Parameters of detect_line_doors. Default-constructed: doorgeom's recommended
/// values (the paper's model plus the extensions and rules of the file comment); `paper()`: the
/// paper's method (its stated values, doorgeom's choices where it states none, extensions off).
/// Why each default differs from the paper, and what it measured: docs/line_door.md.
struct line_door_params {
  // §3.3 — vertical / non-vertical split and merging
  double vertical_tolerance_deg = 10.0;  ///< max angle to the image's vertical axis (assumption 1)
  bool merge_verticals = true;           ///< merge collinear verticals (§3.3)
  bool merge_others = true;              ///< also merge the non-verticals (doorgeom; paper: false)
  merge_params merge{};                  ///< merging thresholds (§3.3)
  // §3.4.1 — pairs of verticals
  double min_width_ratio = 0.05;    ///< D_ij >= this * W_im (paper: 0.05)
  double max_width_ratio = 0.8;     ///< D_ij <= this * W_im (paper: 0.8)
  double parallel_thres_deg = 4.0;  ///< ParallelThres: theta_lr below this (not in the paper)
  double length_thres_ratio = 0.2;  ///< LengthThres = this * image height (not in the paper)
  double length_similarity = 0.5;   ///< min(len_l, len_r) / max(len_l, len_r) at least this
  // §3.4.2 — head line
  double head_margin_x = 0.15;  ///< search rectangle beyond the tops in x, * D_ij
  double head_margin_y = 0.15;  ///< search rectangle above / below the tops, * mean vertical length
  double fill_ratio_min = 0.6;  ///< FR threshold (paper: 0.6)
  bool head_by_delta = true;    ///< head line by FR * Delta among FR >= threshold (paper: false)
  fill_ratio_params fill{};     ///< vertical reach of the FR walk (Algorithm 2)
  // §3.5 — skirting lines
  double skirting_margin_x = 0.4;         ///< rectangle half-width, * door width (paper pre.: 0.25)
  double skirting_margin_y = 0.1;         ///< rectangle half-height, * mean vertical length (0.06)
  double skirting_collinear_deg = 6.0;    ///< SL, SR collinear: angle at most this
  double skirting_collinear_dist = 0.02;  ///< ... and endpoint offsets at most this * H
  // §3.6 — scoring and filters
  double basic_score = 1.0;                         ///< S_b: score of a perfect basic part
  delta_formula delta = delta_formula::complement;  ///< Delta of s_b (docs/line_door.md)
  double extra_score = 1.0;                         ///< S_e: score for collinear skirting lines
  double overlap_iou = 0.0;          ///< two doors overlap when their IoU exceeds this
  double height_ratio = 0.6;         ///< r: doors below r * the best door's height go (paper: 0.6)
  double min_confidence = 0.75;      ///< keep doors with confidence >= this (paper: 0)
  double min_delta = 0.0;            ///< drop candidates with Delta below this (doorgeom; 0 = off)
  bool shape_rules_first = false;    ///< shape and frame rules before the overlap (doorgeom; off)
  bool bottom_from_skirting = true;  ///< bottom corners on collinear SL, SR (paper: false)
  // doorgeom's extensions (file comment)
  bool skirting_pair_search = true;  ///< SL, SR as the nearest collinear pair (paper: false)
  double converging_thres_deg =
      10.0;                           ///< theta_lr up to this for converging LV, RV (paper: 0, off)
  double vanishing_min_dist = 1.5;    ///< ... their intersection >= this * H from the middle row
  double vanishing_max_dx = 0.6;      ///< ... and within this * W of the middle column
  bool bottom_evidence = true;        ///< s_e also from the bottom border (paper: false)
  bool foot_line_evidence = false;    ///< ... or from a foot line (doorgeom; off)
  double foot_margin_y = 0.06;        ///< foot line within this * mean vertical length of the ends
  double foot_coverage = 0.6;         ///< ... covering at least this share of the door's width
  double border_margin = 0.02;        ///< bottoms within this * H of the bottom border: "at it"
  double bottom_min_fill = 0.8;       ///< bottom evidence: the head line's FR at least this
  double bottom_min_delta = 0.6;      ///< ... and Delta at least this
  double bottom_min_aspect = 1.6;     ///< ... and height / width at least this
  double bottom_max_aspect = 3.0;     ///< ... and height / width at most this (paper pre.: 1e9)
  double bottom_max_head_deg = 20.0;  ///< ... and the head line at most this off horizontal (90)
  // doorgeom's shape and frame rules (file comment); 0 = off
  double min_aspect = 0.75;          ///< perspective-corrected height / width at least this (0)
  double max_aspect = 4.0;           ///< ... and at most this (paper: 0, off)
  double aspect_hfov_deg = 60;       ///< horizontal field of view assumed for that correction
  double frameless_max_step = 6.5;   ///< frameless-glazed: casing step below this, grey levels (0)
  double glazing_min_cover = 0.5;    ///< ... and inner verticals covering at least this of LV, RV
  double glazing_max_cover = 1;      ///< ... and at most this (1 = no upper limit)
  double casing_offset_min = 0.012;  ///< casing searched from this * door height off the head ...
  double casing_offset_max = 0.06;   ///< ... to this * door height
  double casing_min_px = 3;          ///< ... and at least this many pixels off, px
  double glazing_offset_min = 0.06;  ///< inner verticals at least this * door width inside ...
  double glazing_offset_max = 0.3;   ///< ... and at most this * door width
  double glazing_max_angle_deg = 4;  ///< ... parallel to LV / RV within this angle
  // doorgeom's chained verticals (file comment)
  bool chain_verticals = true;       ///< offer chains of collinear verticals (paper: false)
  double chain_max_gap = 0.05;       ///< ... gap between facing ends, * H
  double chain_max_offset = 3.0;     ///< ... lateral offset at the junction, px
  double chain_max_angle_deg = 3.0;  ///< ... angle between consecutive fragments
  double chain_min_length = 0.03;    ///< ... fragments shorter than this * H do not take part
  double chain_gap_per_length =
      0.25;  ///< ... gap up to this * the shorter fragment (paper pre.: 0)

  /// The paper's method: its stated values, doorgeom's choices where it states none, every
  /// doorgeom extension and rule off.
  static line_door_params paper() {
    line_door_params p;
    p.merge_others = false;
    p.head_by_delta = false;
    p.skirting_margin_x = 0.25;
    p.skirting_margin_y = 0.06;
    p.min_confidence = 0.0;
    p.bottom_from_skirting = false;
    p.skirting_pair_search = false;
    p.converging_thres_deg = 0.0;
    p.bottom_evidence = false;
    p.bottom_max_aspect = 1e9;
    p.bottom_max_head_deg = 90.0;
    p.min_aspect = 0;
    p.max_aspect = 0;
    p.frameless_max_step = 0;
    p.chain_verticals = false;
    p.chain_gap_per_length = 0.0;
    return p;
  }

  /// Throws doorgeom::invalid_argument naming the first bad field; checks every field (finite,
  /// in range, and bounded where it sets an amount of work).
  void validate() const;
};

inline void line_door_params::validate() const {
  const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  DOORGEOM_CHECK(vertical_tolerance_deg > 0 && vertical_tolerance_deg < 45,
                 "line_door_params.vertical_tolerance_deg must be in (0, 45)");
  merge.validate();
  DOORGEOM_CHECK(in(min_width_ratio, 0, 1), "line_door_params.min_width_ratio must be in [0, 1]");
  DOORGEOM_CHECK(in(max_width_ratio, 0, 1) && max_width_ratio > min_width_ratio,
                 "line_door_params.max_width_ratio must be in (min_width_ratio, 1]");
  DOORGEOM_CHECK(in(parallel_thres_deg, 0, 90),
                 "line_door_params.parallel_thres_deg must be in [0, 90]");
  DOORGEOM_CHECK(in(length_thres_ratio, 0, 1),
                 "line_door_params.length_thres_ratio must be in [0, 1]");
  DOORGEOM_CHECK(in(length_similarity, 0, 1),
                 "line_door_params.length_similarity must be in [0, 1]");
  DOORGEOM_CHECK(in(head_margin_x, 0, 10), "line_door_params.head_margin_x must be in [0, 10]");
  DOORGEOM_CHECK(in(head_margin_y, 0, 10), "line_door_params.head_margin_y must be in [0, 10]");
  DOORGEOM_CHECK(in(fill_ratio_min, 0, 1), "line_door_params.fill_ratio_min must be in [0, 1]");
  fill.validate();
  DOORGEOM_CHECK(fill.vertical_reach <= 64,
                 "line_door_params.fill.vertical_reach must be in [0, 64]");
  DOORGEOM_CHECK(in(skirting_margin_x, 0, 10),
                 "line_door_params.skirting_margin_x must be in [0, 10]");
  DOORGEOM_CHECK(in(skirting_margin_y, 0, 10),
                 "line_door_params.skirting_margin_y must be in [0, 10]");
  DOORGEOM_CHECK(in(skirting_collinear_deg, 0, 90),
                 "line_door_params.skirting_collinear_deg must be in [0, 90]");
  DOORGEOM_CHECK(in(skirting_collinear_dist, 0, 10),
                 "line_door_params.skirting_collinear_dist must be in [0, 10]");
  DOORGEOM_CHECK(delta == delta_formula::complement || delta == delta_formula::printed,
                 "line_door_params.delta must be delta_formula::complement or printed");
  DOORGEOM_CHECK(basic_score > 0 && std::isfinite(basic_score),
                 "line_door_params.basic_score must be finite and > 0");
  DOORGEOM_CHECK(extra_score >= 0 && std::isfinite(extra_score),
                 "line_door_params.extra_score must be finite and >= 0");
  DOORGEOM_CHECK(overlap_iou >= 0 && overlap_iou < 1,
                 "line_door_params.overlap_iou must be in [0, 1)");
  DOORGEOM_CHECK(in(height_ratio, 0, 1), "line_door_params.height_ratio must be in [0, 1]");
  DOORGEOM_CHECK(in(min_confidence, 0, 1), "line_door_params.min_confidence must be in [0, 1]");
  DOORGEOM_CHECK(in(min_delta, 0, 1), "line_door_params.min_delta must be in [0, 1]");
  DOORGEOM_CHECK(in(converging_thres_deg, 0, 45),
                 "line_door_params.converging_thres_deg must be in [0, 45]");
  DOORGEOM_CHECK(in(vanishing_min_dist, 0, 1e6),
                 "line_door_params.vanishing_min_dist must be in [0, 1e6]");
  DOORGEOM_CHECK(in(vanishing_max_dx, 0, 1e6),
                 "line_door_params.vanishing_max_dx must be in [0, 1e6]");
  DOORGEOM_CHECK(in(foot_margin_y, 0, 10), "line_door_params.foot_margin_y must be in [0, 10]");
  DOORGEOM_CHECK(in(foot_coverage, 0, 1), "line_door_params.foot_coverage must be in [0, 1]");
  DOORGEOM_CHECK(in(border_margin, 0, 1), "line_door_params.border_margin must be in [0, 1]");
  DOORGEOM_CHECK(in(bottom_min_fill, 0, 1), "line_door_params.bottom_min_fill must be in [0, 1]");
  DOORGEOM_CHECK(in(bottom_min_delta, 0, 1), "line_door_params.bottom_min_delta must be in [0, 1]");
  DOORGEOM_CHECK(in(bottom_min_aspect, 0, 1e9),
                 "line_door_params.bottom_min_aspect must be in [0, 1e9]");
  DOORGEOM_CHECK(in(bottom_max_aspect, 0, 1e9),
                 "line_door_params.bottom_max_aspect must be in [0, 1e9]");
  DOORGEOM_CHECK(in(bottom_max_head_deg, 0, 90),
                 "line_door_params.bottom_max_head_deg must be in [0, 90]");
  DOORGEOM_CHECK(in(min_aspect, 0, 1e9), "line_door_params.min_aspect must be in [0, 1e9]");
  DOORGEOM_CHECK(in(max_aspect, 0, 1e9) && (max_aspect == 0 || max_aspect >= min_aspect),
                 "line_door_params.max_aspect must be 0 (off) or in [min_aspect, 1e9]");
  DOORGEOM_CHECK(aspect_hfov_deg > 0 && aspect_hfov_deg < 180,
                 "line_door_params.aspect_hfov_deg must be in (0, 180)");
  DOORGEOM_CHECK(in(frameless_max_step, 0, 1e6),
                 "line_door_params.frameless_max_step must be in [0, 1e6]");
  DOORGEOM_CHECK(in(glazing_min_cover, 0, 1),
                 "line_door_params.glazing_min_cover must be in [0, 1]");
  DOORGEOM_CHECK(in(glazing_max_cover, glazing_min_cover, 1),
                 "line_door_params.glazing_max_cover must be in [glazing_min_cover, 1]");
  DOORGEOM_CHECK(in(casing_offset_min, 0, 10),
                 "line_door_params.casing_offset_min must be in [0, 10]");
  DOORGEOM_CHECK(in(casing_offset_max, casing_offset_min, 10),
                 "line_door_params.casing_offset_max must be in [casing_offset_min, 10]");
  DOORGEOM_CHECK(in(casing_min_px, 1, 100), "line_door_params.casing_min_px must be in [1, 100]");
  DOORGEOM_CHECK(in(glazing_offset_min, 0, 10),
                 "line_door_params.glazing_offset_min must be in [0, 10]");
  DOORGEOM_CHECK(in(glazing_offset_max, glazing_offset_min, 10),
                 "line_door_params.glazing_offset_max must be in [glazing_offset_min, 10]");
  DOORGEOM_CHECK(glazing_max_angle_deg >= 0 && glazing_max_angle_deg < 90,
                 "line_door_params.glazing_max_angle_deg must be in [0, 90)");
  DOORGEOM_CHECK(in(chain_max_gap, 0, 10), "line_door_params.chain_max_gap must be in [0, 10]");
  DOORGEOM_CHECK(in(chain_max_offset, 0, 1e6),
                 "line_door_params.chain_max_offset must be in [0, 1e6]");
  DOORGEOM_CHECK(in(chain_max_angle_deg, 0, 90),
                 "line_door_params.chain_max_angle_deg must be in [0, 90]");
  DOORGEOM_CHECK(in(chain_min_length, 0, 10),
                 "line_door_params.chain_min_length must be in [0, 10]");
  DOORGEOM_CHECK(in(chain_gap_per_length, 0, 10),
                 "line_door_params.chain_gap_per_length must be in [0, 10]");
}

/// The image front end of §3.2-3.3: a 5x5 Gaussian low-pass, LSD on the smoothed image, and a
/// Canny edge map of it for the fill ratio (Algorithm 2's edge image). Default-constructed: the
/// recommended front end; `paper()`: the published LSD, OpenCV's customary Canny thresholds and
/// no second LSD pass. Measurements behind the defaults: docs/line_door.md, "Front end".
struct line_door_frontend_params {
  gaussian_params blur{5, 0.0};  ///< §3.2: 5x5 Gaussian (sigma from the kernel size)
  lsd_params lsd = [] {          ///< §3.3: LSD without sub-sampling (doorgeom; paper: S = 0.8)
    lsd_params l;
    l.scale = 1.0;
    return l;
  }();
  canny_params canny = [] {  ///< edge image img_e: thresholds 25 / 75 (paper: none; 50 / 150)
    canny_params c;
    c.low_threshold = 25.0;
    c.high_threshold = 75.0;
    return c;
  }();
  double edge_quant = 1.5;  ///< second LSD pass for LV, RV at q = this (doorgeom; paper: 0, off)
  double edge_vertical_tolerance_deg = 10.0;  ///< second pass: max angle to the vertical axis
  double edge_dedup_px = 1.5;  ///< second pass: drop verticals this close to a first-pass one, px

  /// The paper's front end: the published LSD (`lsd_params::paper()`), 5x5 Gaussian, Canny
  /// with OpenCV's customary thresholds 50 / 150, no second LSD pass.
  static line_door_frontend_params paper() {
    line_door_frontend_params p;
    p.lsd = lsd_params::paper();
    p.canny = canny_params{};
    p.edge_quant = 0.0;
    return p;
  }

  /// Throws doorgeom::invalid_argument naming the first bad field (nested: "...blur.ksize").
  void validate() const {
    DOORGEOM_CHECK(blur.ksize >= 1 && blur.ksize <= 31 && blur.ksize % 2 == 1,
                   "line_door_frontend_params.blur.ksize must be odd and in [1, 31]");
    DOORGEOM_CHECK(std::isfinite(blur.sigma) && blur.sigma <= 100,
                   "line_door_frontend_params.blur.sigma must be finite and <= 100 (<= 0: auto)");
    lsd.validate();
    DOORGEOM_CHECK(canny.low_threshold >= 0 && canny.low_threshold <= 1e6,
                   "line_door_frontend_params.canny.low_threshold must be in [0, 1e6]");
    DOORGEOM_CHECK(
        canny.high_threshold >= canny.low_threshold && canny.high_threshold <= 1e6,
        "line_door_frontend_params.canny.high_threshold must be in [low_threshold, 1e6]");
    DOORGEOM_CHECK(canny.aperture == 3, "line_door_frontend_params.canny.aperture must be 3");
    DOORGEOM_CHECK(edge_quant >= 0 && edge_quant <= 255,
                   "line_door_frontend_params.edge_quant must be in [0, 255]");
    DOORGEOM_CHECK(edge_vertical_tolerance_deg > 0 && edge_vertical_tolerance_deg < 45,
                   "line_door_frontend_params.edge_vertical_tolerance_deg must be in (0, 45)");
    DOORGEOM_CHECK(edge_dedup_px >= 0 && edge_dedup_px <= 1e4,
                   "line_door_frontend_params.edge_dedup_px must be in [0, 1e4]");
  }
};

}  // namespace doorgeom
