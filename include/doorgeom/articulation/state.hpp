// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// DDD-SE, the state of a taught door or drawer from one depth image (teaching-doors-drawers-ddd
/// §V). Steps:
///   1. the model's pose in the camera, ^C T_A (given: ^C T_A = (^W T_C)^-1 ^W T_A);
///   2. the RoI, a box aligned with S_A: y and z the model's s_y and s_z extended by
///      `roi_margin` (10 %), x `roi_depth_m` (1.1 m). Rule chosen where the paper only says "large
///      enough for the RoI to contain a door or drawer in any state": in x the box spans
///      [-0.05, roi_depth_m - 0.05] m towards the side the part moves to (drawers: +x; doors: the
///      side -o sign(r_y) that the panel's free edge swings to), in y it is centred on the panel's
///      zero-state centre r_y; planar patches (articulation/moving_part.hpp planar_patches) are
///      found in the RoI's image rectangle only;
///   3. one hypothesis per patch with at least `min_patch_points` points inside the RoI (counted
///      at the input resolution: subsampled points x stride^2; paper 1000): x_B parallel to the
///      patch normal; the door state is the angle from x_A to x_B about z_A (for the normal and its
///      opposite, keeping the ones with o theta in [-`state_slack_deg`, 180 deg -
///      `state_slack_deg`]: at 180 deg the panel lies folded onto the wall it closes against and
///      fits that wall), the drawer state is the distance of the patch from the zero-state front
///      along x_A. Patches whose normal is more than `max_normal_angle_deg` from the model's
///      possible x_B (perpendicular to z_A for doors, parallel to x_A for drawers) are not
///      hypotheses;
///   4. every hypothesis gets Psi (articulation/hypothesis_cost.hpp, with zeta) in this frame;
///      those with Psi >= 0 are rejected, the least Psi wins;
///   5. its state. With no hypothesis left a door is taken to be aligned with the optical rays:
///      the state at which the panel's plane contains the camera centre (of the two, the one with
///      o theta in [0, 180 deg); `aligned` is set); a drawer gives found = false.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "doorgeom/articulation/hypothesis_cost.hpp"
#include "doorgeom/articulation/model.hpp"
#include "doorgeom/articulation/moving_part.hpp"
#include "doorgeom/core/camera.hpp"
#include "doorgeom/core/check.hpp"

namespace doorgeom {

/// Parameters of estimate_state (§V).
struct state_params {
  planar_patch_params patches;          ///< step 2
  hypothesis_cost_params cost;          ///< step 4
  double roi_margin = 0.1;              ///< y, z extension of the RoI (§V: 10 %)
  double roi_depth_m = 1.1;             ///< x extent of the RoI (§V: 1.1 m)
  std::size_t min_patch_points = 1000;  ///< at the input resolution (§V: 1000)
  double max_normal_angle_deg = 20.0;   ///< patch normal vs the model's possible x_B
  double state_slack_deg = 10.0;        ///< door states with o theta below 0 kept down to this

  void validate() const {
    patches.validate();
    cost.validate();
    DOORGEOM_CHECK(std::isfinite(roi_margin) && roi_margin >= 0 && roi_margin <= 10,
                   "state_params.roi_margin must be in [0, 10]");
    DOORGEOM_CHECK(std::isfinite(roi_depth_m) && roi_depth_m > 0.05 && roi_depth_m <= 20,
                   "state_params.roi_depth_m must be in (0.05, 20]");
    DOORGEOM_CHECK(min_patch_points >= 3, "state_params.min_patch_points must be >= 3");
    DOORGEOM_CHECK(std::isfinite(max_normal_angle_deg) && max_normal_angle_deg > 0 &&
                       max_normal_angle_deg < 90,
                   "state_params.max_normal_angle_deg must be in (0, 90)");
    DOORGEOM_CHECK(std::isfinite(state_slack_deg) && state_slack_deg >= 0 && state_slack_deg < 90,
                   "state_params.state_slack_deg must be in [0, 90)");
  }
  static state_params paper() {
    state_params p;
    p.cost = hypothesis_cost_params::paper();
    return p;
  }
};

/// The estimated state.
struct state_result {
  bool found = false;
  double state = 0;            ///< theta (rad) or extension (m)
  double cost = 0;             ///< Psi of the chosen hypothesis (0 when aligned)
  bool aligned = false;        ///< no hypothesis: the door is taken edge-on to the camera
  std::size_t hypotheses = 0;  ///< hypotheses evaluated
  void clear() { *this = state_result{}; }
};

/// Scratch of estimate_state.
struct state_workspace {
  planar_patches_workspace patches_ws;
  planar_patches_result patches;
  cuboid_samples samples;
  std::vector<std::uint32_t> inside;
};

namespace detail {

/// The RoI box: lo and hi corners in S_A (step 2).
inline void roi_box(const part_model& m, const state_params& p, Eigen::Vector3d& lo,
                    Eigen::Vector3d& hi) {
  const double sy = m.size.y() * (1 + p.roi_margin), sz = m.size.z() * (1 + p.roi_margin);
  double dir = 1.0;
  if (m.type == part_type::door) dir = -double(m.o) * (m.r.y() < 0 ? -1.0 : 1.0);
  const double x0 = -0.05, x1 = p.roi_depth_m - 0.05;
  lo = Eigen::Vector3d(dir > 0 ? x0 : -x1, m.r.y() - 0.5 * sy, -0.5 * sz);
  hi = Eigen::Vector3d(dir > 0 ? x1 : -x0, m.r.y() + 0.5 * sy, 0.5 * sz);
}

/// The image rectangle [x0, x1) x [y0, y1) of the RoI (clipped; empty when behind the camera).
inline bool roi_pixels(const part_model& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                       const pinhole_camerad& cam, int w, int h, std::array<int, 4>& r) {
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  bool any = false;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d a((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                            (c & 4) ? hi.z() : lo.z());
    Eigen::Vector3d q = m.T_camera_joint * a;
    if (q.z() < 0.1) q.z() = 0.1;  // corners behind the camera: clamp (the rectangle widens)
    any = true;
    const double u = cam.fx * q.x() / q.z() + cam.cx, v = cam.fy * q.y() / q.z() + cam.cy;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  r = {std::max(0, int(std::floor(u0))), std::max(0, int(std::floor(v0))),
       std::min(w, int(std::ceil(u1)) + 1), std::min(h, int(std::ceil(v1)) + 1)};
  return any && r[2] - r[0] >= 2 && r[3] - r[1] >= 2;
}

/// Step 5, no hypothesis: the door state at which the panel plane contains the camera centre.
inline double aligned_state(const part_model& m) {
  const Eigen::Vector3d cam_in_A = m.T_camera_joint.inverse() * Eigen::Vector3d::Zero();
  // the panel's in-plane direction from the axis at theta: Rot_z(theta) (0, sign(r_y))
  const double phi_v = std::atan2(-cam_in_A.y(), -cam_in_A.x());  // from the camera to the axis
  const double phi0 = m.r.y() < 0 ? -M_PI / 2 : M_PI / 2;
  for (double cand : {phi_v - phi0, phi_v + M_PI - phi0}) {
    double t = std::remainder(cand, 2 * M_PI);
    if (m.o * t >= 0 && m.o * t < M_PI) return t;
  }
  return 0;
}

}  // namespace detail

/// DDD-SE (see the file comment).
inline void estimate_state(const part_model& m, const depth_frame& f, const pinhole_camerad& cam,
                           const state_params& p, state_workspace& ws, state_result& out) {
  p.validate();
  m.validate();
  cam.validate();
  DOORGEOM_CHECK(
      f.mask.empty() || (f.mask.width() == f.depth.width() && f.mask.height() == f.depth.height()),
      "estimate_state: the mask must have the depth image's size");
  out.clear();
  Eigen::Vector3d lo, hi;
  detail::roi_box(m, p, lo, hi);
  std::array<int, 4> r{};
  const bool door = m.type == part_type::door;
  sample_cuboid(m.size, p.cost.sample_spacing_m, p.cost.max_samples, ws.samples);
  double best = 0;
  if (detail::roi_pixels(m, lo, hi, cam, f.depth.width(), f.depth.height(), r)) {
    depth_frame sub;
    sub.depth = f.depth.subview(r[0], r[1], r[2] - r[0], r[3] - r[1]);
    if (!f.mask.empty()) sub.mask = f.mask.subview(r[0], r[1], r[2] - r[0], r[3] - r[1]);
    pinhole_camerad c2 = cam;
    c2.cx -= r[0];
    c2.cy -= r[1];
    c2.width = r[2] - r[0];
    c2.height = r[3] - r[1];
    planar_patches(sub, c2, p.patches, ws.patches_ws, ws.patches);
    const Eigen::Isometry3d A_C = m.T_camera_joint.inverse();
    const Eigen::Vector3d xA = m.T_camera_joint.linear().col(0),
                          zA = m.T_camera_joint.linear().col(2);
    const double s2 = double(p.patches.stride) * p.patches.stride;
    const double cmax = std::sin(p.max_normal_angle_deg * M_PI / 180.0);
    for (std::size_t k = 0; k < ws.patches.patches(); ++k) {
      ws.inside.clear();
      for (std::uint32_t q = ws.patches.offsets[k]; q < ws.patches.offsets[k + 1]; ++q) {
        const std::uint32_t i = ws.patches.indices[q];
        const Eigen::Vector3d a = A_C * ws.patches.cloud.points[i].cast<double>();
        if ((a.array() >= lo.array()).all() && (a.array() <= hi.array()).all())
          ws.inside.push_back(i);
      }
      if (double(ws.inside.size()) * s2 < double(p.min_patch_points)) continue;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (std::uint32_t i : ws.inside) c += ws.patches.cloud.points[i].cast<double>();
      c /= double(ws.inside.size());
      Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
      for (std::uint32_t i : ws.inside) {
        const Eigen::Vector3d d = ws.patches.cloud.points[i].cast<double>() - c;
        S.noalias() += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
      Eigen::Vector3d nrm = es.eigenvectors().col(0);
      if (nrm.dot(c) > 0) nrm = -nrm;
      auto consider = [&](double state) {
        ++out.hypotheses;
        const hypothesis_cost hc = evaluate_hypothesis(m, state, ws.samples, f, cam, p.cost);
        if (hc.psi < best) {
          best = hc.psi;
          out.found = true;
          out.state = state;
          out.cost = hc.psi;
        }
      };
      if (door) {
        if (std::abs(nrm.dot(zA)) > cmax) continue;
        const double slack = p.state_slack_deg * M_PI / 180.0;
        for (double sgn : {1.0, -1.0}) {
          const double t = door_state_from_normal(m, sgn * nrm);
          if (std::isfinite(t) && m.o * t >= -slack && m.o * t <= M_PI - slack) consider(t);
        }
      } else {
        if (std::abs(nrm.dot(xA)) < std::cos(p.max_normal_angle_deg * M_PI / 180.0)) continue;
        const Eigen::Vector3d front0 = m.T_camera_joint * Eigen::Vector3d(0.5 * m.size.x(), 0, 0);
        consider(xA.dot(c - front0));
      }
    }
  }
  if (!out.found && door) {
    out.found = true;
    out.aligned = true;
    out.state = detail::aligned_state(m);
    out.cost = 0;
  }
}

/// Convenience overload of estimate_state.
[[nodiscard]] inline state_result estimate_state(const part_model& m, const depth_frame& f,
                                                 const pinhole_camerad& cam,
                                                 const state_params& p = {}) {
  state_workspace ws;
  state_result out;
  estimate_state(m, f, cam, p, ws, out);
  return out;
}

}  // namespace doorgeom
