// SPDX-License-Identifier: BSD-3-Clause
// The camera fitted to an organized cloud (examples/common/cloud_projection.hpp): it reprojects
// points to the pixels they came from, also after the cloud is moved into another frame, and
// refuses clouds that are no camera's image.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "cloud_projection.hpp"

namespace {

/// A 160 x 120 organized cloud of a pinhole camera (fx 150, fy 140, cx 81, cy 58) looking at a
/// tilted plane, some pixels missing, moved by T.
doorgeom::point_cloud pinhole_cloud(const Eigen::Isometry3f& T) {
  doorgeom::point_cloud c;
  c.width = 160;
  c.height = 120;
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      const float z = 2.0f + 0.01f * float(u) + 0.004f * float(v);
      const Eigen::Vector3f p((float(u) - 81.0f) / 150.0f * z, (float(v) - 58.0f) / 140.0f * z, z);
      c.points.push_back((u + v) % 7 == 0
                             ? Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN())
                             : Eigen::Vector3f(T * p));
    }
  return c;
}

Eigen::Vector2d reproject(const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector3f& X) {
  return (P * X.cast<double>().homogeneous()).hnormalized();
}

}  // namespace

TEST(tool_cloud_projection, reprojects_points_to_their_pixels_in_any_frame) {
  Eigen::Isometry3f body = Eigen::Isometry3f::Identity();  // optical -> z-up body frame, moved
  body.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  body.translation() << 0.3f, -1.0f, 1.2f;
  for (const Eigen::Isometry3f& T : {Eigen::Isometry3f(Eigen::Isometry3f::Identity()), body}) {
    const doorgeom::point_cloud c = pinhole_cloud(T);
    Eigen::Matrix<double, 3, 4> P;
    ASSERT_TRUE(doorgeom::tool::fit_projection(c.view(), P));
    for (const auto& [u, v] : {std::pair{1, 1}, std::pair{80, 61}, std::pair{158, 118}}) {
      const Eigen::Vector2d q = reproject(P, c.view().at(std::size_t(u), std::size_t(v)));
      EXPECT_NEAR(q.x(), u, 0.01);
      EXPECT_NEAR(q.y(), v, 0.01);
    }
    // A point off the cloud's surface (a door corner in front of it) projects along its ray.
    const float z = 1.5f;
    const Eigen::Vector3f off((40 - 81.0f) / 150.0f * z, (100 - 58.0f) / 140.0f * z, z);
    const Eigen::Vector2d q = reproject(P, T * off);
    EXPECT_NEAR(q.x(), 40, 0.01);
    EXPECT_NEAR(q.y(), 100, 0.01);
  }
}

TEST(tool_cloud_projection, refuses_clouds_that_are_no_cameras_image) {
  Eigen::Matrix<double, 3, 4> P;
  doorgeom::point_cloud flat = pinhole_cloud(Eigen::Isometry3f::Identity());
  flat.width = 0;  // unorganized
  flat.height = 1;
  EXPECT_FALSE(doorgeom::tool::fit_projection(flat.view(), P));
  doorgeom::point_cloud shuffled = pinhole_cloud(Eigen::Isometry3f::Identity());
  for (std::size_t i = 0; i + 37 < shuffled.points.size(); i += 37)
    std::swap(shuffled.points[i], shuffled.points[i + 37 * 3 % 100]);
  EXPECT_FALSE(doorgeom::tool::fit_projection(shuffled.view(), P));
  doorgeom::point_cloud empty;
  empty.width = 4;
  empty.height = 2;
  empty.points.assign(8, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_FALSE(doorgeom::tool::fit_projection(empty.view(), P));
}
