// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Monocular line-segment door detector (lsd-door-detection-indoor-vehicle, "Real-time Door
/// Detection for Indoor Autonomous Vehicle", §3).
///
/// The door model has three key segments, the left and right verticals LV, RV and the head line
/// HL, plus two extra ones, the skirting lines SL, SR that a doorway interrupts (§3.1). The
/// pipeline:
///   1. split the segments into vertical and non-vertical (assumption 1) and merge collinear
///      verticals (§3.3, segments/merge.hpp);
///   2. Algorithm 1 (§3.4): verticals sorted by the x of their top endpoint; a pair (i, j) is
///      kept when D_ij, the x distance of the tops, lies in [0.05 W, 0.8 W] and the five
///      requirements of §3.4.1 hold (theta_lr < ParallelThres; len_l, len_r > LengthThres; tops in
///      the upper half, bottoms in the lower half of the image; lengths similar);
///   3. head line (§3.4.2): among the non-vertical segments with both endpoints in the rectangle
///      above the two tops, the one whose extension p_l p_r has the highest fill ratio FR
///      (Algorithm 2, segments/fill_ratio.hpp), if FR >= 0.6;
///   4. skirting lines (§3.5): non-vertical segments whose right (left) endpoint lies in a
///      rectangle at LV's (RV's) bottom endpoint; the one nearest to that endpoint;
///   5. score (§3.6): s_b = S_b * Delta * lambda, lambda = cos angle(lv, rv); s_e = S_e when SL
///      and SR are collinear; the score is s_b + s_e, the confidence score / (S_b + S_e);
///   6. filters (§3.6): of two overlapping doors the lower score goes; doors shorter than
///      r = 0.6 times the best door's height go.
///
/// Corrections and choices (the paper is silent or, for Delta, wrong):
/// - Delta: the printed Delta = max(d_l, d_r) / w would reward a head line that falls short of
///   the corners, against the text ("the certainty of the up part"); doorgeom uses
///   Delta = 1 - max(d_l, d_r) / w clamped to [0, 1], so a head line that reaches both corners
///   scores 1 (tested). d_l, d_r are the distances from the head segment's endpoints to the
///   top-left / top-right corners, w the distance between those corners.
/// - ParallelThres, LengthThres, the rectangles' sizes, S_b and S_e are not given; the values
///   below are doorgeom's, relative to the image or door size so that they hold at any resolution.
/// - The bottom corners are the intersections of LV and RV with the line through their bottom
///   endpoints (the paper drops the foot line from the model, §3.1).
/// - "Overlap" in the filter means an intersection of positive area (IoU > overlap_iou, 0 by
///   default); the height of a door is the mean length of its left and right edges.
/// - The paper keeps every candidate that survives the filters; `min_confidence` (0 in `paper()`,
///   0.75 by default: s_e must be earned) demands more.
///
/// doorgeom's extensions (all off in `paper()`, on by default except the foot line; what each
/// measured and why its default is what it is: docs/line_door.md):
/// - head line by FR * Delta (`head_by_delta`): among the segments with FR >= the threshold, the
///   one with the highest FR * Delta (a casing's top fills its extension as well as the leaf's
///   head but sits off the leaf's corners); §3.4.2 takes the highest FR.
/// - merging the non-verticals too (`merge_others`): §3.3 merges only the verticals; LSD also
///   cuts head and skirting lines into pieces, which the same merge rule joins.
/// - skirting pair search (`skirting_pair_search`): the collinear pair (one segment from each
///   rectangle) with the smallest summed endpoint distance, falling back to §3.5's nearest-each
///   choice when there is none.
/// - converging verticals (`converging_thres_deg` > ParallelThres): a pair up to that angle
///   passes when its lines meet at least `vanishing_min_dist` * H from the middle row and within
///   `vanishing_max_dx` * W of the middle column (a vertical vanishing point of a pitched
///   camera). lambda = cos(theta_lr) still scores the pair.
/// - bottom evidence (`bottom_evidence`, `foot_line_evidence`): without collinear skirting
///   lines, s_e is earned when both verticals reach the bottom border (or a foot line runs
///   through both bottom endpoints), provided FR >= bottom_min_fill, Delta >= bottom_min_delta,
///   bottom_min_aspect <= height / width <= bottom_max_aspect and the head line lies at most
///   bottom_max_head_deg off horizontal (a door seen nearly frontally).
/// - chained verticals (`chain_verticals`): pieces of a door edge cut by a hinge, a lock or a
///   shadow are joined by `chain_collinear` (segments/merge.hpp: gap <= chain_max_gap * H, or
///   chain_gap_per_length times the shorter piece, lateral offset <= chain_max_offset px, angle
///   <= chain_max_angle_deg); each chain is offered to the pair search beside its pieces.
/// - second LSD pass (line_door_frontend_params::edge_quant): LSD again at a lower gradient
///   quantisation; its near-vertical segments that the first pass lacks are offered as LV, RV
///   candidates only.
///
/// doorgeom's shape and frame rules (off in `paper()`), applied to the doors the overlap filter
/// kept and before the height filter, against distractors the skirting cue of §3.1 does not
/// remove (a floor-standing fire cabinet interrupts the skirting like a door, §2):
/// - aspect (`min_aspect`, `max_aspect`): the corners are the image of a planar rectangle seen by
///   a pinhole camera of horizontal field of view `aspect_hfov_deg`, principal point at the
///   image centre (corrected_aspect); its height / width must lie in [min_aspect, max_aspect].
/// - frameless-glazed (`frameless_max_step`, `glazing_min_cover`, `glazing_max_cover`): a door
///   hangs in a frame whose casing gives a second edge parallel to the head; a cabinet is a box
///   without one, with a window. The casing evidence is the strongest local maximum of the grey
///   profile's central difference across the head at casing_offset_min..casing_offset_max of the
///   door height (casing_step, on the smoothed image); the window's, the smaller share of LV and
///   RV covered by parallel verticals inside the door (parallel_cover). A door with a step below
///   `frameless_max_step` AND a window cover in [glazing_min_cover, glazing_max_cover] goes. It
///   needs the intensity image; the segment-level entry point skips it without one.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/image/canny.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/image/lsd.hpp"
#include "doorgeom/segments/fill_ratio.hpp"
#include "doorgeom/segments/merge.hpp"

namespace doorgeom {

/// Parameters of the line-segment door detector. Default-constructed: doorgeom's recommended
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
  double basic_score = 1.0;          ///< S_b: score of a perfect basic part
  double extra_score = 1.0;          ///< S_e: score for collinear skirting lines
  double overlap_iou = 0.0;          ///< two doors overlap when their IoU exceeds this
  double height_ratio = 0.6;         ///< r: doors below r * the best door's height go (paper: 0.6)
  double min_confidence = 0.75;      ///< keep doors with confidence >= this (paper: 0)
  double min_delta = 0.0;            ///< drop candidates with Delta below this (doorgeom; 0 = off)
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
  DOORGEOM_CHECK(std::isfinite(merge.max_line_distance) && std::isfinite(merge.max_gap),
                 "line_door_params.merge.max_line_distance and max_gap must be finite");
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

namespace detail {

template <class Scalar>
inline bool in_rect(const vec2<Scalar>& p, double x0, double x1, double y0, double y1) noexcept {
  const double x = static_cast<double>(p.x()), y = static_cast<double>(p.y());
  return x >= x0 && x <= x1 && y >= y0 && y <= y1;
}

/// Delta = 1 - max(d_l, d_r) / w of head segment `h` on its extension `e` (file comment).
template <class Scalar>
inline double head_delta(const segment<Scalar>& h, const segment<Scalar>& e) {
  vec2<Scalar> tl = e.a, tr = e.b;
  if (tl.x() > tr.x()) std::swap(tl, tr);
  const double w = static_cast<double>((tr - tl).norm());
  const vec2<Scalar>& hl = h.a.x() <= h.b.x() ? h.a : h.b;
  const vec2<Scalar>& hr = h.a.x() <= h.b.x() ? h.b : h.a;
  const double dl = static_cast<double>((hl - tl).norm()),
               dr = static_cast<double>((hr - tr).norm());
  return w > 0 ? std::clamp(1.0 - std::max(dl, dr) / w, 0.0, 1.0) : 0.0;
}

/// The nearest non-vertical segment whose `right_end` (or left end) lies in the rectangle.
template <class Scalar>
inline std::optional<segment<Scalar>> find_skirting(const std::vector<segment<Scalar>>& others,
                                                    const vec2<Scalar>& bottom, bool right_end,
                                                    double mx, double my) {
  std::optional<segment<Scalar>> best;
  double best_d = std::numeric_limits<double>::infinity();
  const double bx = static_cast<double>(bottom.x()), by = static_cast<double>(bottom.y());
  // The rectangle lies on the outer side of the vertical: left of LV, right of RV (plus a
  // little slack inside, for frames and casings).
  const double x0 = right_end ? bx - mx : bx - 0.2 * mx, x1 = right_end ? bx + 0.2 * mx : bx + mx;
  for (const auto& s : others) {
    const vec2<Scalar>& e = (s.a.x() > s.b.x()) == right_end ? s.a : s.b;
    if (!in_rect(e, x0, x1, by - my, by + my)) continue;
    const double d = static_cast<double>((e - bottom).norm());
    if (d < best_d) best_d = d, best = s;
  }
  return best;
}

/// doorgeom's joint skirting search: of the segments whose right end lies in LV's rectangle and
/// those whose left end lies in RV's, the collinear pair with the smallest summed endpoint
/// distance; false when there is none (the caller then keeps the paper's nearest-each choice).
template <class Scalar>
inline bool find_skirting_pair(const std::vector<segment<Scalar>>& others, const vec2<Scalar>& lb,
                               const vec2<Scalar>& rb, double mx, double my, Scalar max_angle,
                               Scalar max_dist, std::optional<segment<Scalar>>& sl,
                               std::optional<segment<Scalar>>& sr) {
  const double lx = static_cast<double>(lb.x()), ly = static_cast<double>(lb.y());
  const double rx = static_cast<double>(rb.x()), ry = static_cast<double>(rb.y());
  double best = std::numeric_limits<double>::infinity();
  const segment<Scalar>* bl = nullptr;
  const segment<Scalar>* br = nullptr;
  for (const auto& s : others) {
    const vec2<Scalar>& e = s.a.x() > s.b.x() ? s.a : s.b;  // right end
    if (!in_rect(e, lx - mx, lx + 0.2 * mx, ly - my, ly + my)) continue;
    const double ds = static_cast<double>((e - lb).norm());
    if (ds >= best) continue;
    for (const auto& t : others) {
      const vec2<Scalar>& f = t.a.x() > t.b.x() ? t.b : t.a;  // left end
      if (&t == &s || !in_rect(f, rx - 0.2 * mx, rx + mx, ry - my, ry + my)) continue;
      const double d = ds + static_cast<double>((f - rb).norm());
      if (d < best && collinear(s, t, max_angle, max_dist)) best = d, bl = &s, br = &t;
    }
  }
  if (!bl) return false;
  sl = *bl;
  sr = *br;
  return true;
}

/// doorgeom's foot line: the non-vertical segment that runs through both bottom endpoints (within
/// `my` at their x) and covers at least `coverage` of the x range between them.
template <class Scalar>
inline bool has_foot_line(const std::vector<segment<Scalar>>& others, const vec2<Scalar>& lb,
                          const vec2<Scalar>& rb, double my, double coverage) {
  const double lx = static_cast<double>(lb.x()), rx = static_cast<double>(rb.x());
  if (!(rx > lx)) return false;
  for (const auto& s : others) {
    const double x0 = static_cast<double>(std::min(s.a.x(), s.b.x()));
    const double x1 = static_cast<double>(std::max(s.a.x(), s.b.x()));
    if (x1 <= x0 || std::min(x1, rx) - std::max(x0, lx) < coverage * (rx - lx)) continue;
    const double ax = static_cast<double>(s.a.x()), ay = static_cast<double>(s.a.y());
    const double slope =
        static_cast<double>(s.b.y() - s.a.y()) / static_cast<double>(s.b.x() - s.a.x());
    const double yl = ay + slope * (lx - ax), yr = ay + slope * (rx - ax);
    if (std::abs(yl - static_cast<double>(lb.y())) <= my &&
        std::abs(yr - static_cast<double>(rb.y())) <= my)
      return true;
  }
  return false;
}

/// doorgeom: the height / width of the planar rectangle whose image is the quadrilateral `q`
/// (TL, TR, BR, BL), for a pinhole camera with horizontal field of view `hfov_rad` and the
/// principal point at the image centre. The corners' rays r_i are scaled so that the 3-D points
/// P_i = s_i r_i form a parallelogram (P_TL + P_BR = P_TR + P_BL, s_TL = 1: three linear
/// equations); height / width are then the mean lengths of its sides. Falls back to the image
/// quadrilateral's own ratio when the system is singular or a scale comes out non-positive.
template <class Scalar>
inline double corrected_aspect(const quad<Scalar>& q, int width, int height, double hfov_rad) {
  auto dist = [](double ax, double ay, double bx, double by) {
    return std::hypot(ax - bx, ay - by);
  };
  const double img_w =
      (dist(double(q[0].x()), double(q[0].y()), double(q[1].x()), double(q[1].y())) +
       dist(double(q[3].x()), double(q[3].y()), double(q[2].x()), double(q[2].y()))) /
      2;
  const double img_h =
      (dist(double(q[0].x()), double(q[0].y()), double(q[3].x()), double(q[3].y())) +
       dist(double(q[1].x()), double(q[1].y()), double(q[2].x()), double(q[2].y()))) /
      2;
  const double fallback = img_w > 0 ? img_h / img_w : 0.0;
  const double f = 0.5 * double(width) / std::tan(0.5 * hfov_rad);
  const double cx = 0.5 * (double(width) - 1), cy = 0.5 * (double(height) - 1);
  if (!(f > 0)) return fallback;
  double r[4][3];
  for (int i = 0; i < 4; ++i) {
    r[i][0] = (double(q[static_cast<std::size_t>(i)].x()) - cx) / f;
    r[i][1] = (double(q[static_cast<std::size_t>(i)].y()) - cy) / f;
    r[i][2] = 1.0;
  }
  // s_TR r_TR + s_BL r_BL - s_BR r_BR = r_TL, by Cramer's rule.
  const double* c0 = r[1];
  const double* c1 = r[3];
  const double c2[3] = {-r[2][0], -r[2][1], -r[2][2]};
  auto det3 = [](const double* a, const double* b, const double* c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) +
           c[0] * (a[1] * b[2] - a[2] * b[1]);
  };
  const double D = det3(c0, c1, c2);
  if (!(std::abs(D) > 1e-12) || !std::isfinite(D)) return fallback;
  const double s_tr = det3(r[0], c1, c2) / D, s_bl = det3(c0, r[0], c2) / D,
               s_br = det3(c0, c1, r[0]) / D;
  if (!(s_tr > 0 && s_bl > 0 && s_br > 0)) return fallback;
  auto d3 = [](const double* a, double sa, const double* b, double sb) {
    return std::sqrt((sa * a[0] - sb * b[0]) * (sa * a[0] - sb * b[0]) +
                     (sa * a[1] - sb * b[1]) * (sa * a[1] - sb * b[1]) +
                     (sa * a[2] - sb * b[2]) * (sa * a[2] - sb * b[2]));
  };
  const double w3 = (d3(r[0], 1.0, r[1], s_tr) + d3(r[3], s_bl, r[2], s_br)) / 2;
  const double h3 = (d3(r[0], 1.0, r[3], s_bl) + d3(r[1], s_tr, r[2], s_br)) / 2;
  return w3 > 0 && std::isfinite(h3) ? h3 / w3 : fallback;
}

/// doorgeom's glazing measure: the share of the middle 80 % of the side a -> b covered by
/// segments of `segs` that run parallel to it (within `max_angle_rad`) at an offset from `lo` to
/// `hi` pixels, wholly on one side of it: the side of the normal (-dy, dx) of a -> b for
/// `side` > 0, the other for `side` < 0, the larger of the two for 0. Pieces are summed (capped
/// at 1).
template <class Scalar>
inline double parallel_cover(const vec2<Scalar>& a, const vec2<Scalar>& b, double lo, double hi,
                             const std::vector<segment<Scalar>>& segs, double max_angle_rad,
                             int side = 0) {
  const double ax = static_cast<double>(a.x()), ay = static_cast<double>(a.y());
  const double dx = static_cast<double>(b.x()) - ax, dy = static_cast<double>(b.y()) - ay;
  const double L = std::hypot(dx, dy);
  if (!(L > 0) || !std::isfinite(L)) return 0.0;
  const double ux = dx / L, uy = dy / L, nx = -uy, ny = ux;
  const double sin_max = std::sin(max_angle_rad), t0 = 0.1 * L, t1 = 0.9 * L;
  double cover[2] = {0, 0};
  for (const auto& s : segs) {
    const double sx = static_cast<double>(s.a.x()) - ax, sy = static_cast<double>(s.a.y()) - ay;
    const double ex = static_cast<double>(s.b.x()) - ax, ey = static_cast<double>(s.b.y()) - ay;
    const double sl = std::hypot(ex - sx, ey - sy);
    if (!(sl > 0) || std::abs(ux * (ey - sy) - uy * (ex - sx)) > sin_max * sl) continue;
    const double oa = sx * nx + sy * ny, ob = ex * nx + ey * ny;
    if ((oa > 0) != (ob > 0)) continue;
    if (std::min(std::abs(oa), std::abs(ob)) < lo || std::max(std::abs(oa), std::abs(ob)) > hi)
      continue;
    const double ta = sx * ux + sy * uy, tb = ex * ux + ey * uy;
    const double c = std::min(t1, std::max(ta, tb)) - std::max(t0, std::min(ta, tb));
    if (c > 0) cover[oa > 0 ? 1 : 0] += c;
  }
  const double c = side > 0 ? cover[1] : side < 0 ? cover[0] : std::max(cover[0], cover[1]);
  return std::min(1.0, c / (t1 - t0));
}

/// doorgeom's casing measure on the intensity image: the mean grey value m(o) along the lines
/// parallel to the side a -> b (its middle 70 %) at offsets o = -hi .. hi pixels, its central
/// difference g(o) = m(o + 1) - m(o - 1), and the largest |g(o)| at lo <= |o| <= hi that is a
/// local maximum of |g|: the strength of a second edge beside the door's own (at o = 0), in grey
/// levels per 2 px. Pixels outside `gray` are skipped (an offset line mostly outside it gives 0).
/// 0 when the image is empty, the side degenerate or longer than 1e5 px, or not
/// 1 <= lo <= hi <= 128.
template <class Scalar>
inline double casing_step(const vec2<Scalar>& a, const vec2<Scalar>& b, int lo, int hi,
                          image_view<const std::uint8_t> gray) {
  if (gray.empty() || hi < lo || lo < 1 || hi > 128) return 0.0;
  const double ax = static_cast<double>(a.x()), ay = static_cast<double>(a.y());
  const double dx = static_cast<double>(b.x()) - ax, dy = static_cast<double>(b.y()) - ay;
  const double L = std::hypot(dx, dy);
  if (!(L > 1) || !(L < 1e5)) return 0.0;  // degenerate, or corners far outside any image
  const double nx = -dy / L, ny = dx / L;
  const int n = static_cast<int>(0.7 * L) + 1;
  const double sx = 0.7 * dx / double(n), sy = 0.7 * dy / double(n);
  const double p0x = ax + 0.15 * dx, p0y = ay + 0.15 * dy;
  double m[2 * 128 + 5];
  const int K = hi + 1;
  for (int o = -K; o <= K; ++o) {
    double sum = 0;
    int cnt = 0;
    for (int k = 0; k < n; ++k) {
      const long x = round_half_up(p0x + k * sx + o * nx), y = round_half_up(p0y + k * sy + o * ny);
      if (x < 0 || y < 0 || x >= gray.width() || y >= gray.height()) continue;
      sum += gray(static_cast<int>(x), static_cast<int>(y));
      ++cnt;
    }
    if (cnt < n / 2) return 0.0;  // mostly outside the image
    m[o + K] = sum / cnt;
  }
  auto g = [&](int o) { return std::abs(m[o + 1 + K] - m[o - 1 + K]); };
  double best = 0;
  for (int o = lo; o <= hi; ++o)
    for (const int sg : {-1, 1}) {
      const int q = sg * o;
      const double v = g(q);
      if (v >= g(q - 1 < -hi ? q : q - 1) && v >= g(q + 1 > hi ? q : q + 1) && v > best) best = v;
    }
  return best;
}

/// True when some segment of `pool` runs along `s`: both ends of `s` within `tol` pixels of its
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

/// Everything a frame needs, reused from frame to frame: after the first frame, a frame of the
/// same size allocates nothing.
struct line_door_detector_workspace {
  gaussian_workspace blur;
  lsd_workspace lsd;
  canny_workspace canny;
  image<std::uint8_t> smoothed, edges;
  std::vector<segment2f> segments;
  lsd_workspace lsd_edges;                ///< second LSD pass (edge_quant)
  std::vector<segment2f> edge_verticals;  ///< its verticals the first pass lacks
  line_door_workspace<float> doors;
};

/// Detect doors from line segments and an edge image (non-zero = edge) of a width x height frame:
/// the part of the pipeline after the front end, for users who bring their own segment detector.
/// `gray` (optional) is the frame's intensity image, best smoothed like the front end's (the
/// whole pipeline passes its 5x5 Gaussian output): the frameless-glazed rule reads the casing
/// step on it and is skipped when it is empty.
/// `edge_verticals` (optional, doorgeom) are extra candidates for the door edges LV, RV only,
/// e.g. the front end's second, more sensitive LSD pass (line_door_frontend_params::edge_quant):
/// the near-vertical ones are merged among themselves (§3.3) and offered to the pair search of
/// §3.4.1 (and the chaining) beside the verticals of `segments`, but not to the head-line,
/// skirting or glazing searches, which see `segments` alone.
template <class Scalar, class E>
inline void detect_line_doors(const std::vector<segment<Scalar>>& segments,
                              image_view<const E> edges, int width, int height,
                              const line_door_params& p, line_door_workspace<Scalar>& ws,
                              line_door_result<Scalar>& out,
                              image_view<const std::uint8_t> gray = {},
                              const std::vector<segment<Scalar>>* edge_verticals = nullptr) {
  p.validate();
  DOORGEOM_CHECK(width >= 0 && height >= 0, "detect_line_doors: width and height must be >= 0");
  out.doors.clear();
  out.rejected.clear();
  out.rejected_by.clear();
  out.vertical_segments = out.vertical_pairs = out.candidates = 0;
  if (width == 0 || height == 0 || segments.empty()) return;
  const double W = width, H = height, deg = constants<double>::deg_to_rad();

  // 1. split (verticals oriented top -> bottom) and merge.
  ws.verticals_raw.clear();
  ws.others_raw.clear();
  const is_near_vertical vertical{p.vertical_tolerance_deg};
  for (const auto& s : segments) {
    if (is_degenerate(s) || !all_finite(s.a) || !all_finite(s.b)) continue;
    if (vertical(s))
      ws.verticals_raw.push_back(s.a.y() <= s.b.y() ? s : segment<Scalar>(s.b, s.a));
    else
      ws.others_raw.push_back(s);
  }
  if (p.merge_others)
    merge_collinear(ws.others_raw, p.merge, ws.merge, ws.others);
  else
    ws.others = ws.others_raw;
  if (p.merge_verticals) {
    merge_collinear(ws.verticals_raw, p.merge, ws.merge, ws.verticals);
    for (auto& s : ws.verticals)
      if (s.a.y() > s.b.y()) std::swap(s.a, s.b);
  } else {
    ws.verticals = ws.verticals_raw;
  }
  if (edge_verticals && !edge_verticals->empty()) {
    // doorgeom: the door-edge verticals of a second segment source, merged among themselves
    // and offered beside the first source's (which they neither replace nor lengthen: a merge
    // across the sources joined door edges with floor reflections below them), to the pair
    // search only (verticals_raw, which the glazing rule reads, stays the first source's).
    ws.verticals_pool.clear();
    for (const auto& s : *edge_verticals)
      if (!is_degenerate(s) && all_finite(s.a) && all_finite(s.b) && vertical(s))
        ws.verticals_pool.push_back(s.a.y() <= s.b.y() ? s : segment<Scalar>(s.b, s.a));
    if (p.merge_verticals) {
      merge_collinear(ws.verticals_pool, p.merge, ws.merge, ws.edge_merged);
      for (auto s : ws.edge_merged) {
        if (s.a.y() > s.b.y()) std::swap(s.a, s.b);
        ws.verticals.push_back(s);
      }
    } else {
      ws.verticals.insert(ws.verticals.end(), ws.verticals_pool.begin(), ws.verticals_pool.end());
    }
  }
  if (p.chain_verticals) {
    // doorgeom: a door edge in several collinear pieces is offered as one vertical as well.
    chain_params cp;
    cp.max_gap = p.chain_max_gap * H;
    cp.max_offset = p.chain_max_offset;
    cp.max_angle_deg = p.chain_max_angle_deg;
    cp.min_length = p.chain_min_length * H;
    cp.gap_per_length = p.chain_gap_per_length;
    chain_collinear(ws.verticals, cp, ws.chain, ws.chains);
    for (auto s : ws.chains) {
      if (s.a.y() > s.b.y()) std::swap(s.a, s.b);
      ws.verticals.push_back(s);
    }
  }
  out.vertical_segments = ws.verticals.size();

  // Per-segment requirements of §3.4.1 (length, top in upper half, bottom in lower half).
  const double len_thres = p.length_thres_ratio * H;
  auto& V = ws.verticals;
  V.erase(std::remove_if(V.begin(), V.end(),
                         [&](const segment<Scalar>& s) {
                           return !(static_cast<double>(length(s)) > len_thres) ||
                                  !(static_cast<double>(s.a.y()) < H / 2) ||
                                  !(static_cast<double>(s.b.y()) > H / 2);
                         }),
          V.end());
  std::sort(V.begin(), V.end(), [](const segment<Scalar>& s, const segment<Scalar>& t) {
    return s.a.x() < t.a.x() || (s.a.x() == t.a.x() && s.a.y() < t.a.y());
  });
  // Non-verticals sorted by their smaller x, for the rectangle queries.
  auto& O = ws.others;
  std::sort(O.begin(), O.end(), [](const segment<Scalar>& s, const segment<Scalar>& t) {
    return std::min(s.a.x(), s.b.x()) < std::min(t.a.x(), t.b.x());
  });

  // 2-5. pairs, head lines, skirting, scores.
  ws.candidates.clear();
  const double dmin = p.min_width_ratio * W, dmax = p.max_width_ratio * W;
  for (std::size_t i = 0; i < V.size(); ++i) {
    const auto& lv = V[i];
    for (std::size_t j = i + 1; j < V.size(); ++j) {
      const auto& rv = V[j];
      const double D = static_cast<double>(rv.a.x() - lv.a.x());
      if (D > dmax) break;
      if (D < dmin) continue;
      const double theta = static_cast<double>(angle_between(lv, rv));
      if (!(theta < p.parallel_thres_deg * deg)) {
        // doorgeom: a pitched camera makes the verticals converge to a vanishing point far above
        // or below the middle of the image; such a pair passes up to converging_thres_deg.
        if (!(theta < p.converging_thres_deg * deg)) continue;
        const auto vp = intersect(line<Scalar>::through(lv), line<Scalar>::through(rv));
        if (!vp || !(std::abs(static_cast<double>(vp->y()) - H / 2) >= p.vanishing_min_dist * H) ||
            !(std::abs(static_cast<double>(vp->x()) - W / 2) <= p.vanishing_max_dx * W))
          continue;
      }
      const double ll = static_cast<double>(length(lv)), lr = static_cast<double>(length(rv));
      if (std::min(ll, lr) < p.length_similarity * std::max(ll, lr)) continue;
      ++out.vertical_pairs;

      const double mean_len = (ll + lr) / 2;
      const double x0 = static_cast<double>(lv.a.x()) - p.head_margin_x * D;
      const double x1 = static_cast<double>(rv.a.x()) + p.head_margin_x * D;
      const double y0 =
          static_cast<double>(std::min(lv.a.y(), rv.a.y())) - p.head_margin_y * mean_len;
      const double y1 =
          static_cast<double>(std::max(lv.a.y(), rv.a.y())) + p.head_margin_y * mean_len;
      const segment<Scalar>* best_head = nullptr;
      fill_ratio_result<Scalar> best_fr;
      double best_q = 0;
      // Both endpoints must lie in the rectangle, so only segments whose smaller x is >= x0
      // qualify.
      auto first = std::lower_bound(O.begin(), O.end(), x0, [](const segment<Scalar>& s, double x) {
        return static_cast<double>(std::min(s.a.x(), s.b.x())) < x;
      });
      for (auto it = first; it != O.end(); ++it) {
        const auto& s = *it;
        if (static_cast<double>(std::min(s.a.x(), s.b.x())) > x1) break;
        if (!detail::in_rect(s.a, x0, x1, y0, y1) || !detail::in_rect(s.b, x0, x1, y0, y1))
          continue;
        // Stop the walk once it cannot beat the threshold or the best head line so far.
        if (!p.head_by_delta) {
          const double bar = std::max(p.fill_ratio_min, best_head ? best_fr.ratio : 0.0);
          const auto fr = fill_ratio(s, lv, rv, edges, p.fill, bar);
          if (fr.valid && fr.ratio >= p.fill_ratio_min &&
              (!best_head || fr.ratio > best_fr.ratio)) {
            best_head = &s;
            best_fr = fr;
          }
          continue;
        }
        // doorgeom: of the head lines with FR >= the threshold, the one with the highest
        // FR * Delta (the segment that fills the extended line *and* reaches its corners).
        // Delta needs only the extension, so the walk is skipped when even FR = 1 cannot beat
        // the best so far, and otherwise stops once FR >= best / Delta is out of reach (the
        // same head line wins; the bar sits a hair low so that rounding cannot change that).
        if (is_degenerate(s)) continue;
        const auto hl = line<Scalar>::through(s);
        const auto pl = intersect(hl, line<Scalar>::through(lv));
        const auto pr = intersect(hl, line<Scalar>::through(rv));
        if (!pl || !pr) continue;
        const double delta = detail::head_delta(s, segment<Scalar>(*pl, *pr));
        if (best_head && !(delta > best_q)) continue;
        const double bar =
            std::max(p.fill_ratio_min, best_head ? best_q / delta * (1 - 1e-9) : 0.0);
        const auto fr = fill_ratio_of(*pl, *pr, edges, p.fill, bar);
        if (!fr.valid || !(fr.ratio >= p.fill_ratio_min)) continue;
        const double q = fr.ratio * delta;
        if (!best_head || q > best_q) {
          best_head = &s;
          best_fr = fr;
          best_q = q;
        }
      }
      if (!best_head) continue;

      line_door<Scalar> d;
      d.left = lv;
      d.right = rv;
      d.head = *best_head;
      d.fill_ratio = best_fr.ratio;
      const auto bottom = line<Scalar>::through(lv.b, rv.b);
      const auto bl = intersect(bottom, line<Scalar>::through(lv));
      const auto br = intersect(bottom, line<Scalar>::through(rv));
      if (!bl || !br) continue;
      vec2<Scalar> tl = best_fr.extended.a, tr = best_fr.extended.b;
      if (tl.x() > tr.x()) std::swap(tl, tr);
      d.corners = {tl, tr, *br, *bl};
      // Delta = 1 - max(d_l, d_r) / w (see the file comment for the correction).
      d.delta = detail::head_delta(d.head, best_fr.extended);
      d.lambda = std::cos(theta);
      d.basic = p.basic_score * d.delta * d.lambda;
      if (d.delta < p.min_delta) continue;

      const double smx = p.skirting_margin_x * D, smy = p.skirting_margin_y * mean_len;
      const auto sk_angle = static_cast<Scalar>(p.skirting_collinear_deg * deg);
      const auto sk_dist = static_cast<Scalar>(p.skirting_collinear_dist * H);
      if (!p.skirting_pair_search ||
          !detail::find_skirting_pair(O, lv.b, rv.b, smx, smy, sk_angle, sk_dist, d.skirting_left,
                                      d.skirting_right)) {
        d.skirting_left = detail::find_skirting(O, lv.b, true, smx, smy);
        d.skirting_right = detail::find_skirting(O, rv.b, false, smx, smy);
      }
      const bool skirting = d.skirting_left && d.skirting_right &&
                            collinear(*d.skirting_left, *d.skirting_right, sk_angle, sk_dist);
      d.extra = skirting ? p.extra_score : 0.0;
      if (!skirting && p.bottom_evidence && d.fill_ratio >= p.bottom_min_fill &&
          d.delta >= p.bottom_min_delta) {
        // doorgeom: no skirting in view (frame casings, a door bottom at the image border); the
        // image border or a foot line stands in for it when the rest of the door is convincing.
        const double door_w = static_cast<double>((tr - tl).norm());
        const double door_h = static_cast<double>(d.height());
        const double border = H - 1 - p.border_margin * H;
        const bool at_border =
            static_cast<double>(lv.b.y()) >= border && static_cast<double>(rv.b.y()) >= border;
        const double head_deg = std::atan2(std::abs(static_cast<double>(tr.y() - tl.y())),
                                           std::abs(static_cast<double>(tr.x() - tl.x()))) /
                                deg;
        if (door_w > 0 && door_h >= p.bottom_min_aspect * door_w &&
            door_h <= p.bottom_max_aspect * door_w && head_deg <= p.bottom_max_head_deg &&
            (at_border ||
             (p.foot_line_evidence &&
              detail::has_foot_line(O, lv.b, rv.b, p.foot_margin_y * mean_len, p.foot_coverage))))
          d.extra = p.extra_score;
      }
      if (skirting && p.bottom_from_skirting) {
        // The skirting lines run along the wall-floor line: where LV and RV meet it is where the
        // door meets the floor, even when LSD cut a vertical short above it.
        const auto& sl = *d.skirting_left;
        const auto& sr = *d.skirting_right;
        const auto floor = line<Scalar>::through(sl.a.x() < sl.b.x() ? sl.a : sl.b,
                                                 sr.a.x() > sr.b.x() ? sr.a : sr.b);
        const auto fl = intersect(floor, line<Scalar>::through(lv));
        const auto fr = intersect(floor, line<Scalar>::through(rv));
        if (fl && fr) {
          d.corners[3] = *fl;
          d.corners[2] = *fr;
        }
      }
      d.score = d.basic + d.extra;
      d.confidence = d.score / (p.basic_score + p.extra_score);
      ws.candidates.push_back(d);
    }
  }
  out.candidates = ws.candidates.size();

  // 6. filters: overlap (greedy by score), then height relative to the best door, then confidence.
  auto& C = ws.candidates;
  ws.order.resize(C.size());
  for (std::size_t k = 0; k < C.size(); ++k) ws.order[k] = k;
  // std::sort with an index tie-break: deterministic like stable_sort, without its buffer.
  std::sort(ws.order.begin(), ws.order.end(), [&](std::size_t a, std::size_t b) {
    return C[a].score > C[b].score || (C[a].score == C[b].score && a < b);
  });
  auto reject = [&](const line_door<Scalar>& d, rejection why) {
    out.rejected.push_back(d);
    out.rejected_by.push_back(why);
  };
  for (std::size_t k : ws.order) {
    bool overlaps = false;
    for (const auto& kept : out.doors)
      if (static_cast<double>(iou(kept.corners, C[k].corners)) > p.overlap_iou) {
        overlaps = true;
        break;
      }
    if (overlaps)
      reject(C[k], rejection::overlap);
    else
      out.doors.push_back(C[k]);
  }
  // doorgeom's shape and frame rules on the doors the overlap filter kept (file comment).
  const bool frameless_rule = p.frameless_max_step > 0 && !gray.empty();
  if (p.min_aspect > 0 || p.max_aspect > 0 || frameless_rule) {
    std::size_t keep = 0;
    for (std::size_t k = 0; k < out.doors.size(); ++k) {
      auto& d = out.doors[k];
      rejection why = rejection::none;
      if (p.min_aspect > 0 || p.max_aspect > 0) {
        d.aspect = detail::corrected_aspect(d.corners, width, height, p.aspect_hfov_deg * deg);
        if (d.aspect < p.min_aspect || (p.max_aspect > 0 && d.aspect > p.max_aspect))
          why = rejection::aspect;
      }
      if (why == rejection::none && frameless_rule) {
        const double h = static_cast<double>(d.height());
        const double w = static_cast<double>(
            ((d.corners[1] - d.corners[0]).norm() + (d.corners[2] - d.corners[3]).norm()) /
            Scalar(2));
        // Offsets in whole pixels, at most 128 (casing_step's profile; a larger door is far
        // bigger than any image here).
        const double lo = std::min(128.0, std::max(p.casing_min_px, p.casing_offset_min * h));
        const double hi = std::min(128.0, std::max(lo + 1, p.casing_offset_max * h));
        d.casing_step =
            detail::casing_step(d.corners[0], d.corners[1], static_cast<int>(std::lround(lo)),
                                static_cast<int>(std::lround(hi)), gray);
        const double ang = p.glazing_max_angle_deg * deg;
        const double glo = p.glazing_offset_min * w, ghi = p.glazing_offset_max * w;
        // The normal (-dy, dx) of a side run top to bottom points to -x: the inside of the door
        // is side -1 of TL -> BL and side +1 of TR -> BR.
        d.glazing = std::min(
            detail::parallel_cover(d.corners[0], d.corners[3], glo, ghi, ws.verticals_raw, ang, -1),
            detail::parallel_cover(d.corners[1], d.corners[2], glo, ghi, ws.verticals_raw, ang, 1));
        if (d.casing_step < p.frameless_max_step && d.glazing >= p.glazing_min_cover &&
            d.glazing <= p.glazing_max_cover)
          why = rejection::frameless;
      }
      if (why != rejection::none)
        reject(d, why);
      else
        out.doors[keep++] = d;
    }
    out.doors.resize(keep);
  }
  if (!out.doors.empty()) {
    const double h_best = static_cast<double>(out.doors.front().height());
    std::size_t keep = 0;
    for (std::size_t k = 0; k < out.doors.size(); ++k) {
      const auto& d = out.doors[k];
      if (static_cast<double>(d.height()) < p.height_ratio * h_best)
        reject(d, rejection::height);
      else if (d.confidence < p.min_confidence)
        reject(d, rejection::confidence);
      else
        out.doors[keep++] = d;
    }
    out.doors.resize(keep);
  }
}

/// Convenience overload returning the result.
template <class Scalar, class E>
[[nodiscard]] inline line_door_result<Scalar> detect_line_doors(
    const std::vector<segment<Scalar>>& segments, image_view<const E> edges,
    const line_door_params& p = {}) {
  line_door_workspace<Scalar> ws;
  line_door_result<Scalar> out;
  detect_line_doors(segments, edges, edges.width(), edges.height(), p, ws, out);
  return out;
}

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
  const auto& more = detect_line_segments(smoothed, second, ws.lsd_edges);
  const is_near_vertical vertical{fp.edge_vertical_tolerance_deg};
  for (const auto& s : more)
    if (vertical(s.segment) && !detail::covered_by(s.segment, ws.segments, fp.edge_dedup_px))
      ws.edge_verticals.push_back(s.segment);
}

/// Front end only (§3.2-3.3): smoothed image, LSD segments and the Canny edge map into `ws`, and
/// (doorgeom, `edge_quant` > 0) the second pass's door-edge verticals into ws.edge_verticals.
inline void line_door_frontend(image_view<const std::uint8_t> gray,
                               const line_door_frontend_params& fp,
                               line_door_detector_workspace& ws) {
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
  const auto& found = detect_line_segments(smoothed, fp.lsd, ws.lsd);
  for (const auto& s : found) ws.segments.push_back(s.segment);
  canny(smoothed, ws.edges.view(), fp.canny, ws.canny);
  line_door_edge_pass(smoothed, fp, ws);
}

/// The whole pipeline on a grayscale frame: front end, then detect_line_doors.
inline void detect_line_doors(image_view<const std::uint8_t> gray, const line_door_params& p,
                              const line_door_frontend_params& fp, line_door_detector_workspace& ws,
                              line_door_result<float>& out) {
  p.validate();
  fp.validate();
  line_door_frontend(gray, fp, ws);
  detect_line_doors(ws.segments, image_view<const std::uint8_t>(ws.edges.view()), gray.width(),
                    gray.height(), p, ws.doors, out,
                    image_view<const std::uint8_t>(ws.smoothed.view()), &ws.edge_verticals);
}

/// Convenience overload (allocates its workspace).
[[nodiscard]] inline line_door_result<float> detect_line_doors(
    image_view<const std::uint8_t> gray, const line_door_params& p = {},
    const line_door_frontend_params& fp = {}) {
  line_door_detector_workspace ws;
  line_door_result<float> out;
  detect_line_doors(gray, p, fp, ws, out);
  return out;
}

}  // namespace doorgeom
