// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Hypothesis evaluation and selection (teaching-doors-drawers-ddd §IV-C).
///
/// - Psi(H, k) = zeta(H, k) (-Omega(H, k) + |Phi(H, k)|), zeta = 1 + exp(-(theta / sigma)^2),
///   sigma = 5 deg for doors and 0.05 m for drawers.
/// - Omega and Phi "as described in [18]" (not given in the paper). doorgeom's rule, in the
///   spirit of [18]'s scene fitting and transparency terms: the cuboid's faces that look at the
///   camera are sampled on a grid of `sample_spacing_m`; each sample q is placed by ^C T_B for
///   the state and projected into depth image k; with the measured depth z at that pixel (the
///   nearest pixel; missing, masked or outside the image: no evidence),
///     |z - q_z| <= tau:  the sample fits the scene, Omega += a,
///     z - q_z > tau:     the camera sees through the model (the measured surface is behind it):
///                        Phi += a (transparency),
///     z - q_z < -tau:    the sample is occluded: no evidence,
///   with a = sample_spacing_m^2, so Omega and Phi are areas (m^2) and a large, well-fitting
///   panel scores better than a small one. tau = `fit_tolerance_m`; paper(): 3 epsilon = 0.0204 m
///   from §VI-B's plane-fit noise epsilon = 0.0068 m.
/// - Psi_Sigma(H, Theta') = sum over Theta' of min(Psi, 0).
/// - consistent_subsequence: the temporally consistent Theta* (dynamic programme): among the
///   subsequences of Theta (frame order) whose successive states differ by at most
///   `max_state_change` the one with the least Psi_Sigma. Rule chosen: pairs with Psi >= 0 are
///   never part of Theta* (they add nothing to Psi_Sigma and §V rejects positive costs); ties
///   keep the earlier predecessor.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "doorgeom/articulation/integrate.hpp"
#include "doorgeom/articulation/model.hpp"
#include "doorgeom/articulation/moving_part.hpp"
#include "doorgeom/core/camera.hpp"
#include "doorgeom/core/check.hpp"

namespace doorgeom {

/// Parameters of the hypothesis evaluation (§IV-C).
struct hypothesis_cost_params {
  double sample_spacing_m = 0.01;           ///< grid of the cuboid surface samples, m
  double fit_tolerance_m = 0.04;            ///< tau, m (paper: 3 eps = 0.0204, §VI-B)
  double sigma_door_deg = 5.0;              ///< sigma of zeta for doors (§IV-C: 5 deg)
  double sigma_drawer_m = 0.05;             ///< sigma of zeta for drawers (§IV-C: 0.05 m)
  double max_state_change_door_deg = 30.0;  ///< temporal constraint of Theta*, doors
  double max_state_change_drawer_m = 0.15;  ///< temporal constraint of Theta*, drawers
  std::size_t max_samples = 200000;         ///< bound on the samples of one cuboid

  void validate() const {
    DOORGEOM_CHECK(std::isfinite(sample_spacing_m) && sample_spacing_m >= 0.001,
                   "hypothesis_cost_params.sample_spacing_m must be >= 0.001");
    DOORGEOM_CHECK(std::isfinite(fit_tolerance_m) && fit_tolerance_m > 0,
                   "hypothesis_cost_params.fit_tolerance_m must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(sigma_door_deg) && sigma_door_deg > 0,
                   "hypothesis_cost_params.sigma_door_deg must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(sigma_drawer_m) && sigma_drawer_m > 0,
                   "hypothesis_cost_params.sigma_drawer_m must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(max_state_change_door_deg) && max_state_change_door_deg > 0,
                   "hypothesis_cost_params.max_state_change_door_deg must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(max_state_change_drawer_m) && max_state_change_drawer_m > 0,
                   "hypothesis_cost_params.max_state_change_drawer_m must be finite and > 0");
    DOORGEOM_CHECK(max_samples >= 6 && max_samples <= 10000000,
                   "hypothesis_cost_params.max_samples must be in [6, 1e7]");
  }
  /// The paper's values: tau = 3 eps (§VI-B).
  static hypothesis_cost_params paper() {
    hypothesis_cost_params p;
    p.fit_tolerance_m = 3 * 0.0068;
    return p;
  }
};

/// Omega, Phi and Psi of one hypothesis state in one frame.
struct hypothesis_cost {
  double omega = 0;  ///< scene fitting, m^2
  double phi = 0;    ///< transparency, m^2
  double zeta = 1;   ///< zero-state factor
  double psi = 0;    ///< Psi = zeta (-Omega + |Phi|)
};

/// Surface samples of a cuboid in S_B (outward face normal beside each point).
struct cuboid_samples {
  std::vector<Eigen::Vector3d> points, normals;
  double area = 0;  ///< area per sample, m^2
};

/// Samples the six faces of a cuboid of size s centred at S_B's origin on a grid of `spacing`
/// (at least 2 x 2 per face; the spacing grows when more than max_samples would be needed).
inline void sample_cuboid(const Eigen::Vector3d& s, double spacing, std::size_t max_samples,
                          cuboid_samples& out) {
  out.points.clear();
  out.normals.clear();
  const double total = 2 * (s.x() * s.y() + s.y() * s.z() + s.x() * s.z());
  double sp = spacing;
  if (total / (sp * sp) > double(max_samples)) sp = std::sqrt(total / double(max_samples));
  out.area = sp * sp;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const int na = std::max(1, static_cast<int>(std::floor(s[a] / sp))),
                nb = std::max(1, static_cast<int>(std::floor(s[b] / sp)));
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      for (int i = 0; i < na; ++i)
        for (int j = 0; j < nb; ++j) {
          Eigen::Vector3d q;
          q[axis] = 0.5 * sign * s[axis];
          q[a] = -0.5 * s[a] + (i + 0.5) * s[a] / na;
          q[b] = -0.5 * s[b] + (j + 0.5) * s[b] / nb;
          out.points.push_back(q);
          out.normals.push_back(n);
        }
    }
}

/// zeta(H, k) = 1 + exp(-(theta / sigma)^2) (§IV-C).
inline double zero_state_factor(part_type t, double state, const hypothesis_cost_params& p) {
  const double sigma = t == part_type::door ? p.sigma_door_deg * M_PI / 180.0 : p.sigma_drawer_m;
  return 1.0 + std::exp(-(state / sigma) * (state / sigma));
}

/// Omega, Phi and Psi of model `m` at `state` against depth frame `f` (see the file comment);
/// `samples` from sample_cuboid(m.size, ...).
inline hypothesis_cost evaluate_hypothesis(const part_model& m, double state,
                                           const cuboid_samples& samples, const depth_frame& f,
                                           const pinhole_camerad& cam,
                                           const hypothesis_cost_params& p) {
  hypothesis_cost c;
  const Eigen::Isometry3d T = T_camera_panel(m, state);
  const Eigen::Matrix3d R = T.linear();
  const int w = f.depth.width(), h = f.depth.height();
  for (std::size_t i = 0; i < samples.points.size(); ++i) {
    const Eigen::Vector3d q = T * samples.points[i];
    if (!(q.z() > 0.05)) continue;
    if ((R * samples.normals[i]).dot(q) >= 0) continue;  // face turned away from the camera
    const double u = cam.fx * q.x() / q.z() + cam.cx, v = cam.fy * q.y() / q.z() + cam.cy;
    const int x = static_cast<int>(std::lround(u)), y = static_cast<int>(std::lround(v));
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    if (!f.mask.empty() && f.mask(x, y) != 0) continue;
    const float z = f.depth(x, y);
    if (!(std::isfinite(z) && z > 0)) continue;
    const double e = double(z) - q.z();
    if (std::abs(e) <= p.fit_tolerance_m)
      c.omega += samples.area;
    else if (e > p.fit_tolerance_m)
      c.phi += samples.area;
  }
  c.zeta = zero_state_factor(m.type, state, p);
  c.psi = c.zeta * (-c.omega + std::abs(c.phi));
  return c;
}

/// Theta* and Psi_Sigma of §IV-C.
struct subsequence_result {
  std::vector<std::size_t> chosen;  ///< indices into Theta, increasing
  double cost = 0;                  ///< Psi_Sigma(H, Theta*) <= 0
};

/// Scratch of consistent_subsequence.
struct subsequence_workspace {
  std::vector<double> best;
  std::vector<std::ptrdiff_t> prev;
};

/// The temporally consistent subsequence Theta* (dynamic programme, see the file comment):
/// `states` in frame order, `psi[i]` the cost of states[i].
inline void consistent_subsequence(const std::vector<state_sample>& states,
                                   const std::vector<double>& psi, double max_change,
                                   subsequence_workspace& ws, subsequence_result& out) {
  DOORGEOM_CHECK(states.size() == psi.size(),
                 "consistent_subsequence: psi must have one cost per state");
  DOORGEOM_CHECK(std::isfinite(max_change) && max_change >= 0,
                 "consistent_subsequence: max_change must be finite and >= 0");
  out.chosen.clear();
  out.cost = 0;
  const std::size_t n = states.size();
  ws.best.assign(n, 0.0);
  ws.prev.assign(n, -1);
  std::ptrdiff_t end = -1;
  for (std::size_t j = 0; j < n; ++j) {
    if (!(psi[j] < 0)) continue;
    double b = 0;
    std::ptrdiff_t pj = -1;
    for (std::size_t i = 0; i < j; ++i) {
      if (!(psi[i] < 0) || states[i].frame >= states[j].frame) continue;
      if (std::abs(states[j].state - states[i].state) > max_change) continue;
      if (ws.best[i] < b) {
        b = ws.best[i];
        pj = static_cast<std::ptrdiff_t>(i);
      }
    }
    ws.best[j] = psi[j] + b;
    ws.prev[j] = pj;
    if (end < 0 || ws.best[j] < out.cost) {
      out.cost = ws.best[j];
      end = static_cast<std::ptrdiff_t>(j);
    }
  }
  for (std::ptrdiff_t j = end; j >= 0; j = ws.prev[static_cast<std::size_t>(j)])
    out.chosen.push_back(static_cast<std::size_t>(j));
  std::reverse(out.chosen.begin(), out.chosen.end());
}

/// A hypothesis' evaluation over its state sequence.
struct sequence_cost {
  std::vector<hypothesis_cost> per_state;  ///< Psi for every (theta, k) of Theta
  subsequence_result best;                 ///< Theta* and Psi_Sigma(H, Theta*)
};

/// Scratch of evaluate_sequence.
struct sequence_cost_workspace {
  cuboid_samples samples;
  std::vector<double> psi;
  subsequence_workspace dp;
};

/// Psi for every state of H against its frame of `frames`, then Theta* (§IV-C).
inline void evaluate_sequence(const part_hypothesis& H, const std::vector<depth_frame>& frames,
                              const pinhole_camerad& cam, const hypothesis_cost_params& p,
                              sequence_cost_workspace& ws, sequence_cost& out) {
  p.validate();
  out.per_state.clear();
  sample_cuboid(H.model.size, p.sample_spacing_m, p.max_samples, ws.samples);
  ws.psi.clear();
  for (const state_sample& s : H.states) {
    hypothesis_cost c;
    if (s.frame < frames.size())
      c = evaluate_hypothesis(H.model, s.state, ws.samples, frames[s.frame], cam, p);
    out.per_state.push_back(c);
    ws.psi.push_back(c.psi);
  }
  const double dmax = H.model.type == part_type::door ? p.max_state_change_door_deg * M_PI / 180.0
                                                      : p.max_state_change_drawer_m;
  consistent_subsequence(H.states, ws.psi, dmax, ws.dp, out.best);
}

}  // namespace doorgeom
