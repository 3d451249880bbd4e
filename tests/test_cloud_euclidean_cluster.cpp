// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include <doorgeom/cloud/euclidean_cluster.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_euclidean_cluster {

namespace {
using V = Eigen::Vector3f;
}

TEST(cloud_euclidean_cluster, separates_blobs_and_filters_sizes) {
  std::vector<V> pts;
  for (int i = 0; i < 30; ++i) pts.push_back(V(0.01f * i, 0, 0));  // a line of 30, 1 cm apart
  for (int i = 0; i < 10; ++i) pts.push_back(V(1.0f + 0.01f * i, 0, 0));  // 10 more, 70 cm away
  pts.push_back(V(5, 5, 5));                                              // a singleton
  const auto r = doorgeom::euclidean_cluster(doorgeom::make_cloud_view(pts), {0.015f, 1});
  ASSERT_EQ(r.clusters(), 3u);
  EXPECT_EQ(r.cluster_size(0), 30u);
  EXPECT_EQ(r.cluster_size(1), 10u);
  EXPECT_EQ(r.cluster_size(2), 1u);
  const auto f = doorgeom::euclidean_cluster(doorgeom::make_cloud_view(pts), {0.015f, 5, 20});
  ASSERT_EQ(f.clusters(), 1u);
  EXPECT_EQ(f.cluster_size(0), 10u);
  // A tolerance below the spacing splits everything.
  EXPECT_EQ(doorgeom::euclidean_cluster(doorgeom::make_cloud_view(pts), {0.005f}).clusters(),
            pts.size());
}

TEST(cloud_euclidean_cluster, degenerate_inputs) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<V> all_nan(5, V(nan, nan, nan)), dup(7, V(1, 1, 1));
  EXPECT_EQ(doorgeom::euclidean_cluster(doorgeom::make_cloud_view(all_nan)).clusters(), 0u);
  EXPECT_EQ(doorgeom::euclidean_cluster(doorgeom::cloud_view()).clusters(), 0u);
  const auto d = doorgeom::euclidean_cluster(doorgeom::make_cloud_view(dup));
  ASSERT_EQ(d.clusters(), 1u);
  EXPECT_EQ(d.cluster_size(0), 7u);
  EXPECT_THROW((void)doorgeom::euclidean_cluster(doorgeom::make_cloud_view(dup), {0.0f}),
               doorgeom::invalid_argument);
}

}  // namespace test_cloud_euclidean_cluster
