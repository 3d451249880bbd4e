// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Parameter files of the hallway commands (`detect hallway`, `eval hallway`): param_table.hpp's
// format with schema "doorgeom.hallway_params.v1" and one key per field of
// hallway_doorway_params, nested fields dotted ("preprocess.blur_ksize",
// "registration.max_peak_width_px", "segmentation.threshold_m", "lines.key", "colour.metric"),
// the enumerations by name ("colour.metric": "rgb" or "ciede2000", "lines.key": "intercept" or
// "level"), e.g.
//   {"preset": "paper", "colour.threshold": 35, "registration.subpixel": true}
// `--dump-params` writes every key with its effective value.

#include <string>
#include <vector>

#include <doorgeom/detect/hallway_doorway_detector.hpp>

#include "cli.hpp"
#include "json.hpp"
#include "param_table.hpp"

namespace doorgeom::tool {

inline constexpr const char* hallway_params_schema = "doorgeom.hallway_params.v1";

struct hallway_options {
  std::string preset = "improved";
  hallway_doorway_params params{};
};

/// Every field of hallway_doorway_params, by its parameter-file key.
inline std::vector<param_field> hallway_fields(hallway_options& o) {
  auto& pre = o.params.preprocess;
  auto& r = o.params.registration;
  auto& s = o.params.segmentation;
  auto& l = o.params.lines;
  auto& c = o.params.colour;
  return {
      {"preprocess.blur_ksize", &pre.blur_ksize},
      {"preprocess.blur_colour", &pre.blur_colour},
      {"preprocess.median_depth", &pre.median_depth},
      {"preprocess.use_calibration", &pre.use_calibration},
      {"registration.strip_width_px", &r.strip_width_px},
      {"registration.margin_px", &r.margin_px},
      {"registration.window_search_px", &r.window_search_px},
      {"registration.depth_spread_m", &r.depth_spread_m},
      {"registration.ambiguity_drop", &r.ambiguity_drop},
      {"registration.max_peak_width_px", &r.max_peak_width_px},
      {"registration.depth_scaled", &r.depth_scaled},
      {"registration.max_dy_px", &r.max_dy_px},
      {"registration.min_shift_px", &r.min_shift_px},
      {"registration.marker_margin_px", &r.marker_margin_px},
      {"registration.pyramid_factor", &r.pyramid_factor},
      {"registration.subpixel", &r.subpixel},
      {"registration.depth_agreement", &r.depth_agreement},
      {"registration.colour_agreement", &r.colour_agreement},
      {"registration.colour_sample_step_px", &r.colour_sample_step_px},
      {"registration.compensate_exposure", &r.compensate_exposure},
      {"segmentation.window_px", &s.window_px},
      {"segmentation.threshold_m", &s.threshold_m},
      {"segmentation.min_region_px", &s.min_region_px},
      {"lines.merge_tolerance_m", &l.merge_tolerance_m},
      {"lines.key", &l.key},
      {"lines.piecewise", &l.piecewise},
      {"colour.metric", &c.metric},
      {"colour.threshold", &c.threshold},
      {"colour.min_depth_offset_m", &c.min_depth_offset_m},
      {"colour.min_neighbour_px", &c.min_neighbour_px},
      {"colour.sample_step_px", &c.sample_step_px},
      {"colour.edge_trim", &c.edge_trim},
      {"colour.seed", &c.seed},
      {"max_frames", &o.params.max_frames},
      {"max_panorama_width_px", &o.params.max_panorama_width_px},
  };
}

inline hallway_options hallway_preset(const std::string& preset) {
  check_preset(preset);
  hallway_options o;
  o.preset = preset;
  if (preset == "paper") o.params = hallway_doorway_params::paper();
  return o;
}

/// The options of a command from its --preset and --params (as line_door_options_from): the
/// file's preset and keys when a file is given, else the preset. A command that overrides fields
/// from its own options validates again.
inline hallway_options hallway_options_from(const std::string& preset, bool preset_given,
                                            const std::string& params_path) {
  check_preset(preset);
  if (params_path.empty()) return hallway_preset(preset);
  const json doc = read_json_file(params_path);
  if (!doc.is_object()) throw usage_error{params_path + ": expected a JSON object"};
  check_schema(doc, hallway_params_schema, params_path);
  const std::string file = file_preset(doc, params_path);
  hallway_options o = hallway_preset(file.empty() ? "improved" : file);
  if (preset_given && preset != o.preset)
    throw usage_error{"--preset " + preset + " and " + params_path + " (preset " + o.preset +
                      ") disagree; give one of them"};
  apply_params(doc, hallway_fields(o), params_path);
  o.params.validate();  // doorgeom::invalid_argument naming the field: exit status 2
  return o;
}

/// The effective parameters as a parameter file (what --params reads back).
inline json hallway_options_json(hallway_options o) {
  return dump_params(hallway_params_schema, o.preset, hallway_fields(o));
}

}  // namespace doorgeom::tool
