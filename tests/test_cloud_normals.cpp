// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <doorgeom/cloud/normals.hpp>
#include <doorgeom/cloud/voxel_grid.hpp>

#include "cloud_test_scene.hpp"
#include "support/allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_normals {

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
      pts.push_back(V(s, t * std::cos(a), 2.0f - t * std::sin(a)));
    }
  const auto res = doorgeom::estimate_normals(doorgeom::make_cloud_view(pts),
                                              doorgeom::normal_params{0.05f, 5, V::Zero()});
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
  const auto rc =
      doorgeom::estimate_normals(doorgeom::make_cloud_view(corner), doorgeom::normal_params{0.04f});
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
  EXPECT_THROW(
      (void)doorgeom::estimate_normals_organized(doorgeom::make_cloud_view(flat), 1, {}, org),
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
  EXPECT_THROW((void)doorgeom::estimate_normals(doorgeom::make_cloud_view(line),
                                                doorgeom::normal_params{0.0f}),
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

// The vectorized cell-block pass against a brute-force reference on the voxel centroids of the
// noisy door scene (wall, recessed leaf, floor, edges): the neighbourhood is every point within
// the radius (the same float distance test), the moments are summed in double about p, the
// eigenproblem solved by Eigen's iterative solver. Normals agree to 1e-5 rad where the smallest
// eigenvalue is separated, curvatures to 1e-5 relative (+1e-7), and the radius graph built in
// the same pass equals the brute-force neighbour lists exactly; a reused workspace allocates
// nothing.
TEST(cloud_normals, cell_block_pass_matches_brute_force_reference) {
  doorgeom_test::door_scene s;
  s.distance = 2.6f;
  s.noise_scale = 0.5f;
  s.width = 320;
  s.height = 240;
  s.f = 262.5f;
  const auto cloud = s.render();
  const auto vg = doorgeom::voxel_grid(cloud.view(), doorgeom::voxel_grid_params{0.02f});
  const auto view = vg.view();
  const std::size_t n = vg.points.size();
  ASSERT_GT(n, 5000u);
  const float radius = 0.05f, graph_radius = 0.03f;
  std::vector<std::uint32_t> by_x(n);
  for (std::size_t i = 0; i < n; ++i) by_x[i] = static_cast<std::uint32_t>(i);
  std::sort(by_x.begin(), by_x.end(),
            [&](std::uint32_t a, std::uint32_t b) { return vg.points[a].x() < vg.points[b].x(); });
  for (float cell : {0.05f, 0.025f}) {  // one and two cells of reach
    doorgeom::grid_index idx(view, cell);
    doorgeom::normals_result res;
    doorgeom::neighbour_graph g;
    doorgeom::normals_scratch sc;
    doorgeom::estimate_normals(view, idx, doorgeom::normal_params{radius}, res, &g, graph_radius,
                               sc);
    ASSERT_EQ(g.size(), n);
    std::size_t checked = 0, graph_mismatch = 0;
    for (std::size_t i = 0; i < n; i += 3) {
      const V p = vg.points[i];
      Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
      Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
      std::size_t cnt = 0;
      std::vector<std::uint32_t> nb;
      // Every point whose x is within the radius (a sorted slab, so the test stays fast).
      const auto lo =
          std::lower_bound(by_x.begin(), by_x.end(), p.x() - 1.01f * radius,
                           [&](std::uint32_t a, float x) { return vg.points[a].x() < x; });
      const auto hi =
          std::upper_bound(lo, by_x.end(), p.x() + 1.01f * radius,
                           [&](float x, std::uint32_t a) { return x < vg.points[a].x(); });
      for (auto it = lo; it != hi; ++it) {
        const std::uint32_t j = *it;
        const V d = vg.points[j] - p;
        const float d2 = doorgeom::detail::squared_distance(d.x(), d.y(), d.z());
        if (d2 <= graph_radius * graph_radius && j != i)
          nb.push_back(static_cast<std::uint32_t>(j));
        if (d2 > radius * radius) continue;
        const Eigen::Vector3d dd = d.cast<double>();
        s1 += dd;
        s2 += dd * dd.transpose();
        ++cnt;
      }
      std::sort(nb.begin(), nb.end());
      graph_mismatch += std::vector<std::uint32_t>(g.begin(i), g.end(i)) != nb;
      if (cnt < 5) {
        EXPECT_FALSE(std::isfinite(res.curvature[i])) << i;
        continue;
      }
      const Eigen::Vector3d m = s1 / static_cast<double>(cnt);
      const Eigen::Matrix3d C = s2 / static_cast<double>(cnt) - m * m.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
      const Eigen::Vector3d ev = es.eigenvalues();
      if (!(ev[1] > 1e-9 * ev.sum())) continue;  // a line: no normal either way
      ASSERT_TRUE(std::isfinite(res.curvature[i])) << i;
      const double curv = std::max(0.0, ev[0]) / ev.sum();
      EXPECT_NEAR(res.curvature[i], curv, 1e-5 * curv + 1e-7) << i;
      if (ev[1] - ev[0] > 1e-3 * ev.sum()) {  // angle between the normals below 1e-5 rad
        const Eigen::Vector3d nd = res.normals[i].cast<double>().normalized();
        EXPECT_LT(nd.cross(es.eigenvectors().col(0)).norm(), 1e-5) << i;
      }
      ++checked;
    }
    EXPECT_GT(checked, n / 8);
    EXPECT_EQ(graph_mismatch, 0u) << "cell " << cell;
#ifndef DOORGEOM_NO_ALLOCATION_COUNTER
    const auto normals = res.normals;
    const auto indices = g.indices;
    std::size_t allocations = 0;
    {
      doorgeom::test::count_allocations scope;
      doorgeom::estimate_normals(view, idx, doorgeom::normal_params{radius}, res, &g, graph_radius,
                                 sc);
      allocations = scope.count();
    }
    EXPECT_EQ(allocations, 0u);
    EXPECT_EQ(res.normals, normals);
    EXPECT_EQ(g.indices, indices);
#endif
  }
}

// The Newton solver for covariances against Eigen's iterative solver: flat (plane-like), linear,
// isotropic (the fallback) and random positive semi-definite matrices, at several scales.
TEST(cloud_normals, psd_newton_eigen_matches_iterative_solver) {
  doorgeom::random_engine rng(6);
  int newton_cases = 0;
  for (int t = 0; t < 600; ++t) {
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = rng.uniform<double>(-1, 1);
    Eigen::Vector3d l;
    switch (t % 4) {
      case 0:
        l << 1e-5 * rng.uniform<double>(0, 1), rng.uniform<double>(0.2, 1),
            rng.uniform<double>(0.2, 1);
        break;  // flat
      case 1:
        l << 1e-7, 1e-6, 1.0;
        break;  // a line
      case 2:
        l << 1.0, 1.0 + 1e-3, 1.0 + 2e-3;
        break;  // nearly isotropic
      default:
        l << rng.uniform<double>(0, 1), rng.uniform<double>(0, 1), rng.uniform<double>(0, 1);
        break;
    }
    const Eigen::Matrix3d Q = Eigen::HouseholderQR<Eigen::Matrix3d>(R).householderQ();
    const double scale = std::pow(10.0, rng.uniform<double>(-6, 2));
    const Eigen::Matrix3d A = scale * Q * l.asDiagonal() * Q.transpose();
    Eigen::Vector3d ev, v;
    ASSERT_TRUE(doorgeom::detail::sym3_psd_smallest(A, ev, v)) << t;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(ev[k], es.eigenvalues()[k], 1e-9 * scale) << t;
    if (t % 4 == 0) {
      EXPECT_NEAR(ev[0], es.eigenvalues()[0], 1e-6 * std::abs(es.eigenvalues()[0]) + 1e-14 * scale)
          << t;
    }
    if (es.eigenvalues()[1] - es.eigenvalues()[0] > 1e-3 * scale) {
      EXPECT_NEAR(std::abs(v.dot(es.eigenvectors().col(0))), 1.0, 1e-6) << t;
      ++newton_cases;
    }
  }
  EXPECT_GT(newton_cases, 300);
  Eigen::Vector3d ev, v;
  EXPECT_FALSE(doorgeom::detail::sym3_psd_smallest(Eigen::Matrix3d::Zero(), ev, v));
  EXPECT_FALSE(
      doorgeom::detail::sym3_psd_smallest(Eigen::Matrix3d::Identity(), ev, v));  // no smallest
}

}  // namespace test_cloud_normals
