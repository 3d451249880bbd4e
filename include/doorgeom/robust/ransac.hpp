// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// RANSAC (Fischler and Bolles 1981): one seeded, adaptive loop over an estimator, used by every
/// robust fit in doorgeom (line prototypes of the monocular-depth thesis §4.2.5, the leaf plane
/// and the frame lines of door-leaf-detection-3d-sensor §III-C).
///
/// The estimator concept (a mock estimator in tests/test_robust_ransac.cpp checks the control
/// flow against it):
/// \code
/// struct my_estimator {
///   using model_type = ...;                         // the estimated model
///   static constexpr std::size_t sample_size = 2;   // minimal sample size s
///   std::size_t size() const;                       // number of data items n
///   // Fit to `sample_size` distinct item indices; false = degenerate sample.
///   bool fit_minimal(const doorgeom::index_t* sample, model_type& out) const;
///   double residual(const model_type& m, std::size_t i) const;  // inlier when <= threshold
///   // Refit to `count` inlier indices; false = keep the current model.
///   bool refit(const doorgeom::index_t* inliers, std::size_t count, model_type& out) const;
/// };
/// \endcode
/// Control flow: iteration k draws a minimal sample uniformly (random_engine::sample_distinct),
/// fits it (a degenerate sample still counts as an iteration), counts the items whose residual is
/// at most `inlier_threshold` and keeps the model with the most (ties: the earlier one). Whenever
/// the best count grows to w n, the required number of iterations becomes
/// N = ceil(log(1 - p) / log(1 - w^s)) (p = confidence), clamped to [min_iterations,
/// max_iterations]; the loop stops after N iterations (confidence 1: always max_iterations). The
/// best model is then refitted on its inliers and the inliers recounted under the refit, repeated
/// until the inlier set no longer changes or `refit_rounds` refits were made. A refit that keeps
/// no inlier, or (with `refit_keeps_count`) fewer inliers than the model it refines, is discarded
/// and ends the refinement. When `converged`, the model is exactly the refit of its inliers.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

/// RANSAC control parameters. The defaults follow scikit-learn's RANSACRegressor (the thesis'
/// implementation, §4.2.5) except max_iterations (1000 instead of 100: the adaptive bound stops
/// far earlier on clean data anyway).
struct ransac_params {
  double inlier_threshold = 1.0;      ///< residual <= this is an inlier (unit of the residual); > 0
  double confidence = 0.99;           ///< p: probability of one all-inlier sample; (0, 1]
  std::size_t max_iterations = 1000;  ///< hard cap on the samples drawn; in [1, 10^8]
  std::size_t min_iterations = 1;     ///< samples drawn even when the adaptive bound is lower
  std::size_t refit_rounds = 4;       ///< refit-and-recount rounds on the inliers; <= 100
  bool refit_keeps_count = false;     ///< discard a refit that has fewer inliers than its model
  std::uint64_t seed = 0;             ///< seed of doorgeom::random_engine

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(inlier_threshold) && inlier_threshold > 0,
                   "ransac_params.inlier_threshold must be finite and > 0");
    DOORGEOM_CHECK(confidence > 0 && confidence <= 1, "ransac_params.confidence must be in (0, 1]");
    DOORGEOM_CHECK(max_iterations >= 1 && max_iterations <= 100'000'000,
                   "ransac_params.max_iterations must be in [1, 10^8]");
    DOORGEOM_CHECK(min_iterations <= max_iterations,
                   "ransac_params.min_iterations must be <= max_iterations");
    DOORGEOM_CHECK(refit_rounds <= 100, "ransac_params.refit_rounds must be <= 100");
  }
};

/// Outcome of a RANSAC run.
template <class Model>
struct ransac_result {
  Model model{};                        ///< the best model after refinement (valid when found)
  std::vector<index_t> inliers;         ///< items with residual <= threshold under `model`
  std::size_t sample_inliers = 0;       ///< inliers of the best minimal-sample model
  std::size_t iterations = 0;           ///< samples drawn
  std::size_t required_iterations = 0;  ///< the final adaptive bound N
  std::size_t refits = 0;               ///< refits accepted
  bool converged = false;               ///< the last refit kept the inlier set
  bool found = false;                   ///< false: fewer items than a sample, or no model

  void clear() {
    model = Model{};
    inliers.clear();
    sample_inliers = iterations = required_iterations = refits = 0;
    converged = found = false;
  }
};

/// N = ceil(log(1 - p) / log(1 - w^s)) for inlier ratio w, sample size s, confidence p, before
/// clamping; SIZE_MAX when no finite bound exists (w^s == 0 or p == 1), 0 when w == 1.
inline std::size_t ransac_required_iterations(double inlier_ratio, std::size_t sample_size,
                                              double confidence) noexcept {
  const double ws = std::pow(inlier_ratio, double(sample_size));
  if (!(ws > 0) || !(confidence < 1)) return std::numeric_limits<std::size_t>::max();
  if (ws >= 1) return 0;
  const double n = std::ceil(std::log(1 - confidence) / std::log1p(-ws));
  if (!(n < 1e18)) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(std::max(0.0, n));
}

/// Caller-owned scratch memory for ransac.
struct ransac_workspace {
  std::vector<index_t> previous;
};

/// RANSAC drawing from a caller's engine (several fits that share one stream). Clears `out`.
/// Throws on a bad parameter (naming it) or an estimator with more than 2^32 - 1 items.
template <class Estimator>
void ransac(const Estimator& est, const ransac_params& params, random_engine& rng,
            ransac_workspace& ws, ransac_result<typename Estimator::model_type>& out) {
  params.validate();
  using model_type = typename Estimator::model_type;
  constexpr std::size_t s = Estimator::sample_size;
  static_assert(s >= 1, "doorgeom: an estimator's sample_size must be >= 1");
  out.clear();
  const std::size_t n = est.size();
  DOORGEOM_CHECK(n < std::numeric_limits<index_t>::max(),
                 "ransac: the estimator must have fewer than 2^32 - 1 items");
  if (n < s) return;
  index_t sample[s];
  std::size_t best_count = 0;
  model_type best{}, candidate{};
  std::size_t required = params.max_iterations;
  while (out.iterations < required) {
    ++out.iterations;
    rng.sample_distinct(n, s, sample);
    if (!est.fit_minimal(sample, candidate)) continue;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (est.residual(candidate, i) <= params.inlier_threshold) ++count;
    if (count > best_count) {
      best_count = count;
      best = candidate;
      const std::size_t need =
          ransac_required_iterations(double(count) / double(n), s, params.confidence);
      required = std::clamp(need, params.min_iterations, params.max_iterations);
    }
  }
  out.required_iterations = required;
  out.sample_inliers = best_count;
  if (best_count == 0) return;
  const auto collect = [&](const model_type& m, std::vector<index_t>& into) {
    into.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (est.residual(m, i) <= params.inlier_threshold) into.push_back(static_cast<index_t>(i));
  };
  collect(best, out.inliers);
  for (std::size_t round = 0; round < params.refit_rounds; ++round) {
    model_type refined = best;
    if (!est.refit(out.inliers.data(), out.inliers.size(), refined)) break;
    ws.previous.swap(out.inliers);
    collect(refined, out.inliers);
    if (out.inliers.empty() ||
        (params.refit_keeps_count && out.inliers.size() < ws.previous.size())) {
      out.inliers.swap(ws.previous);
      break;
    }
    best = refined;
    ++out.refits;
    if (out.inliers == ws.previous) {
      out.converged = true;
      break;
    }
  }
  out.model = best;
  out.found = !out.inliers.empty();
}

/// RANSAC with its own engine seeded by params.seed. Clears `out`; allocates only while `out` and
/// `ws` grow.
template <class Estimator>
void ransac(const Estimator& est, const ransac_params& params, ransac_workspace& ws,
            ransac_result<typename Estimator::model_type>& out) {
  random_engine rng(params.seed);
  ransac(est, params, rng, ws, out);
}

/// RANSAC, by value.
template <class Estimator>
[[nodiscard]] ransac_result<typename Estimator::model_type> ransac(
    const Estimator& est, const ransac_params& params = {}) {
  ransac_workspace ws;
  ransac_result<typename Estimator::model_type> out;
  ransac(est, params, ws, out);
  return out;
}

}  // namespace doorgeom
