// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Parameter files for the line-door tool commands: a flat JSON object, e.g.
//   {"preset": "paper", "fill_ratio_min": 0.55, "lsd.quant": 2.0, "canny.low_threshold": 40}
// "preset" ("paper" or "improved") is applied first, then every other key overrides one field.
// An unknown key, a non-number value or a non-integral value for an integer field is a usage
// error naming the file and the key.

#include <string>
#include <utility>
#include <vector>

#include <doorgeom/detect/line_door_detector.hpp>

#include "cli.hpp"
#include "json.hpp"

namespace doorgeom::tool {

struct line_door_options {
  std::string preset = "improved";
  line_door_params doors = line_door_params{};
  line_door_frontend_params frontend{};
};

inline line_door_options load_line_door_options(const std::string& path) {
  const json doc = read_json_file(path);  // names the file; a directory or bad JSON: exit 2
  if (!doc.is_object()) throw usage_error{path + ": expected a JSON object"};
  line_door_options o;
  if (const auto p = doc.find("preset"); p != doc.end()) {
    if (!p->is_string() || (*p != "paper" && *p != "improved"))
      throw usage_error{path + ": preset must be \"paper\" or \"improved\""};
    o.preset = p->get<std::string>();
    o.doors = o.preset == "paper" ? line_door_params::paper() : line_door_params{};
    if (o.preset == "paper") o.frontend = line_door_frontend_params::paper();
  }
  auto& d = o.doors;
  auto& fe = o.frontend;
  const std::vector<std::pair<const char*, double*>> fields = {
      {"vertical_tolerance_deg", &d.vertical_tolerance_deg},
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
      {"skirting_margin_x", &d.skirting_margin_x},
      {"skirting_margin_y", &d.skirting_margin_y},
      {"skirting_collinear_deg", &d.skirting_collinear_deg},
      {"skirting_collinear_dist", &d.skirting_collinear_dist},
      {"basic_score", &d.basic_score},
      {"extra_score", &d.extra_score},
      {"overlap_iou", &d.overlap_iou},
      {"height_ratio", &d.height_ratio},
      {"min_confidence", &d.min_confidence},
      {"min_delta", &d.min_delta},
      {"converging_thres_deg", &d.converging_thres_deg},
      {"vanishing_min_dist", &d.vanishing_min_dist},
      {"vanishing_max_dx", &d.vanishing_max_dx},
      {"foot_margin_y", &d.foot_margin_y},
      {"foot_coverage", &d.foot_coverage},
      {"border_margin", &d.border_margin},
      {"bottom_min_fill", &d.bottom_min_fill},
      {"bottom_min_delta", &d.bottom_min_delta},
      {"bottom_min_aspect", &d.bottom_min_aspect},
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
      {"bottom_max_aspect", &d.bottom_max_aspect},
      {"bottom_max_head_deg", &d.bottom_max_head_deg},
      {"chain_max_gap", &d.chain_max_gap},
      {"chain_max_offset", &d.chain_max_offset},
      {"chain_max_angle_deg", &d.chain_max_angle_deg},
      {"chain_min_length", &d.chain_min_length},
      {"chain_gap_per_length", &d.chain_gap_per_length},
      {"blur.sigma", &fe.blur.sigma},
      {"lsd.scale", &fe.lsd.scale},
      {"lsd.sigma_scale", &fe.lsd.sigma_scale},
      {"lsd.quant", &fe.lsd.quant},
      {"lsd.angle_tolerance_deg", &fe.lsd.angle_tolerance_deg},
      {"lsd.log_eps", &fe.lsd.log_eps},
      {"lsd.density_threshold", &fe.lsd.density_threshold},
      {"canny.low_threshold", &fe.canny.low_threshold},
      {"canny.high_threshold", &fe.canny.high_threshold},
      {"edge_quant", &fe.edge_quant},
      {"edge_vertical_tolerance_deg", &fe.edge_vertical_tolerance_deg},
      {"edge_dedup_px", &fe.edge_dedup_px},
  };
  for (const auto& [key, value] : doc.items()) {
    if (key == "preset") continue;
    if (key == "delta") {  // "complement" (default) or "printed" (§3.6 as printed)
      if (!value.is_string() || (value != "complement" && value != "printed"))
        throw usage_error{path + ": delta must be \"complement\" or \"printed\""};
      d.delta = value == "printed" ? delta_formula::printed : delta_formula::complement;
      continue;
    }
    double* target = nullptr;
    for (const auto& field : fields)
      if (key == field.first) target = field.second;
    int* int_target = key == "fill.vertical_reach" ? &d.fill.vertical_reach
                      : key == "blur.ksize"        ? &fe.blur.ksize
                                                   : nullptr;
    bool* bool_target = key == "merge_verticals"        ? &d.merge_verticals
                        : key == "merge_others"         ? &d.merge_others
                        : key == "head_by_delta"        ? &d.head_by_delta
                        : key == "bottom_from_skirting" ? &d.bottom_from_skirting
                        : key == "skirting_pair_search" ? &d.skirting_pair_search
                        : key == "bottom_evidence"      ? &d.bottom_evidence
                        : key == "foot_line_evidence"   ? &d.foot_line_evidence
                        : key == "chain_verticals"      ? &d.chain_verticals
                                                        : nullptr;
    if (bool_target) {
      if (!value.is_boolean()) throw usage_error{path + ": " + key + " must be true or false"};
      *bool_target = value.get<bool>();
      continue;
    }
    if (!target && !int_target) throw usage_error{path + ": unknown parameter " + key};
    // Checked conversions: a double for real fields, an integral number within int for the
    // integer ones (the params' own validate() then checks the range).
    if (target)
      *target = to_number(value, path + ": " + key);
    else
      *int_target = to_int(value, path + ": " + key);
  }
  d.validate();  // throws doorgeom::invalid_argument naming the field: exit status 2
  return o;
}

}  // namespace doorgeom::tool
