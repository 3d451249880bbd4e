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
///   6. its model DM (^C T_A; ^W T_A = ^W T_C ^C T_A with articulation/model.hpp's
///      T_world_joint) and the states of Theta*.
/// Fewer than 3 frames, no motion, or no hypothesis with a negative cost give found = false.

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
  moving_part_params moving;     ///< §IV-A
  integrate_params integration;  ///< §IV-B
  hypothesis_cost_params cost;   ///< §IV-C
  std::size_t min_frames = 3;    ///< fewer frames: no model

  void validate() const {
    moving.validate();
    integration.validate();
    cost.validate();
    DOORGEOM_CHECK(min_frames >= 3, "teach_params.min_frames must be >= 3");
  }
  /// The paper's printed values (tau = 3 eps); everything the paper leaves open as the defaults.
  static teach_params paper() {
    teach_params p;
    p.cost = hypothesis_cost_params::paper();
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

/// Steps 4-6: evaluate every hypothesis, keep the least Psi_Sigma.
inline void select_hypothesis(const std::vector<depth_frame>& frames, const pinhole_camerad& cam,
                              const teach_params& p, teach_workspace& ws, teach_result& out) {
  double best = 0;
  for (const part_hypothesis& H : ws.hyps.hypotheses) {
    evaluate_sequence(H, frames, cam, p.cost, ws.cost_ws, ws.cost);
    if (ws.cost.best.chosen.empty() || !(ws.cost.best.cost < best)) continue;
    best = ws.cost.best.cost;
    out.found = true;
    out.model = H.model;
    out.cost = best;
    out.states.clear();
    for (std::size_t i : ws.cost.best.chosen) out.states.push_back(H.states[i]);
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
