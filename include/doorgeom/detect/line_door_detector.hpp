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
/// - The paper keeps every candidate that survives the filters; `min_confidence` (0 in the paper
///   preset) lets a user demand more, e.g. the skirting-line evidence.
///
/// doorgeom's extensions (all off in `paper()`; `improved()` turns on all but the foot line):
/// - head line by FR * Delta (`head_by_delta`): §3.4.2 takes the segment of highest fill ratio;
///   the top of a casing or frame fills its extension as well as the leaf's head does but sits
///   off the leaf's corners, so among the segments with FR >= the threshold doorgeom takes the
///   one with the highest FR * Delta.
/// - merging the non-verticals too (`merge_others`): §3.3 merges only the verticals, "for
///   speed"; LSD also cuts head lines and skirting lines into pieces, and a head line piece that
///   stops short of a corner lowers Delta, a skirting piece that stops short of the door misses
///   its rectangle. Merging them with the same rule costs little (the head and skirting searches
///   then see fewer segments).
/// - skirting pair search: §3.5 picks SL and SR each nearest to its bottom endpoint, which often
///   takes a short casing foot or floor-reflection piece and then finds SL, SR not collinear;
///   `skirting_pair_search` picks the collinear pair (one segment from each rectangle) with the
///   smallest summed endpoint distance, falling back to the paper's choice when there is none.
/// - converging verticals: assumption 5 (parallel verticals) fails when the camera is pitched;
///   with `converging_thres_deg` > ParallelThres a pair up to that angle passes when its lines
///   meet at least `vanishing_min_dist` * H from the middle row and within `vanishing_max_dx` * W
///   of the middle column (a vertical vanishing point), which a V of two unrelated lines rarely
///   does. lambda = cos(theta_lr) still scores the pair.
/// - bottom evidence (`bottom_evidence`, `foot_line_evidence`): without collinear skirting lines,
///   s_e is earned when both verticals reach the bottom border (or a foot line runs through both
///   bottom endpoints), provided FR >= bottom_min_fill, Delta >= bottom_min_delta and the door is
///   at least bottom_min_aspect times as tall as wide. Alone, on the synthetic sets it added
///   more false positives (foot lines of cabinets, §3.1's own warning) than doors, so
///   `improved()` turns only the border part on (the foot line stays off) with two more limits that
///   keep it to doors seen nearly frontally: the head line at most `bottom_max_head_deg` (20)
///   degrees off horizontal and the door at most `bottom_max_aspect` (3) times as tall as wide
///   (a door cut by the border shows less than its full height). Without them the border rule
///   took fire cabinets seen at a steep angle (head lines 20-36 degrees, aspect 3.1-5.1 on
///   corridor_lines seed 7); with them it finds real doors photographed from close by, whose
///   foot is out of view (README).
/// - chained verticals (`chain_verticals`, on in `improved()`): a door edge cut by a hinge, a
///   lock or a shadow, or bent by lens distortion, comes out of LSD in collinear pieces that the
///   merge of §3.3 does not join (the gap is over merge.max_gap, or the far ends lie more than
///   merge.max_line_distance off the other piece's line). `chain_collinear`
///   (segments/merge.hpp) joins pieces whose facing ends meet (gap <= chain_max_gap * H, lateral
///   offset <= chain_max_offset px, angle <= chain_max_angle_deg); each chain is offered to the
///   pair search *beside* its pieces, so a door found from one piece is not lost. Loosening the
///   merge itself instead (max_line_distance 4 px, max_gap 40 px) fused door edges with their
///   frames and head lines with casings and lost doors everywhere.
/// - length-scaled chain gap (`chain_gap_per_length`, 0.25 in `improved()`): a hinge or a lock
///   hides a length of a door edge that does not shrink with the image, and a door seen from
///   close by is cut by a longer gap than chain_max_gap * H; two *long* fragments may bridge a
///   gap up to chain_gap_per_length times the shorter one's length (short texture pieces keep
///   the fixed limit). Measured (improved preset, 0 -> 0.25): real photographs R 0.786 -> 0.821,
///   P 1.000 -> 1.000 (DOR_S3_66: a 46 px gap at the lower hinge, 0.053 H, between pieces of 286
///   and 249 px); corridor_lines seed 7 and seed 1 (300 and 1 000 frames) and corridor_door_views
///   seed 7 unchanged; corridor_door_views seed 1 R 0.869 -> 0.863 (one door: a 37 px gap of an
///   out-of-scope door near the camera is now bridged, that door becomes the tallest and the
///   height filter r drops the in-scope door beside it). Any value in 0.2-0.5 measured the same.
///
/// doorgeom's shape and frame rules (off in `paper()`, on in `improved()`), applied to the doors
/// the overlap filter kept and before the height filter, against the distractors the skirting
/// cue of §3.1 does not remove (a floor-standing fire cabinet interrupts the skirting exactly
/// like a door: the four-corner model's failure the paper names, §2):
/// - aspect (`min_aspect`, `max_aspect`): the corners are taken as the image of a planar
///   rectangle seen by a pinhole camera with horizontal field of view `aspect_hfov_deg` and the
///   principal point at the image centre (detail::corrected_aspect); its height / width must lie
///   in [min_aspect, max_aspect]. DIN 18101 leaves span 1.79 (1.11 x 1.985 m) to 3.46 (0.61 x
///   2.11 m); the bounds are looser because the correction is only as good as the assumed field
///   of view and the corners (a door seen at a steep angle measured 0.93). It removes wide wall
///   panels and the narrow glazed sidelights that stand beside many real doors.
/// - frameless-glazed (`frameless_max_step`, `glazing_min_cover`): a door hangs in a frame, whose
///   casing or lining gives a second edge parallel to the head a few centimetres from it; a fire
///   cabinet (or a sidelight, a display case) is a box without one, and has a window. The head's
///   casing evidence is the strongest local maximum of the grey-value profile's central
///   difference across the head at offsets of casing_offset_min..casing_offset_max of the door
///   height (detail::casing_step, on the smoothed image: LSD and Canny often miss a thin casing
///   there); the window's is the smaller share of LV and RV covered by vertical segments running
///   parallel to them inside the door (detail::parallel_cover). A door with no casing step of
///   `frameless_max_step` grey levels AND a window of `glazing_min_cover` goes; either alone is
///   common on real doors (frames painted like the wall; glazed leaves), both together rarely.
///   It needs the intensity image: the segment-level `detect_line_doors` takes it as an optional
///   last argument and skips the rule without it.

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

/// Parameters of the line-segment door detector. Defaults are the paper's values where it gives
/// them (marked "paper") and doorgeom's documented choices elsewhere.
struct line_door_params {
  // §3.3 — vertical / non-vertical split and merging
  double vertical_tolerance_deg = 10.0;  ///< max angle to the image's vertical axis (assumption 1)
  bool merge_verticals = true;           ///< merge collinear verticals (paper: yes, verticals only)
  bool merge_others = false;             ///< also merge the collinear non-verticals (doorgeom;
                                         ///< paper: no, "for speed", §3.3)
  merge_params merge{};                  ///< merging thresholds
  // §3.4.1 — pairs of verticals
  double min_width_ratio = 0.05;    ///< D_ij >= 0.05 W_im (paper)
  double max_width_ratio = 0.8;     ///< D_ij <= 0.8 W_im (paper)
  double parallel_thres_deg = 4.0;  ///< ParallelThres: theta_lr below this, degrees
  double length_thres_ratio = 0.2;  ///< LengthThres = this * image height
  double length_similarity = 0.5;   ///< min(len_l, len_r) / max(len_l, len_r) at least this
  // §3.4.2 — head line
  double head_margin_x = 0.15;  ///< search rectangle extends this * D_ij beyond the tops in x
  double head_margin_y = 0.15;  ///< ... and this * mean vertical length above/below the tops
  double fill_ratio_min = 0.6;  ///< FR threshold (paper)
  bool head_by_delta = false;   ///< choose the head line by FR * Delta among those with FR >=
                                ///< the threshold (doorgeom; paper: the highest FR, §3.4.2)
  fill_ratio_params fill{};     ///< vertical reach of the FR walk (paper: the pixels above/below)
  // §3.5 — skirting lines
  double skirting_margin_x = 0.25;      ///< rectangle half-width at a bottom endpoint, * door width
  double skirting_margin_y = 0.06;      ///< rectangle half-height, * mean vertical length
  double skirting_collinear_deg = 6.0;  ///< SL, SR collinear: angle at most this
  double skirting_collinear_dist = 0.02;  ///< ... and endpoint offsets at most this * image height
  // §3.6 — scoring and filters
  double basic_score = 1.0;     ///< S_b: score of a perfect basic part
  double extra_score = 1.0;     ///< S_e: score for collinear skirting lines
  double overlap_iou = 0.0;     ///< two doors overlap when their IoU exceeds this
  double height_ratio = 0.6;    ///< r: doors shorter than r * the best door's height go (paper)
  double min_confidence = 0.0;  ///< keep doors with confidence >= this (paper: no threshold)
  double min_delta = 0.0;       ///< drop candidates with Delta below this before the overlap
                                ///< filter (doorgeom; paper: 0, no such rule)
  bool bottom_from_skirting = false;  ///< bottom corners on the skirting line when SL, SR are
                                      ///< collinear (doorgeom; paper: the verticals' bottom ends)
  // doorgeom's extensions (all off in the paper preset; see the file comment)
  bool skirting_pair_search = false;  ///< choose SL, SR jointly: the nearest collinear pair in the
                                      ///< two rectangles (paper: each nearest on its own, §3.5)
  double converging_thres_deg = 0.0;  ///< theta_lr up to this passes when LV and RV converge to a
                                      ///< vertical vanishing point (camera pitch); 0 = off, degrees
  double vanishing_min_dist = 1.5;    ///< ... their intersection at least this * H from the
                                      ///< image's middle row
  double vanishing_max_dx = 0.6;      ///< ... and within this * W of the middle column (loose:
                                      ///< photographs are often cropped off-centre)
  bool bottom_evidence = false;       ///< without collinear SL, SR: s_e is also earned by a foot
                                      ///< line or by both verticals reaching the bottom border,
                                      ///< when the stricter checks below hold
  bool foot_line_evidence = false;    ///< ... a foot line counts (else only the border does)
  double foot_margin_y = 0.06;        ///< foot line: within this * mean vertical length of both
                                      ///< bottom endpoints (at their x)
  double foot_coverage = 0.6;         ///< ... covering at least this share of the door's width
  double border_margin = 0.02;        ///< bottoms within this * H of the bottom border count as
                                      ///< "cut by the border"
  double bottom_min_fill = 0.8;       ///< the head line's FR must reach this for bottom evidence
  double bottom_min_delta = 0.6;      ///< ... and Delta this
  double bottom_min_aspect = 1.6;     ///< ... and height / width this (doors are taller than
                                      ///< wide: DIN 18101 leaves 1.79-3.4; posters, cabinets less)
  // doorgeom's shape and frame rules against door-like distractors (file comment, "shape and
  // frame rules"); applied to the doors the overlap filter kept, before the height filter.
  // All off (0) in the paper preset.
  double min_aspect = 0;             ///< drop a door whose perspective-corrected height / width is
                                     ///< below this (0 = off; DIN 18101 leaves: 1.79 and more)
  double max_aspect = 0;             ///< ... or above this (0 = off; DIN 18101 leaves: up to 3.46)
  double aspect_hfov_deg = 60;       ///< horizontal field of view assumed for that correction,
                                     ///< degrees (principal point at the image centre)
  double frameless_max_step = 0;     ///< frameless-glazed rule: a door whose head shows no second
                                     ///< edge (casing) stronger than this, grey levels per 2 px
                                     ///< on the smoothed image, ... (0 = off; needs the image)
  double glazing_min_cover = 0.5;    ///< ... and whose two inner verticals (a window's sides)
                                     ///< each cover at least this share of LV / RV is dropped
  double glazing_max_cover = 1;      ///< ... unless they cover more than this (doorgeom; 1 =
                                     ///< off): a fully glazed leaf, not a cabinet's window
                                     ///< (bench/README.md, "Frameless doors")
  double casing_offset_min = 0.012;  ///< the second edge is looked for at offsets from the head
                                     ///< of at least this * door height ...
  double casing_offset_max = 0.06;   ///< ... up to this * door height (casings 4.5-8 cm, frames
                                     ///< to 10 cm on a 2 m door: 2-5 %)
  double casing_min_px = 3;          ///< ... and at least this many pixels (the door's own edge
                                     ///< spreads over +-2 px after smoothing)
  double glazing_offset_min = 0.06;  ///< inner verticals: offset inwards from LV / RV at least
                                     ///< this * door width ...
  double glazing_offset_max = 0.3;   ///< ... and at most this * door width
  double glazing_max_angle_deg = 4;  ///< ... parallel to LV / RV within this angle, degrees
  // doorgeom's recall extensions (off in the paper preset; see the file comment)
  double bottom_max_aspect = 1e9;     ///< bottom evidence: height / width at most this (off by
                                      ///< default; a door cut by the border shows less than its
                                      ///< full height, so its visible aspect stays under the
                                      ///< narrowest DIN 18101 leaf's 3.4; foreshortened boxes
                                      ///< seen at a steep angle look narrower)
  double bottom_max_head_deg = 90.0;  ///< bottom evidence: head line at most this many degrees
                                      ///< off horizontal (90 = off): a door close enough to be cut
                                      ///< by the border is accepted without skirting only when seen
                                      ///< nearly frontally
  bool chain_verticals = false;       ///< also offer chains of collinear vertical fragments (a
                                      ///< door edge cut by a hinge or bent by the lens) to the
                                      ///< pair search, beside the pieces (segments/merge.hpp,
                                      ///< chain_collinear; paper: merged verticals only, §3.3)
  double chain_max_gap = 0.05;        ///< ... gap between facing ends, * image height
  double chain_max_offset = 3.0;      ///< ... lateral offset at the junction, px
  double chain_max_angle_deg = 3.0;   ///< ... angle between consecutive fragments, degrees
  double chain_min_length = 0.03;     ///< ... fragments shorter than this * H do not take part
  double chain_gap_per_length = 0.0;  ///< ... the gap may also reach this * the shorter
                                      ///< fragment's length (0 = off; file comment)

  /// The paper's method exactly (its stated values; doorgeom's choices where it states none).
  static line_door_params paper() { return line_door_params{}; }
  /// doorgeom's improved defaults (see the README for the measurements behind them).
  /// Chosen on seed 7 (corridor_door_views 150 frames, corridor_lines 300 frames), reported on
  /// held-out seed 1 (README): the paper's model finds most in-scope doors but keeps many wall
  /// panels and half-door pairings; demanding the skirting evidence (confidence >= 0.75 means
  /// s_e was earned), with wider skirting rectangles for frames and casings, and putting the
  /// bottom corners on the skirting line roughly doubles the precision for a loss of recall. Two
  /// further rules win much of that recall back: SL and SR are searched as a collinear pair (the
  /// nearest-each rule of §3.5 often picks a short casing foot instead of the skirting), and
  /// verticals that converge to a vertical vanishing point (a pitched camera, theta_lr up to 10
  /// degrees) pass the parallel test. The height filter keeps the paper's r = 0.6: 0.7 paid
  /// before the second LSD pass and the longer chains, which now offer tall out-of-scope
  /// candidates that 0.7 let remove shorter true doors (seed 7 tuning, 2026-12-15: corridor_lines
  /// 1 000 frames R 0.867 -> 0.878, corridor_door_views F1 unchanged; held out seed 1 R 0.894 ->
  /// 0.903, photographs unchanged).
  /// Merging the collinear non-verticals as well as the verticals (head and skirting lines in
  /// one piece) then raises precision and recall a little more, and choosing the head line by
  /// FR * Delta (a casing's top edge can fill its extension as well as the leaf's, but reaches
  /// the leaf's corners worse) a few doors more (README).
  /// Against door-like distractors (README, "distractors"): a door's perspective-corrected
  /// aspect must lie in [0.75, 4] (wide wall panels, sidelights beside a door), and a door with
  /// no casing edge beside its head but a window inside (both inner verticals covering half of
  /// LV, RV) goes: on corridor_lines nearly every remaining false positive was such a frameless
  /// glazed fire cabinet. Thresholds chosen on seed 7 (corridor_lines 1 000 frames).
  /// For recall (chosen on corridor_lines
  /// seed 7, checked on seed 1, corridor_door_views and the photographs): door edges in several
  /// collinear pieces are offered as one vertical (`chain_verticals`), and a door whose two
  /// verticals run into the bottom border earns s_e without skirting when it is seen nearly
  /// frontally (`bottom_evidence` with `bottom_max_head_deg` 20 and `bottom_max_aspect` 3; without
  /// those two limits the border evidence kept fire cabinets seen at a steep angle).
  static line_door_params improved() {
    line_door_params p;
    p.min_confidence = 0.75;
    p.bottom_from_skirting = true;
    p.skirting_margin_x = 0.4;
    p.skirting_margin_y = 0.1;
    p.skirting_pair_search = true;
    p.converging_thres_deg = 10.0;
    p.merge_others = true;
    p.head_by_delta = true;
    p.min_aspect = 0.75;
    p.max_aspect = 4.0;
    p.frameless_max_step = 6.5;
    p.glazing_min_cover = 0.5;
    p.chain_verticals = true;
    p.bottom_evidence = true;
    p.bottom_max_aspect = 3.0;
    p.bottom_max_head_deg = 20.0;
    p.chain_gap_per_length = 0.25;
    return p;
  }

  void validate() const {
    DOORGEOM_CHECK(vertical_tolerance_deg > 0 && vertical_tolerance_deg < 45,
                   "line_door_params: vertical_tolerance_deg must be in (0, 45)");
    merge.validate();
    DOORGEOM_CHECK(
        min_width_ratio >= 0 && min_width_ratio < max_width_ratio && max_width_ratio <= 1,
        "line_door_params: need 0 <= min_width_ratio < max_width_ratio <= 1");
    DOORGEOM_CHECK(parallel_thres_deg >= 0 && parallel_thres_deg <= 90,
                   "line_door_params: parallel_thres_deg must be in [0, 90]");
    DOORGEOM_CHECK(length_thres_ratio >= 0 && length_thres_ratio <= 1,
                   "line_door_params: length_thres_ratio must be in [0, 1]");
    DOORGEOM_CHECK(length_similarity >= 0 && length_similarity <= 1,
                   "line_door_params: length_similarity must be in [0, 1]");
    DOORGEOM_CHECK(head_margin_x >= 0 && head_margin_y >= 0,
                   "line_door_params: head_margin_x and head_margin_y must be >= 0");
    DOORGEOM_CHECK(fill_ratio_min >= 0 && fill_ratio_min <= 1,
                   "line_door_params: fill_ratio_min must be in [0, 1]");
    fill.validate();
    DOORGEOM_CHECK(skirting_margin_x >= 0 && skirting_margin_y >= 0,
                   "line_door_params: skirting margins must be >= 0");
    DOORGEOM_CHECK(skirting_collinear_deg >= 0 && skirting_collinear_dist >= 0,
                   "line_door_params: skirting collinearity tolerances must be >= 0");
    DOORGEOM_CHECK(basic_score > 0, "line_door_params: basic_score (S_b) must be > 0");
    DOORGEOM_CHECK(extra_score >= 0, "line_door_params: extra_score (S_e) must be >= 0");
    DOORGEOM_CHECK(overlap_iou >= 0 && overlap_iou < 1,
                   "line_door_params: overlap_iou must be in [0, 1)");
    DOORGEOM_CHECK(height_ratio >= 0 && height_ratio <= 1,
                   "line_door_params: height_ratio must be in [0, 1]");
    DOORGEOM_CHECK(min_confidence >= 0 && min_confidence <= 1,
                   "line_door_params: min_confidence must be in [0, 1]");
    DOORGEOM_CHECK(min_delta >= 0 && min_delta <= 1,
                   "line_door_params: min_delta must be in [0, 1]");
    DOORGEOM_CHECK(converging_thres_deg >= 0 && converging_thres_deg <= 45,
                   "line_door_params: converging_thres_deg must be in [0, 45]");
    DOORGEOM_CHECK(vanishing_min_dist >= 0 && vanishing_max_dx >= 0,
                   "line_door_params: vanishing_min_dist and vanishing_max_dx must be >= 0");
    DOORGEOM_CHECK(foot_margin_y >= 0 && foot_coverage >= 0 && foot_coverage <= 1,
                   "line_door_params: foot_margin_y must be >= 0, foot_coverage in [0, 1]");
    DOORGEOM_CHECK(border_margin >= 0 && border_margin <= 1,
                   "line_door_params: border_margin must be in [0, 1]");
    DOORGEOM_CHECK(bottom_min_fill >= 0 && bottom_min_fill <= 1 && bottom_min_delta >= 0 &&
                       bottom_min_delta <= 1 && bottom_min_aspect >= 0,
                   "line_door_params: bottom_min_fill, bottom_min_delta must be in [0, 1], "
                   "bottom_min_aspect >= 0");
    DOORGEOM_CHECK(
        min_aspect >= 0 && max_aspect >= 0 && (max_aspect == 0 || max_aspect >= min_aspect),
        "line_door_params: min_aspect and max_aspect must be >= 0, max_aspect >= min_aspect");
    DOORGEOM_CHECK(aspect_hfov_deg > 0 && aspect_hfov_deg < 180,
                   "line_door_params: aspect_hfov_deg must be in (0, 180)");
    DOORGEOM_CHECK(
        frameless_max_step >= 0 && glazing_min_cover >= 0 && glazing_min_cover <= 1 &&
            glazing_max_cover >= glazing_min_cover && glazing_max_cover <= 1,
        "line_door_params: frameless_max_step must be >= 0, glazing_min_cover in [0, 1], "
        "glazing_max_cover in [glazing_min_cover, 1]");
    DOORGEOM_CHECK(casing_offset_min >= 0 && casing_offset_max >= casing_offset_min &&
                       casing_min_px >= 1 && casing_min_px <= 100,
                   "line_door_params: need 0 <= casing_offset_min <= casing_offset_max, "
                   "casing_min_px in [1, 100]");
    DOORGEOM_CHECK(glazing_offset_min >= 0 && glazing_offset_max >= glazing_offset_min &&
                       glazing_max_angle_deg >= 0 && glazing_max_angle_deg < 90,
                   "line_door_params: need 0 <= glazing_offset_min <= glazing_offset_max, "
                   "glazing_max_angle_deg in [0, 90)");
    DOORGEOM_CHECK(
        bottom_max_aspect >= 0 && bottom_max_head_deg >= 0 && bottom_max_head_deg <= 90,
        "line_door_params: bottom_max_aspect must be >= 0, bottom_max_head_deg in [0, 90]");
    DOORGEOM_CHECK(chain_max_gap >= 0 && chain_max_offset >= 0 && chain_max_angle_deg >= 0 &&
                       chain_max_angle_deg <= 90 && chain_min_length >= 0 &&
                       chain_gap_per_length >= 0,
                   "line_door_params: chain_max_gap, chain_max_offset, chain_min_length, "
                   "chain_gap_per_length must be >= 0, "
                   "chain_max_angle_deg in [0, 90]");
  }
};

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
/// Canny edge map of it for the fill ratio (the paper's edge image; its thresholds are not
/// given: `paper()` uses OpenCV's customary 50 / 150, doorgeom's default 25 / 75, see below).
struct line_door_frontend_params {
  gaussian_params blur{5, 0.0};  ///< §3.2: 5x5 Gaussian (sigma from the kernel size)
  /// §3.3: LSD, doorgeom's default (|g|^2 rectangle moments, half-maximum segment ends; see
  /// image/lsd.hpp). With the improved door preset (before head_by_delta) it measured, against
  /// the published LSD with 0.5 px end extension, P 0.871 R 0.779 (was 0.892 / 0.735) on
  /// corridor_lines seed 1, 1 000 frames; P 0.979 R 0.833 (0.986 / 0.815) on corridor_door_views;
  /// P 0.833 R 0.536 (0.824 / 0.500) on the real photographs (README, "Line-segment door
  /// detector").
  /// doorgeom, this pipeline only: no LSD sub-sampling (scale S = 1; the image LSD default is
  /// 0.8). §3.2's 5x5 Gaussian already low-passes the frame, and sub-sampling it again loses
  /// faint and foreshortened door edges: with chain_verticals and the border evidence on, S = 1
  /// measured F1 0.839 -> 0.860 on corridor_lines seed 1 (1 000 frames), 0.901 -> 0.906 on
  /// corridor_door_views seed 1, 0.776 -> 0.840 on the real photographs (precision 0.905 ->
  /// 0.955); on the tuning seed 7 0.822 -> 0.816 (corridor_lines) and 0.903 -> 0.924
  /// (corridor_door_views, 150 frames). README, "Line-segment door detector".
  lsd_params lsd = [] {
    lsd_params l;
    l.scale = 1.0;
    return l;
  }();
  /// Edge image img_e for Algorithm 2. doorgeom, this pipeline: hysteresis thresholds 25 / 75
  /// (`paper()`: OpenCV's customary 50 / 150; the paper gives none). A head line of low contrast
  /// (a pale leaf under a pale casing) loses the pixels that Algorithm 2 counts at 50 / 150 and
  /// fails FR >= 0.6; with every other improved rule on, 25 / 75 measured F1 0.903 -> 0.903 on
  /// corridor_lines seed 7 (1 000 frames, tuning) and 0.948 -> 0.962 on corridor_door_views
  /// seed 7 (150), 0.896 -> 0.897 on corridor_lines seed 1 (1 000) and 0.920 -> 0.927 on
  /// corridor_door_views seed 1 (300), 0.857 -> 0.880 on the real photographs (README).
  canny_params canny = [] {
    canny_params c;
    c.low_threshold = 25.0;
    c.high_threshold = 75.0;
    return c;
  }();

  /// doorgeom: a second LSD pass for the door edges (0 = off; `paper()`: off). The same LSD
  /// (`lsd` above) runs again on the smoothed frame with the gradient quantisation q =
  /// `edge_quant` (threshold rho = q / sin tau), and its near-vertical segments that the first
  /// pass does not already give (`edge_dedup_px`) are offered to the detector as candidates for
  /// LV and RV only (detect_line_doors' `edge_verticals`): the head line, skirting and glazing
  /// searches still see the first pass alone.
  /// Why (diagnosis on corridor_lines seed 7, 1 000 frames, bench/README.md): of the 10 doors found
  /// with the ground-truth segments but not with LSD, 6 lacked a door edge: a doorway seen
  /// obliquely whose leaf is narrower than D_ij >= 0.05 W, so the pair must be the frame's outer
  /// edges, of frame against wall, 3-20 grey levels; after the 5x5 Gaussian their |g| (median 2-9
  /// along the edge) hovers around rho = 5.2 of q = 2, and LSD returns nothing or pieces (best
  /// piece 2-39 % of the edge). Lowering q for the whole front end recovers them but changes every
  /// other segment: on the photographs, q = 1.5 lost 3 of 22 doors (a region grown into the
  /// neighbouring texture took a door edge; more floor clutter beat the skirting pair; more
  /// inner verticals triggered the frameless-glazed rule on the best candidate, whose overlap
  /// then removed the right one). The second pass leaves all that unchanged and adds only
  /// verticals. Measured (improved door preset, edge_quant 0 -> 1.5, P / R at IoU 0.5; README,
  /// bench/README.md "Line-door segment supply"): held-out seed 1: corridor_lines 1 000 frames
  /// 0.950 / 0.850 -> 0.953 / 0.894, 300 frames 0.968 / 0.833 -> 0.971 / 0.917,
  /// corridor_door_views 0.993 / 0.869 -> 0.987 / 0.905; photographs 1.000 / 0.786 -> 1.000 /
  /// 0.821; tuning seed 7: corridor_lines 1 000 0.955 / 0.857 -> 0.955 / 0.867, 300 0.870 /
  /// 0.833 -> 0.875 / 0.875, corridor_door_views 1.000 / 0.926 -> 1.000 / 0.914. With
  /// chain_gap_per_length on as well (improved()), the synthetic figures are the same, except
  /// corridor_door_views seed 1 0.993 / 0.863 -> 0.987 / 0.905, and the photographs stay at
  /// 1.000 / 0.821 (both rules recover the same door there). q = 1.5 is the
  /// whole-front-end trial's value; 1.2 and 1.0 found more doors on seed 7 but cost precision
  /// (q = 1.0, in an earlier variant that merged both sources' verticals: corridor_lines
  /// seed 1 P 0.928, photographs P 0.957).
  double edge_quant = 1.5;
  double edge_vertical_tolerance_deg = 10.0;  ///< second pass: keep segments at most this far
                                              ///< from the image's vertical axis, degrees
  double edge_dedup_px = 1.5;  ///< second pass: drop a vertical that lies within this many
                               ///< pixels of a first-pass segment along its whole length

  /// The paper's front end: the published LSD (`lsd_params::paper()`), 5x5 Gaussian, Canny
  /// with OpenCV's customary thresholds 50 / 150, no second LSD pass.
  static line_door_frontend_params paper() {
    line_door_frontend_params p;
    p.lsd = lsd_params::paper();
    p.canny = canny_params{};
    p.edge_quant = 0.0;
    return p;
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
  DOORGEOM_CHECK(fp.edge_quant >= 0 && std::isfinite(fp.edge_quant),
                 "line_door_frontend_params: edge_quant must be >= 0");
  DOORGEOM_CHECK(fp.edge_vertical_tolerance_deg > 0 && fp.edge_vertical_tolerance_deg < 45,
                 "line_door_frontend_params: edge_vertical_tolerance_deg must be in (0, 45)");
  DOORGEOM_CHECK(fp.edge_dedup_px >= 0 && std::isfinite(fp.edge_dedup_px),
                 "line_door_frontend_params: edge_dedup_px must be >= 0");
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
