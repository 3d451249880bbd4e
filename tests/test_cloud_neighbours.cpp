// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include <doorgeom/cloud/neighbours.hpp>

#include "cloud_test_scene.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_neighbours {

namespace {
using V = Eigen::Vector3f;
std::vector<V> random_cloud(int n, std::uint64_t seed) {
  doorgeom::random_engine rng(seed);
  std::vector<V> pts;
  for (int i = 0; i < n; ++i)
    pts.emplace_back(rng.uniform<float>(-1, 1), rng.uniform<float>(-1, 1),
                     rng.uniform<float>(0, 0.5f));
  pts[5] = V(std::numeric_limits<float>::quiet_NaN(), 0, 0);
  return pts;
}
}  // namespace

TEST(cloud_neighbours, radius_equals_brute_force) {
  const auto pts = random_cloud(3000, 11);
  for (float cell : {0.05f, 0.1f, 0.3f}) {
    doorgeom::grid_index idx(doorgeom::make_cloud_view(pts), cell);
    std::vector<std::uint32_t> out;
    for (int q = 0; q < 50; ++q) {
      const V c = pts[static_cast<std::size_t>(q * 37 + 1)];
      idx.radius_search(c, 0.1f, out);
      std::sort(out.begin(), out.end());
      std::vector<std::uint32_t> ref;
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (std::isfinite(pts[i].sum()) && (pts[i] - c).squaredNorm() <= 0.01f)
          ref.push_back(static_cast<std::uint32_t>(i));
      EXPECT_EQ(out, ref) << "cell " << cell << " query " << q;
    }
  }
}

TEST(cloud_neighbours, knn_equals_brute_force) {
  const auto pts = random_cloud(2000, 12);
  doorgeom::grid_index idx(doorgeom::make_cloud_view(pts), 0.05f);
  std::vector<std::uint32_t> out;
  std::vector<float> d2;
  for (int q = 0; q < 40; ++q) {
    const V c(0.05f * q - 1.0f, 0.3f, 0.25f + 0.02f * q);  // also queries outside the cloud
    for (std::size_t k : {1u, 7u, 30u}) {
      idx.knn_search(c, k, out, d2);
      std::vector<std::pair<float, std::uint32_t>> ref;
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (std::isfinite(pts[i].sum()))
          ref.emplace_back((pts[i] - c).squaredNorm(), static_cast<std::uint32_t>(i));
      std::sort(ref.begin(), ref.end());
      ASSERT_EQ(out.size(), k);
      for (std::size_t j = 0; j < k; ++j)
        EXPECT_EQ(out[j], ref[j].second) << "q " << q << " k " << k;
    }
  }
  // More neighbours asked than points exist.
  std::vector<V> three = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)};
  doorgeom::grid_index small(doorgeom::make_cloud_view(three), 0.1f);
  EXPECT_EQ(small.knn_search(V(0, 0, 0), 10, out, d2), 3u);
}

TEST(cloud_neighbours, radius_graph_is_symmetric_and_excludes_self) {
  const auto pts = random_cloud(1500, 13);
  doorgeom::grid_index idx(doorgeom::make_cloud_view(pts), 0.08f);
  doorgeom::neighbour_graph g;
  std::vector<std::uint32_t> scratch;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  doorgeom::build_radius_graph(idx, pts.size(), 0.08f, g, scratch, pairs);
  ASSERT_EQ(g.size(), pts.size());
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < pts.size(); i += 17) {
    std::vector<std::uint32_t> nb(g.begin(i), g.end(i));
    if (!std::isfinite(pts[i].sum())) {
      EXPECT_TRUE(nb.empty());
      continue;
    }
    idx.radius_search(pts[i], 0.08f, out);
    out.erase(std::remove(out.begin(), out.end(), static_cast<std::uint32_t>(i)), out.end());
    std::sort(out.begin(), out.end());
    EXPECT_EQ(nb, out);
    for (auto j : nb)
      EXPECT_TRUE(std::binary_search(g.begin(j), g.end(j), static_cast<std::uint32_t>(i)));
  }
}

TEST(cloud_neighbours, organized_window_search) {
  const auto cloud = doorgeom_test::door_scene{}.render();
  const auto v = cloud.view();
  std::vector<std::uint32_t> out;
  const std::size_t centre = 240 * 640 + 100;  // on the wall
  ASSERT_TRUE(v.is_valid(centre));
  EXPECT_EQ(doorgeom::organized_neighbours(v, centre, 2, 1.0f, out), 25u);
  for (auto j : out) EXPECT_LE((v[j] - v[centre]).norm(), 1.0f);
  EXPECT_EQ(doorgeom::organized_neighbours(v, centre, 2, 0.0f, out), 1u);     // only itself
  EXPECT_EQ(doorgeom::organized_neighbours(v, 0, 1, 1.0f, out) <= 4u, true);  // corner clipped
  std::vector<V> flat = {V(0, 0, 1), V(1, 0, 1)};
  EXPECT_THROW(
      (void)doorgeom::organized_neighbours(doorgeom::make_cloud_view(flat), 0, 1, 1.0f, out),
      doorgeom::invalid_argument);
}

TEST(cloud_neighbours, degenerate_inputs) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<V> all_nan(10, V(nan, nan, nan));
  doorgeom::grid_index idx(doorgeom::make_cloud_view(all_nan), 0.1f);
  std::vector<std::uint32_t> out;
  std::vector<float> d2;
  EXPECT_EQ(idx.radius_search(V(0, 0, 0), 1.0f, out), 0u);
  EXPECT_EQ(idx.knn_search(V(0, 0, 0), 3, out, d2), 0u);
  std::vector<V> dup(50, V(1, 1, 1));
  doorgeom::grid_index di(doorgeom::make_cloud_view(dup), 0.1f);
  EXPECT_EQ(di.radius_search(V(1, 1, 1), 0.0f, out), 50u);
  EXPECT_EQ(di.knn_search(V(1, 1, 1), 5, out, d2), 5u);
  EXPECT_EQ(out[0], 0u);  // ties broken by index
  EXPECT_THROW((void)doorgeom::grid_index(doorgeom::make_cloud_view(dup), 0.0f),
               doorgeom::invalid_argument);
  EXPECT_EQ(idx.radius_search(V(nan, 0, 0), 1.0f, out), 0u);
}

// Radius graph and radius search when the cell is smaller than the radius (several cells of
// reach) and when the extent needs more than 63 key bits (the wrapped 21-bit keys): both equal
// brute force.
TEST(cloud_neighbours, graph_and_search_with_small_cells_and_wrapped_keys) {
  auto pts = random_cloud(1200, 14);
  pts.emplace_back(1000.0f, 1000.0f, 1000.0f);  // far corner: 1e-4 m cells need 3 x 24 bits
  pts.emplace_back(1000.0f, 1000.0f, 1000.0005f);
  for (float cell : {0.03f, 0.0001f}) {
    doorgeom::grid_index idx(doorgeom::make_cloud_view(pts), cell);
    doorgeom::neighbour_graph g;
    doorgeom::radius_graph_workspace ws;
    const float r = cell == 0.03f ? 0.1f : 0.0006f;
    doorgeom::build_radius_graph(idx, pts.size(), r, g, ws);
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < pts.size(); i += 7) {
      std::vector<std::uint32_t> ref;
      for (std::size_t j = 0; j < pts.size(); ++j) {
        if (!std::isfinite(pts[j].sum()) || !std::isfinite(pts[i].sum())) continue;
        const V d = pts[j] - pts[i];
        if (j != i && doorgeom::detail::squared_distance(d.x(), d.y(), d.z()) <= r * r)
          ref.push_back(static_cast<std::uint32_t>(j));
      }
      EXPECT_EQ(std::vector<std::uint32_t>(g.begin(i), g.end(i)), ref)
          << "cell " << cell << " point " << i;
      if (!std::isfinite(pts[i].sum())) continue;
      idx.radius_search(pts[i], r, out);
      out.erase(std::remove(out.begin(), out.end(), static_cast<std::uint32_t>(i)), out.end());
      std::sort(out.begin(), out.end());
      EXPECT_EQ(out, ref) << "cell " << cell << " point " << i;
    }
    const std::size_t last = pts.size() - 1;
    EXPECT_EQ(std::vector<std::uint32_t>(g.begin(last), g.end(last)),
              std::vector<std::uint32_t>{static_cast<std::uint32_t>(last - 1)});
  }
}

TEST(cloud_neighbours, huge_coordinates_throw_and_far_queries_are_clamped) {
  const std::vector<V> far = {V(-1e30f, 0, 0), V(1, 0, 0)};
  doorgeom::grid_index g;
  EXPECT_THROW((void)g.build(doorgeom::make_cloud_view(far), 0.1f), doorgeom::invalid_argument);
  const std::vector<V> unit = {V(0, 0, 0), V(1, 1, 1)};
  EXPECT_THROW((void)g.build(doorgeom::make_cloud_view(unit), 1e-30f), doorgeom::invalid_argument);
  // A valid grid queried far outside (query cell beyond int64 before clamping) finds nothing and
  // a huge radius finds everything.
  g.build(doorgeom::make_cloud_view(unit), 0.5f);
  std::vector<std::uint32_t> out;
  EXPECT_EQ(g.radius_search(V(1e30f, 0, 0), 1.0f, out), 0u);
  EXPECT_EQ(g.radius_search(V(0, 0, 0), 1e30f, out), 2u);
  std::vector<float> d2;
  EXPECT_EQ(g.knn_search(V(0.9f, 0.9f, 0.9f), 1, out, d2), 1u);
  EXPECT_EQ(out[0], 1u);
}

// A query whose x range lies entirely outside the grid (while y and z overlap it) must not index
// the dense cell directory out of bounds.
TEST(cloud_neighbours, query_beside_the_grid_in_x_finds_nothing) {
  const std::vector<V> unit = {V(0, 0, 0), V(1, 1, 1), V(0.5f, 0.5f, 0.5f)};
  doorgeom::grid_index g(doorgeom::make_cloud_view(unit), 0.5f);
  std::vector<std::uint32_t> out;
  EXPECT_EQ(g.radius_search(V(100, 0.5f, 0.5f), 1.0f, out), 0u);
  EXPECT_EQ(g.radius_search(V(-100, 0.5f, 0.5f), 1.0f, out), 0u);
  EXPECT_EQ(g.radius_search(V(1.2f, 1, 1), 0.5f, out), 1u);
}

}  // namespace test_cloud_neighbours
