// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/eval/cluster_metrics.hpp: pair-counting precision/recall/F1 on hand-computed cases,
// noise handling, the empty-denominator convention, and a brute-force O(n^2) reference.
#include <gtest/gtest.h>

#include <doorgeom/core/random.hpp>
#include <doorgeom/eval/cluster_metrics.hpp>

#include <cstdint>
#include <vector>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_eval_cluster_metrics {

namespace {
doorgeom::pair_counts brute_force(const std::vector<int>& p, const std::vector<int>& t) {
  doorgeom::pair_counts c;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const bool sp = p[i] >= 0 && p[i] == p[j];
      const bool st = t[i] >= 0 && t[i] == t[j];
      c.predicted_pairs += sp;
      c.truth_pairs += st;
      c.true_positive_pairs += sp && st;
    }
  return c;
}
}  // namespace

TEST(eval_cluster_metrics, pairs_of) {
  EXPECT_EQ(doorgeom::detail::pairs_of(0), 0u);
  EXPECT_EQ(doorgeom::detail::pairs_of(1), 0u);
  EXPECT_EQ(doorgeom::detail::pairs_of(2), 1u);
  EXPECT_EQ(doorgeom::detail::pairs_of(5), 10u);
  EXPECT_EQ(doorgeom::detail::pairs_of(100000), 4999950000u);
  const std::vector<int> runs{1, 1, 1, 2, 3, 3};
  EXPECT_EQ(doorgeom::detail::sum_pairs_of_runs(runs.begin(), runs.end(), [](int v) { return v; }),
            4u);
}

TEST(eval_cluster_metrics, hand_computed_case) {
  // Predicted {0,1} {2,3,4}; truth {0,1,2} {3,4}. Pairs together: predicted 1 + 3 = 4, truth
  // 3 + 1 = 4, both: (0,1) and (3,4) = 2.
  const std::vector<int> pred{0, 0, 1, 1, 1}, truth{0, 0, 0, 1, 1};
  const auto c = doorgeom::count_pairs(pred, truth);
  EXPECT_EQ(c.true_positive_pairs, 2u);
  EXPECT_EQ(c.predicted_pairs, 4u);
  EXPECT_EQ(c.truth_pairs, 4u);
  const auto s = doorgeom::pair_scores(pred, truth);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_DOUBLE_EQ(s.recall, 0.5);
  EXPECT_DOUBLE_EQ(s.f1, 0.5);
  // Asymmetric case: predicted {0,1,2,3} {4}; truth {0,1} {2,3} {4}:
  // predicted pairs 6, truth pairs 2, both 2 -> P = 1/3, R = 1, F1 = 0.5.
  const auto a = doorgeom::pair_scores({7, 7, 7, 7, 8}, {0, 0, 1, 1, 2});
  EXPECT_DOUBLE_EQ(a.precision, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.recall, 1.0);
  EXPECT_DOUBLE_EQ(a.f1, 0.5);
  // Swapping the roles swaps precision and recall.
  const auto b = doorgeom::pair_scores({0, 0, 1, 1, 2}, {7, 7, 7, 7, 8});
  EXPECT_DOUBLE_EQ(b.precision, 1.0);
  EXPECT_DOUBLE_EQ(b.recall, 1.0 / 3.0);
}

TEST(eval_cluster_metrics, label_values_do_not_matter) {
  const auto s = doorgeom::pair_scores({5, 5, 9, 9, 9, 1000}, {1, 1, 0, 0, 0, 3});
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.f1, 1.0);
}

TEST(eval_cluster_metrics, empty_denominators) {
  // Nothing together in the prediction: precision 1 by convention, recall 0, F1 0.
  const auto single = doorgeom::pair_scores({0, 1, 2, 3}, {0, 0, 0, 0});
  EXPECT_EQ(single.precision, 1.0);
  EXPECT_EQ(single.recall, 0.0);
  EXPECT_EQ(single.f1, 0.0);
  // Nothing together in the truth: recall 1, precision 0.
  const auto merged = doorgeom::pair_scores({0, 0, 0}, {0, 1, 2});
  EXPECT_EQ(merged.precision, 0.0);
  EXPECT_EQ(merged.recall, 1.0);
  EXPECT_EQ(merged.f1, 0.0);
  // No pairs anywhere (also: no items): all 1.
  for (const auto& s : {doorgeom::pair_scores({}, {}), doorgeom::pair_scores({3}, {4}),
                        doorgeom::pair_scores({0, 1}, {0, 1})}) {
    EXPECT_EQ(s.precision, 1.0);
    EXPECT_EQ(s.recall, 1.0);
    EXPECT_EQ(s.f1, 1.0);
  }
  EXPECT_EQ(doorgeom::count_pairs({}, {}).predicted_pairs, 0u);
}

TEST(eval_cluster_metrics, noise_items_never_pair) {
  // Any negative label is noise: a singleton, whatever its value.
  const auto c = doorgeom::count_pairs({-1, -1, 0, 0}, {0, 0, 0, 0});
  EXPECT_EQ(c.predicted_pairs, 1u);
  EXPECT_EQ(c.truth_pairs, 6u);
  EXPECT_EQ(c.true_positive_pairs, 1u);
  const auto s = c.scores();
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0 / 6.0);
  // Noise in both with different negative values; noise items agreeing is not a pair.
  const auto d = doorgeom::count_pairs({-1, -7, 2, 2, -1}, {-3, -3, 5, 5, -1});
  EXPECT_EQ(d.predicted_pairs, 1u);
  EXPECT_EQ(d.truth_pairs, 1u);
  EXPECT_EQ(d.true_positive_pairs, 1u);
  const auto all_noise = doorgeom::pair_scores({-1, -1, -1}, {-2, -2, -2});
  EXPECT_EQ(all_noise.precision, 1.0);
  EXPECT_EQ(all_noise.recall, 1.0);
}

TEST(eval_cluster_metrics, length_mismatch_throws) {
  EXPECT_THROW((void)doorgeom::count_pairs({0, 1}, {0}), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::pair_scores({}, {0}), doorgeom::invalid_argument);
}

TEST(eval_cluster_metrics, equals_brute_force_on_random_labelings) {
  doorgeom::random_engine rng(404);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = rng.uniform_index(60);
    const auto k = std::int64_t(1 + rng.uniform_index(6));
    std::vector<int> p(n), t(n);
    for (std::size_t i = 0; i < n; ++i) {
      p[i] = int(rng.uniform_int(-1, k));  // -1 is noise
      t[i] = int(rng.uniform_int(-2, k));
    }
    const auto fast = doorgeom::count_pairs(p, t), ref = brute_force(p, t);
    ASSERT_EQ(fast.true_positive_pairs, ref.true_positive_pairs) << "trial " << trial;
    ASSERT_EQ(fast.predicted_pairs, ref.predicted_pairs) << "trial " << trial;
    ASSERT_EQ(fast.truth_pairs, ref.truth_pairs) << "trial " << trial;
    const auto s = doorgeom::pair_scores(p, t), r = ref.scores();
    EXPECT_EQ(s.precision, r.precision);
    EXPECT_EQ(s.recall, r.recall);
    EXPECT_EQ(s.f1, r.f1);
    EXPECT_GE(s.f1, 0.0);
    EXPECT_LE(s.f1, 1.0);
  }
}

}  // namespace test_eval_cluster_metrics
