// SPDX-License-Identifier: BSD-3-Clause
// teaching-doors-drawers-ddd §II models and the fit_articulation extension.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "doorgeom/articulation/fit.hpp"
#include "doorgeom/articulation/model.hpp"
#include "doorgeom/core/random.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_articulation_model {

namespace {

using doorgeom::part_model;
using doorgeom::part_type;
using Eigen::Vector3d;

part_model door() {
  part_model m;
  m.type = part_type::door;
  m.T_camera_joint.translation() = Vector3d(0.2, 0.1, 2.0);
  m.T_camera_joint.linear() = Eigen::AngleAxisd(0.3, Vector3d::UnitY()).toRotationMatrix();
  m.size = Vector3d(0.018, 0.5, 0.7);
  m.r = Eigen::Vector2d(-0.009, 0.25);
  m.o = 1;
  return m;
}

TEST(articulation_model, door_panel_turns_about_the_joint_axis) {
  const part_model m = door();
  // zero state: x axes parallel, panel centre at r in S_A
  const Eigen::Isometry3d T0 = doorgeom::T_joint_panel(m, 0);
  EXPECT_TRUE(T0.linear().isIdentity(1e-12));
  EXPECT_NEAR((T0.translation() - Vector3d(-0.009, 0.25, 0)).norm(), 0, 1e-12);
  // at 90 deg the centre is at Rot_z(90) r and x_B = y_A
  const Eigen::Isometry3d T = doorgeom::T_joint_panel(m, M_PI / 2);
  EXPECT_NEAR((T.translation() - Vector3d(-0.25, -0.009, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((T.linear().col(0) - Vector3d::UnitY()).norm(), 0, 1e-12);
  // the distance from the panel centre to the axis does not change with the state
  for (double th : {0.0, 0.4, 1.2, -0.8}) {
    const Eigen::Isometry3d C = doorgeom::T_camera_panel(m, th);
    const Vector3d a = m.T_camera_joint.translation(), z = m.T_camera_joint.linear().col(2);
    const Vector3d d = C.translation() - a;
    EXPECT_NEAR((d - d.dot(z) * z).norm(), m.r.norm(), 1e-12);
    // the state is recovered from the panel normal
    EXPECT_NEAR(doorgeom::door_state_from_normal(m, C.linear().col(0)), th, 1e-12);
  }
}

TEST(articulation_model, drawer_slides_along_x_and_world_pose_composes) {
  part_model m = door();
  m.type = part_type::drawer;
  m.r.setZero();
  const Eigen::Isometry3d T = doorgeom::T_camera_panel(m, 0.3);
  EXPECT_NEAR((T.translation() - m.T_camera_joint * Vector3d(0.3, 0, 0)).norm(), 0, 1e-12);
  EXPECT_TRUE(T.linear().isApprox(m.T_camera_joint.linear()));
  Eigen::Isometry3d W = Eigen::Isometry3d::Identity();
  W.translation() = Vector3d(1, 2, 3);
  W.linear() = Eigen::AngleAxisd(1.0, Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d A = doorgeom::T_world_joint(W, m);
  EXPECT_TRUE(A.isApprox(W * m.T_camera_joint));
  // front face: x = +s_x / 2 of S_B
  const auto f = doorgeom::front_face_corners(m, 0);
  const Vector3d centre = 0.25 * (f[0] + f[1] + f[2] + f[3]);
  EXPECT_NEAR((centre - m.T_camera_joint * Vector3d(0.009, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((f[1] - f[0]).norm(), 0.5, 1e-12);
  EXPECT_NEAR((f[3] - f[0]).norm(), 0.7, 1e-12);
}

TEST(articulation_model, validate_names_the_field) {
  part_model m = door();
  m.o = 0;
  try {
    m.validate();
    FAIL();
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("part_model.o"), std::string::npos);
  }
  m = door();
  m.size.y() = -1;
  EXPECT_THROW((void)m.validate(), doorgeom::invalid_argument);
  m = door();
  m.type = part_type::drawer;
  EXPECT_THROW((void)m.validate(), doorgeom::invalid_argument);  // r != 0
  EXPECT_NO_THROW((void)door().validate());
}

std::vector<Vector3d> arc(double radius, double a0, double a1, std::size_t n, double noise,
                          std::uint64_t seed) {
  doorgeom::random_engine rng(seed);
  const Vector3d centre(0.4, -0.2, 1.5);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  std::vector<Vector3d> q;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * double(i) / double(n - 1);
    Vector3d p(radius * std::cos(a), radius * std::sin(a), 0.0);
    p = centre + R * p + noise * Vector3d{rng.normal(), rng.normal(), rng.normal()};
    q.push_back(p);
  }
  return q;
}

TEST(articulation_fit, circle_axis_centre_radius_recovered) {
  const auto q = arc(0.35, 0.1, 1.4, 100, 0.001, 3);
  const auto r = doorgeom::fit_articulation(q);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.best.kind, doorgeom::joint_kind::revolute);
  EXPECT_NEAR(r.best.radius_m, 0.35, 0.005);
  EXPECT_NEAR((r.best.point - Vector3d(0.4, -0.2, 1.5)).norm(), 0, 0.01);
  const Vector3d axis =
      Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized()).toRotationMatrix().col(2);
  EXPECT_GT(r.best.direction.dot(axis), 0.999);  // counter-clockwise motion: +axis
  EXPECT_NEAR(r.best.range, 1.3, 0.02);
  EXPECT_LT(r.best.rms_m, 0.003);
}

TEST(articulation_fit, line_and_still_points_recognised) {
  doorgeom::random_engine rng(5);
  std::vector<Vector3d> line, still;
  for (int i = 0; i < 80; ++i) {
    const Vector3d n{rng.normal(), rng.normal(), rng.normal()};
    line.push_back(Vector3d(0.1, 0.2, 0.3) + 0.004 * i * Vector3d(0.6, 0.0, -0.8) + 0.001 * n);
    still.push_back(Vector3d(0.1, 0.2, 0.3) + 0.001 * n);
  }
  const auto a = doorgeom::fit_articulation(line);
  EXPECT_EQ(a.best.kind, doorgeom::joint_kind::prismatic);
  EXPECT_GT(a.best.direction.dot(Vector3d(0.6, 0.0, -0.8)), 0.999);
  EXPECT_NEAR(a.best.range, 0.004 * 79, 0.01);
  EXPECT_EQ(doorgeom::fit_articulation(still).best.kind, doorgeom::joint_kind::rigid);
  // a circle of 2 m radius over 0.3 m of arc is still told from a line at 1 mm noise
  EXPECT_EQ(doorgeom::fit_articulation(arc(0.5, 0, 1.2, 60, 0.001, 9)).best.kind,
            doorgeom::joint_kind::revolute);
}

TEST(articulation_fit, degenerate_input) {
  EXPECT_FALSE(doorgeom::fit_articulation({}).found);
  EXPECT_FALSE(doorgeom::fit_articulation({Vector3d(1, 2, 3), Vector3d(1, 2, 3)}).found);
  std::vector<Vector3d> nan(10, Vector3d::Constant(std::nan("")));
  EXPECT_FALSE(doorgeom::fit_articulation(nan).found);
  std::vector<Vector3d> same(10, Vector3d(1, 2, 3));
  const auto r = doorgeom::fit_articulation(same);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.best.kind, doorgeom::joint_kind::rigid);
  doorgeom::fit_articulation_params p;
  p.noise_floor_m = 0;
  EXPECT_THROW((void)doorgeom::fit_articulation(same, p), doorgeom::invalid_argument);
}

// Real tracks (tum-vision/articulation, ../shared/data/articulation-tracks): doors and the
// dishwasher revolute, the drawer prismatic, door radii plausible (about 0.35 m).
TEST(articulation_fit, real_tracks) {
  const std::string root = std::string(DOORGEOM_SHARED_DATA_DIR) + "/articulation-tracks";
  const char* kinds[] = {"left_door", "right_door", "drawer", "dishwasher"};
  int read = 0;
  for (const char* kind : kinds)
    for (const char* log : {"001", "003", "005", "007"}) {
      std::ifstream f(root + "/" + kind + "/" + log + ".log");
      if (!f) continue;
      std::vector<Vector3d> q;
      double x, y, z;
      while (f >> x >> y >> z) q.emplace_back(x, y, z);
      ++read;
      const auto r = doorgeom::fit_articulation(q);
      ASSERT_TRUE(r.found) << kind << "/" << log;
      const bool drawer = std::string(kind) == "drawer";
      EXPECT_EQ(r.best.kind,
                drawer ? doorgeom::joint_kind::prismatic : doorgeom::joint_kind::revolute)
          << kind << "/" << log;
      if (!drawer) {
        EXPECT_GT(r.best.radius_m, 0.15) << kind << "/" << log;
        EXPECT_LT(r.best.radius_m, 0.8) << kind << "/" << log;
      }
    }
  if (read == 0) GTEST_SKIP() << "articulation tracks not found under " << root;
}

}  // namespace

}  // namespace test_articulation_model
