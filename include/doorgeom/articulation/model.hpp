// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Door and drawer models (teaching-doors-drawers-ddd §II, "augmented environment map").
///
/// - §II-A door model: a cuboid panel of size s = (s_x, s_y, s_z) (s_x the thickness, 0.018 m in
///   §IV-B) turning about a revolute joint. S_A lies on the joint axis with z parallel to it; S_B
///   is the cuboid centre with axes parallel to its edges (x = panel normal). The origin of S_A is
///   the orthogonal projection of the origin of S_B onto the axis; in the zero state (theta = 0,
///   closed) the x-axes of S_A and S_B are parallel and r = (r_x, r_y) is the panel centre in
///   S_A. The state theta is the angle from x_A to x_B about z_A; o in {-1, 1} is the sign every
///   non-zero state of the door has (§IV-B "opening direction").
/// - §II-B drawer model: the front is a cuboid drawn along the x-axis of S_B; S_A = S_B in the
///   zero state, the state is the extension (m), r = 0 and o = 1.
/// - The pose of the panel for a state: ^A T_B(theta) = Rot_z(theta) Trans(r_x, r_y, 0) (door) or
///   Trans(e, 0, 0) (drawer), so ^C T_B = ^C T_A ^A T_B.
/// - §IV-C: the model in the map, ^W T_A = ^W T_C ^C T_A.
///
/// Geometry is in double: the models are a handful of numbers per part and are composed with
/// camera poses whose translations reach metres.

#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "doorgeom/core/check.hpp"

namespace doorgeom {

/// eta of §IV-B: the kind of articulated part.
enum class part_type { door, drawer };

inline const char* to_string(part_type t) noexcept {
  return t == part_type::door ? "door" : "drawer";
}

/// Thickness s_x of a door panel or drawer front (§IV-B: "set to a constant value of 0.018 m").
inline constexpr double panel_thickness_m = 0.018;

/// A door or drawer model DM (§II): type, joint frame ^C T_A (or ^W T_A in a map), size s,
/// r = (r_x, r_y) and opening direction o.
struct part_model {
  part_type type = part_type::door;                                  ///< eta
  Eigen::Isometry3d T_camera_joint = Eigen::Isometry3d::Identity();  ///< ^C T_A
  Eigen::Vector3d size = Eigen::Vector3d(panel_thickness_m, 0, 0);   ///< s = (s_x, s_y, s_z), m
  Eigen::Vector2d r = Eigen::Vector2d::Zero();  ///< panel centre in S_A at theta = 0
  int o = 1;                                    ///< opening direction, -1 or 1

  /// Throws doorgeom::invalid_argument when a field is not finite, a size is not > 0, o is not
  /// +-1, or a drawer has r != 0 or o != 1 (§IV-B).
  void validate() const {
    DOORGEOM_CHECK(T_camera_joint.matrix().allFinite(), "part_model.T_camera_joint must be finite");
    const Eigen::Matrix3d R = T_camera_joint.linear();
    DOORGEOM_CHECK(
        (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0,
        "part_model.T_camera_joint must be a rigid transform");
    DOORGEOM_CHECK(size.allFinite() && size.minCoeff() > 0,
                   "part_model.size must be finite and > 0");
    DOORGEOM_CHECK(r.allFinite(), "part_model.r must be finite");
    DOORGEOM_CHECK(o == 1 || o == -1, "part_model.o must be 1 or -1");
    if (type == part_type::drawer)
      DOORGEOM_CHECK(o == 1 && r.isZero(), "part_model.r must be 0 and o 1 for a drawer");
  }
};

/// ^A T_B for `state` (§II): Rot_z(theta) Trans(r_x, r_y, 0) for a door, Trans(e, 0, 0) for a
/// drawer.
inline Eigen::Isometry3d T_joint_panel(const part_model& m, double state) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (m.type == part_type::door) {
    T.linear() = Eigen::AngleAxisd(state, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = T.linear() * Eigen::Vector3d(m.r.x(), m.r.y(), 0);
  } else {
    T.translation() = Eigen::Vector3d(state, 0, 0);
  }
  return T;
}

/// ^C T_B = ^C T_A ^A T_B(state): the pose of the panel (cuboid centre, x = panel normal).
inline Eigen::Isometry3d T_camera_panel(const part_model& m, double state) {
  return m.T_camera_joint * T_joint_panel(m, state);
}

/// ^W T_A = ^W T_C ^C T_A (§IV-C, last equation): the model's pose in the environment map.
inline Eigen::Isometry3d T_world_joint(const Eigen::Isometry3d& T_world_camera,
                                       const part_model& m) {
  return T_world_camera * m.T_camera_joint;
}

/// The model expressed in another frame: ^W T_A from ^C T_A and ^W T_C (a map entry), or back
/// with the inverse.
inline part_model transformed(const part_model& m, const Eigen::Isometry3d& T_new_camera) {
  part_model out = m;
  out.T_camera_joint = T_new_camera * m.T_camera_joint;
  return out;
}

/// The four corners of the front face (x = +s_x / 2 in S_B: the face the panel normal points
/// out of) in the camera frame for `state`, in the order (-y, -z), (+y, -z), (+y, +z), (-y, +z)
/// of S_B.
inline std::array<Eigen::Vector3d, 4> front_face_corners(const part_model& m, double state) {
  const Eigen::Isometry3d T = T_camera_panel(m, state);
  const double hx = 0.5 * m.size.x(), hy = 0.5 * m.size.y(), hz = 0.5 * m.size.z();
  return {T * Eigen::Vector3d(hx, -hy, -hz), T * Eigen::Vector3d(hx, hy, -hz),
          T * Eigen::Vector3d(hx, hy, hz), T * Eigen::Vector3d(hx, -hy, hz)};
}

/// The state of a panel whose normal (camera frame) is `x_panel`: for a door the signed angle
/// from x_A to the projection of x_panel onto the plane perpendicular to z_A (§V: "the angle
/// between the x-axes of S_B and S_A"); NaN when x_panel is parallel to the axis.
inline double door_state_from_normal(const part_model& m, const Eigen::Vector3d& x_panel) {
  const Eigen::Matrix3d R = m.T_camera_joint.linear();
  const Eigen::Vector3d v = R.transpose() * x_panel;  // in S_A
  if (std::hypot(v.x(), v.y()) < 1e-9) return std::nan("");
  return std::atan2(v.y(), v.x());
}

}  // namespace doorgeom
