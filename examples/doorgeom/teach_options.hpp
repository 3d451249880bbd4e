// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Parameter files of the teaching commands (`teach`, `state`, `eval teach`): param_table.hpp's
// format with schema "doorgeom.teach_params.v1". One file holds both steps of the method: every
// field of teach_params under "teach." (DDD-THD: "teach.moving.patches.stride",
// "teach.integration.mppi_cluster_m", "teach.cost.fit_tolerance_m", "teach.min_frames", ...) and
// every field of state_params under "state." (DDD-SE: "state.patches.min_points",
// "state.roi_depth_m", ...), so that the same file serves `teach` (which reads the teach. keys),
// `state` (the state. keys) and `eval teach` (both), e.g.
//   {"preset": "paper", "teach.cost.fit_tolerance_m": 0.03, "state.cost.fit_tolerance_m": 0.03}
// `--dump-params` writes every key with its effective value.

#include <string>
#include <vector>

#include <doorgeom/articulation/state.hpp>
#include <doorgeom/articulation/teach.hpp>

#include "cli.hpp"
#include "json.hpp"
#include "param_table.hpp"

namespace doorgeom::tool {

inline constexpr const char* teach_params_schema = "doorgeom.teach_params.v1";

struct teach_options {
  std::string preset = "improved";
  teach_params teach{};
  state_params state{};
};

/// Every field of teach_params and state_params, by its parameter-file key.
inline std::vector<param_field> teach_fields(teach_options& o) {
  auto& mv = o.teach.moving;
  auto& in = o.teach.integration;
  auto& tc = o.teach.cost;
  auto& t = o.teach;
  auto& s = o.state;
  return {
      {"teach.moving.patches.stride", &mv.patches.stride},
      {"teach.moving.patches.normal_half_window", &mv.patches.normal_half_window},
      {"teach.moving.patches.normal_radius_m", &mv.patches.normal_radius_m},
      {"teach.moving.patches.neighbour_distance_m", &mv.patches.neighbour_distance_m},
      {"teach.moving.patches.angle_threshold_deg", &mv.patches.angle_threshold_deg},
      {"teach.moving.patches.curvature_threshold", &mv.patches.curvature_threshold},
      {"teach.moving.patches.min_points", &mv.patches.min_points},
      {"teach.moving.window", &mv.window},
      {"teach.moving.min_depth_change_m", &mv.min_depth_change_m},
      {"teach.moving.depth_change_per_m2", &mv.depth_change_per_m2},
      {"teach.moving.max_displacement_m", &mv.max_displacement_m},
      {"teach.moving.cluster_radius_m", &mv.cluster_radius_m},
      {"teach.moving.similar_m", &mv.similar_m},
      {"teach.moving.min_support", &mv.min_support},
      {"teach.moving.thickness_m", &mv.thickness_m},
      {"teach.integration.min_pair_angle_deg", &in.min_pair_angle_deg},
      {"teach.integration.z_cluster_angle_deg", &in.z_cluster_angle_deg},
      {"teach.integration.min_z_cluster", &in.min_z_cluster},
      {"teach.integration.mppi_cluster_m", &in.mppi_cluster_m},
      {"teach.integration.min_mppi_cluster", &in.min_mppi_cluster},
      {"teach.integration.face_cluster_m", &in.face_cluster_m},
      {"teach.integration.min_face_cluster", &in.min_face_cluster},
      {"teach.integration.max_face_clusters", &in.max_face_clusters},
      {"teach.integration.drawer_axis_angle_deg", &in.drawer_axis_angle_deg},
      {"teach.integration.min_drawer_cluster", &in.min_drawer_cluster},
      {"teach.integration.min_drawer_travel_m", &in.min_drawer_travel_m},
      {"teach.integration.drawer_front_tolerance_m", &in.drawer_front_tolerance_m},
      {"teach.integration.doors", &in.doors},
      {"teach.integration.drawers", &in.drawers},
      {"teach.cost.sample_spacing_m", &tc.sample_spacing_m},
      {"teach.cost.fit_tolerance_m", &tc.fit_tolerance_m},
      {"teach.cost.sigma_door_deg", &tc.sigma_door_deg},
      {"teach.cost.sigma_drawer_m", &tc.sigma_drawer_m},
      {"teach.cost.max_state_change_door_deg", &tc.max_state_change_door_deg},
      {"teach.cost.max_state_change_drawer_m", &tc.max_state_change_drawer_m},
      {"teach.cost.max_samples", &tc.max_samples},
      {"teach.min_frames", &t.min_frames},
      {"teach.refine_zero_state", &t.refine_zero_state},
      {"teach.zero_search_door_deg", &t.zero_search_door_deg},
      {"teach.zero_step_door_deg", &t.zero_step_door_deg},
      {"teach.zero_search_drawer_m", &t.zero_search_drawer_m},
      {"teach.zero_step_drawer_m", &t.zero_step_drawer_m},
      {"teach.fit_zero_plane", &t.fit_zero_plane},
      {"teach.zero_plane_margin", &t.zero_plane_margin},
      {"teach.zero_plane_window_m", &t.zero_plane_window_m},
      {"teach.zero_plane_iterations", &t.zero_plane_iterations},
      {"teach.zero_plane_min_points", &t.zero_plane_min_points},
      {"teach.min_state_range_door_deg", &t.min_state_range_door_deg},
      {"teach.min_state_range_drawer_m", &t.min_state_range_drawer_m},
      {"state.patches.stride", &s.patches.stride},
      {"state.patches.normal_half_window", &s.patches.normal_half_window},
      {"state.patches.normal_radius_m", &s.patches.normal_radius_m},
      {"state.patches.neighbour_distance_m", &s.patches.neighbour_distance_m},
      {"state.patches.angle_threshold_deg", &s.patches.angle_threshold_deg},
      {"state.patches.curvature_threshold", &s.patches.curvature_threshold},
      {"state.patches.min_points", &s.patches.min_points},
      {"state.cost.sample_spacing_m", &s.cost.sample_spacing_m},
      {"state.cost.fit_tolerance_m", &s.cost.fit_tolerance_m},
      {"state.cost.sigma_door_deg", &s.cost.sigma_door_deg},
      {"state.cost.sigma_drawer_m", &s.cost.sigma_drawer_m},
      {"state.cost.max_state_change_door_deg", &s.cost.max_state_change_door_deg},
      {"state.cost.max_state_change_drawer_m", &s.cost.max_state_change_drawer_m},
      {"state.cost.max_samples", &s.cost.max_samples},
      {"state.roi_margin", &s.roi_margin},
      {"state.roi_depth_m", &s.roi_depth_m},
      {"state.min_patch_points", &s.min_patch_points},
      {"state.max_normal_angle_deg", &s.max_normal_angle_deg},
      {"state.state_slack_deg", &s.state_slack_deg},
  };
}

inline teach_options teach_preset(const std::string& preset) {
  check_preset(preset);
  teach_options o;
  o.preset = preset;
  if (preset == "paper") {
    o.teach = teach_params::paper();
    o.state = state_params::paper();
  }
  return o;
}

/// The options of a command from its --preset and --params (as line_door_options_from): the
/// file's preset and keys when a file is given, else the preset.
inline teach_options teach_options_from(const std::string& preset, bool preset_given,
                                        const std::string& params_path) {
  check_preset(preset);
  if (params_path.empty()) return teach_preset(preset);
  const json doc = read_json_file(params_path);
  if (!doc.is_object()) throw usage_error{params_path + ": expected a JSON object"};
  check_schema(doc, teach_params_schema, params_path);
  const std::string file = file_preset(doc, params_path);
  teach_options o = teach_preset(file.empty() ? "improved" : file);
  if (preset_given && preset != o.preset)
    throw usage_error{"--preset " + preset + " and " + params_path + " (preset " + o.preset +
                      ") disagree; give one of them"};
  apply_params(doc, teach_fields(o), params_path);
  o.teach.validate();  // doorgeom::invalid_argument naming the field: exit status 2
  o.state.validate();
  return o;
}

/// The effective parameters as a parameter file (what --params reads back).
inline json teach_options_json(teach_options o) {
  return dump_params(teach_params_schema, o.preset, teach_fields(o));
}

}  // namespace doorgeom::tool
