// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The 1-D depth graph and its segmentation by the sliding-window standard deviation:
/// hallway-doorway-depth-colour §4.6 and §4.7.2.
///
/// Steps:
/// 1. `column_profile`: the mean of the valid depth values of every column (§4.7.2, "the mean of
///    all the depth values for each column"); valid = finite and > 0; a column without one is NaN.
/// 2. `sliding_stddev`: a window of `window_px` columns slides along the graph; the standard
///    deviation of the valid values in the window is recorded at the window's middle column
///    (§4.6). Columns closer than half a window to an end, and windows with fewer than two valid
///    values, get NaN. The population standard deviation (divide by the count) is used.
/// 3. `segment_profile`: columns whose deviation is above `threshold_m` are grouped into runs;
///    a deviation window is the union of the windows centred on a run's columns (§4.6, "All peaks
///    above a fixed threshold are then extracted"). The regions are the stretches between
///    deviation windows (§4.7.2, §5.6 "A segment is an extract of the depthgraph that are between
///    two deviation windows"); a stretch shorter than `min_region_px` is no region. Each region
///    also gets its extent split at the middle of its neighbouring deviation windows (§5.6, "the
///    deviation window are split in the middle into two regions"), or at the graph's end.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom {

/// The 1-D depth graph: one mean depth per column.
struct depth_profile {
  std::vector<float> mean_m;         ///< mean valid depth of each column, m (NaN: none)
  std::vector<std::uint32_t> valid;  ///< valid pixels of each column
  std::size_t size() const noexcept { return mean_m.size(); }
  void clear() {
    mean_m.clear();
    valid.clear();
  }
};

/// Column means of the valid pixels of `depth` (step 1). Allocates nothing once `out` is warm.
inline void column_profile(image_view<const float> depth, depth_profile& out) {
  const int w = depth.width(), h = depth.height();
  out.mean_m.assign(static_cast<std::size_t>(w), 0.0f);
  out.valid.assign(static_cast<std::size_t>(w), 0u);
  std::vector<float>& acc = out.mean_m;  // sums first (row by row, cache friendly), then means
  for (int y = 0; y < h; ++y) {
    const float* row = depth.row(y);
    for (int x = 0; x < w; ++x) {
      const float z = row[x];
      if (std::isfinite(z) && z > 0.0f) {
        acc[static_cast<std::size_t>(x)] += z;
        ++out.valid[static_cast<std::size_t>(x)];
      }
    }
  }
  for (int x = 0; x < w; ++x) {
    const std::uint32_t n = out.valid[static_cast<std::size_t>(x)];
    acc[static_cast<std::size_t>(x)] =
        n > 0 ? acc[static_cast<std::size_t>(x)] / static_cast<float>(n)
              : std::numeric_limits<float>::quiet_NaN();
  }
}

/// Convenience: the depth graph of `depth` by value.
[[nodiscard]] inline depth_profile column_profile(image_view<const float> depth) {
  depth_profile out;
  column_profile(depth, out);
  return out;
}

/// Sliding-window standard deviation of `profile` (step 2); `window_px` odd >= 3.
inline void sliding_stddev(const std::vector<float>& profile, int window_px,
                           std::vector<float>& out) {
  DOORGEOM_CHECK(window_px >= 3 && window_px % 2 == 1 && window_px <= 100001,
                 "sliding_stddev: window_px must be odd and in [3, 100001]");
  const std::size_t n = profile.size(), r = static_cast<std::size_t>(window_px / 2);
  out.assign(n, std::numeric_limits<float>::quiet_NaN());
  if (n < static_cast<std::size_t>(window_px)) return;
  double s = 0, s2 = 0;
  std::size_t cnt = 0;
  auto add = [&](float v, int sign) {
    if (!std::isfinite(v)) return;
    s += sign * static_cast<double>(v);
    s2 += sign * static_cast<double>(v) * v;
    cnt = sign > 0 ? cnt + 1 : cnt - 1;
  };
  for (std::size_t i = 0; i < static_cast<std::size_t>(window_px); ++i) add(profile[i], 1);
  for (std::size_t c = r;; ++c) {
    if (cnt >= 2) {
      const double mean = s / static_cast<double>(cnt);
      out[c] =
          static_cast<float>(std::sqrt(std::max(0.0, s2 / static_cast<double>(cnt) - mean * mean)));
    }
    if (c + r + 1 >= n) break;
    add(profile[c + r + 1], 1);
    add(profile[c - r], -1);
  }
}

/// Parameters of `segment_profile` (hallway paper §4.6, §4.7.2; the paper prints no values).
struct profile_segmentation_params {
  int window_px = 31;          ///< sliding window of the standard deviation, columns (odd)
  double threshold_m = 0.008;  ///< a column deviates when its standard deviation is above this, m
  int min_region_px = 24;      ///< shorter stretches between deviation windows are no region
  void validate() const {
    DOORGEOM_CHECK(window_px >= 3 && window_px % 2 == 1 && window_px <= 100001,
                   "profile_segmentation_params.window_px must be odd and in [3, 100001]");
    DOORGEOM_CHECK(std::isfinite(threshold_m) && threshold_m > 0,
                   "profile_segmentation_params.threshold_m must be finite and > 0");
    DOORGEOM_CHECK(min_region_px >= 1, "profile_segmentation_params.min_region_px must be >= 1");
  }
};

/// A half-open column interval [x0, x1).
struct column_interval {
  int x0 = 0, x1 = 0;
  int length() const noexcept { return x1 - x0; }
};

/// A region of the depth graph (step 3).
struct profile_region {
  column_interval core;    ///< the columns between two deviation windows (line fits use these)
  column_interval extent;  ///< the region split at the middles of its deviation windows
};

/// Deviation windows and regions of a depth graph.
struct profile_segmentation {
  std::vector<float> stddev;                ///< step 2 (NaN where undefined)
  std::vector<column_interval> deviations;  ///< deviation windows, left to right
  std::vector<profile_region> regions;      ///< regions, left to right
  void clear() {
    stddev.clear();
    deviations.clear();
    regions.clear();
  }
};

/// Steps 2 and 3 on a depth graph. An empty or all-NaN graph gives no regions; a flat graph one
/// region spanning it. Allocates nothing once `out` is warm.
inline void segment_profile(const std::vector<float>& profile, const profile_segmentation_params& p,
                            profile_segmentation& out) {
  p.validate();
  out.deviations.clear();
  out.regions.clear();
  sliding_stddev(profile, p.window_px, out.stddev);
  const int n = static_cast<int>(profile.size()), r = p.window_px / 2;
  // deviation windows: the union of the windows around columns above the threshold
  for (int c = 0; c < n; ++c) {
    if (!(out.stddev[static_cast<std::size_t>(c)] > p.threshold_m)) continue;
    const int a = std::max(0, c - r), b = std::min(n, c + r + 1);
    if (!out.deviations.empty() && a <= out.deviations.back().x1)
      out.deviations.back().x1 = std::max(out.deviations.back().x1, b);
    else
      out.deviations.push_back({a, b});
  }
  // regions: stretches between deviation windows holding valid columns
  int start = 0;
  const std::size_t nd = out.deviations.size();
  for (std::size_t i = 0; i <= nd; ++i) {
    const int end = i < nd ? out.deviations[i].x0 : n;
    int a = start, b = end;
    while (a < b && !std::isfinite(profile[static_cast<std::size_t>(a)])) ++a;
    while (b > a && !std::isfinite(profile[static_cast<std::size_t>(b - 1)])) --b;
    if (b - a >= p.min_region_px) {
      profile_region reg;
      reg.core = {a, b};
      const int left = i > 0 ? (out.deviations[i - 1].x0 + out.deviations[i - 1].x1) / 2 : 0;
      const int right = i < nd ? (out.deviations[i].x0 + out.deviations[i].x1) / 2 : n;
      reg.extent = {std::min(left, a), std::max(right, b)};
      out.regions.push_back(reg);
    }
    if (i < nd) start = out.deviations[i].x1;
  }
  // neighbouring extents meet: where a dropped stretch lay between two regions, split it evenly
  for (std::size_t i = 1; i < out.regions.size(); ++i) {
    profile_region& l = out.regions[i - 1];
    profile_region& rr = out.regions[i];
    if (l.extent.x1 != rr.extent.x0) {
      const int mid = (l.core.x1 + rr.core.x0) / 2;
      l.extent.x1 = mid;
      rr.extent.x0 = mid;
    }
  }
}

/// Convenience: `segment_profile` by value.
[[nodiscard]] inline profile_segmentation segment_profile(
    const std::vector<float>& profile, const profile_segmentation_params& p = {}) {
  profile_segmentation out;
  segment_profile(profile, p, out);
  return out;
}

}  // namespace doorgeom
