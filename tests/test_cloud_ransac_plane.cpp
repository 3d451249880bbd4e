// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include <doorgeom/cloud/ransac_plane.hpp>

#include "cloud_test_scene.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_ransac_plane {

namespace {
using V = Eigen::Vector3f;
}

TEST(cloud_ransac_plane, finds_the_plane_among_outliers_deterministically) {
  auto pts = doorgeom_test::plane_patch(30, 30, 0.03f, 2.5f, 4, 0.002f);
  doorgeom::random_engine rng(9);
  for (int i = 0; i < 400; ++i)
    pts.emplace_back(rng.uniform<float>(0, 1), rng.uniform<float>(0, 1), rng.uniform<float>(1, 4));
  doorgeom::ransac_plane_params p;
  p.threshold_m = 0.01f;
  p.seed = 42;
  const auto a = doorgeom::ransac_plane(doorgeom::make_cloud_view(pts), p);
  ASSERT_TRUE(a.found);
  EXPECT_NEAR(a.model.normal.z(), -1.0f, 1e-3f);  // towards the origin
  EXPECT_NEAR(a.model.signed_distance(V(0.45f, 0.45f, 2.5f)), 0.0f, 2e-3f);
  EXPECT_GE(a.inliers.size(), 900u);
  EXPECT_LT(a.inliers.size(), 900u + 40u);
  EXPECT_LT(a.iterations, p.max_iterations);  // the adaptive budget stopped early
  const auto b = doorgeom::ransac_plane(doorgeom::make_cloud_view(pts), p);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(cloud_ransac_plane, adaptive_iterations_follow_the_inlier_ratio) {
  const auto pts = doorgeom_test::plane_patch(20, 20, 0.05f, 1.0f);
  doorgeom::ransac_plane_params p;
  const auto clean = doorgeom::ransac_plane(doorgeom::make_cloud_view(pts), p);
  ASSERT_TRUE(clean.found);
  EXPECT_EQ(clean.iterations, 1u);  // w = 1 after the first good sample
  auto noisy = pts;
  doorgeom::random_engine rng(3);
  for (int i = 0; i < 400; ++i)
    noisy.emplace_back(rng.uniform<float>(0, 1), rng.uniform<float>(0, 1),
                       rng.uniform<float>(2, 4));
  const auto r = doorgeom::ransac_plane(doorgeom::make_cloud_view(noisy), p);
  EXPECT_GT(r.iterations, 10u);  // w = 0.5: N = log(0.01) / log(1 - 0.125) = 35
  EXPECT_LE(r.iterations, 60u);
}

TEST(cloud_ransac_plane, degenerate_inputs) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<V> line, dup(20, V(1, 2, 3)), all_nan(10, V(nan, nan, nan)),
      two = {V(0, 0, 1), V(1, 0, 1)};
  for (int i = 0; i < 20; ++i) line.push_back(V(0.1f * i, 0, 1));
  for (const auto* pts : {&line, &dup, &all_nan, &two}) {
    const auto r = doorgeom::ransac_plane(doorgeom::make_cloud_view(*pts));
    EXPECT_FALSE(r.found);
    EXPECT_TRUE(r.inliers.empty());
  }
  doorgeom::ransac_plane_params bad;
  bad.threshold_m = 0.0f;
  EXPECT_THROW((void)doorgeom::ransac_plane(doorgeom::make_cloud_view(line), bad),
               doorgeom::invalid_argument);
  bad.threshold_m = 0.01f;
  bad.confidence = 1.0;
  EXPECT_THROW((void)doorgeom::ransac_plane(doorgeom::make_cloud_view(line), bad),
               doorgeom::invalid_argument);
}

}  // namespace test_cloud_ransac_plane
