// SPDX-License-Identifier: BSD-3-Clause
// robust/ransac.hpp: the one RANSAC loop's control flow on a mock estimator (adaptive bound,
// min / max iterations, degenerate samples, refit rounds, refit_keeps_count, a shared engine),
// and its parameter checks.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include <doorgeom/core/random.hpp>
#include <doorgeom/robust/ransac.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_robust_ransac {

namespace {
using doorgeom::index_t;

// Mock model: items 0..good-1 are "inliers". A sample made only of inliers fits the good model
// (all `good` items are inliers of it); any other sample fits a model whose only inliers are the
// sample itself. Samples containing item `degenerate` are degenerate. Counts the calls.
struct mock_model {
  using model_type = int;  // 1 = good, 0 = bad (inliers: the sample)
  static constexpr std::size_t sample_size = 2;
  std::size_t n = 100, good = 50, degenerate = 1000;
  mutable std::size_t fits = 0, refits = 0, refit_count = 0;
  mutable std::size_t last_sample[2] = {0, 0};

  std::size_t size() const { return n; }
  bool fit_minimal(const index_t* s, model_type& out) const {
    ++fits;
    last_sample[0] = s[0];
    last_sample[1] = s[1];
    if (s[0] == degenerate || s[1] == degenerate) return false;
    out = (s[0] < good && s[1] < good) ? 1 : 0;
    return true;
  }
  double residual(const model_type& m, std::size_t i) const {
    if (m == 1) return i < good ? 0.0 : 5.0;
    return (i == last_sample[0] || i == last_sample[1]) ? 0.0 : 5.0;
  }
  bool refit(const index_t*, std::size_t count, model_type& out) const {
    ++refits;
    refit_count = count;
    return out == 1;
  }
};

doorgeom::ransac_result<int> ransac_of(const mock_model& m, const doorgeom::ransac_params& p,
                                       doorgeom::ransac_workspace& ws) {
  doorgeom::ransac_result<int> r;
  doorgeom::ransac(m, p, ws, r);
  return r;
}

TEST(robust_ransac, required_iterations_formula) {
  using doorgeom::ransac_required_iterations;
  // ceil(log(0.01) / log(1 - 0.25)) = ceil(16.008) = 17
  EXPECT_EQ(ransac_required_iterations(0.5, 2, 0.99), 17u);
  EXPECT_EQ(ransac_required_iterations(0.5, 2, 0.999), 25u);
  EXPECT_EQ(ransac_required_iterations(1.0, 2, 0.99), 0u);
  EXPECT_EQ(ransac_required_iterations(0.0, 2, 0.99), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(ransac_required_iterations(0.5, 2, 1.0), std::numeric_limits<std::size_t>::max());
}

TEST(robust_ransac, mock_model_control_flow) {
  doorgeom::ransac_workspace ws;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    mock_model m;
    doorgeom::ransac_params p;
    p.seed = seed;
    const auto r = ransac_of(m, p, ws);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.model, 1);
    EXPECT_EQ(r.inliers.size(), 50u);
    EXPECT_EQ(r.iterations, m.fits);
    // The bound becomes 17 once the good model (w = 0.5) is found; more only if it came later.
    EXPECT_EQ(r.required_iterations, 17u);
    EXPECT_GE(r.iterations, 17u);
    EXPECT_EQ(r.iterations == 17u, true) << "good model found late, seed " << seed;
    EXPECT_EQ(m.refit_count, 50u);
    EXPECT_TRUE(r.converged);
  }
  {  // Higher confidence, more iterations.
    mock_model m;
    doorgeom::ransac_params p;
    p.confidence = 0.999;
    const auto r = ransac_of(m, p, ws);
    EXPECT_EQ(r.iterations, 25u);
  }
  {  // min_iterations raises the bound.
    mock_model m;
    doorgeom::ransac_params p;
    p.min_iterations = 40;
    EXPECT_EQ(ransac_of(m, p, ws).iterations, 40u);
  }
  {  // No good model: every sample is its own model with 2 inliers, w = 0.02, N ~ 11500 > cap.
    mock_model m;
    m.good = 0;
    doorgeom::ransac_params p;
    p.max_iterations = 300;
    const auto r = ransac_of(m, p, ws);
    EXPECT_EQ(r.iterations, 300u);
    EXPECT_EQ(m.fits, 300u);
    EXPECT_EQ(r.inliers.size(), 2u);
    EXPECT_EQ(m.refits, 1u);  // refit refused (bad model): the sampled model is kept
  }
  {  // Degenerate samples count as iterations and never become the model.
    mock_model m;
    m.n = 2;
    m.good = 2;
    m.degenerate = 0;
    doorgeom::ransac_params p;
    p.max_iterations = 50;
    const auto r = ransac_of(m, p, ws);
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.iterations, 50u);
  }
  {  // Fewer items than a sample: no iteration at all.
    mock_model m;
    m.n = 1;
    const auto r = ransac_of(m, doorgeom::ransac_params{}, ws);
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.iterations, 0u);
    EXPECT_EQ(m.fits, 0u);
  }
}

TEST(robust_ransac, bad_parameters_throw_naming_them) {
  mock_model m;
  doorgeom::ransac_workspace ws;
  auto message = [&](doorgeom::ransac_params p) -> std::string {
    try {
      (void)ransac_of(m, p, ws);
    } catch (const doorgeom::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  doorgeom::ransac_params p;
  p.inlier_threshold = 0;
  EXPECT_NE(message(p).find("inlier_threshold"), std::string::npos);
  p = {};
  p.confidence = 0;
  EXPECT_NE(message(p).find("confidence"), std::string::npos);
  p = {};
  p.confidence = 1.5;
  EXPECT_NE(message(p).find("confidence"), std::string::npos);
  p = {};
  p.max_iterations = 0;
  EXPECT_NE(message(p).find("max_iterations"), std::string::npos);
  p = {};
  p.min_iterations = 5000;
  EXPECT_NE(message(p).find("min_iterations"), std::string::npos);
  p = {};
  p.refit_rounds = 1000;
  EXPECT_NE(message(p).find("ransac_params.refit_rounds"), std::string::npos);
  p = {};
  p.inlier_threshold = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(p).find("ransac_params.inlier_threshold"), std::string::npos);
}

// An estimator whose refit loses inliers: refit_keeps_count refuses it, the default accepts it.
struct shrinking_model {
  using model_type = int;  // inliers of model k: items [0, 50 - 10 k)
  static constexpr std::size_t sample_size = 1;
  std::size_t size() const { return 100; }
  bool fit_minimal(const index_t*, model_type& out) const {
    out = 0;
    return true;
  }
  double residual(const model_type& m, std::size_t i) const {
    return i < std::size_t(50 - 10 * m) ? 0.0 : 5.0;
  }
  bool refit(const index_t*, std::size_t, model_type& out) const {
    if (out >= 3) return false;
    ++out;
    return true;
  }
};

TEST(robust_ransac, refit_keeps_count_refuses_a_refit_that_loses_inliers) {
  doorgeom::ransac_params p;
  p.max_iterations = 5;
  doorgeom::ransac_result<int> r;
  doorgeom::ransac_workspace ws;
  doorgeom::ransac(shrinking_model{}, p, ws, r);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.model, 3);  // three refits accepted, the fourth refused by the estimator
  EXPECT_EQ(r.refits, 3u);
  EXPECT_EQ(r.inliers.size(), 20u);
  EXPECT_EQ(r.sample_inliers, 50u);
  p.refit_keeps_count = true;
  doorgeom::ransac(shrinking_model{}, p, ws, r);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.model, 0);
  EXPECT_EQ(r.refits, 0u);
  EXPECT_EQ(r.inliers.size(), 50u);
}

TEST(robust_ransac, shared_engine_continues_its_stream) {
  // Two fits drawing from one engine equal one fit seeded with the engine's state at that point.
  mock_model m;
  doorgeom::ransac_params p;
  p.seed = 5;
  doorgeom::random_engine shared(5);
  doorgeom::ransac_workspace ws;
  doorgeom::ransac_result<int> a, b, c;
  doorgeom::ransac(m, p, shared, ws, a);
  doorgeom::ransac(m, p, ws, c);
  EXPECT_EQ(a.iterations, c.iterations);  // first fit: same as seeding with p.seed
  doorgeom::random_engine copy = shared;
  doorgeom::ransac(m, p, shared, ws, b);
  mock_model m2;
  doorgeom::ransac_result<int> b2;
  doorgeom::ransac(m2, p, copy, ws, b2);
  EXPECT_EQ(b.iterations, b2.iterations);
  EXPECT_EQ(b.inliers, b2.inliers);
}

TEST(robust_ransac, by_value_overload_equals_workspace_overload) {
  mock_model m1, m2;
  doorgeom::ransac_params p;
  p.seed = 11;
  const auto r1 = doorgeom::ransac(m1, p);
  doorgeom::ransac_workspace ws;
  doorgeom::ransac_result<int> r2;
  r2.inliers.assign(7, 3);  // stale content is cleared
  doorgeom::ransac(m2, p, ws, r2);
  EXPECT_EQ(r1.inliers, r2.inliers);
  EXPECT_EQ(r1.iterations, r2.iterations);
  EXPECT_EQ(r1.found, r2.found);
}
}  // namespace

}  // namespace test_robust_ransac
