// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

#include <doorgeom/cloud/voxel_grid.hpp>

#include "cloud_test_scene.hpp"
#include "support/allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_voxel_grid {

namespace {
using doorgeom::voxel_grid;
using doorgeom::voxel_grid_params;
using V = Eigen::Vector3f;

// Brute-force reference: map from (i, j, k) to sum and count.
std::map<std::tuple<long long, long long, long long>, std::pair<Eigen::Vector3d, int>> reference(
    const std::vector<V>& pts, float leaf) {
  std::map<std::tuple<long long, long long, long long>, std::pair<Eigen::Vector3d, int>> m;
  const float inv = 1.0f / leaf;
  for (const auto& p : pts) {
    if (!std::isfinite(p.sum())) continue;
    auto key = std::make_tuple(static_cast<long long>(std::floor(p.z() * inv)),
                               static_cast<long long>(std::floor(p.y() * inv)),
                               static_cast<long long>(std::floor(p.x() * inv)));
    auto& e = m[key];
    if (e.second == 0) e.first.setZero();
    e.first += p.cast<double>();
    ++e.second;
  }
  return m;
}
}  // namespace

TEST(cloud_voxel_grid, equals_brute_force_centroids_in_key_order) {
  doorgeom::random_engine rng(7);
  std::vector<V> pts;
  for (int i = 0; i < 5000; ++i)
    pts.emplace_back(rng.uniform<float>(-1, 2), rng.uniform<float>(-0.5f, 0.5f),
                     rng.uniform<float>(1, 3));
  const auto res = voxel_grid(doorgeom::make_cloud_view(pts), voxel_grid_params{0.1f});
  const auto ref = reference(pts, 0.1f);
  ASSERT_EQ(res.points.size(), ref.size());
  std::size_t k = 0;
  for (const auto& kv : ref) {  // ordered by (z, y, x) = the key order
    const Eigen::Vector3d c = kv.second.first / kv.second.second;
    EXPECT_NEAR(res.points[k].x(), c.x(), 1e-5);
    EXPECT_NEAR(res.points[k].y(), c.y(), 1e-5);
    EXPECT_NEAR(res.points[k].z(), c.z(), 1e-5);
    EXPECT_EQ(res.counts[k], static_cast<std::uint32_t>(kv.second.second));
    ++k;
  }
}

TEST(cloud_voxel_grid, one_km_extent_at_1cm_needs_64_bit_keys) {
  // 10^5 voxels per axis: 10^15 voxels, far beyond PCL's 32-bit keys.
  std::vector<V> pts = {V(0.003f, 0.004f, 0.001f), V(0.006f, 0.002f, 0.004f),
                        V(1000.0f, 1000.0f, 1000.0f), V(999.995f, 999.998f, 999.999f),
                        V(500.0f, 0.0f, 1000.0f)};
  const auto res = voxel_grid(doorgeom::make_cloud_view(pts), voxel_grid_params{0.01f});
  ASSERT_EQ(res.points.size(), 4u);  // the first two share a voxel; the rest are apart
  EXPECT_EQ(res.counts[0], 2u);
  EXPECT_NEAR(res.points[0].x(), 0.0045f, 1e-6);
  EXPECT_NEAR(res.points.back().x(), 1000.0f, 1e-3);
}

TEST(cloud_voxel_grid, nan_empty_single_duplicates) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<V> all_nan(100, V(nan, nan, nan));
  EXPECT_TRUE(voxel_grid(doorgeom::make_cloud_view(all_nan)).points.empty());
  EXPECT_TRUE(voxel_grid(doorgeom::cloud_view()).points.empty());
  std::vector<V> one = {V(1, 2, 3)};
  const auto r1 = voxel_grid(doorgeom::make_cloud_view(one));
  ASSERT_EQ(r1.points.size(), 1u);
  EXPECT_EQ(r1.points[0], V(1, 2, 3));
  std::vector<V> dup(1000, V(0.5f, 0.5f, 0.5f));
  dup.emplace_back(nan, 0.0f, 0.0f);
  const auto rd = voxel_grid(doorgeom::make_cloud_view(dup));
  ASSERT_EQ(rd.points.size(), 1u);
  EXPECT_EQ(rd.counts[0], 1000u);
  EXPECT_NEAR(rd.points[0].x(), 0.5f, 1e-6);
}

TEST(cloud_voxel_grid, bad_leaf_size_throws) {
  std::vector<V> one = {V(1, 2, 3)};
  EXPECT_THROW((void)voxel_grid(doorgeom::make_cloud_view(one), voxel_grid_params{0.0f}),
               doorgeom::invalid_argument);
  EXPECT_THROW((void)voxel_grid(doorgeom::make_cloud_view(one), voxel_grid_params{-1.0f}),
               doorgeom::invalid_argument);
  EXPECT_THROW((void)voxel_grid(doorgeom::make_cloud_view(one),
                                voxel_grid_params{std::numeric_limits<float>::quiet_NaN()}),
               doorgeom::invalid_argument);
  // More than 2^64 voxels: 1e12 per axis.
  std::vector<V> far = {V(-1e9f, -1e9f, -1e9f), V(1e9f, 1e9f, 1e9f)};
  EXPECT_THROW((void)voxel_grid(doorgeom::make_cloud_view(far), voxel_grid_params{0.001f}),
               doorgeom::invalid_argument);
}

TEST(cloud_voxel_grid, min_points_and_workspace_reuse) {
  const auto cloud = doorgeom_test::door_scene{}.render();
  doorgeom::voxel_grid_workspace ws;
  doorgeom::voxel_grid_result a, c;
  voxel_grid(cloud.view(), voxel_grid_params{0.05f, 1}, ws, a);
  const std::size_t na = a.points.size();
  const auto* data = a.points.data();
  voxel_grid(cloud.view(), voxel_grid_params{0.05f, 1}, ws, a);
  EXPECT_EQ(a.points.size(), na);
  EXPECT_EQ(a.points.data(), data);  // no reallocation on the same input
  voxel_grid(cloud.view(), voxel_grid_params{0.05f, 20}, ws, c);
  EXPECT_LT(c.points.size(), na);
  for (auto n : c.counts) EXPECT_GE(n, 20u);
}

// The organized, noisy door scene (consecutive pixels share voxels, depth noise flips between
// two): the hashed accumulation equals the reference exactly (the same points summed in input
// order in double), in key order; a reused workspace allocates nothing.
TEST(cloud_voxel_grid, organized_noisy_scene_equals_reference_exactly_and_reuse_allocates_nothing) {
  doorgeom_test::door_scene s;
  s.distance = 2.6f;
  s.noise_scale = 0.5f;
  const auto cloud = s.render();
  doorgeom::voxel_grid_workspace ws;
  doorgeom::voxel_grid_result res;
  voxel_grid(cloud.view(), voxel_grid_params{0.02f}, ws, res);
  const auto ref = reference(cloud.points, 0.02f);
  ASSERT_EQ(res.points.size(), ref.size());
  std::size_t k = 0, mismatches = 0;
  for (const auto& kv : ref) {
    const Eigen::Vector3d c = kv.second.first * (1.0 / kv.second.second);
    const V cf(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()));
    mismatches +=
        res.points[k] != cf || res.counts[k] != static_cast<std::uint32_t>(kv.second.second);
    ++k;
  }
  EXPECT_EQ(mismatches, 0u);
#ifndef DOORGEOM_NO_ALLOCATION_COUNTER
  const auto first = res.points;
  std::size_t allocations = 0;
  {
    doorgeom::test::count_allocations scope;
    voxel_grid(cloud.view(), voxel_grid_params{0.02f}, ws, res);
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(res.points, first);
#endif
}

// Coordinates whose cell index does not fit in 64 bits are rejected before the float-to-integer
// conversion (which would be undefined behaviour), not silently wrapped.
TEST(cloud_voxel_grid, huge_coordinates_or_tiny_leaf_throw_instead_of_overflowing) {
  const std::vector<V> far = {V(-1e30f, 0, 0), V(1, 0, 0)};
  EXPECT_THROW((void)voxel_grid(doorgeom::make_cloud_view(far)), doorgeom::invalid_argument);
  const std::vector<V> int64_min = {V(-9.223372e18f, 0, 0), V(1, 1, 1)};  // an I8 field's INT64_MIN
  EXPECT_THROW((void)voxel_grid(doorgeom::make_cloud_view(int64_min)), doorgeom::invalid_argument);
  const std::vector<V> unit = {V(0, 0, 0), V(1, 1, 1)};
  voxel_grid_params tiny;
  tiny.leaf_size = 1e-30f;
  EXPECT_THROW((void)voxel_grid(doorgeom::make_cloud_view(unit), tiny), doorgeom::invalid_argument);
  tiny.leaf_size = 1e-45f;  // 1 / leaf is infinite
  EXPECT_THROW((void)voxel_grid(doorgeom::make_cloud_view(unit), tiny), doorgeom::invalid_argument);
  // Large but representable extents still work: 1 km at 1 cm.
  const std::vector<V> km = {V(-500, 0, 0), V(500, 0, 0)};
  voxel_grid_params cm;
  cm.leaf_size = 0.01f;
  EXPECT_EQ(voxel_grid(doorgeom::make_cloud_view(km), cm).points.size(), 2u);
}

}  // namespace test_cloud_voxel_grid
