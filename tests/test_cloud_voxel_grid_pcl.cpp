// SPDX-License-Identifier: BSD-3-Clause
// doorgeom's cloud primitives against PCL 1.13 (VoxelGrid, NormalEstimation, ConvexHull,
// SACSegmentation). The PCD reader is checked against PCL's own binary_compressed office1.pcd in
// test_io_pcd_read.cpp (the project links no PCL io component).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <doorgeom/adapters/pcl.hpp>
#include <doorgeom/cloud/convex_hull.hpp>
#include <doorgeom/cloud/normals.hpp>
#include <doorgeom/cloud/ransac_plane.hpp>
#include <doorgeom/cloud/voxel_grid.hpp>

#include "cloud_test_scene.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_voxel_grid_pcl {

namespace {
using V = Eigen::Vector3f;
pcl::PointCloud<pcl::PointXYZ> small_scene() {
  doorgeom_test::door_scene s;
  s.width = 160;
  s.height = 120;
  s.f = 131.25f;
  return doorgeom::to_pcl(s.render().view());
}
}  // namespace

TEST(cloud_pcl, voxel_grid_equals_pcl_on_small_extents) {
  const auto cloud = small_scene();
  for (float leaf : {0.02f, 0.05f, 0.13f}) {
    pcl::PointCloud<pcl::PointXYZ> out;
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(cloud.makeShared());
    vg.setLeafSize(leaf, leaf, leaf);
    vg.filter(out);
    const auto ours =
        doorgeom::voxel_grid(doorgeom::view_of(cloud), doorgeom::voxel_grid_params{leaf});
    ASSERT_EQ(ours.points.size(), out.size()) << leaf;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const V p(out[i].x, out[i].y, out[i].z);
      EXPECT_LT((ours.points[i] - p).norm(), 1e-5f * (1.0f + p.norm())) << leaf << " " << i;
    }
  }
}

TEST(cloud_pcl, pcl_voxel_grid_overflows_where_ours_does_not) {
  // 200 m at 1 cm: 8e12 voxels overflow PCL's 32-bit index; PCL then returns the input.
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 100; ++i) c.push_back(pcl::PointXYZ(0.001f * float(i % 5), 0.0f, 0.0f));
  c.push_back(pcl::PointXYZ(200.0f, 200.0f, 200.0f));
  pcl::PointCloud<pcl::PointXYZ> out;
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  vg.setInputCloud(c.makeShared());
  vg.setLeafSize(0.01f, 0.01f, 0.01f);
  vg.filter(out);
  EXPECT_EQ(out.size(), c.size());  // PCL: unfiltered
  EXPECT_EQ(
      doorgeom::voxel_grid(doorgeom::view_of(c), doorgeom::voxel_grid_params{0.01f}).points.size(),
      2u);
}

TEST(cloud_pcl, normals_and_curvature_match_pcl) {
  const auto full = small_scene();
  const auto vg = doorgeom::voxel_grid(doorgeom::view_of(full), doorgeom::voxel_grid_params{0.03f});
  pcl::PointCloud<pcl::PointXYZ> pc;
  for (const auto& p : vg.points) pc.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(pc.makeShared());
  ne.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  ne.setRadiusSearch(0.08);
  ne.setViewPoint(0, 0, 0);
  pcl::PointCloud<pcl::Normal> pn;
  ne.compute(pn);
  const auto ours = doorgeom::estimate_normals(vg.view(), doorgeom::normal_params{0.08f, 3});
  std::size_t compared = 0;
  for (std::size_t i = 0; i < pc.size(); ++i) {
    if (!std::isfinite(pn[i].normal_x) || !std::isfinite(ours.curvature[i])) continue;
    const V n(pn[i].normal_x, pn[i].normal_y, pn[i].normal_z);
    EXPECT_GT(n.dot(ours.normals[i]), 0.9999f) << i;
    EXPECT_NEAR(ours.curvature[i], pn[i].curvature, 1e-4f) << i;
    ++compared;
  }
  EXPECT_GT(compared, pc.size() * 9 / 10);
}

TEST(cloud_pcl, hull_area_matches_pcl_convex_hull) {
  doorgeom::random_engine rng(4);
  std::vector<V> pts;
  pcl::PointCloud<pcl::PointXYZ> pc;
  for (int i = 0; i < 2000; ++i) {
    const V p(rng.uniform<float>(-0.5f, 0.5f), rng.uniform<float>(-1.0f, 1.0f), 3.0f);
    if (p.x() * p.x() / 0.25f + p.y() * p.y() > 1.0f) continue;  // an ellipse
    pts.push_back(p);
    pc.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::ConvexHull<pcl::PointXYZ> ch;
  ch.setInputCloud(pc.makeShared());
  ch.setDimension(2);
  ch.setComputeAreaVolume(true);
  pcl::PointCloud<pcl::PointXYZ> hull_pts;
  ch.reconstruct(hull_pts);
  const auto view = doorgeom::make_cloud_view(pts);
  const auto pl = doorgeom::plane3f::from_point_normal(V(0, 0, 3), V(0, 0, -1));
  const auto f = doorgeom::plane_frame::make(pl, V(0, -1, 0), V(0, 0, 3));
  std::vector<std::uint32_t> all(pts.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  const auto hull = doorgeom::region_hull(view, all.begin(), all.end(), f);
  EXPECT_EQ(hull.size(), hull_pts.size());
  EXPECT_NEAR(std::abs(doorgeom::detail::signed_area_raw(hull.data(), hull.size())),
              ch.getTotalArea(), 1e-5);
}

TEST(cloud_pcl, ransac_plane_agrees_with_sac_segmentation) {
  auto pts = doorgeom_test::plane_patch(40, 40, 0.02f, 2.0f, 8, 0.003f);
  doorgeom::random_engine rng(6);
  for (int i = 0; i < 600; ++i)
    pts.emplace_back(rng.uniform<float>(0, 0.8f), rng.uniform<float>(0, 0.8f),
                     rng.uniform<float>(1, 3));
  pcl::PointCloud<pcl::PointXYZ> pc;
  for (const auto& p : pts) pc.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.01);
  seg.setInputCloud(pc.makeShared());
  pcl::PointIndices inl;
  pcl::ModelCoefficients coef;
  seg.segment(inl, coef);
  doorgeom::ransac_plane_params p;
  p.threshold_m = 0.01f;
  const auto ours = doorgeom::ransac_plane(doorgeom::make_cloud_view(pts), p);
  ASSERT_TRUE(ours.found);
  V n(coef.values[0], coef.values[1], coef.values[2]);
  EXPECT_GT(std::abs(n.normalized().dot(ours.model.normal)), 0.999f);
  EXPECT_NEAR(double(ours.inliers.size()), double(inl.indices.size()),
              0.03 * double(inl.indices.size()));
}

}  // namespace test_cloud_voxel_grid_pcl
