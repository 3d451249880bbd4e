// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>

#include <doorgeom/cloud/normals.hpp>

#include "cloud_test_scene.hpp"

namespace {
using V = Eigen::Vector3f;
}

TEST(cloud_normals, closed_form_eigen_matches_iterative_solver) {
  doorgeom::random_engine rng(5);
  for (int t = 0; t < 500; ++t) {
    Eigen::Matrix3d A;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) A(i, j) = A(j, i) = rng.uniform<double>(-1, 1);
    if (t % 3 == 0) A = A * A.transpose();  // positive semi-definite, like a covariance
    if (t % 5 == 0) A(2, 2) = A(1, 1);
    Eigen::Vector3d ev, v;
    ASSERT_TRUE(doorgeom::detail::sym3_smallest(A, ev, v)) << t;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(ev[k], es.eigenvalues()[k], 1e-9) << t;
    if (es.eigenvalues()[1] - es.eigenvalues()[0] > 1e-3) {
      EXPECT_NEAR(std::abs(v.dot(es.eigenvectors().col(0))), 1.0, 1e-6) << t;
    }
  }
  Eigen::Vector3d ev, v;
  EXPECT_FALSE(doorgeom::detail::sym3_smallest(Eigen::Matrix3d::Zero(), ev, v));
  Eigen::Matrix3d D = Eigen::Vector3d(3, 1, 2).asDiagonal();
  ASSERT_TRUE(doorgeom::detail::sym3_smallest(D, ev, v));
  EXPECT_EQ(v, Eigen::Vector3d(0, 1, 0));
}

TEST(cloud_normals, plane_normals_face_the_sensor_with_low_curvature) {
  // A tilted plane 2 m ahead: normal (0, -sin a, -cos a) towards the origin.
  const float a = 0.3f;
  const Eigen::Vector3f n(0, -std::sin(a), -std::cos(a));
  std::vector<V> pts;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      const float s = -0.4f + 0.02f * i, t = -0.4f + 0.02f * j;
      pts.push_back(V(s, t * std::cos(a), 2.0f - t * std::sin(a) ));
    }
  const auto res = doorgeom::estimate_normals(doorgeom::make_cloud_view(pts), doorgeom::normal_params{0.05f, 5, V::Zero()});
  ASSERT_EQ(res.valid, pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(res.normals[i].dot(n), 1.0f, 1e-4f);
    EXPECT_LT(res.curvature[i], 1e-5f);
  }
  // A corner has high curvature.
  std::vector<V> corner;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      corner.push_back(V(0.01f * i, 0.01f * j, 1.0f));
      corner.push_back(V(0.0f, 0.01f * j, 1.0f - 0.01f * (i + 1)));
    }
  const auto rc = doorgeom::estimate_normals(doorgeom::make_cloud_view(corner), doorgeom::normal_params{0.04f});
  EXPECT_GT(rc.curvature[0], 0.05f);
}

TEST(cloud_normals, organized_matches_unorganized_on_a_wall) {
  doorgeom_test::door_scene s;
  s.noise_scale = 0.0f;
  s.door = false;
  const auto cloud = s.render();
  doorgeom::normals_result org;
  doorgeom::estimate_normals_organized(cloud.view(), 3, doorgeom::normal_params{0.05f}, org);
  const std::size_t i = 200 * 640 + 320;
  ASSERT_TRUE(std::isfinite(org.curvature[i]));
  EXPECT_NEAR(org.normals[i].z(), -1.0f, 1e-4f);
  EXPECT_GT(org.valid, cloud.points.size() / 2);
  std::vector<V> flat = {V(0, 0, 1)};
  EXPECT_THROW(doorgeom::estimate_normals_organized(doorgeom::make_cloud_view(flat), 1, {}, org),
               doorgeom::invalid_argument);
}

TEST(cloud_normals, degenerate_inputs_give_nan_normals) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<V> line, dup(30, V(1, 1, 1)), all_nan(20, V(nan, nan, nan)), single = {V(0, 0, 1)};
  for (int i = 0; i < 30; ++i) line.push_back(V(0.01f * i, 0, 1));
  for (const auto* pts : {&line, &dup, &all_nan, &single}) {
    const auto r = doorgeom::estimate_normals(doorgeom::make_cloud_view(*pts));
    EXPECT_EQ(r.valid, 0u);
    for (std::size_t i = 0; i < pts->size(); ++i) {
      EXPECT_TRUE(std::isnan(r.normals[i].x()));
      EXPECT_TRUE(std::isinf(r.curvature[i]));
    }
  }
  EXPECT_THROW((void)doorgeom::estimate_normals(doorgeom::make_cloud_view(line), doorgeom::normal_params{0.0f}),
               doorgeom::invalid_argument);
}

TEST(cloud_normals, graph_pass_equals_separate_graph) {
  const auto pts = doorgeom_test::plane_patch(30, 30, 0.02f, 1.5f, 3, 0.002f);
  const auto view = doorgeom::make_cloud_view(pts);
  doorgeom::grid_index idx(view, 0.05f);
  doorgeom::normals_result a, b;
  doorgeom::normals_scratch sc;
  doorgeom::neighbour_graph g1, g2;
  doorgeom::estimate_normals(view, idx, doorgeom::normal_params{0.05f}, a, &g1, 0.03f, sc);
  doorgeom::estimate_normals(view, idx, doorgeom::normal_params{0.05f}, b);
  std::vector<std::uint32_t> scratch;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  doorgeom::build_radius_graph(idx, pts.size(), 0.03f, g2, scratch, pairs);
  EXPECT_EQ(g1.offsets, g2.offsets);
  EXPECT_EQ(g1.indices, g2.indices);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(a.normals[i], b.normals[i]);
}
