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

#include "doorgeom/articulation/hypothesis_cost.hpp"
#include "doorgeom/articulation/integrate.hpp"
#include "doorgeom/articulation/model.hpp"
#include "doorgeom/articulation/moving_part.hpp"
#include "doorgeom/core/camera.hpp"

namespace doorgeom {

/// Parameters of teach_from_demonstration: those of each step.
struct teach_params {
  moving_part_params moving;           ///< §IV-A
  integrate_params integration;        ///< §IV-B
  hypothesis_cost_params cost;         ///< §IV-C
  std::size_t min_frames = 3;          ///< fewer frames: no model
  bool refine_zero_state = true;       ///< zero-state refinement on the first frame (paper: off)
  double zero_search_door_deg = 15.0;  ///< its search range, doors, deg
  double zero_step_door_deg = 1.0;     ///< its step, doors, deg
  double zero_search_drawer_m = 0.1;   ///< its search range, drawers, m
  double zero_step_drawer_m = 0.005;   ///< its step, drawers, m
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
};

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
