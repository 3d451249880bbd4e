// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD step 8, rectangle improvement (Grompone von Gioi et al., "LSD: a Line Segment Detector",
/// IPOL 2012, §4.8): while a rectangle is not yet meaningful (-log10 NFA <= -log10 ε), try
/// variants and keep the one of lowest NFA: finer precisions p/2, ..., p/32; thinner rectangles
/// (width - 0.5 px per step, 5 steps); one side moved in by 0.5 px per step, then the other; finer
/// precisions again. doorgeom's band is [w_min, w_max] (not symmetric around the centre), so a
/// thinner rectangle moves both sides in by 0.25 px and a side move shifts the output line by
/// 0.25 px (r.offset). Each stage's variants are counted in one scan (nfa_batch.hpp). Internal
/// (namespace doorgeom::detail).

#include "doorgeom/detail/lsd/common.hpp"
#include "doorgeom/detail/lsd/nfa.hpp"
#include "doorgeom/detail/lsd/nfa_batch.hpp"
#include "doorgeom/detail/lsd/rectangle.hpp"

namespace doorgeom {

namespace detail {

/// One §4.8 stage: up to five variants of `rec`, each made from the previous by `step` (which
/// returns false when no further variant exists); `rec` and `best` become the best variant when
/// it beats `best`.
template <class Step>
inline void lsd_improve_stage(const lsd_grid& g, lsd_nfa_tables& t, lsd_rect& rec, double& best,
                              Step step) {
  lsd_rect cand[5];
  double v[5];
  int m = 0;
  lsd_rect r = rec;
  for (int i = 0; i < 5; ++i) {
    if (!step(r)) break;
    cand[m++] = r;
  }
  if (m == 0) return;
  const lsd_rect base = rec;
  rect_log_nfa_batch(g, t, base, m, cand, v);
  for (int j = 0; j < m; ++j)
    if (v[j] > best) {
      best = v[j];
      rec = cand[j];
    }
}

/// LSD §4.6 and §4.8: the -log10 NFA of `rec`, improved (and `rec` replaced by the best variant)
/// while it is not above log_eps. Returns the final -log10 NFA.
inline double improve_rect(const lsd_grid& g, lsd_nfa_tables& t, lsd_rect& rec, double log_eps) {
  double best = rect_log_nfa(g, t, rec);
  if (best > log_eps) return best;
  auto finer = [](lsd_rect& r) {
    r.p *= 0.5;
    return true;
  };
  lsd_improve_stage(g, t, rec, best, finer);
  if (best > log_eps) return best;
  lsd_improve_stage(g, t, rec, best, [](lsd_rect& r) {
    if (r.width() - 0.5 < 0.5) return false;
    r.wmin += 0.25;
    r.wmax -= 0.25;
    return true;
  });
  if (best > log_eps) return best;
  lsd_improve_stage(g, t, rec, best, [](lsd_rect& r) {
    if (r.width() - 0.5 < 0.5) return false;
    r.wmin += 0.5;
    r.offset += 0.25;
    return true;
  });
  if (best > log_eps) return best;
  lsd_improve_stage(g, t, rec, best, [](lsd_rect& r) {
    if (r.width() - 0.5 < 0.5) return false;
    r.wmax -= 0.5;
    r.offset -= 0.25;
    return true;
  });
  if (best > log_eps) return best;
  lsd_improve_stage(g, t, rec, best, finer);
  return best;
}

}  // namespace detail

}  // namespace doorgeom
