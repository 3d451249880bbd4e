// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <doorgeom/adapters/pcl.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_adapters_pcl {

namespace dg = doorgeom;

TEST(adapters_pcl, pointxyz_view_is_zero_copy) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 5; ++i) c.push_back(pcl::PointXYZ(float(i), float(2 * i), float(3 * i)));
  const auto v = dg::view_of(c);
  ASSERT_EQ(v.size(), 5u);
  EXPECT_FALSE(v.is_organized());
  EXPECT_EQ(v.point_stride(), static_cast<std::ptrdiff_t>(sizeof(pcl::PointXYZ)));
  EXPECT_EQ(v[4], Eigen::Vector3f(4, 8, 12));
  c.points[4].x = 40;  // no copy: the view sees the change
  EXPECT_EQ(v[4].x(), 40.f);
}

TEST(adapters_pcl, rich_point_types_and_organized_clouds) {
  pcl::PointCloud<pcl::PointXYZRGBNormal> c(4, 3);
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.points[i].x = float(i);
    c.points[i].y = -float(i);
    c.points[i].z = 1.f;
  }
  c.points[5].z = std::numeric_limits<float>::quiet_NaN();
  const auto v = dg::view_of(c);
  EXPECT_TRUE(v.is_organized());
  EXPECT_EQ(v.width(), 4u);
  EXPECT_EQ(v.height(), 3u);
  EXPECT_EQ(v.at(std::size_t(2), std::size_t(1)), Eigen::Vector3f(6, -6, 1));
  EXPECT_FALSE(v.is_valid(5));
  EXPECT_TRUE(v.is_valid(6));
}

TEST(adapters_pcl, empty_cloud_and_round_trip) {
  pcl::PointCloud<pcl::PointXYZ> empty;
  EXPECT_TRUE(dg::view_of(empty).empty());
  std::vector<Eigen::Vector3f> pts{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {1, 1, 1}};
  const auto back = dg::to_pcl(dg::make_cloud_view(pts, 2, 2));
  EXPECT_EQ(back.width, 2u);
  EXPECT_EQ(back.height, 2u);
  EXPECT_EQ(back.points[2].y, 8.f);
}

}  // namespace test_adapters_pcl
