// SPDX-License-Identifier: BSD-3-Clause
// Generic DBSCAN and the point grid index: Ester et al.'s core / border / noise semantics, the
// documented border tie rule, grid == brute force on random data (2-D, 3-D, float, double),
// degenerate input and bad parameters.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include <doorgeom/cluster/dbscan.hpp>
#include <doorgeom/core/random.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cluster_dbscan {

namespace {
using doorgeom::dbscan_noise;
using doorgeom::dbscan_params;
using v2 = Eigen::Vector2d;
using v3 = Eigen::Vector3d;

template <class F>
std::string thrown_message(F&& f) {
  try {
    f();
  } catch (const doorgeom::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Blobs plus uniform clutter, so that there are cores, borders and noise.
template <class Scalar, int D>
std::vector<Eigen::Matrix<Scalar, D, 1>> blobs(std::size_t n, std::uint64_t seed) {
  doorgeom::random_engine rng(seed);
  std::vector<Eigen::Matrix<Scalar, D, 1>> centres(6), pts;
  for (auto& c : centres)
    for (int d = 0; d < D; ++d) c[d] = rng.uniform(Scalar(0), Scalar(20));
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Matrix<Scalar, D, 1> p;
    if (rng.uniform01() < 0.25) {
      for (int d = 0; d < D; ++d) p[d] = rng.uniform(Scalar(0), Scalar(20));
    } else {
      const auto& c = centres[rng.uniform_index(centres.size())];
      for (int d = 0; d < D; ++d) p[d] = c[d] + rng.normal(Scalar(0), Scalar(0.8));
    }
    pts.push_back(p);
  }
  return pts;
}

TEST(cluster_dbscan, bad_parameters_throw_naming_them) {
  const std::vector<v2> pts{v2(0, 0)};
  EXPECT_NE(thrown_message([&] {
              (void)doorgeom::dbscan_points(pts, {0.0, 2});
            }).find("eps"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] {
              (void)doorgeom::dbscan_points(pts, {-1.0, 2});
            }).find("eps"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] {
              (void)doorgeom::dbscan_points(pts, {1.0, 0});
            }).find("min_pts"),
            std::string::npos);
  EXPECT_THROW((void)doorgeom::dbscan_points(pts, {std::nan(""), 2}), std::invalid_argument);
}

TEST(cluster_dbscan, empty_input_gives_no_clusters) {
  const auto r = doorgeom::dbscan_points(std::vector<v2>{}, {1.0, 3});
  EXPECT_TRUE(r.labels.empty());
  EXPECT_EQ(r.cluster_count, 0u);
}

TEST(cluster_dbscan, core_border_noise_on_a_line) {
  // x = 0, 1, 2, 3 (a chain), 4.9 (border: within 1 of x = 3.9? no) ... built by hand:
  // eps = 1.05, min_pts = 3: 1, 2 are core (3 neighbours each), 0 and 3 are border, 10 is noise.
  const std::vector<v2> pts{v2(0, 0), v2(1, 0), v2(2, 0), v2(3, 0), v2(10, 0)};
  const auto r = doorgeom::dbscan_points(pts, {1.05, 3});
  EXPECT_EQ(r.labels, (std::vector<int>{0, 0, 0, 0, dbscan_noise}));
  EXPECT_EQ(r.is_core, (std::vector<std::uint8_t>{0, 1, 1, 0, 0}));
  EXPECT_EQ(r.cluster_count, 1u);
}

TEST(cluster_dbscan, border_tie_goes_to_the_cluster_with_the_lower_first_core) {
  // Two dense groups at x = 0 and x = 4, a border point at x = 2 within eps = 2 of one core of
  // each (x = 0.1 and x = 3.9) but with only 3 neighbours itself (not core at min_pts = 4).
  std::vector<v2> left{v2(-0.2, 0), v2(-0.1, 0), v2(0.0, 0), v2(0.1, 0)};
  std::vector<v2> right{v2(3.9, 0), v2(4.0, 0), v2(4.1, 0), v2(4.2, 0)};
  const v2 border(2.0, 0);
  {  // left group first: the border joins cluster 0 = left
    std::vector<v2> pts = left;
    pts.insert(pts.end(), right.begin(), right.end());
    pts.push_back(border);
    const auto r = doorgeom::dbscan_points(pts, {1.95, 4});
    ASSERT_EQ(r.cluster_count, 2u);
    EXPECT_EQ(r.is_core[8], 0);
    EXPECT_EQ(r.labels[8], r.labels[0]);
    EXPECT_EQ(r.labels[0], 0);
  }
  {  // right group first: the border joins the right group, now cluster 0
    std::vector<v2> pts = right;
    pts.insert(pts.end(), left.begin(), left.end());
    pts.insert(pts.begin() + 2, border);  // its own index does not matter
    const auto r = doorgeom::dbscan_points(pts, {1.95, 4});
    ASSERT_EQ(r.cluster_count, 2u);
    EXPECT_EQ(r.labels[2], r.labels[0]);
    EXPECT_EQ(r.labels[0], 0);
  }
}

TEST(cluster_dbscan, duplicates_single_point_and_min_pts_one) {
  const std::vector<v2> same(10, v2(3, 4));
  EXPECT_EQ(doorgeom::dbscan_points(same, {0.1, 5}).labels, std::vector<int>(10, 0));
  EXPECT_EQ(doorgeom::dbscan_points(same, {0.1, 10}).cluster_count, 1u);
  EXPECT_EQ(doorgeom::dbscan_points(same, {0.1, 11}).labels, std::vector<int>(10, dbscan_noise));
  const std::vector<v2> one{v2(1, 1)};
  EXPECT_EQ(doorgeom::dbscan_points(one, {1.0, 1}).labels, std::vector<int>{0});
  EXPECT_EQ(doorgeom::dbscan_points(one, {1.0, 2}).labels, std::vector<int>{dbscan_noise});
  // min_pts = 1: every point is core; clusters are the connected components at eps.
  const std::vector<v2> two{v2(0, 0), v2(5, 0)};
  EXPECT_EQ(doorgeom::dbscan_points(two, {1.0, 1}).labels, (std::vector<int>{0, 1}));
}

TEST(cluster_dbscan, non_finite_points_are_noise_and_connect_nothing) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  // Two pairs 1.6 apart would be joined through a point in the middle if it counted.
  const std::vector<v2> pts{v2(0, 0), v2(0.1, 0), v2(nan, 0), v2(1.7, 0), v2(1.8, 0), v2(inf, 0)};
  const auto r = doorgeom::dbscan_points(pts, {1.0, 2});
  EXPECT_EQ(r.labels, (std::vector<int>{0, 0, dbscan_noise, 1, 1, dbscan_noise}));
  EXPECT_EQ(r.labels, doorgeom::dbscan_points_brute_force(pts, {1.0, 2}).labels);
  const std::vector<v2> all_nan(3, v2(nan, nan));
  EXPECT_EQ(doorgeom::dbscan_points(all_nan, {1.0, 1}).labels, std::vector<int>(3, dbscan_noise));
}

template <class Scalar, int D>
void grid_equals_brute_force(std::uint64_t seed) {
  const auto pts = blobs<Scalar, D>(250, seed);
  for (const double eps : {0.4, 1.5}) {
    for (const std::size_t min_pts : {1u, 5u}) {
      const auto g = doorgeom::dbscan_points(pts, {eps, min_pts});
      const auto b = doorgeom::dbscan_points_brute_force(pts, {eps, min_pts});
      ASSERT_EQ(g.labels, b.labels) << "seed " << seed << " eps " << eps << " min_pts " << min_pts;
      ASSERT_EQ(g.is_core, b.is_core) << "seed " << seed;
      ASSERT_EQ(g.cluster_count, b.cluster_count);
    }
  }
}

TEST(cluster_dbscan, grid_equals_brute_force_2d_3d_float_double) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    grid_equals_brute_force<double, 2>(seed);
    grid_equals_brute_force<double, 3>(seed);
    grid_equals_brute_force<float, 2>(seed);
    grid_equals_brute_force<float, 3>(seed);
  }
}

// Points on an integer lattice with eps = 1: every neighbour sits exactly at distance eps, on a
// cell boundary of the grid (the worst case for the cell runs and the <= comparison), plus a
// 3-D far outlier whose cell coordinates are clamped.
TEST(cluster_dbscan, lattice_at_exactly_eps_equals_brute_force) {
  std::vector<v2> p2;
  std::vector<v3> p3;
  doorgeom::random_engine rng(17);
  for (int x = 0; x < 12; ++x)
    for (int y = 0; y < 9; ++y) {
      if (rng.uniform01() < 0.3) continue;  // holes, so that some points are border or noise
      p2.emplace_back(x, y);
      for (int z = 0; z < 5; ++z)
        if (rng.uniform01() < 0.6) p3.emplace_back(x, y, z);
    }
  p3.emplace_back(-3e12, 4e12, 1e13);
  for (std::size_t min_pts : {2, 3, 4, 5, 7}) {
    const auto g2 = doorgeom::dbscan_points(p2, {1.0, min_pts});
    EXPECT_EQ(g2.labels, doorgeom::dbscan_points_brute_force(p2, {1.0, min_pts}).labels);
    EXPECT_EQ(g2.is_core, doorgeom::dbscan_points_brute_force(p2, {1.0, min_pts}).is_core);
    const auto g3 = doorgeom::dbscan_points(p3, {1.0, min_pts});
    EXPECT_EQ(g3.labels, doorgeom::dbscan_points_brute_force(p3, {1.0, min_pts}).labels);
    EXPECT_EQ(g3.is_core, doorgeom::dbscan_points_brute_force(p3, {1.0, min_pts}).is_core);
    EXPECT_GT(g3.cluster_count, 0u);
  }
}

TEST(cluster_dbscan, workspace_reuse_and_far_outliers) {
  auto pts = blobs<double, 2>(200, 9);
  pts.push_back(v2(1e15, -1e15));  // absurd extent: clamped cells, still exact
  doorgeom::point_dbscan_workspace<double, 2> ws;
  doorgeom::dbscan_result a, b;
  doorgeom::dbscan_points(pts, {0.7, 4}, ws, a);
  doorgeom::dbscan_points(pts, {0.7, 4}, ws, b);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.labels, doorgeom::dbscan_points_brute_force(pts, {0.7, 4}).labels);
  EXPECT_EQ(a.labels.back(), dbscan_noise);
}

TEST(cluster_dbscan, permutation_keeps_the_core_partition) {
  const auto pts = blobs<double, 3>(400, 5);
  const auto r = doorgeom::dbscan_points(pts, {1.0, 5});
  std::vector<std::size_t> perm(pts.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  doorgeom::random_engine rng(3);
  rng.shuffle(perm.begin(), perm.end());
  std::vector<v3> q;
  for (const auto i : perm) q.push_back(pts[i]);
  const auto s = doorgeom::dbscan_points(q, {1.0, 5});
  std::map<int, int> map;  // label in r -> label in s, must be a bijection on core points
  for (std::size_t k = 0; k < perm.size(); ++k) {
    const std::size_t i = perm[k];
    ASSERT_EQ(r.is_core[i], s.is_core[k]);
    if (!r.is_core[i]) continue;
    auto [it, fresh] = map.emplace(r.labels[i], s.labels[k]);
    ASSERT_EQ(it->second, s.labels[k]);
    (void)fresh;
  }
  EXPECT_EQ(r.cluster_count, s.cluster_count);
}

TEST(cluster_dbscan, generic_query_with_a_custom_metric) {
  // Chebyshev distance on integers through the brute-force query: 0..4 and 10..12 at eps 1.
  const std::vector<int> x{0, 1, 2, 3, 4, 10, 11, 12, 20};
  auto q = doorgeom::make_brute_force_query(
      x.size(), 1.0, [&](std::size_t i, std::size_t j) { return std::abs(x[i] - x[j]); },
      [](std::size_t) { return true; });
  const auto r = doorgeom::dbscan(q, 2);
  EXPECT_EQ(r.labels, (std::vector<int>{0, 0, 0, 0, 0, 1, 1, 1, dbscan_noise}));
}
}  // namespace

// The precomputed neighbour graph gives the labels of the query it was built from, including an
// item that is not its own neighbour (a brute-force query reports no invalid item, not even to
// itself) and a repeated self report; rebuilding reuses it.
TEST(cluster_dbscan, precomputed_neighbours_equal_their_query) {
  auto pts = blobs<double, 2>(300, 21);
  pts[7] = v2(std::nan(""), 0);  // invalid: never its own neighbour
  auto q = doorgeom::make_brute_force_query(
      pts.size(), 0.6, [&](std::size_t i, std::size_t j) { return (pts[i] - pts[j]).norm(); },
      [&](std::size_t i) { return doorgeom::all_finite(pts[i]); });
  doorgeom::precomputed_neighbours g;
  for (int round = 0; round < 2; ++round) {
    g.build(pts.size(), [&](std::size_t i, auto&& visit) {
      q.for_each_neighbour(i, [&](std::size_t j) {
        if (j >= i) visit(j);
        if (j == i) visit(j);  // reported twice: counted once
        return true;
      });
    });
    for (std::size_t min_pts : {1, 3, 6}) {
      const auto direct = doorgeom::dbscan(q, min_pts);
      const auto graph = doorgeom::dbscan(g, min_pts);
      EXPECT_EQ(direct.labels, graph.labels);
      EXPECT_EQ(direct.is_core, graph.is_core);
      EXPECT_EQ(graph.labels[7], dbscan_noise);
    }
  }
  EXPECT_EQ(g.size(), pts.size());
}

}  // namespace test_cluster_dbscan
