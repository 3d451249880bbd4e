// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Parameter files of the RGB + depth commands (`detect rgbd`, `eval rgbd`): param_table.hpp's
// format with schema "doorgeom.rgbd_params.v1" and one key per field of rgbd_door_params,
// nested fields dotted ("frontend.depth_canny.low_threshold", "frontend.lsd.quant",
// "edges.threshold", "model.alpha_px", "validation.floor_below_check", "max_models"), e.g.
//   {"preset": "paper", "edges.threshold": 0.05, "frontend.depth_smoothing.ksize": 5}
// `--dump-params` writes every key with its effective value.

#include <string>
#include <vector>

#include <doorgeom/detect/rgbd_door_detector.hpp>

#include "cli.hpp"
#include "json.hpp"
#include "param_table.hpp"

namespace doorgeom::tool {

inline constexpr const char* rgbd_params_schema = "doorgeom.rgbd_params.v1";

struct rgbd_options {
  std::string preset = "improved";
  rgbd_door_params params{};
};

/// Every field of rgbd_door_params, by its parameter-file key.
inline std::vector<param_field> rgbd_fields(rgbd_options& o) {
  auto& fe = o.params.frontend;
  auto& e = o.params.edges;
  auto& m = o.params.model;
  auto& v = o.params.validation;
  return {
      {"frontend.colour_canny.low_threshold", &fe.colour_canny.low_threshold},
      {"frontend.colour_canny.high_threshold", &fe.colour_canny.high_threshold},
      {"frontend.colour_canny.aperture", &fe.colour_canny.aperture},
      {"frontend.colour_canny.l2_gradient", &fe.colour_canny.l2_gradient},
      {"frontend.depth_canny.low_threshold", &fe.depth_canny.low_threshold},
      {"frontend.depth_canny.high_threshold", &fe.depth_canny.high_threshold},
      {"frontend.depth_canny.aperture", &fe.depth_canny.aperture},
      {"frontend.depth_canny.l2_gradient", &fe.depth_canny.l2_gradient},
      {"frontend.depth_smoothing.ksize", &fe.depth_smoothing.ksize},
      {"frontend.depth_smoothing.sigma", &fe.depth_smoothing.sigma},
      {"frontend.lsd.scale", &fe.lsd.scale},
      {"frontend.lsd.sigma_scale", &fe.lsd.sigma_scale},
      {"frontend.lsd.quant", &fe.lsd.quant},
      {"frontend.lsd.angle_tolerance_deg", &fe.lsd.angle_tolerance_deg},
      {"frontend.lsd.log_eps", &fe.lsd.log_eps},
      {"frontend.lsd.density_threshold", &fe.lsd.density_threshold},
      {"frontend.lsd.n_bins", &fe.lsd.n_bins},
      {"frontend.lsd.refine", &fe.lsd.refine},
      {"frontend.lsd.squared_magnitude_moments", &fe.lsd.squared_magnitude_moments},
      {"frontend.lsd.half_maximum_ends", &fe.lsd.half_maximum_ends},
      {"frontend.lsd.endpoint_extension", &fe.lsd.endpoint_extension},
      {"frontend.angles.vertical_min_deg", &fe.angles.vertical_min_deg},
      {"frontend.angles.vertical_max_deg", &fe.angles.vertical_max_deg},
      {"frontend.angles.horizontal_min_deg", &fe.angles.horizontal_min_deg},
      {"frontend.angles.horizontal_max_deg", &fe.angles.horizontal_max_deg},
      {"frontend.dbscan_eps_px", &fe.dbscan_eps_px},
      {"frontend.dbscan_min_pts", &fe.dbscan_min_pts},
      {"frontend.dbscan_max_angle_deg", &fe.dbscan_max_angle_deg},
      {"frontend.point_spacing_px", &fe.point_spacing_px},
      {"frontend.ransac_threshold_px", &fe.ransac_threshold_px},
      {"frontend.ransac_max_iterations", &fe.ransac_max_iterations},
      {"frontend.seed", &fe.seed},
      {"frontend.min_length_px", &fe.min_length_px},
      {"edges.spacing_px", &e.spacing_px},
      {"edges.distance_px", &e.distance_px},
      {"edges.threshold", &e.threshold},
      {"edges.majority", &e.majority},
      {"model.alpha_px", &m.alpha_px},
      {"model.beta_px", &m.beta_px},
      {"model.min_pair_gap_px", &m.min_pair_gap_px},
      {"model.doorway_top_px", &m.doorway_top_px},
      {"model.doorway_side_px", &m.doorway_side_px},
      {"model.unique_px", &m.unique_px},
      {"model.bottom_diff_px", &m.bottom_diff_px},
      {"model.extend_sides_with_colour", &m.extend_sides_with_colour},
      {"model.extend_distance_px", &m.extend_distance_px},
      {"model.extend_gap_px", &m.extend_gap_px},
      {"model.doorway_from_colour_top", &m.doorway_from_colour_top},
      {"validation.min_width_px", &v.min_width_px},
      {"validation.min_height_px", &v.min_height_px},
      {"validation.reduced_majority", &v.reduced_majority},
      {"validation.half_threshold", &v.half_threshold},
      {"validation.bottom_threshold", &v.bottom_threshold},
      {"validation.window_majority", &v.window_majority},
      {"validation.near_px", &v.near_px},
      {"validation.comparable_ratio", &v.comparable_ratio},
      {"validation.overlap", &v.overlap},
      {"validation.border_bottom_px", &v.border_bottom_px},
      {"validation.floor_below_check", &v.floor_below_check},
      {"validation.floor_slope", &v.floor_slope},
      {"max_models", &o.params.max_models},
  };
}

inline rgbd_options rgbd_preset(const std::string& preset) {
  check_preset(preset);
  rgbd_options o;
  o.preset = preset;
  if (preset == "paper") o.params = rgbd_door_params::paper();
  return o;
}

/// The options of a command from its --preset and --params (as line_door_options_from): the
/// file's preset and keys when a file is given, else the preset.
inline rgbd_options rgbd_options_from(const std::string& preset, bool preset_given,
                                      const std::string& params_path) {
  check_preset(preset);
  if (params_path.empty()) return rgbd_preset(preset);
  const json doc = read_json_file(params_path);
  if (!doc.is_object()) throw usage_error{params_path + ": expected a JSON object"};
  check_schema(doc, rgbd_params_schema, params_path);
  const std::string file = file_preset(doc, params_path);
  rgbd_options o = rgbd_preset(file.empty() ? "improved" : file);
  if (preset_given && preset != o.preset)
    throw usage_error{"--preset " + preset + " and " + params_path + " (preset " + o.preset +
                      ") disagree; give one of them"};
  apply_params(doc, rgbd_fields(o), params_path);
  o.params.validate();  // doorgeom::invalid_argument naming the field: exit status 2
  return o;
}

/// The effective parameters as a parameter file (what --params reads back).
inline json rgbd_options_json(rgbd_options o) {
  return dump_params(rgbd_params_schema, o.preset, rgbd_fields(o));
}

}  // namespace doorgeom::tool
