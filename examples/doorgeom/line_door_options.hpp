// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Parameter files of the line-door commands (`detect lines`, `eval lines`): param_table.hpp's
// format with schema "doorgeom.line_door_params.v1" and one key per field of line_door_params
// ("fill_ratio_min", "merge.max_gap", "fill.vertical_reach") and line_door_frontend_params
// ("blur.ksize", "lsd.quant", "canny.l2_gradient", "edge_quant"), e.g.
//   {"preset": "paper", "fill_ratio_min": 0.55, "lsd.quant": 2.0, "canny.low_threshold": 40}
// `--dump-params` writes every key with its effective value.

#include <string>
#include <vector>

#include <doorgeom/detect/line_door_detector.hpp>

#include "cli.hpp"
#include "json.hpp"
#include "param_table.hpp"

namespace doorgeom::tool {

inline constexpr const char* line_door_params_schema = "doorgeom.line_door_params.v1";

struct line_door_options {
  std::string preset = "improved";
  line_door_params doors = line_door_params{};
  line_door_frontend_params frontend{};
};

/// Every field of the detector's and the front end's parameters, by its parameter-file key.
inline std::vector<param_field> line_door_fields(line_door_options& o) {
  auto& d = o.doors;
  auto& fe = o.frontend;
  return {
      {"vertical_tolerance_deg", &d.vertical_tolerance_deg},
      {"merge_verticals", &d.merge_verticals},
      {"merge_others", &d.merge_others},
      {"merge.max_angle_deg", &d.merge.max_angle_deg},
      {"merge.max_line_distance", &d.merge.max_line_distance},
      {"merge.max_gap", &d.merge.max_gap},
      {"min_width_ratio", &d.min_width_ratio},
      {"max_width_ratio", &d.max_width_ratio},
      {"parallel_thres_deg", &d.parallel_thres_deg},
      {"length_thres_ratio", &d.length_thres_ratio},
      {"length_similarity", &d.length_similarity},
      {"head_margin_x", &d.head_margin_x},
      {"head_margin_y", &d.head_margin_y},
      {"fill_ratio_min", &d.fill_ratio_min},
      {"head_by_delta", &d.head_by_delta},
      {"delta", &d.delta},
      {"fill.vertical_reach", &d.fill.vertical_reach},
      {"skirting_margin_x", &d.skirting_margin_x},
      {"skirting_margin_y", &d.skirting_margin_y},
      {"skirting_collinear_deg", &d.skirting_collinear_deg},
      {"skirting_collinear_dist", &d.skirting_collinear_dist},
      {"basic_score", &d.basic_score},
      {"extra_score", &d.extra_score},
      {"overlap_iou", &d.overlap_iou},
      {"height_ratio", &d.height_ratio},
      {"min_confidence", &d.min_confidence},
      {"shape_rules_first", &d.shape_rules_first},
      {"min_delta", &d.min_delta},
      {"bottom_from_skirting", &d.bottom_from_skirting},
      {"skirting_pair_search", &d.skirting_pair_search},
      {"converging_thres_deg", &d.converging_thres_deg},
      {"vanishing_min_dist", &d.vanishing_min_dist},
      {"vanishing_max_dx", &d.vanishing_max_dx},
      {"bottom_evidence", &d.bottom_evidence},
      {"foot_line_evidence", &d.foot_line_evidence},
      {"foot_margin_y", &d.foot_margin_y},
      {"foot_coverage", &d.foot_coverage},
      {"border_margin", &d.border_margin},
      {"bottom_min_fill", &d.bottom_min_fill},
      {"bottom_min_delta", &d.bottom_min_delta},
      {"bottom_min_aspect", &d.bottom_min_aspect},
      {"bottom_max_aspect", &d.bottom_max_aspect},
      {"bottom_max_head_deg", &d.bottom_max_head_deg},
      {"min_aspect", &d.min_aspect},
      {"max_aspect", &d.max_aspect},
      {"aspect_hfov_deg", &d.aspect_hfov_deg},
      {"frameless_max_step", &d.frameless_max_step},
      {"glazing_min_cover", &d.glazing_min_cover},
      {"glazing_max_cover", &d.glazing_max_cover},
      {"casing_offset_min", &d.casing_offset_min},
      {"casing_offset_max", &d.casing_offset_max},
      {"casing_min_px", &d.casing_min_px},
      {"glazing_offset_min", &d.glazing_offset_min},
      {"glazing_offset_max", &d.glazing_offset_max},
      {"glazing_max_angle_deg", &d.glazing_max_angle_deg},
      {"chain_verticals", &d.chain_verticals},
      {"chain_max_gap", &d.chain_max_gap},
      {"chain_max_offset", &d.chain_max_offset},
      {"chain_max_angle_deg", &d.chain_max_angle_deg},
      {"chain_min_length", &d.chain_min_length},
      {"chain_gap_per_length", &d.chain_gap_per_length},
      {"blur.ksize", &fe.blur.ksize},
      {"blur.sigma", &fe.blur.sigma},
      {"lsd.scale", &fe.lsd.scale},
      {"lsd.sigma_scale", &fe.lsd.sigma_scale},
      {"lsd.quant", &fe.lsd.quant},
      {"lsd.angle_tolerance_deg", &fe.lsd.angle_tolerance_deg},
      {"lsd.log_eps", &fe.lsd.log_eps},
      {"lsd.density_threshold", &fe.lsd.density_threshold},
      {"lsd.n_bins", &fe.lsd.n_bins},
      {"lsd.refine", &fe.lsd.refine},
      {"lsd.squared_magnitude_moments", &fe.lsd.squared_magnitude_moments},
      {"lsd.half_maximum_ends", &fe.lsd.half_maximum_ends},
      {"lsd.endpoint_extension", &fe.lsd.endpoint_extension},
      {"canny.low_threshold", &fe.canny.low_threshold},
      {"canny.high_threshold", &fe.canny.high_threshold},
      {"canny.aperture", &fe.canny.aperture},
      {"canny.l2_gradient", &fe.canny.l2_gradient},
      {"edge_quant", &fe.edge_quant},
      {"edge_vertical_tolerance_deg", &fe.edge_vertical_tolerance_deg},
      {"edge_dedup_px", &fe.edge_dedup_px},
  };
}

/// The options of `preset` ("paper" or "improved").
inline line_door_options line_door_preset(const std::string& preset) {
  check_preset(preset);
  line_door_options o;
  o.preset = preset;
  if (preset == "paper") {
    o.doors = line_door_params::paper();
    o.frontend = line_door_frontend_params::paper();
  }
  return o;
}

/// Reads a parameter file: its preset first (improved when it names none), then its keys.
/// Throws usage_error (or doorgeom::invalid_argument from validate()) naming the file and key.
inline line_door_options load_line_door_options(const std::string& path) {
  const json doc = read_json_file(path);  // names the file; a directory or bad JSON: exit 2
  if (!doc.is_object()) throw usage_error{path + ": expected a JSON object"};
  check_schema(doc, line_door_params_schema, path);
  const std::string preset = file_preset(doc, path);
  line_door_options o = line_door_preset(preset.empty() ? "improved" : preset);
  apply_params(doc, line_door_fields(o), path);
  o.doors.validate();  // throws doorgeom::invalid_argument naming the field: exit status 2
  o.frontend.validate();
  return o;
}

/// The effective parameters as a parameter file (what --params reads back).
inline json line_door_options_json(line_door_options o) {
  return dump_params(line_door_params_schema, o.preset, line_door_fields(o));
}

/// The options of a command from its --preset and --params: the file's preset and keys when a
/// file is given (a --preset given as well that names another preset is a usage error), else
/// the preset.
inline line_door_options line_door_options_from(const std::string& preset, bool preset_given,
                                                const std::string& params_path) {
  check_preset(preset);
  if (params_path.empty()) return line_door_preset(preset);
  line_door_options o = load_line_door_options(params_path);
  if (preset_given && preset != o.preset)
    throw usage_error{"--preset " + preset + " and " + params_path + " (preset " + o.preset +
                      ") disagree; give one of them"};
  return o;
}

}  // namespace doorgeom::tool
