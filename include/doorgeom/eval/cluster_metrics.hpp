// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Pair-counting precision, recall and F1 of a clustering against ground truth, as used to score
/// segment clusterings (monocular-depth thesis §4.2.4, Table 4.1).
///
/// Over all unordered pairs of items: a pair is a true positive when both labelings put its two
/// items in one cluster; precision = TP / (pairs together in the prediction), recall = TP / (pairs
/// together in the truth). Negative labels mark noise; by default every noise item is its own
/// singleton cluster (so noise never forms pairs). A ratio with denominator 0 is 1, F1 is 0 when
/// precision + recall is 0 (as in detection_metrics.hpp). O(n log n), no quadratic pair loop.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/eval/detection_metrics.hpp"

namespace doorgeom {

struct pair_counts {
  std::uint64_t true_positive_pairs = 0;  ///< together in both
  std::uint64_t predicted_pairs = 0;      ///< together in the prediction
  std::uint64_t truth_pairs = 0;          ///< together in the truth
  prf scores() const noexcept {
    const double tp = double(true_positive_pairs);
    return prf::from(tp, double(predicted_pairs) - tp, double(truth_pairs) - tp);
  }
};

namespace detail {
inline std::uint64_t pairs_of(std::uint64_t n) noexcept {
  return n * (n - (n > 0)) / 2;
}

/// Sum of C(run, 2) over runs of equal keys in a sorted sequence.
template <class It, class Key>
inline std::uint64_t sum_pairs_of_runs(It first, It last, Key key) {
  std::uint64_t total = 0;
  while (first != last) {
    It run = first;
    std::uint64_t n = 0;
    while (run != last && key(*run) == key(*first)) ++run, ++n;
    total += pairs_of(n);
    first = run;
  }
  return total;
}
}  // namespace detail

/// Pair counts of `predicted` against `truth` (same length; throws otherwise).
inline pair_counts count_pairs(const std::vector<int>& predicted, const std::vector<int>& truth) {
  DOORGEOM_CHECK(predicted.size() == truth.size(),
                 "count_pairs: predicted and truth must have the same length");
  // Noise becomes a unique label below every real label (-1 - index), so it pairs with nothing.
  std::vector<std::pair<std::int64_t, std::int64_t>> lab(predicted.size());
  for (std::size_t i = 0; i < predicted.size(); ++i) {
    const auto unique = -1 - static_cast<std::int64_t>(i);
    lab[i] = {predicted[i] < 0 ? unique : predicted[i], truth[i] < 0 ? unique : truth[i]};
  }
  pair_counts c;
  std::sort(lab.begin(), lab.end());
  c.true_positive_pairs =
      detail::sum_pairs_of_runs(lab.begin(), lab.end(), [](const auto& p) { return p; });
  c.predicted_pairs =
      detail::sum_pairs_of_runs(lab.begin(), lab.end(), [](const auto& p) { return p.first; });
  std::sort(lab.begin(), lab.end(),
            [](const auto& a, const auto& b) { return a.second < b.second; });
  c.truth_pairs =
      detail::sum_pairs_of_runs(lab.begin(), lab.end(), [](const auto& p) { return p.second; });
  return c;
}

/// Pair-counting precision, recall and F1.
inline prf pair_scores(const std::vector<int>& predicted, const std::vector<int>& truth) {
  return count_pairs(predicted, truth).scores();
}

}  // namespace doorgeom
