// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Hand-built depth images for the articulation tests: oriented boxes ray-cast exactly from a
// pinhole camera at the origin (camera frame), no noise.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "doorgeom/articulation/model.hpp"
#include "doorgeom/articulation/moving_part.hpp"
#include "doorgeom/core/camera.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom::test {

struct box {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  ///< box centre and axes, camera frame
  Eigen::Vector3d half = Eigen::Vector3d::Ones();
};

/// Axis-aligned box from its corners.
inline box aabb(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  box b;
  b.T.translation() = 0.5 * (lo + hi);
  b.half = 0.5 * (hi - lo);
  return b;
}

/// The panel of a model at a state as a box.
inline box panel_box(const part_model& m, double state) {
  box b;
  b.T = T_camera_panel(m, state);
  b.half = 0.5 * m.size;
  return b;
}

/// Depth (z) of the nearest box along each pixel's ray; NaN where nothing is hit.
inline image<float> render(const pinhole_camerad& cam, const std::vector<box>& boxes) {
  image<float> d(cam.width, cam.height, std::numeric_limits<float>::quiet_NaN());
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d ray((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      double best = std::numeric_limits<double>::infinity();
      for (const box& b : boxes) {
        const Eigen::Matrix3d Rt = b.T.linear().transpose();
        const Eigen::Vector3d o = Rt * (-b.T.translation()), r = Rt * ray;
        double t0 = 0, t1 = std::numeric_limits<double>::infinity();
        bool hit = true;
        for (int k = 0; k < 3 && hit; ++k) {
          if (std::abs(r[k]) < 1e-12) {
            if (std::abs(o[k]) > b.half[k]) hit = false;
            continue;
          }
          double a = (-b.half[k] - o[k]) / r[k], c = (b.half[k] - o[k]) / r[k];
          if (a > c) std::swap(a, c);
          t0 = std::max(t0, a);
          t1 = std::min(t1, c);
          if (t0 > t1) hit = false;
        }
        if (hit && t0 > 0 && t0 < best) best = t0;
      }
      if (std::isfinite(best)) d(u, v) = static_cast<float>(best);  // ray z = 1: t is the depth
    }
  return d;
}

/// A door in a wall 2.5 m in front of the camera: the wall (with the doorway cut out, a room
/// wall 2 m behind it) and the door panel at `state`. The model: hinge at x = -0.4 m, z_A up
/// (camera -y), x_A towards the camera, panel 0.8 x 2.0 m, r = (-0.009, 0.4).
inline part_model wall_door() {
  part_model m;
  m.type = part_type::door;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, 0, -1);
  R.col(2) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = R.col(2).cross(R.col(0));
  m.T_camera_joint.linear() = R;
  m.T_camera_joint.translation() = Eigen::Vector3d(-0.4, 0.1, 2.5 - 0.018);
  m.size = Eigen::Vector3d(0.018, 0.8, 2.0);
  m.r = Eigen::Vector2d(-0.009, 0.4);
  m.o = -1;
  return m;
}

inline std::vector<box> wall_with_doorway(const part_model& m, double state) {
  const double y0 = 0.1 - 1.0, y1 = 0.1 + 1.0;  // doorway rows (camera y)
  std::vector<box> b;
  b.push_back(aabb({-3, -2, 2.5}, {-0.405, 2, 2.6}));
  b.push_back(aabb({0.405, -2, 2.5}, {3, 2, 2.6}));
  b.push_back(aabb({-0.405, -2, 2.5}, {0.405, y0 - 0.005, 2.6}));
  b.push_back(aabb({-0.405, y1 + 0.005, 2.5}, {0.405, 2, 2.6}));
  b.push_back(aabb({-3, -2, 4.5}, {3, 2, 4.6}));  // the room behind
  b.push_back(panel_box(m, state));
  return b;
}

/// A cabinet drawer: a 0.7 x 0.25 m front in a carcass face at z = 1.8 m, pulled along the
/// camera's -z (x_A towards the camera).
inline part_model cabinet_drawer() {
  part_model m = wall_door();
  m.type = part_type::drawer;
  m.size = Eigen::Vector3d(0.018, 0.7, 0.25);
  m.r.setZero();
  m.o = 1;
  m.T_camera_joint.translation() = Eigen::Vector3d(0.1, 0.2, 1.8 - 0.009);
  return m;
}

/// The carcass front and the drawer `m` pulled out by `e` metres.
inline std::vector<box> cabinet(const part_model& m, double e) {
  std::vector<box> b;
  b.push_back(aabb({-2, -2, 1.8}, {2, 2, 1.9}));  // the carcass front
  b.push_back(panel_box(m, e));
  return b;
}

/// Smoothstep in [0, 1]: a demonstrator's motion that starts and stops gently.
inline double ease(double f) {
  return f * f * (3 - 2 * f);
}

/// A rendered demonstration: the depth frames and their true states.
struct sequence {
  std::vector<image<float>> depth;
  std::vector<double> states;
  std::vector<depth_frame> frames() const {
    std::vector<depth_frame> f(depth.size());
    for (std::size_t k = 0; k < depth.size(); ++k) f[k].depth = depth[k].view();
    return f;
  }
};

/// The door `m` of wall_with_doorway opened to `open_rad` over `n` frames (eased).
inline sequence door_sequence(const part_model& m, std::size_t n, double open_rad) {
  sequence s;
  pinhole_camerad cam;
  for (std::size_t k = 0; k < n; ++k) {
    const double th = m.o * ease(double(k) / double(n - 1)) * open_rad;
    s.states.push_back(th);
    s.depth.push_back(render(cam, wall_with_doorway(m, th)));
  }
  return s;
}

}  // namespace doorgeom::test
