// SPDX-License-Identifier: BSD-3-Clause
// Every params struct's member validate() (docs/conventions.md): the defaults pass, and a bad
// value in one field (NaN, out of range, unbounded work) throws doorgeom::invalid_argument whose
// message names "struct.field".
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include <doorgeom/cloud/boundary.hpp>
#include <doorgeom/cloud/euclidean_cluster.hpp>
#include <doorgeom/cloud/normals.hpp>
#include <doorgeom/cloud/ransac_plane.hpp>
#include <doorgeom/cloud/region_growing.hpp>
#include <doorgeom/cloud/voxel_grid.hpp>
#include <doorgeom/cluster/dbscan.hpp>
#include <doorgeom/image/gaussian.hpp>
#include <doorgeom/robust/ransac.hpp>
#include <doorgeom/segments/angle_filter.hpp>
#include <doorgeom/segments/dbscan.hpp>
#include <doorgeom/segments/merge.hpp>
#include <doorgeom/segments/ransac_line.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_params_validate {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr float nanf = std::numeric_limits<float>::quiet_NaN();

// The message of the exception `p.validate()` throws after `change(p)`, or "" if none.
template <class P>
std::string failure(const std::function<void(P&)>& change) {
  P p{};
  change(p);
  try {
    p.validate();
  } catch (const doorgeom::invalid_argument& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_NAMES(P, field, change)                                              \
  EXPECT_NE(failure<P>([](P& p) { change; }).find(#P "." field), std::string::npos) \
      << #P " with " #change

TEST(core_params_validate, defaults_pass) {
  EXPECT_NO_THROW((void)doorgeom::ransac_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::ransac_plane_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::vertical_lines_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::boundary_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::voxel_grid_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::normal_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::region_growing_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::euclidean_cluster_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::dbscan_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::segment_dbscan_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::angle_filter_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::merge_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::chain_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::gaussian_params{}.validate());
  EXPECT_NO_THROW((void)doorgeom::line_prototype_params{}.validate());
}

TEST(core_params_validate, each_field_is_named) {
  using namespace doorgeom;
  EXPECT_NAMES(ransac_params, "inlier_threshold", p.inlier_threshold = nan);
  EXPECT_NAMES(ransac_params, "confidence", p.confidence = nan);
  EXPECT_NAMES(ransac_params, "max_iterations", p.max_iterations = 1'000'000'000);
  EXPECT_NAMES(ransac_plane_params, "threshold_m", p.threshold_m = nanf);
  EXPECT_NAMES(ransac_plane_params, "confidence", p.confidence = 1.0);
  EXPECT_NAMES(ransac_plane_params, "max_iterations", p.max_iterations = 0);
  EXPECT_NAMES(boundary_params, "cell_size", p.cell_size = nanf);
  EXPECT_NAMES(voxel_grid_params, "leaf_size", p.leaf_size = nanf);
  EXPECT_NAMES(voxel_grid_params, "leaf_size", p.leaf_size = 0.0f);
  EXPECT_NAMES(normal_params, "radius", p.radius = -1.0f);
  EXPECT_NAMES(normal_params, "viewpoint", p.viewpoint.x() = nanf);
  EXPECT_NAMES(region_growing_params, "radius", p.radius = nanf);
  EXPECT_NAMES(region_growing_params, "angle_threshold_rad", p.angle_threshold_rad = nanf);
  EXPECT_NAMES(region_growing_params, "curvature_threshold", p.curvature_threshold = nanf);
  EXPECT_NAMES(region_growing_params, "min_region_size", p.max_region_size = 1);
  EXPECT_NAMES(euclidean_cluster_params, "tolerance", p.tolerance = 0.0f);
  EXPECT_NAMES(euclidean_cluster_params, "min_size", (p.max_size = 0, p.min_size = 2));
  EXPECT_NAMES(dbscan_params, "eps", p.eps = nan);
  EXPECT_NAMES(dbscan_params, "min_pts", p.min_pts = 0);
  EXPECT_NAMES(segment_dbscan_params, "eps", p.eps = std::numeric_limits<double>::infinity());
  EXPECT_NAMES(segment_dbscan_params, "min_pts", p.min_pts = 0);
  EXPECT_NAMES(angle_filter_params, "vertical_min_deg", p.vertical_min_deg = nan);
  EXPECT_NAMES(angle_filter_params, "horizontal_max_deg", p.horizontal_max_deg = 91);
  EXPECT_NAMES(merge_params, "max_gap", p.max_gap = nan);
  EXPECT_NAMES(merge_params, "max_line_distance", p.max_line_distance = -1);
  EXPECT_NAMES(chain_params, "max_overlap", p.max_overlap = nan);
  EXPECT_NAMES(chain_params, "gap_per_length", p.gap_per_length = -0.5);
  EXPECT_NAMES(gaussian_params, "ksize", p.ksize = 4);
  EXPECT_NAMES(gaussian_params, "ksize", p.ksize = 1001);
  EXPECT_NAMES(gaussian_params, "sigma", p.sigma = 1e300);
  EXPECT_NAMES(line_prototype_params, "point_spacing", p.point_spacing = 1e-300);
  EXPECT_NAMES(line_prototype_params, "min_length", p.min_length = nan);
  EXPECT_NAMES(ransac_params, "refit_rounds", p.refit_rounds = 101);
}

TEST(core_params_validate, nested_params_are_validated_by_their_owner) {
  doorgeom::line_prototype_params p;
  p.ransac.confidence = 0;
  try {
    p.validate();
    FAIL() << "no exception";
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ransac_params.confidence"), std::string::npos);
  }
}

}  // namespace

}  // namespace test_core_params_validate
