// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD step 7, region refinement (Grompone von Gioi et al., "LSD: a Line Segment Detector", IPOL
/// 2012, §4.7): a region whose rectangle has a density of aligned points k / (length · width)
/// below D is first regrown from its seed with the tolerance τ' = 2 x the standard deviation of
/// the level-line angles (relative to the seed's) of the pixels within one rectangle width of the
/// seed; while the density is still below D, the region is cut to the pixels within a radius
/// around the seed, starting at the farther rectangle end's distance and shrinking by 0.75 each
/// time. A region of fewer than 2 pixels is rejected. Internal (namespace doorgeom::detail).

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "doorgeom/detail/lsd/common.hpp"
#include "doorgeom/detail/lsd/rectangle.hpp"
#include "doorgeom/detail/lsd/region.hpp"

namespace doorgeom {

namespace detail {

/// §4.7 τ': 2 x the standard deviation of the angles between the seed's level-line vector and
/// those of the region's pixels closer than `radius` to the seed (0 when there are none). Frees
/// every pixel of the region (status unused) for the regrowing.
inline double refine_tolerance(lsd_grid& g, const lsd_region& reg, double radius) {
  const lsd_region_point seed = reg[0];
  const float su = g.dir[2 * static_cast<std::size_t>(seed.index)];
  const float sv = g.dir[2 * static_cast<std::size_t>(seed.index) + 1];
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const auto& pt : reg) {
    g.status[static_cast<std::size_t>(pt.index)] = lsd_unused;
    const double ddx = pt.x - seed.x, ddy = pt.y - seed.y;
    if (ddx * ddx + ddy * ddy < radius * radius) {
      const float u = g.dir[2 * static_cast<std::size_t>(pt.index)];
      const float v = g.dir[2 * static_cast<std::size_t>(pt.index) + 1];
      const double a =
          std::atan2(static_cast<double>(su * v - sv * u), static_cast<double>(su * u + sv * v));
      sum += a;
      sum2 += a * a;
      ++n;
    }
  }
  const double mean = n > 0 ? sum / n : 0.0;
  const double var = n > 0 ? std::max(0.0, sum2 / n - mean * mean) : 0.0;
  return 2.0 * std::sqrt(var);
}

/// §4.7 second step: cut the region to the pixels within radius r of its seed (the others
/// unused again), r from the farther rectangle end's distance, r *= 0.75 before each cut, until
/// the density reaches `density_threshold`. False when fewer than 2 pixels remain.
inline bool shrink_region(lsd_grid& g, lsd_region& reg, lsd_rect& rec, double density_threshold,
                          bool squared) {
  const lsd_region_point seed = reg[0];
  const double e1x = rec.cx + rec.lmin * rec.dx, e1y = rec.cy + rec.lmin * rec.dy;
  const double e2x = rec.cx + rec.lmax * rec.dx, e2y = rec.cy + rec.lmax * rec.dy;
  double rad =
      std::max(std::hypot(e1x - seed.x, e1y - seed.y), std::hypot(e2x - seed.x, e2y - seed.y));
  while (rect_density(rec, reg.size) < density_threshold) {
    rad *= 0.75;
    std::size_t keep = 0;
    for (std::size_t i = 0; i < reg.size; ++i) {
      const double ddx = reg[i].x - seed.x, ddy = reg[i].y - seed.y;
      if (ddx * ddx + ddy * ddy <= rad * rad)
        reg[keep++] = reg[i];
      else
        g.status[static_cast<std::size_t>(reg[i].index)] = lsd_unused;
    }
    reg.size = keep;
    if (reg.size < 2) return false;
    rec = region_to_rect(g, reg, rec.p, squared);
  }
  return true;
}

/// LSD §4.7: accept `reg` (rectangle `rec`) as it is when its density reaches
/// `density_threshold`, else regrow it with τ' and, if still too sparse, shrink it; `reg` and
/// `rec` are replaced. Returns false when the region is rejected.
inline bool refine_region(lsd_grid& g, lsd_region& reg, lsd_rect& rec, double density_threshold,
                          bool squared) {
  if (rect_density(rec, reg.size) >= density_threshold) return true;
  const lsd_region_point seed = reg[0];
  const double tau2 = refine_tolerance(g, reg, rec.width());
  grow_region(g, reg, seed.index, seed.x, seed.y, static_cast<float>(std::cos(tau2)));
  if (reg.size < 2) return false;
  rec = region_to_rect(g, reg, rec.p, squared);
  if (rect_density(rec, reg.size) >= density_threshold) return true;
  return shrink_region(g, reg, rec, density_threshold, squared);
}

}  // namespace detail

}  // namespace doorgeom
