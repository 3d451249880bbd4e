// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// DDD-THD, teaching by human demonstration (teaching-doors-drawers-ddd §III, §IV): from a depth
/// sequence of a static camera in which a person opens one door or drawer, the model of that
/// part. The orchestrator follows §IV's steps:
///   1. removal of people: the caller's per-frame masks (depth_frame::mask; the paper uses
///      TensorMask, which is outside this library);
///   2. MPHs per frame (articulation/moving_part.hpp, §IV-A);
///   3. integration of MPHs into door/drawer hypotheses (articulation/integrate.hpp, §IV-B);
///   4. the cost of every hypothesis, Psi_Sigma over its temporally consistent Theta*
///      (articulation/hypothesis_cost.hpp, §IV-C);
///   5. the hypothesis with the least cost;
/// with two doorgeom rules (off in paper()):
///   - zero-state refinement (before step 4): a demonstration starts with the part closed, so
///     the zero state of each hypothesis is moved to the state, within +-`zero_search_door_deg`
///     (+-`zero_search_drawer_m`) of the integrated one in steps of `zero_step_door_deg`
///     (`zero_step_drawer_m`), at which the cuboid best fits the first frame (least
///     -Omega + |Phi|); Theta and o follow. It corrects a zero state taken from an MPH of a
///     part already slightly open, or from the most retracted drawer MPH;
///   - zero-state plane fit (after that refinement; fit_zero_state_plane): the fit above is
///     flat within about +-tau / s_y (+-3 deg for a 0.8 m door), so the zero state is then
///     fitted by least squares to the closed front itself: the first frame's points inside
///     the zero-state front face's rectangle (shrunk by `zero_plane_margin` per side, within
///     `zero_plane_window_m` of its plane), a plane through them (least squares), refitted
///     `zero_plane_iterations` times to the points within tau of the last plane; a door's x_A
///     is turned about z_A onto that plane's normal (r, the axis and so the panel's pose at
///     every measured state stay as integrated: only the zero the states count from moves), a
///     drawer's zero state is moved along x_A onto the plane; Theta and o follow;
///   - a hypothesis whose Theta* spans less than `min_state_range_door_deg`
///     (`min_state_range_drawer_m`) explains no motion (a wall, a static carcass) and is not
///     taken;
///   6. its model DM (^C T_A; ^W T_A = ^W T_C ^C T_A with articulation/model.hpp's
///      T_world_joint) and the states of Theta*; a door's o is the sign of the sum of the states
///      of Theta* (the integrated o also counts MPHs that Theta* leaves out).
/// Fewer than 3 frames, no motion, or no hypothesis with a negative cost give found = false.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "doorgeom/articulation/hypothesis_cost.hpp"
#include "doorgeom/articulation/integrate.hpp"
#include "doorgeom/articulation/model.hpp"
#include "doorgeom/articulation/moving_part.hpp"
#include "doorgeom/core/camera.hpp"

namespace doorgeom {

/// Parameters of teach_from_demonstration: those of each step.
struct teach_params {
  moving_part_params moving;              ///< §IV-A
  integrate_params integration;           ///< §IV-B
  hypothesis_cost_params cost;            ///< §IV-C
  std::size_t min_frames = 3;             ///< fewer frames: no model
  bool refine_zero_state = true;          ///< zero-state refinement on the first frame (paper: off)
  double zero_search_door_deg = 15.0;     ///< its search range, doors, deg
  double zero_step_door_deg = 1.0;        ///< its step, doors, deg
  double zero_search_drawer_m = 0.1;      ///< its search range, drawers, m
  double zero_step_drawer_m = 0.005;      ///< its step, drawers, m
  bool fit_zero_plane = true;             ///< zero-state plane fit (paper: off)
  double zero_plane_margin = 0.1;         ///< its face shrink per side, fraction of s_y, s_z
  double zero_plane_window_m = 0.15;      ///< its first selection: distance from the face, m
  std::size_t zero_plane_iterations = 3;  ///< its refits to the points within tau
  std::size_t zero_plane_min_points = 50;  ///< fewer points in the face: no fit
  double min_state_range_door_deg = 10.0;  ///< least span of Theta*, doors (paper: 0)
  double min_state_range_drawer_m = 0.05;  ///< least span of Theta*, drawers (paper: 0)

  void validate() const {
    moving.validate();
    integration.validate();
    cost.validate();
    DOORGEOM_CHECK(min_frames >= 3, "teach_params.min_frames must be >= 3");
    DOORGEOM_CHECK(std::isfinite(zero_search_door_deg) && zero_search_door_deg >= 0 &&
                       zero_search_door_deg <= 90,
                   "teach_params.zero_search_door_deg must be in [0, 90]");
    DOORGEOM_CHECK(std::isfinite(zero_step_door_deg) && zero_step_door_deg >= 0.05,
                   "teach_params.zero_step_door_deg must be >= 0.05");
    DOORGEOM_CHECK(std::isfinite(zero_search_drawer_m) && zero_search_drawer_m >= 0 &&
                       zero_search_drawer_m <= 2,
                   "teach_params.zero_search_drawer_m must be in [0, 2]");
    DOORGEOM_CHECK(std::isfinite(zero_step_drawer_m) && zero_step_drawer_m >= 0.0005,
                   "teach_params.zero_step_drawer_m must be >= 0.0005");
    DOORGEOM_CHECK(
        std::isfinite(zero_plane_margin) && zero_plane_margin >= 0 && zero_plane_margin < 0.5,
        "teach_params.zero_plane_margin must be in [0, 0.5)");
    DOORGEOM_CHECK(
        std::isfinite(zero_plane_window_m) && zero_plane_window_m > 0 && zero_plane_window_m <= 2,
        "teach_params.zero_plane_window_m must be in (0, 2]");
    DOORGEOM_CHECK(zero_plane_iterations <= 100,
                   "teach_params.zero_plane_iterations must be <= 100");
    DOORGEOM_CHECK(zero_plane_min_points >= 3, "teach_params.zero_plane_min_points must be >= 3");
    DOORGEOM_CHECK(std::isfinite(min_state_range_door_deg) && min_state_range_door_deg >= 0,
                   "teach_params.min_state_range_door_deg must be finite and >= 0");
    DOORGEOM_CHECK(std::isfinite(min_state_range_drawer_m) && min_state_range_drawer_m >= 0,
                   "teach_params.min_state_range_drawer_m must be finite and >= 0");
  }
  /// The paper's method: tau = 3 eps (§VI-B), no zero-state refinement, no motion rule;
  /// everything the paper leaves open as the defaults.
  static teach_params paper() {
    teach_params p;
    p.cost = hypothesis_cost_params::paper();
    p.refine_zero_state = false;
    p.fit_zero_plane = false;
    p.min_state_range_door_deg = 0;
    p.min_state_range_drawer_m = 0;
    return p;
  }
};

/// The taught model.
struct teach_result {
  bool found = false;
  part_model model;                  ///< DM, ^C T_A in the teaching camera
  std::vector<state_sample> states;  ///< Theta* of the chosen hypothesis
  double cost = 0;                   ///< Psi_Sigma(H*, Theta*)
  std::size_t mphs = 0;              ///< MPHs found (§IV-A)
  std::size_t hypotheses = 0;        ///< hypotheses evaluated (§IV-B)
  void clear() {
    found = false;
    model = part_model{};
    states.clear();
    cost = 0;
    mphs = hypotheses = 0;
  }
};

/// Scratch of teach_from_demonstration.
struct teach_workspace {
  moving_part_workspace moving;
  moving_parts_result mph;
  integrate_result hyps;
  sequence_cost_workspace cost_ws;
  sequence_cost cost;
  std::vector<Eigen::Vector3d> zero_points;  ///< fit_zero_state_plane's points
};

/// The zero-state plane fit (see the file comment): `H`'s zero state fitted by least squares to
/// the closed front seen in `first` (the first frame of the demonstration). Returns false (H
/// unchanged) when fewer than `zero_plane_min_points` points lie in the face or a door's fitted
/// normal is within 45 deg of z_A.
inline bool fit_zero_state_plane(part_hypothesis& H, const depth_frame& first,
                                 const pinhole_camerad& cam, const teach_params& p,
                                 std::vector<Eigen::Vector3d>& pts) {
  const part_model& m = H.model;
  const bool door = m.type == part_type::door;
  const Eigen::Isometry3d A_C = m.T_camera_joint.inverse();
  const double hy = (0.5 - p.zero_plane_margin) * m.size.y(),
               hz = (0.5 - p.zero_plane_margin) * m.size.z(), fx = m.r.x() + 0.5 * m.size.x();
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const Eigen::Vector3d& q : front_face_corners(m, 0.0)) {
    if (q.z() < 0.05) return false;
    const double u = cam.fx * q.x() / q.z() + cam.cx, v = cam.fy * q.y() / q.z() + cam.cy;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  const int w = first.depth.width(), h = first.depth.height();
  const int x0 = std::max(0, int(std::floor(u0))), x1 = std::min(w - 1, int(std::ceil(u1)));
  const int y0 = std::max(0, int(std::floor(v0))), y1 = std::min(h - 1, int(std::ceil(v1)));
  pts.clear();
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float z = first.depth(x, y);
      if (!std::isfinite(z) || z <= 0) continue;
      if (!first.mask.empty() && first.mask(x, y) != 0) continue;
      const Eigen::Vector3d c((x - cam.cx) * z / cam.fx, (y - cam.cy) * z / cam.fy, z);
      const Eigen::Vector3d a = A_C * c;
      if (std::abs(a.y() - m.r.y()) > hy || std::abs(a.z()) > hz) continue;
      if (std::abs(a.x() - fx) > p.zero_plane_window_m) continue;
      pts.push_back(c);
    }
  Eigen::Vector3d n = m.T_camera_joint.linear().col(0), c0 = Eigen::Vector3d::Zero();
  std::size_t used = 0;
  for (std::size_t it = 0; it <= p.zero_plane_iterations; ++it) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    std::size_t k = 0;
    for (const Eigen::Vector3d& q : pts)
      if (it == 0 || std::abs(n.dot(q - c0)) <= p.cost.fit_tolerance_m) {
        c += q;
        ++k;
      }
    if (k < p.zero_plane_min_points) break;
    c /= double(k);
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& q : pts)
      if (it == 0 || std::abs(n.dot(q - c0)) <= p.cost.fit_tolerance_m)
        S.noalias() += (q - c) * (q - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
    n = es.eigenvectors().col(0);
    if (n.dot(c) > 0) n = -n;  // towards the camera, as x_A
    c0 = c;
    used = k;
  }
  if (used < p.zero_plane_min_points) return false;
  const Eigen::Vector3d xA = m.T_camera_joint.linear().col(0);
  double shift = 0;  // the states' change
  if (door) {
    const double t = door_state_from_normal(m, n);
    const Eigen::Vector3d zA = m.T_camera_joint.linear().col(2);
    if (!std::isfinite(t) || std::abs(n.dot(zA)) > std::sqrt(0.5)) return false;
    H.model.T_camera_joint.rotate(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()));
    shift = t;
  } else {
    const double e = xA.dot(c0 - m.T_camera_joint.translation()) - 0.5 * m.size.x();
    H.model.T_camera_joint.pretranslate(e * xA);
    shift = e;
  }
  double sum = 0;
  for (auto& st : H.states) {
    st.state -= shift;
    sum += st.state;
  }
  if (door) H.model.o = sum < 0 ? -1 : 1;
  return true;
}

namespace detail {

/// The zero-state refinement (see the file comment): H's zero state moved to the best fit of
/// frame 0.
inline void refine_zero_state(part_hypothesis& H, const std::vector<depth_frame>& frames,
                              const pinhole_camerad& cam, const teach_params& p,
                              cuboid_samples& samples) {
  const bool door = H.model.type == part_type::door;
  const double range = door ? p.zero_search_door_deg * M_PI / 180.0 : p.zero_search_drawer_m;
  const double step = door ? p.zero_step_door_deg * M_PI / 180.0 : p.zero_step_drawer_m;
  sample_cuboid(H.model.size, p.cost.sample_spacing_m, p.cost.max_samples, samples);
  const int n = static_cast<int>(std::floor(range / step));
  double best = std::numeric_limits<double>::infinity(), best_d = 0;
  for (int i = -n; i <= n; ++i) {
    const double d = i * step;
    const hypothesis_cost c = evaluate_hypothesis(H.model, d, samples, frames[0], cam, p.cost);
    const double v = -c.omega + std::abs(c.phi);
    if (v < best || (v == best && std::abs(d) < std::abs(best_d))) {
      best = v;
      best_d = d;
    }
  }
  if (best_d == 0) return;
  H.model.T_camera_joint = H.model.T_camera_joint * T_joint_panel(
                                                        [&] {
                                                          part_model shift = H.model;
                                                          shift.r.setZero();
                                                          return shift;
                                                        }(),
                                                        best_d);
  double sum = 0;
  for (auto& s : H.states) {
    s.state -= best_d;
    sum += s.state;
  }
  if (door) H.model.o = sum < 0 ? -1 : 1;
}

/// Steps 4-6: evaluate every hypothesis, keep the least Psi_Sigma.
inline void select_hypothesis(const std::vector<depth_frame>& frames, const pinhole_camerad& cam,
                              const teach_params& p, teach_workspace& ws, teach_result& out) {
  double best = 0;
  for (part_hypothesis& H : ws.hyps.hypotheses) {
    if (p.refine_zero_state) refine_zero_state(H, frames, cam, p, ws.cost_ws.samples);
    if (p.fit_zero_plane) fit_zero_state_plane(H, frames[0], cam, p, ws.zero_points);
    evaluate_sequence(H, frames, cam, p.cost, ws.cost_ws, ws.cost);
    if (ws.cost.best.chosen.empty() || !(ws.cost.best.cost < best)) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i : ws.cost.best.chosen) {
      lo = std::min(lo, H.states[i].state);
      hi = std::max(hi, H.states[i].state);
    }
    const double need = H.model.type == part_type::door ? p.min_state_range_door_deg * M_PI / 180.0
                                                        : p.min_state_range_drawer_m;
    if (hi - lo < need) continue;
    best = ws.cost.best.cost;
    out.found = true;
    out.model = H.model;
    out.cost = best;
    out.states.clear();
    double sum = 0;
    for (std::size_t i : ws.cost.best.chosen) {
      out.states.push_back(H.states[i]);
      sum += H.states[i].state;
    }
    if (out.model.type == part_type::door) out.model.o = sum < 0 ? -1 : 1;
  }
}

}  // namespace detail

/// DDD-THD (see the file comment).
inline void teach_from_demonstration(const std::vector<depth_frame>& frames,
                                     const pinhole_camerad& cam, const teach_params& p,
                                     teach_workspace& ws, teach_result& out) {
  p.validate();
  cam.validate();
  out.clear();
  if (frames.size() < p.min_frames) return;
  extract_moving_parts(frames, cam, p.moving, ws.moving, ws.mph);  // steps 1-2
  out.mphs = ws.mph.hypotheses.size();
  integrate_hypotheses(ws.mph.hypotheses, p.integration, ws.hyps);  // step 3
  out.hypotheses = ws.hyps.hypotheses.size();
  detail::select_hypothesis(frames, cam, p, ws, out);  // steps 4-6
}

/// Convenience overload of teach_from_demonstration.
[[nodiscard]] inline teach_result teach_from_demonstration(const std::vector<depth_frame>& frames,
                                                           const pinhole_camerad& cam,
                                                           const teach_params& p = {}) {
  teach_workspace ws;
  teach_result out;
  teach_from_demonstration(frames, cam, p, ws, out);
  return out;
}

}  // namespace doorgeom
