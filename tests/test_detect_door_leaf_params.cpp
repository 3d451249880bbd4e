// SPDX-License-Identifier: BSD-3-Clause
// door_leaf_params: the defaults are the recommended values, paper() the paper's, and validate()
// rejects NaN, negative and work-unbounded values of every field, naming the field.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <doorgeom/detect/door_leaf_detector.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_params {

namespace dg = doorgeom;
using dg::door_leaf_params;

namespace {

const float fnan = std::numeric_limits<float>::quiet_NaN();

void expect_rejected(const door_leaf_params& p, const std::string& field) {
  try {
    p.validate();
    ADD_FAILURE() << field << ": accepted";
  } catch (const dg::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("door_leaf_params." + field), std::string::npos)
        << field << ": " << e.what();
  }
  // The detector validates first, also on an empty cloud.
  EXPECT_THROW((void)dg::detect_door_leaves(dg::cloud_view(), p), dg::invalid_argument) << field;
}

}  // namespace

TEST(detect_door_leaf_params, defaults_are_the_recommended_preset_and_paper_the_papers) {
  const door_leaf_params d, p = door_leaf_params::paper();
  EXPECT_NO_THROW((void)d.validate());
  EXPECT_NO_THROW((void)p.validate());
  EXPECT_FLOAT_EQ(d.voxel.leaf_size, 0.025f);
  EXPECT_FLOAT_EQ(d.normals.radius, 0.06f);
  EXPECT_FLOAT_EQ(d.growing.radius, 0.04f);
  EXPECT_FLOAT_EQ(d.leaf_edge_step, 0.4f);
  EXPECT_FLOAT_EQ(d.strip_merge_angle_rad, 0.1745f);
  EXPECT_FLOAT_EQ(d.depth_noise_coefficient, 0.0029f);
  EXPECT_FLOAT_EQ(d.refill_hull_margin, 0.06f);
  EXPECT_FLOAT_EQ(d.floor_snap, 0.3f);
  EXPECT_FLOAT_EQ(d.handle_split_deviations, 2.0f);
  EXPECT_FLOAT_EQ(d.min_handle_cells, 1.5f);
  EXPECT_EQ(d.measures.door_width.ideal_count, 5u);
  EXPECT_EQ(d.measures.door_height.ideal_count, 2u);
  EXPECT_DOUBLE_EQ(d.measures.handle_floor.deviation, 0.10);
  // The paper: Table I as printed, 2 cm voxels, 5 cm normals, every extension off.
  EXPECT_FLOAT_EQ(p.voxel.leaf_size, 0.02f);
  EXPECT_FLOAT_EQ(p.normals.radius, 0.05f);
  EXPECT_FLOAT_EQ(p.growing.radius, 0.03f);
  EXPECT_FLOAT_EQ(p.refill_depth_margin, 0.015f);
  EXPECT_FLOAT_EQ(p.refill_hull_margin, 0.02f);
  EXPECT_EQ(p.leaf_edge_step, 0.0f);
  EXPECT_EQ(p.strip_merge_angle_rad, 0.0f);
  EXPECT_EQ(p.depth_noise_coefficient, 0.0f);
  EXPECT_EQ(p.floor_snap, 0.0f);
  EXPECT_EQ(p.handle_split_deviations, 0.0f);
  EXPECT_EQ(p.min_handle_cells, 0.0f);
  EXPECT_EQ(p.measures.door_width.ideal_count, 3u);
  EXPECT_DOUBLE_EQ(p.measures.door_height.ideals[0], 1.9);
  EXPECT_DOUBLE_EQ(p.measures.handle_floor.deviation, 0.01);
  EXPECT_DOUBLE_EQ(p.confidence_threshold, 0.8);
  EXPECT_FLOAT_EQ(p.sensor_height, 0.74f);
  EXPECT_FLOAT_EQ(p.max_leaf_tilt_rad, 0.2618f);
}

TEST(detect_door_leaf_params, every_field_rejects_nan_negative_and_unbounded_values) {
  using P = door_leaf_params;
  struct field {
    const char* name;
    float P::*member;
    float too_big;
  };
  const std::vector<field> fields = {
      {"max_leaf_tilt_rad", &P::max_leaf_tilt_rad, 2.0f},
      {"min_region_width", &P::min_region_width, 1e3f},
      {"max_region_width", &P::max_region_width, 1e3f},
      {"min_region_height", &P::min_region_height, 1e3f},
      {"refill_depth_margin", &P::refill_depth_margin, 1e3f},
      {"refill_hull_margin", &P::refill_hull_margin, 1e3f},
      {"depth_noise_coefficient", &P::depth_noise_coefficient, 2.0f},
      {"spacing_factor", &P::spacing_factor, 1e3f},
      {"leaf_edge_step", &P::leaf_edge_step, 1e3f},
      {"edge_min_fill", &P::edge_min_fill, 2.0f},
      {"strip_merge_angle_rad", &P::strip_merge_angle_rad, 2.0f},
      {"strip_gap_band", &P::strip_gap_band, 1e3f},
      {"edge_band", &P::edge_band, 1e3f},
      {"handle_split_deviations", &P::handle_split_deviations, 1e3f},
      {"min_handle_cells", &P::min_handle_cells, 1e7f},
      {"sensor_height", &P::sensor_height, 1e3f},
      {"floor_max_tilt_rad", &P::floor_max_tilt_rad, 2.0f},
      {"floor_snap", &P::floor_snap, 1e3f},
      {"visible_band", &P::visible_band, 1e3f},
      {"view_cut_tolerance", &P::view_cut_tolerance, 1e3f},
  };
  for (const auto& f : fields) {
    for (const auto& base : {P{}, P::paper()}) {
      P p = base;
      if (f.member != &P::sensor_height) {  // NaN sensor_height means "unknown" (documented)
        p.*f.member = fnan;
        expect_rejected(p, f.name);
      }
      p = base;
      p.*f.member = -1.0f;
      expect_rejected(p, f.name);
      p = base;
      p.*f.member = f.too_big;
      expect_rejected(p, f.name);
      p = base;
      p.*f.member = std::numeric_limits<float>::infinity();
      expect_rejected(p, f.name);
    }
  }
  P unknown;
  unknown.sensor_height = fnan;
  EXPECT_NO_THROW((void)unknown.validate());

  const std::vector<std::pair<std::string, std::function<void(P&)>>> nested = {
      {"voxel.leaf_size", [](P& p) { p.voxel.leaf_size = fnan; }},
      {"voxel.leaf_size", [](P& p) { p.voxel.leaf_size = 1e-30f; }},  // unbounded voxel count
      {"normals.radius", [](P& p) { p.normals.radius = fnan; }},
      {"normals.viewpoint", [](P& p) { p.normals.viewpoint.x() = fnan; }},
      {"growing.radius", [](P& p) { p.growing.radius = fnan; }},
      {"growing.radius", [](P& p) { p.growing.radius = 1.0f; }},  // above normals.radius
      {"growing.angle_threshold_rad", [](P& p) { p.growing.angle_threshold_rad = fnan; }},
      {"growing.curvature_threshold", [](P& p) { p.growing.curvature_threshold = -1.0f; }},
      {"growing.min_region_size", [](P& p) { p.growing.max_region_size = 1; }},
      {"ransac.threshold_m", [](P& p) { p.ransac.threshold_m = fnan; }},
      {"ransac.confidence", [](P& p) { p.ransac.confidence = 1.0; }},
      {"ransac.max_iterations", [](P& p) { p.ransac.max_iterations = 0; }},
      {"boundary.cell_size", [](P& p) { p.boundary.cell_size = fnan; }},
      {"boundary.cell_size", [](P& p) { p.boundary.cell_size = 1e-9f; }},
      {"lines.inlier_threshold_m", [](P& p) { p.lines.inlier_threshold_m = fnan; }},
      {"lines.max_tilt_rad", [](P& p) { p.lines.max_tilt_rad = fnan; }},
      {"lines.min_separation_m", [](P& p) { p.lines.min_separation_m = fnan; }},
      {"lines.iterations", [](P& p) { p.lines.iterations = 0; }},
      {"lines.max_gap_m", [](P& p) { p.lines.max_gap_m = -1.0f; }},
      {"handle_cluster.tolerance", [](P& p) { p.handle_cluster.tolerance = fnan; }},
      {"handle_cluster.min_size", [](P& p) { p.handle_cluster.max_size = 1; }},
      {"measures.door_width", [](P& p) { p.measures.door_width.deviation = -1; }},
      {"measures.door_height", [](P& p) { p.measures.door_height.ideals[0] = std::nan(""); }},
      {"measures.handle_width", [](P& p) { p.measures.handle_width.deviation = std::nan(""); }},
      {"measures.handle_height", [](P& p) { p.measures.handle_height.ideal_count = 0; }},
      {"measures.handle_floor", [](P& p) { p.measures.handle_floor.deviation = -1; }},
      {"measures.handle_frame", [](P& p) { p.measures.handle_frame.deviation = -1; }},
      {"measures.height_discrepancy", [](P& p) { p.measures.height_discrepancy.ideal_count = 9; }},
      {"measures.width_discrepancy",
       [](P& p) {
         p.measures.width_discrepancy.deviation = std::numeric_limits<double>::infinity();
       }},
      {"up", [](P& p) { p.up = Eigen::Vector3f::Zero(); }},
      {"up", [](P& p) { p.up.y() = fnan; }},
      {"confidence_threshold", [](P& p) { p.confidence_threshold = std::nan(""); }},
      {"confidence_threshold", [](P& p) { p.confidence_threshold = 1.5; }},
  };
  for (const auto& c : nested) {
    P p;
    c.second(p);
    expect_rejected(p, c.first);
  }
}

}  // namespace test_detect_door_leaf_params
