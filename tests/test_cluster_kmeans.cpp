// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <doorgeom/cluster/kmeans.hpp>
#include <doorgeom/core/random.hpp>

#include "allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cluster_kmeans {

namespace {
using namespace doorgeom;

std::vector<float> two_blobs(std::uint64_t seed, std::size_t n) {
  random_engine rng(seed);
  std::vector<float> v;
  for (std::size_t i = 0; i < n; ++i) {
    const bool a = i % 3 != 0;
    v.push_back(static_cast<float>((a ? 200.0 : 40.0) + rng.normal(0.0, 5.0)));
    v.push_back(static_cast<float>((a ? 30.0 : 90.0) + rng.normal(0.0, 5.0)));
    v.push_back(static_cast<float>((a ? 60.0 : 160.0) + rng.normal(0.0, 5.0)));
  }
  return v;
}

TEST(ClusterKmeans, FindsTwoDominantColours) {
  const std::vector<float> v = two_blobs(1, 600);
  const kmeans_result r = kmeans({v.data(), 600, 3});
  ASSERT_EQ(r.clusters(), 2u);
  const int big = r.largest();
  EXPECT_EQ(r.counts[static_cast<std::size_t>(big)], 400u);
  EXPECT_NEAR(r.centres[static_cast<std::size_t>(big) * 3 + 0], 200.0, 1.5);
  EXPECT_NEAR(r.centres[static_cast<std::size_t>(1 - big) * 3 + 2], 160.0, 1.5);
  for (std::size_t i = 0; i < 600; ++i) EXPECT_EQ(r.labels[i] == big, i % 3 != 0);
}

TEST(ClusterKmeans, DeterministicUnderASeed) {
  const std::vector<float> v = two_blobs(2, 300);
  kmeans_params p;
  p.k = 4;
  p.seed = 9;
  const kmeans_result a = kmeans({v.data(), 300, 3}, p), b = kmeans({v.data(), 300, 3}, p);
  EXPECT_EQ(a.centres, b.centres);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.cost, b.cost);
  p.seed = 10;
  const kmeans_result c = kmeans({v.data(), 300, 3}, p);
  EXPECT_EQ(c.clusters(), 4u);  // other seeds may split differently, but are just as valid
}

TEST(ClusterKmeans, LloydStepsLowerTheCost) {
  const std::vector<float> v = two_blobs(3, 200);
  kmeans_params p;
  p.k = 3;
  p.max_iterations = 1;
  const double c1 = kmeans({v.data(), 200, 3}, p).cost;
  p.max_iterations = 50;
  const kmeans_result r = kmeans({v.data(), 200, 3}, p);
  EXPECT_LE(r.cost, c1);
  // every point is with its nearest centre
  for (std::size_t i = 0; i < 200; ++i) {
    double best = 1e300;
    int bc = -1;
    for (std::size_t c = 0; c < r.clusters(); ++c) {
      double d = 0;
      for (int k = 0; k < 3; ++k) {
        const double e =
            v[i * 3 + static_cast<std::size_t>(k)] - r.centres[c * 3 + static_cast<std::size_t>(k)];
        d += e * e;
      }
      if (d < best) {
        best = d;
        bc = static_cast<int>(c);
      }
    }
    EXPECT_EQ(r.labels[i], bc);
  }
}

TEST(ClusterKmeans, DegenerateData) {
  const kmeans_result e = kmeans({nullptr, 0, 3});
  EXPECT_EQ(e.clusters(), 0u);
  std::vector<float> same(30, 5.0f);
  const kmeans_result s = kmeans({same.data(), 10, 3});
  EXPECT_EQ(s.clusters(), 1u);  // fewer distinct points than k
  EXPECT_EQ(s.counts[0], 10u);
  std::vector<float> one{1, 2, 3};
  EXPECT_EQ(kmeans({one.data(), 1, 3}).clusters(), 1u);
  std::vector<float> bad{1, std::nanf(""), 3};
  EXPECT_THROW((void)kmeans({bad.data(), 1, 3}), invalid_argument);
  kmeans_params p;
  p.k = 0;
  EXPECT_THROW((void)kmeans({one.data(), 1, 3}, p), invalid_argument);
  p = {};
  p.tolerance = -1;
  EXPECT_THROW((void)kmeans({one.data(), 1, 3}, p), invalid_argument);
}

TEST(ClusterKmeans, WarmCallAllocatesNothing) {
  const std::vector<float> v = two_blobs(4, 100);
  kmeans_workspace ws;
  kmeans_result out;
  kmeans({v.data(), 100, 3}, {}, ws, out);
  test::count_allocations scope;
  kmeans({v.data(), 100, 3}, {}, ws, out);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace

}  // namespace test_cluster_kmeans
