// SPDX-License-Identifier: BSD-3-Clause
// RANSAC line prototypes (thesis §4.2.5): the generic loop's control flow on a mock model, the
// orientation-free line model (a vertical cluster fits as well as a horizontal one -- the case
// scikit-learn's RANSACRegressor fails on), the TLS refit, prototype extent and length filter,
// degenerate input and bad parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include <doorgeom/core/random.hpp>
#include <doorgeom/segments/ransac_line.hpp>

#include "support/fragmented_lines.hpp"

namespace {
using doorgeom::segment2d;
using doorgeom::vec2;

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
  bool fit_minimal(const std::size_t* s, model_type& out) const {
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
  bool refit(const std::size_t*, std::size_t count, model_type& out) const {
    ++refits;
    refit_count = count;
    return out == 1;
  }
};

TEST(segments_ransac_line, required_iterations_formula) {
  using doorgeom::ransac_required_iterations;
  // ceil(log(0.01) / log(1 - 0.25)) = ceil(16.008) = 17
  EXPECT_EQ(ransac_required_iterations(0.5, 2, 0.99), 17u);
  EXPECT_EQ(ransac_required_iterations(0.5, 2, 0.999), 25u);
  EXPECT_EQ(ransac_required_iterations(1.0, 2, 0.99), 0u);
  EXPECT_EQ(ransac_required_iterations(0.0, 2, 0.99), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(ransac_required_iterations(0.5, 2, 1.0), std::numeric_limits<std::size_t>::max());
}

TEST(segments_ransac_line, mock_model_control_flow) {
  doorgeom::ransac_workspace ws;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    mock_model m;
    doorgeom::ransac_params p;
    p.seed = seed;
    const auto r = doorgeom::ransac(m, p, ws);
    ASSERT_TRUE(r.success);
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
    const auto r = doorgeom::ransac(m, p, ws);
    EXPECT_EQ(r.iterations, 25u);
  }
  {  // min_iterations raises the bound.
    mock_model m;
    doorgeom::ransac_params p;
    p.min_iterations = 40;
    EXPECT_EQ(doorgeom::ransac(m, p, ws).iterations, 40u);
  }
  {  // No good model: every sample is its own model with 2 inliers, w = 0.02, N ~ 11500 > cap.
    mock_model m;
    m.good = 0;
    doorgeom::ransac_params p;
    p.max_iterations = 300;
    const auto r = doorgeom::ransac(m, p, ws);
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
    const auto r = doorgeom::ransac(m, p, ws);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.iterations, 50u);
  }
  {  // Fewer items than a sample: no iteration at all.
    mock_model m;
    m.n = 1;
    const auto r = doorgeom::ransac(m, doorgeom::ransac_params{}, ws);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.iterations, 0u);
    EXPECT_EQ(m.fits, 0u);
  }
}

TEST(segments_ransac_line, bad_parameters_throw_naming_them) {
  mock_model m;
  doorgeom::ransac_workspace ws;
  auto message = [&](doorgeom::ransac_params p) -> std::string {
    try {
      (void)doorgeom::ransac(m, p, ws);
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
  const std::vector<segment2d> segs{segment2d(0, 0, 50, 0)};
  doorgeom::line_prototype_params lp;
  lp.point_spacing = 0;
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0}, lp), std::invalid_argument);
  lp = {};
  lp.min_length = -1;
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0}, lp), std::invalid_argument);
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0, 0}), std::invalid_argument);
}

using doorgeom_test::ransac_cluster_at;

double angle_error_deg(const doorgeom::line2d& l, double deg) {
  const double r = deg * 3.14159265358979323846 / 180;
  const double c = std::abs(l.direction.dot(vec2<double>(std::cos(r), std::sin(r))));
  return std::acos(std::min(1.0, c)) * 180 / 3.14159265358979323846;
}

TEST(segments_ransac_line, vertical_cluster_fits_as_well_as_horizontal) {
  doorgeom::line_prototype_workspace<double> ws;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    double err[2], len[2];
    const double angles[2] = {0.0, 90.0};
    for (int k = 0; k < 2; ++k) {
      const auto segs = ransac_cluster_at(angles[k], seed);
      const std::vector<int> labels(segs.size(), 0);
      doorgeom::line_prototype_params p;
      p.ransac.seed = seed;
      const auto protos = doorgeom::line_prototypes(segs, labels, p, ws);
      ASSERT_EQ(protos.size(), 1u);
      err[k] = angle_error_deg(protos[0].fitted, angles[k]);
      len[k] = doorgeom::length(protos[0].seg);
      EXPECT_LT(err[k], 0.3) << "seed " << seed << " angle " << angles[k];
      EXPECT_NEAR(len[k], 300, 6) << "seed " << seed;
      EXPECT_EQ(protos[0].cluster, 0);
    }
    // Exactly x = const for the vertical case: the model has no preferred axis.
    EXPECT_NEAR(err[1], err[0], 0.2);
  }
  // A perfectly vertical cluster (the case y = f(x) regression cannot represent).
  const std::vector<segment2d> vert{segment2d(50, 10, 50, 60), segment2d(50, 70, 50, 150)};
  const auto p = doorgeom::line_prototypes(vert, {0, 0});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(std::abs(p[0].fitted.direction.y()), 1.0, 1e-12);
  EXPECT_NEAR(std::min(p[0].seg.a.y(), p[0].seg.b.y()), 10, 1e-9);
  EXPECT_NEAR(std::max(p[0].seg.a.y(), p[0].seg.b.y()), 150, 1e-9);
  EXPECT_NEAR(p[0].seg.a.x(), 50, 1e-9);
}

TEST(segments_ransac_line, refit_is_total_least_squares_of_the_inliers) {
  const auto segs = ransac_cluster_at(37, 4);
  std::vector<vec2<double>> pts;
  for (const auto& s : segs) doorgeom::interpolate_segment(s, 1.0, pts);
  const doorgeom::line_model<double> model{pts.data(), pts.size()};
  doorgeom::ransac_workspace ws;
  doorgeom::ransac_params p;
  p.seed = 9;
  const auto r = doorgeom::ransac(model, p, ws);
  ASSERT_TRUE(r.success);
  ASSERT_TRUE(r.converged);
  // Reference TLS: eigenvector of the largest eigenvalue of the inliers' covariance.
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto i : r.inliers) c += pts[i];
  c /= double(r.inliers.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto i : r.inliers) cov += (pts[i] - c) * (pts[i] - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const Eigen::Vector2d dir = es.eigenvectors().col(1);
  EXPECT_NEAR(std::abs(dir.dot(r.model.direction)), 1.0, 1e-12);
  EXPECT_NEAR((r.model.point - c).norm(), 0.0, 1e-9);
  EXPECT_NEAR(r.model.direction.norm(), 1.0, 1e-12);
  // Every inlier is within the threshold, every other point beyond it.
  std::vector<std::uint8_t> in(pts.size(), 0);
  for (const auto i : r.inliers) in[i] = 1;
  for (std::size_t i = 0; i < pts.size(); ++i)
    EXPECT_EQ(model.residual(r.model, i) <= p.inlier_threshold, bool(in[i]));
}

TEST(segments_ransac_line, seeded_and_deterministic) {
  const auto segs = ransac_cluster_at(12, 2);
  const std::vector<int> labels(segs.size(), 0);
  doorgeom::line_prototype_params p;
  p.ransac.seed = 77;
  const auto a = doorgeom::line_prototypes(segs, labels, p);
  const auto b = doorgeom::line_prototypes(segs, labels, p);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].seg.a, b[0].seg.a);
  EXPECT_EQ(a[0].seg.b, b[0].seg.b);
  EXPECT_EQ(a[0].iterations, b[0].iterations);
}

TEST(segments_ransac_line, interpolation_is_proportional_to_length) {
  std::vector<vec2<double>> pts;
  doorgeom::interpolate_segment(segment2d(0, 0, 10, 0), 1.0, pts);
  EXPECT_EQ(pts.size(), 11u);
  pts.clear();
  doorgeom::interpolate_segment(segment2d(0, 0, 100, 0), 1.0, pts);
  EXPECT_EQ(pts.size(), 101u);
  pts.clear();
  doorgeom::interpolate_segment(segment2d(0, 0, 0.2, 0), 1.0, pts);  // at least both endpoints
  EXPECT_EQ(pts.size(), 2u);
  pts.clear();
  doorgeom::interpolate_segment(segment2d(3, 3, 3, 3), 1.0, pts);  // zero length: its point
  EXPECT_EQ(pts.size(), 1u);
  pts.clear();
  doorgeom::interpolate_segment(segment2d(std::nan(""), 3, 3, 3), 1.0, pts);  // NaN: nothing
  EXPECT_EQ(pts.size(), 0u);
}

TEST(segments_ransac_line, several_clusters_noise_short_and_degenerate) {
  std::vector<segment2d> segs;
  std::vector<int> labels;
  for (const auto& s : ransac_cluster_at(0, 1)) segs.push_back(s), labels.push_back(2);   // long
  for (const auto& s : ransac_cluster_at(90, 2)) segs.push_back(s), labels.push_back(0);  // long
  segs.emplace_back(5, 5, 15, 5), labels.push_back(1);    // 10 px: below min_length 20
  segs.emplace_back(7, 7, 7, 7), labels.push_back(3);     // one point: no line
  segs.emplace_back(0, 0, 500, 0), labels.push_back(-1);  // noise: ignored
  const auto p = doorgeom::line_prototypes(segs, labels);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].cluster, 0);
  EXPECT_EQ(p[1].cluster, 2);
  EXPECT_LT(angle_error_deg(p[0].fitted, 90), 0.5);
  EXPECT_LT(angle_error_deg(p[1].fitted, 0), 0.5);
  EXPECT_TRUE(doorgeom::line_prototypes(std::vector<segment2d>{}, {}).empty());
  EXPECT_TRUE(doorgeom::line_prototypes(segs, std::vector<int>(segs.size(), -1)).empty());
  doorgeom::line_prototype_params keep_short;
  keep_short.min_length = 0;
  EXPECT_EQ(doorgeom::line_prototypes(segs, labels, keep_short).size(), 3u);
  // Duplicated segments: a cluster of identical copies gives that segment back.
  const std::vector<segment2d> dup(4, segment2d(10, 10, 110, 10));
  const auto d = doorgeom::line_prototypes(dup, {0, 0, 0, 0});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(doorgeom::length(d[0].seg), 100, 1e-9);
}

TEST(segments_ransac_line, float_instantiation) {
  std::vector<doorgeom::segment2f> segs;
  for (const auto& s : ransac_cluster_at(90, 3)) segs.push_back(s.cast<float>());
  const auto p = doorgeom::line_prototypes(segs, std::vector<int>(segs.size(), 0));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(std::abs(p[0].fitted.direction.y()), 1.0f, 1e-4f);
}
}  // namespace
