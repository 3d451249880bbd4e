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
///   3. head line (§3.4.2): among the non-vertical segments with both endpoints in the search
///      rectangle generated from the two tops (Fig. 3a: from head_margin_x D_ij left of LV's top
///      to head_margin_x D_ij right of RV's, and from head_margin_y times the mean vertical length
///      above the higher top to as far below the lower one), the one whose extension p_l p_r has
///      the highest fill ratio FR (Algorithm 2, segments/fill_ratio.hpp), if FR >= 0.6;
///   4. skirting lines (§3.5): non-vertical segments whose right (left) endpoint lies in a
///      rectangle at LV's (RV's) bottom endpoint; the one nearest to that endpoint;
///   5. score (§3.6): s_b = S_b * Delta * lambda, lambda = cos angle(lv, rv); s_e = S_e when SL
///      and SR are collinear; the score is s_b + s_e, the confidence score / (S_b + S_e);
///   6. filters (§3.6): of two overlapping doors the lower score goes; doors shorter than
///      r = 0.6 times the best door's height go.
///
/// The stages, one header each in detect/line_door/ (namespace line_door_stages), called in this
/// order by detect_line_doors: params.hpp, types.hpp; frontend.hpp (§3.2-3.3 image front end);
/// vertical_pairs.hpp (§3.3 split and merge, §3.4.1 pairs); head_line.hpp (§3.4.2 head line and
/// the basic part of §3.6); bottom_evidence.hpp (§3.5 skirting lines, doorgeom's bottom evidence);
/// filters.hpp (§3.6 score, overlap and height filters); shape_rules.hpp (doorgeom's aspect and
/// frameless-glazed rules, between the overlap and the height filter).
///
/// Corrections and choices (the paper is silent or, for Delta, wrong):
/// - Delta: the printed Delta = max(d_l, d_r) / w would reward a head line that falls short of
///   the corners, against the text ("the certainty of the up part"); doorgeom uses
///   Delta = 1 - max(d_l, d_r) / w clamped to [0, 1], so a head line that reaches both corners
///   scores 1 (tested), in both presets. d_l, d_r are the distances from the head segment's
///   endpoints to the top-left / top-right corners, w the distance between those corners. The
///   printed formula is offered as `delta = delta_formula::printed` so that the method can be run
///   as printed and compared (docs/line_door.md: what it measured).
/// - Values the paper does not give, chosen by doorgeom (relative to the image or door size so
///   that they hold at any resolution): the vertical tolerance of assumption 1 (10 degrees off
///   the image's vertical axis), ParallelThres (4 degrees), LengthThres (0.2 H), the length
///   similarity (the shorter vertical at least half the longer), the head-line rectangle
///   (head_margin_x, head_margin_y: 0.15), the skirting rectangles and their collinearity test,
///   S_b and S_e (1).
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

#include <cstddef>
#include <cstdint>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/detect/line_door/bottom_evidence.hpp"
#include "doorgeom/detect/line_door/filters.hpp"
#include "doorgeom/detect/line_door/frontend.hpp"
#include "doorgeom/detect/line_door/head_line.hpp"
#include "doorgeom/detect/line_door/params.hpp"
#include "doorgeom/detect/line_door/shape_rules.hpp"
#include "doorgeom/detect/line_door/types.hpp"
#include "doorgeom/detect/line_door/vertical_pairs.hpp"

namespace doorgeom {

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
  namespace st = line_door_stages;
  p.validate();
  DOORGEOM_CHECK(width >= 0 && height >= 0, "detect_line_doors: width and height must be >= 0");
  out.doors.clear();
  out.rejected.clear();
  out.rejected_by.clear();
  out.vertical_segments = out.vertical_pairs = out.candidates = 0;
  if (width == 0 || height == 0 || segments.empty()) return;
  const double W = width, H = height;

  // §3.3: verticals and non-verticals, merged (and doorgeom's second source and chains).
  st::split_and_merge(segments, p, ws);
  st::add_edge_verticals(edge_verticals, p, ws);
  st::add_vertical_chains(p, H, ws);
  out.vertical_segments = ws.verticals.size();
  // §3.4.1: each vertical's own requirements; Algorithm 1's order.
  st::keep_door_edge_candidates(p, H, ws.verticals);
  st::sort_by_left_end(ws.others);

  // §3.4-3.6 for every pair: Algorithm 1's test, the head line, the skirting lines, the score.
  const auto& V = ws.verticals;
  ws.candidates.clear();
  for (std::size_t i = 0; i < V.size(); ++i) {
    for (std::size_t j = i + 1; j < V.size(); ++j) {
      st::vertical_pair g;
      const st::pair_test t = st::test_vertical_pair(V[i], V[j], p, W, H, g);
      if (t == st::pair_test::stop) break;
      if (t == st::pair_test::skip) continue;
      ++out.vertical_pairs;
      st::head_line_match<Scalar> head;
      if (!st::find_head_line(V[i], V[j], g, ws.others, edges, p, head)) continue;
      line_door<Scalar> d;
      if (!st::basic_part(V[i], V[j], head, g, p, d)) continue;
      st::bottom_evidence(ws.others, V[i], V[j], g, p, H, d);
      st::score_door(p, d);
      ws.candidates.push_back(d);
    }
  }
  out.candidates = ws.candidates.size();

  // §3.6 filters: overlap, then (doorgeom) shape and frame rules, then height and confidence;
  // with shape_rules_first the shape and frame rules judge every candidate before the overlap.
  if (p.shape_rules_first)
    st::apply_shape_rules(p, width, height, gray, ws.verticals_raw, ws.candidates, out);
  st::overlap_filter(p, ws, out);
  if (!p.shape_rules_first)
    st::apply_shape_rules(p, width, height, gray, ws.verticals_raw, out.doors, out);
  st::height_and_confidence_filter(p, out);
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
