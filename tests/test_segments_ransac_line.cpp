// SPDX-License-Identifier: BSD-3-Clause
// RANSAC line prototypes (thesis §4.2.5): the orientation-free line model (a vertical cluster fits
// as well as a horizontal one -- the case scikit-learn's RANSACRegressor fails on), the TLS refit,
// prototype extent and length filter, degenerate input and bad parameters. The RANSAC loop itself
// is tested in test_robust_ransac.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include <doorgeom/core/random.hpp>
#include <doorgeom/segments/ransac_line.hpp>

#include "support/fragmented_lines.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_segments_ransac_line {

namespace {
using doorgeom::segment2d;
using doorgeom::vec2;

TEST(segments_ransac_line, bad_parameters_throw_naming_them) {
  const std::vector<segment2d> segs{segment2d(0, 0, 50, 0)};
  doorgeom::line_prototype_params lp;
  lp.point_spacing = 0;
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0}, lp), std::invalid_argument);
  lp = {};
  lp.min_length = -1;
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0}, lp), std::invalid_argument);
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0, 0}), std::invalid_argument);
  lp = {};
  lp.point_spacing = 1e-300;  // would interpolate without bound
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0}, lp), std::invalid_argument);
  lp = {};
  lp.ransac.max_iterations = 0;  // nested params are validated too
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0}, lp), std::invalid_argument);
}

TEST(segments_ransac_line, labels_must_be_compact) {
  // A label of INT_MAX must not size a table of 2^31 entries: a clear error instead.
  const std::vector<segment2d> segs{segment2d(0, 0, 50, 0), segment2d(0, 1, 50, 1)};
  try {
    (void)doorgeom::line_prototypes(segs, {0, std::numeric_limits<int>::max()});
    FAIL() << "no exception";
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("labels must be < labels.size()"), std::string::npos);
  }
  EXPECT_THROW((void)doorgeom::line_prototypes(segs, {0, 2}), doorgeom::invalid_argument);
  EXPECT_EQ(doorgeom::line_prototypes(segs, {1, 1}).size(), 1u);  // label 1 < 2: fine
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
      std::vector<doorgeom::line_prototype<double>> protos;
      doorgeom::line_prototypes(segs, labels, p, ws, protos);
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
  const doorgeom::line_estimator<double> model{pts.data(), pts.size()};
  doorgeom::ransac_params p;
  p.seed = 9;
  const auto r = doorgeom::ransac(model, p);
  ASSERT_TRUE(r.found);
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
  doorgeom::interpolate_segment(segment2d(0, 0, 10.5, 0), 1.0, pts);  // ceil(10.5) intervals
  EXPECT_EQ(pts.size(), 12u);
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
  // The length filter at its bound: 21 px passes min_length 20, 19 px does not.
  EXPECT_EQ(doorgeom::line_prototypes(std::vector<segment2d>{segment2d(0, 0, 21, 0)}, {0}).size(),
            1u);
  EXPECT_EQ(doorgeom::line_prototypes(std::vector<segment2d>{segment2d(0, 0, 19, 0)}, {0}).size(),
            0u);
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

}  // namespace test_segments_ransac_line
