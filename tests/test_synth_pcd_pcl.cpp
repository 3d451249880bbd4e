// SPDX-License-Identifier: BSD-3-Clause
// PCD files written by doorgeom::io (ASCII and binary, with and without rgb) load in PCL with the
// same size, organization, points (NaN where the sensor has no depth) and colours.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <doorgeom/io/pcd_write.hpp>
#include <doorgeom/synth.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_synth_pcd_pcl {

namespace ds = doorgeom::synth;

namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "doorgeom_synth_" + name + ".pcd";
}

bool same_float(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

}  // namespace

TEST(synth_pcd_pcl, structured_light_cloud_loads_in_pcl) {
  // door_leaf_3d at a quarter of its size: structured-light depth with missing pixels
  const ds::frame f = ds::render(ds::scaled(ds::presets::door_leaf_3d(2, 1), 0.25));
  ASSERT_GT(f.cloud.points.size(), 0u);
  std::size_t missing = 0;
  for (const auto& p : f.cloud.points) missing += std::isnan(p.z()) ? 1u : 0u;
  ASSERT_GT(missing, 0u) << "the test wants NaN points in the file";
  const auto* rgb = reinterpret_cast<const std::uint8_t*>(f.rgb.data());
  for (const auto format : {doorgeom::pcd_format::ascii, doorgeom::pcd_format::binary}) {
    const std::string tag = format == doorgeom::pcd_format::ascii ? "ascii" : "binary";
    const std::string xyz_path = temp_path("xyz_" + tag), rgb_path = temp_path("rgb_" + tag);
    ASSERT_NO_THROW(doorgeom::write_pcd(xyz_path, f.cloud.view(), format));
    ASSERT_NO_THROW(doorgeom::write_pcd(rgb_path, f.cloud.view(), format, rgb));

    pcl::PointCloud<pcl::PointXYZ> xyz;
    ASSERT_EQ(pcl::io::loadPCDFile(xyz_path, xyz), 0) << tag;
    EXPECT_EQ(xyz.width, f.cloud.width) << tag;
    EXPECT_EQ(xyz.height, f.cloud.height) << tag;
    EXPECT_FALSE(xyz.is_dense) << tag;
    ASSERT_EQ(xyz.size(), f.cloud.points.size()) << tag;
    for (std::size_t i = 0; i < xyz.size(); ++i) {
      ASSERT_TRUE(same_float(xyz[i].x, f.cloud.points[i].x())) << tag << " point " << i;
      ASSERT_TRUE(same_float(xyz[i].y, f.cloud.points[i].y())) << tag << " point " << i;
      ASSERT_TRUE(same_float(xyz[i].z, f.cloud.points[i].z())) << tag << " point " << i;
    }

    pcl::PointCloud<pcl::PointXYZRGB> coloured;
    ASSERT_EQ(pcl::io::loadPCDFile(rgb_path, coloured), 0) << tag;
    ASSERT_EQ(coloured.size(), f.cloud.points.size()) << tag;
    EXPECT_EQ(coloured.height, f.cloud.height) << tag;
    for (std::size_t i = 0; i < coloured.size(); ++i) {
      ASSERT_TRUE(same_float(coloured[i].z, f.cloud.points[i].z())) << tag;
      ASSERT_EQ(coloured[i].r, rgb[3 * i]) << tag << " point " << i;
      ASSERT_EQ(coloured[i].g, rgb[3 * i + 1]) << tag << " point " << i;
      ASSERT_EQ(coloured[i].b, rgb[3 * i + 2]) << tag << " point " << i;
    }
    std::remove(xyz_path.c_str());
    std::remove(rgb_path.c_str());
  }
}

TEST(synth_pcd_pcl, unorganized_cloud_round_trips) {
  doorgeom::point_cloud c;
  c.points = {Eigen::Vector3f(1.5f, -2.25f, 3e-7f), Eigen::Vector3f(-1e6f, 0.1f, 7.0f)};
  const std::string path = temp_path("unorganized");
  ASSERT_NO_THROW(doorgeom::write_pcd(path, c.view(), doorgeom::pcd_format::ascii));
  pcl::PointCloud<pcl::PointXYZ> loaded;
  ASSERT_EQ(pcl::io::loadPCDFile(path, loaded), 0);
  ASSERT_EQ(loaded.size(), 2u);
  EXPECT_EQ(loaded.height, 1u);
  EXPECT_EQ(loaded[0].z, 3e-7f);  // shortest round-trip formatting is exact
  EXPECT_EQ(loaded[1].x, -1e6f);
  EXPECT_EQ(loaded[1].y, 0.1f);
  std::remove(path.c_str());
}

}  // namespace test_synth_pcd_pcl
