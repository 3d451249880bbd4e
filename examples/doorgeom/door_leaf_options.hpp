// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Parameter files of the door-leaf commands (`detect leaf`, `eval leaf`): param_table.hpp's
// format with schema "doorgeom.door_leaf_params.v1" and one key per field of door_leaf_params,
// nested fields dotted ("voxel.leaf_size", "ransac.threshold_m", "measures.door_width"), e.g.
//   {"preset": "improved", "confidence_threshold": 0.7, "up": [0, 0, 1]}
// `--dump-params` writes every key with its effective value.

#include <string>
#include <vector>

#include <doorgeom/detect/door_leaf_detector.hpp>

#include "cli.hpp"
#include "json.hpp"
#include "param_table.hpp"

namespace doorgeom::tool {

inline constexpr const char* door_leaf_params_schema = "doorgeom.door_leaf_params.v1";

struct door_leaf_options {
  std::string preset = "improved";
  door_leaf_params params{};
};

/// Every field of door_leaf_params, by its parameter-file key.
inline std::vector<param_field> door_leaf_fields(door_leaf_options& o) {
  auto& p = o.params;
  return {
      {"voxel.leaf_size", &p.voxel.leaf_size},
      {"voxel.min_points_per_voxel", &p.voxel.min_points_per_voxel},
      {"normals.radius", &p.normals.radius},
      {"normals.min_neighbours", &p.normals.min_neighbours},
      {"normals.viewpoint", &p.normals.viewpoint},
      {"growing.radius", &p.growing.radius},
      {"growing.angle_threshold_rad", &p.growing.angle_threshold_rad},
      {"growing.curvature_threshold", &p.growing.curvature_threshold},
      {"growing.min_region_size", &p.growing.min_region_size},
      {"growing.max_region_size", &p.growing.max_region_size},
      {"max_leaf_tilt_rad", &p.max_leaf_tilt_rad},
      {"min_region_width", &p.min_region_width},
      {"max_region_width", &p.max_region_width},
      {"min_region_height", &p.min_region_height},
      {"refill_depth_margin", &p.refill_depth_margin},
      {"refill_hull_margin", &p.refill_hull_margin},
      {"depth_noise_coefficient", &p.depth_noise_coefficient},
      {"ransac.threshold_m", &p.ransac.threshold_m},
      {"ransac.confidence", &p.ransac.confidence},
      {"ransac.max_iterations", &p.ransac.max_iterations},
      {"ransac.refine", &p.ransac.refine},
      {"ransac.seed", &p.ransac.seed},
      {"boundary.cell_size", &p.boundary.cell_size},
      {"boundary.min_hole_cells", &p.boundary.min_hole_cells},
      {"boundary.holes_within_hull", &p.boundary.holes_within_hull},
      {"spacing_factor", &p.spacing_factor},
      {"leaf_edge_step", &p.leaf_edge_step},
      {"edge_min_fill", &p.edge_min_fill},
      {"strip_merge_angle_rad", &p.strip_merge_angle_rad},
      {"strip_gap_band", &p.strip_gap_band},
      {"lines.inlier_threshold_m", &p.lines.inlier_threshold_m},
      {"lines.max_tilt_rad", &p.lines.max_tilt_rad},
      {"lines.min_separation_m", &p.lines.min_separation_m},
      {"lines.min_inliers", &p.lines.min_inliers},
      {"lines.iterations", &p.lines.iterations},
      {"lines.max_gap_m", &p.lines.max_gap_m},
      {"lines.seed", &p.lines.seed},
      {"edge_band", &p.edge_band},
      {"handle_cluster.tolerance", &p.handle_cluster.tolerance},
      {"handle_cluster.min_size", &p.handle_cluster.min_size},
      {"handle_cluster.max_size", &p.handle_cluster.max_size},
      {"handle_split_deviations", &p.handle_split_deviations},
      {"min_handle_cells", &p.min_handle_cells},
      {"measures.door_width", &p.measures.door_width},
      {"measures.door_height", &p.measures.door_height},
      {"measures.handle_width", &p.measures.handle_width},
      {"measures.handle_height", &p.measures.handle_height},
      {"measures.handle_floor", &p.measures.handle_floor},
      {"measures.handle_frame", &p.measures.handle_frame},
      {"measures.height_discrepancy", &p.measures.height_discrepancy},
      {"measures.width_discrepancy", &p.measures.width_discrepancy},
      {"up", &p.up},
      {"sensor_height", &p.sensor_height},
      {"floor_max_tilt_rad", &p.floor_max_tilt_rad},
      {"floor_snap", &p.floor_snap},
      {"visible_band", &p.visible_band},
      {"view_cut_tolerance", &p.view_cut_tolerance},
      {"confidence_threshold", &p.confidence_threshold},
      {"seed", &p.seed},
  };
}

inline door_leaf_options door_leaf_preset(const std::string& preset) {
  check_preset(preset);
  door_leaf_options o;
  o.preset = preset;
  if (preset == "paper") o.params = door_leaf_params::paper();
  return o;
}

/// The options of a command from its --preset and --params (as line_door_options_from).
inline door_leaf_options door_leaf_options_from(const std::string& preset, bool preset_given,
                                                const std::string& params_path) {
  check_preset(preset);
  if (params_path.empty()) return door_leaf_preset(preset);
  const json doc = read_json_file(params_path);
  if (!doc.is_object()) throw usage_error{params_path + ": expected a JSON object"};
  check_schema(doc, door_leaf_params_schema, params_path);
  const std::string file = file_preset(doc, params_path);
  door_leaf_options o = door_leaf_preset(file.empty() ? "improved" : file);
  if (preset_given && preset != o.preset)
    throw usage_error{"--preset " + preset + " and " + params_path + " (preset " + o.preset +
                      ") disagree; give one of them"};
  apply_params(doc, door_leaf_fields(o), params_path);
  o.params.validate();  // doorgeom::invalid_argument naming the field: exit status 2
  return o;
}

inline json door_leaf_options_json(door_leaf_options o) {
  return dump_params(door_leaf_params_schema, o.preset, door_leaf_fields(o));
}

}  // namespace doorgeom::tool
