// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// LSD step 3, pseudo-ordering of the pixels (Grompone von Gioi et al., "LSD: a Line Segment
/// Detector", IPOL 2012, §4.3): the pixels with an angle by decreasing |g|, in n_bins bins of
/// equal width over [0, max |g|] (one counting sort; raster order within a bin). Internal
/// (namespace doorgeom::detail).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "doorgeom/detail/lsd/common.hpp"

namespace doorgeom {

namespace detail {

/// Buffers of the pseudo-ordering.
struct lsd_ordering {
  std::vector<std::int32_t> order;           ///< grid indices, seeds in visiting order
  std::vector<std::int32_t> histogram;       ///< n_bins + 1 counters, then bin starts
  std::vector<std::int32_t> candidate_bins;  ///< reversed bin of each candidate
};

/// Sizes the buffers for a sub-sampled image of ns pixels (the worst case: every pixel).
inline void prepare_ordering(lsd_ordering& o, std::size_t ns) {
  o.order.resize(ns);
  o.candidate_bins.resize(ns);
}

/// LSD §4.3: o.order[0 .. g.n_defined) = g.candidates sorted by bin b = floor(|g| n_bins / max |g|)
/// (clamped to n_bins - 1) in decreasing b, stably (raster order within a bin). g.max_mag > 0.
inline void pseudo_order(const lsd_grid& g, int n_bins, lsd_ordering& o) {
  const int nb = n_bins;
  o.histogram.assign(static_cast<std::size_t>(nb) + 1, 0);
  const float f = static_cast<float>(nb) / g.max_mag;
  auto bin = [&](std::int32_t i) {
    int b = static_cast<int>(g.mag[static_cast<std::size_t>(i)] * f);
    return b >= nb ? nb - 1 : b;
  };
  const std::int32_t* cand = g.candidates.data();
  std::int32_t* rb = o.candidate_bins.data();  // bins computed once, read back sequentially
  std::int32_t* hist = o.histogram.data();
  for (std::size_t c = 0; c < g.n_defined; ++c) {
    rb[c] = nb - 1 - bin(cand[c]);
    ++hist[rb[c] + 1];
  }
  for (int b = 0; b < nb; ++b) hist[b + 1] += hist[b];
  std::int32_t* order = o.order.data();
  for (std::size_t c = 0; c < g.n_defined; ++c) order[hist[rb[c]]++] = cand[c];
}

}  // namespace detail

}  // namespace doorgeom
