// SPDX-License-Identifier: BSD-3-Clause
// teaching-doors-drawers-ddd §IV-B: joint-axis pieces against brute force, Algorithm 1 and the
// drawer procedure on hand-built MPH sets with a known axis; §IV-C cost and dynamic programme.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "articulation_scene.hpp"
#include "doorgeom/articulation/hypothesis_cost.hpp"
#include "doorgeom/articulation/integrate.hpp"
#include "doorgeom/articulation/joint_axis.hpp"
#include "doorgeom/core/random.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_articulation_integrate {

namespace {

using Eigen::Vector3d;
using namespace doorgeom;

// MPHs of a model at the given states (exact panel poses).
std::vector<moving_part_hypothesis> mphs_of(const part_model& m,
                                            const std::vector<double>& states) {
  std::vector<moving_part_hypothesis> h;
  for (std::size_t k = 0; k < states.size(); ++k) {
    moving_part_hypothesis x;
    x.T_camera_panel = T_camera_panel(m, states[k]);
    x.size = m.size;
    x.frame = k;
    x.support = 100;
    h.push_back(x);
  }
  return h;
}

TEST(articulation_joint_axis, z_candidate_and_mppi_on_a_known_axis) {
  const part_model m = test::wall_door();
  const Eigen::Isometry3d A = T_camera_panel(m, -0.3), B = T_camera_panel(m, -0.9);
  Vector3d z;
  ASSERT_TRUE(z_axis_candidate(A.linear().col(0), B.linear().col(0), 0.1, z));
  EXPECT_GT(z.dot(m.T_camera_joint.linear().col(2)), 1 - 1e-12);  // up (camera -y)
  EXPECT_FALSE(z_axis_candidate(A.linear().col(0), A.linear().col(0), 0.1, z));
  Vector3d q;
  ASSERT_TRUE(mppi(A.translation(), A.linear().col(0), B.translation(), B.linear().col(0), z, q));
  EXPECT_NEAR(q.dot(z), 0, 1e-12);  // on Pi
  // the yz-planes of S_B meet r_x from the axis: the MPPI is |r_x| / cos(half angle) away
  const Vector3d axis = m.T_camera_joint.translation();
  const Vector3d d = q - axis;
  EXPECT_LT((d - d.dot(z) * z).norm(), 0.02);
}

TEST(articulation_joint_axis, closed_form_equals_brute_force_minimum) {
  random_engine rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vector3d> c, x;
    const Vector3d z = Vector3d{rng.uniform(-0.2, 0.2), -1.0, rng.uniform(-0.3, 0.3)}.normalized();
    for (int i = 0; i < 6; ++i) {
      c.push_back(Vector3d{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(1.0, 3.0)});
      const double a = rng.uniform(-1.5, 1.5);
      const Vector3d e1 = z.unitOrthogonal(), e2 = z.cross(e1);
      x.push_back((std::cos(a) * e1 + std::sin(a) * e2 + rng.uniform(-0.1, 0.1) * z).normalized());
    }
    const joint_axis_fit f = fit_joint_axis(c, x, z);
    ASSERT_TRUE(f.found);
    EXPECT_NEAR(f.p.dot(z), 0, 1e-9);
    // brute force: coordinate search around the closed form and random restarts
    double best = f.cost;
    const Vector3d e1 = z.unitOrthogonal(), e2 = z.cross(e1);
    for (int s = 0; s < 4000; ++s) {
      const double s1 = rng.uniform(-0.3, 0.3), s2 = rng.uniform(-0.3, 0.3);
      const Vector3d p = f.p + s1 * e1 + s2 * e2;
      const double r = f.r_x + rng.uniform(-0.3, 0.3);
      best = std::min(best, joint_cost(c, x, z, p, r));
    }
    EXPECT_GE(best, f.cost - 1e-12) << trial;
    // the gradient vanishes at the closed form
    const double h = 1e-6;
    for (const Vector3d& dir : {e1, e2}) {
      const double g =
          (joint_cost(c, x, z, f.p + h * dir, f.r_x) - joint_cost(c, x, z, f.p - h * dir, f.r_x)) /
          (2 * h);
      EXPECT_NEAR(g, 0, 1e-5);
    }
  }
}

TEST(articulation_joint_axis, exact_axis_from_exact_mphs_and_degenerate_sets) {
  const part_model m = test::wall_door();
  std::vector<Vector3d> c, x;
  for (double th : {0.0, -0.3, -0.7, -1.2}) {
    const Eigen::Isometry3d T = T_camera_panel(m, th);
    c.push_back(T.translation());
    x.push_back(T.linear().col(0));
  }
  const Vector3d z = m.T_camera_joint.linear().col(2);
  const joint_axis_fit f = fit_joint_axis(c, x, z);
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(f.r_x, m.r.x(), 1e-9);
  const Vector3d a = m.T_camera_joint.translation();
  EXPECT_NEAR((f.p - (a - a.dot(z) * z)).norm(), 0, 1e-9);
  EXPECT_NEAR(f.cost, 0, 1e-12);
  // all x-axes parallel: no unique axis
  std::vector<Vector3d> xs(4, x[0]);
  EXPECT_FALSE(fit_joint_axis(c, xs, z).found);
  EXPECT_FALSE(fit_joint_axis({c[0], c[1]}, {x[0], x[1]}, z).found);
}

TEST(articulation_joint_axis, z_candidate_needs_the_least_pair_angle) {  // Algorithm 1 line 2
  const Vector3d a(0, 0, -1);
  auto turned = [&](double deg) {
    return Vector3d(Eigen::AngleAxisd(deg * M_PI / 180, Vector3d::UnitY()) * a);
  };
  Vector3d z;
  EXPECT_TRUE(z_axis_candidate(a, turned(10.5), 10 * M_PI / 180, z));
  EXPECT_GT(std::abs(z.y()), 1 - 1e-12);
  EXPECT_FALSE(z_axis_candidate(a, turned(9.5), 10 * M_PI / 180, z));
  EXPECT_FALSE(z_axis_candidate(a, turned(-9.5), 10 * M_PI / 180, z));
}

TEST(articulation_joint_axis, greedy_clusters_densest_first) {
  const std::vector<double> v{0.0, 0.01, 0.02, 0.5, 0.51, 2.0};
  std::vector<int> labels;
  std::vector<std::size_t> counts;
  const int k = greedy_clusters(
      v.size(), [&](std::size_t i, std::size_t j) { return std::abs(v[i] - v[j]) <= 0.015; }, 2,
      labels, counts);
  ASSERT_EQ(k, 2);
  EXPECT_EQ(labels[1], 0);  // 0.01 has two neighbours: it founds the first cluster
  EXPECT_EQ(labels[0], 0);
  EXPECT_EQ(labels[2], 0);
  EXPECT_EQ(labels[3], 1);
  EXPECT_EQ(labels[4], 1);
  EXPECT_EQ(labels[5], -1);
}

TEST(articulation_integrate, door_hypothesis_recovers_the_known_model) {
  const part_model m = test::wall_door();
  const std::vector<double> states{0.0, -0.1, -0.25, -0.4, -0.6, -0.8, -1.0, -1.2};
  const integrate_result r = integrate_hypotheses(mphs_of(m, states));
  ASSERT_GE(r.z_clusters, 1u);
  ASSERT_GE(r.axis_clusters, 1u);
  const part_hypothesis* door = nullptr;
  for (const auto& h : r.hypotheses)
    if (h.model.type == part_type::door) door = &h;
  ASSERT_NE(door, nullptr);
  EXPECT_TRUE(door->model.T_camera_joint.isApprox(m.T_camera_joint, 1e-9));
  EXPECT_NEAR((door->model.size - m.size).norm(), 0, 1e-9);
  EXPECT_NEAR((door->model.r - m.r).norm(), 0, 1e-9);
  EXPECT_EQ(door->model.o, -1);
  ASSERT_EQ(door->states.size(), states.size());
  for (std::size_t k = 0; k < states.size(); ++k) {
    EXPECT_NEAR(door->states[k].state, states[k], 1e-9);
    EXPECT_EQ(door->states[k].frame, k);
  }
  // one MPH at a wrong place (another parallel surface) does not move the axis
  auto h = mphs_of(m, states);
  moving_part_hypothesis wall = h[0];
  wall.T_camera_panel.translation() += Vector3d(1.5, 0, 0.3);
  wall.size = Vector3d(0.018, 3.0, 2.2);
  h.push_back(wall);
  const integrate_result r2 = integrate_hypotheses(h);
  bool exact = false;
  for (const auto& H : r2.hypotheses)
    exact = exact ||
            (H.model.type == part_type::door &&
             H.model.T_camera_joint.translation().isApprox(m.T_camera_joint.translation(), 1e-6));
  EXPECT_TRUE(exact);
}

TEST(articulation_integrate, z_candidates_cluster_sign_invariant) {  // Algorithm 1 line 3
  // a flap hinged about the camera's x-axis: z candidates have no y component to orient them,
  // and a pair's candidate is +x or -x as its later MPH is more or less open. Out-of-order
  // states give both signs; they are one axis
  part_model m = test::wall_door();
  Eigen::Matrix3d R;
  R.col(0) = Vector3d(0, 0, -1);
  R.col(2) = Vector3d(1, 0, 0);
  R.col(1) = R.col(2).cross(R.col(0));
  m.T_camera_joint.linear() = R;
  m.size = Vector3d(0.018, 0.5, 0.8);
  m.r = Eigen::Vector2d(-0.009, 0.25);
  m.o = 1;
  const std::vector<double> states{0.0, 0.4, 0.1, 0.6, 0.2, 0.8, 0.3, 1.0};
  integrate_params p;
  p.drawers = false;
  const integrate_result r = integrate_hypotheses(mphs_of(m, states), p);
  EXPECT_EQ(r.z_clusters, 1u);
  ASSERT_FALSE(r.hypotheses.empty());
  const part_hypothesis& h = r.hypotheses[0];
  EXPECT_GT(std::abs(h.model.T_camera_joint.linear().col(2).dot(R.col(2))), 1 - 1e-9);
  EXPECT_EQ(h.states.size(), states.size());
}

TEST(articulation_integrate, drawer_hypothesis_from_parallel_fronts) {
  part_model m = test::wall_door();
  m.type = part_type::drawer;
  m.size = Vector3d(0.018, 0.6, 0.2);
  m.r.setZero();
  m.o = 1;
  const std::vector<double> states{0.0, 0.02, 0.06, 0.12, 0.2, 0.28, 0.33};
  integrate_params p;
  const integrate_result r = integrate_hypotheses(mphs_of(m, states), p);
  ASSERT_EQ(r.hypotheses.size(), 1u);  // parallel x-axes: no door
  const part_hypothesis& d = r.hypotheses[0];
  EXPECT_EQ(d.model.type, part_type::drawer);
  EXPECT_GT(d.model.T_camera_joint.linear().col(0).dot(m.T_camera_joint.linear().col(0)), 1 - 1e-9);
  EXPECT_NEAR((d.model.T_camera_joint.translation() - m.T_camera_joint.translation()).norm(), 0,
              1e-9);
  EXPECT_NEAR(d.model.size.y(), 0.6, 1e-9);
  EXPECT_NEAR(d.model.size.z(), 0.2, 1e-9);
  for (std::size_t k = 0; k < states.size(); ++k) EXPECT_NEAR(d.states[k].state, states[k], 1e-9);
  // a drawer that does not move is no drawer
  const integrate_result still = integrate_hypotheses(mphs_of(m, {0, 0, 0, 0}), p);
  EXPECT_TRUE(still.hypotheses.empty());
  EXPECT_TRUE(integrate_hypotheses({}).hypotheses.empty());
}

TEST(articulation_cost, omega_and_phi_on_a_rendered_panel) {
  pinhole_camerad cam;
  const part_model m = test::wall_door();
  const image<float> depth = test::render(cam, test::wall_with_doorway(m, -0.6));
  depth_frame f;
  f.depth = depth.view();
  cuboid_samples s;
  const hypothesis_cost_params p;
  sample_cuboid(m.size, p.sample_spacing_m, p.max_samples, s);
  const hypothesis_cost right = evaluate_hypothesis(m, -0.6, s, f, cam, p);
  // the visible faces fit: about the front face (0.8 x 2.0) plus the visible edge faces
  EXPECT_GT(right.omega, 1.5);
  EXPECT_LT(right.phi, 0.02);
  EXPECT_NEAR(right.zeta, 1 + std::exp(-std::pow(0.6 / (5 * M_PI / 180), 2)), 1e-12);
  EXPECT_NEAR(right.psi, right.zeta * (-right.omega + right.phi), 1e-12);
  // the closed state: the camera sees through the model into the room behind
  const hypothesis_cost closed = evaluate_hypothesis(m, 0.0, s, f, cam, p);
  EXPECT_GT(closed.phi, 0.1);
  EXPECT_GT(closed.psi, right.psi);
  EXPECT_NEAR(closed.zeta, 2.0, 1e-12);
  // masked pixels give no evidence
  image<std::uint8_t> mask(cam.width, cam.height, 255);
  f.mask = mask.view();
  const hypothesis_cost none = evaluate_hypothesis(m, -0.6, s, f, cam, p);
  EXPECT_EQ(none.omega, 0.0);
  EXPECT_EQ(none.phi, 0.0);
}

TEST(articulation_cost, zeta_sigma_and_fit_tolerance_at_their_bounds) {  // §IV-C, §VI-B
  const hypothesis_cost_params p;
  // zeta = 1 + exp(-1) at one sigma: 5 deg for doors, 0.05 m for drawers
  EXPECT_NEAR(zero_state_factor(part_type::door, 5 * M_PI / 180, p), 1 + std::exp(-1.0), 1e-12);
  EXPECT_NEAR(zero_state_factor(part_type::door, -5 * M_PI / 180, p), 1 + std::exp(-1.0), 1e-12);
  EXPECT_NEAR(zero_state_factor(part_type::drawer, 0.05, p), 1 + std::exp(-1.0), 1e-12);
  EXPECT_NEAR(zero_state_factor(part_type::drawer, 0.1, p), 1 + std::exp(-4.0), 1e-12);
  // the closed, fronto-parallel door; the measured depth moved back by a constant: a sample
  // fits within tau (0.04 m; paper() 3 eps = 0.0204 m) and is seen through beyond it
  pinhole_camerad cam;
  const part_model m = test::wall_door();
  const image<float> closed = test::render(cam, test::wall_with_doorway(m, 0.0));
  cuboid_samples s;
  sample_cuboid(m.size, p.sample_spacing_m, p.max_samples, s);
  depth_frame f;
  f.depth = closed.view();
  const hypothesis_cost base = evaluate_hypothesis(m, 0.0, s, f, cam, p);
  EXPECT_GT(base.omega, 1.5);  // the 0.8 x 2.0 front
  auto moved = [&](double dz, const hypothesis_cost_params& q) {
    image<float> d = closed;
    for (std::size_t i = 0; i < d.pixels().size(); ++i)
      if (std::isfinite(d.data()[i])) d.data()[i] += static_cast<float>(dz);
    depth_frame g;
    g.depth = d.view();
    return evaluate_hypothesis(m, 0.0, s, g, cam, q);
  };
  EXPECT_NEAR(moved(0.038, p).omega, base.omega, 1e-9);
  EXPECT_NEAR(moved(0.038, p).phi, base.phi, 1e-9);
  const hypothesis_cost through = moved(0.042, p);
  EXPECT_LT(through.omega, 0.01);
  EXPECT_NEAR(through.phi, base.omega + base.phi, 0.01);
  // Psi = zeta (-Omega + |Phi|): the transparency counts in full
  EXPECT_NEAR(through.psi, through.zeta * (-through.omega + through.phi), 1e-12);
  EXPECT_GT(through.psi, 1.5 * through.zeta);
  const hypothesis_cost_params paper = hypothesis_cost_params::paper();
  EXPECT_NEAR(moved(0.0195, paper).omega, base.omega, 1e-9);
  EXPECT_LT(moved(0.0215, paper).omega, 0.01);
}

double brute_subsequence(const std::vector<state_sample>& st, const std::vector<double>& psi,
                         double dmax) {
  const std::size_t n = st.size();
  double best = 0;
  for (std::size_t mask = 1; mask < (std::size_t(1) << n); ++mask) {
    double c = 0;
    bool ok = true;
    std::ptrdiff_t last = -1;
    for (std::size_t i = 0; i < n && ok; ++i) {
      if (!(mask >> i & 1)) continue;
      if (!(psi[i] < 0)) ok = false;
      if (last >= 0 && std::abs(st[i].state - st[std::size_t(last)].state) > dmax) ok = false;
      c += std::min(psi[i], 0.0);
      last = std::ptrdiff_t(i);
    }
    if (ok) best = std::min(best, c);
  }
  return best;
}

TEST(articulation_cost, consistent_subsequence_equals_brute_force) {
  random_engine rng(3);
  subsequence_workspace ws;
  subsequence_result r;
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng.uniform_index(static_cast<std::size_t>(11));
    std::vector<state_sample> st;
    std::vector<double> psi;
    for (std::size_t i = 0; i < n; ++i) {
      st.push_back({rng.uniform(-1.0, 1.0), i});
      psi.push_back(rng.uniform(-1.0, 0.5));
    }
    consistent_subsequence(st, psi, 0.4, ws, r);
    EXPECT_NEAR(r.cost, brute_subsequence(st, psi, 0.4), 1e-12) << trial;
    double c = 0;
    for (std::size_t k = 0; k < r.chosen.size(); ++k) {
      c += psi[r.chosen[k]];
      if (k > 0) {
        EXPECT_LE(std::abs(st[r.chosen[k]].state - st[r.chosen[k - 1]].state), 0.4);
      }
    }
    EXPECT_NEAR(c, r.cost, 1e-12);
  }
  // an outlier state in the middle is skipped
  const std::vector<state_sample> st{{0.0, 0}, {0.1, 1}, {2.0, 2}, {0.2, 3}};
  consistent_subsequence(st, {-1, -1, -1.5, -1}, 0.3, ws, r);
  EXPECT_EQ(r.chosen, (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_DOUBLE_EQ(r.cost, -3.0);
  EXPECT_THROW((void)consistent_subsequence(st, {-1.0}, 0.3, ws, r), invalid_argument);
}

}  // namespace

}  // namespace test_articulation_integrate
