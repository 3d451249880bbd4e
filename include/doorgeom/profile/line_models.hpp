// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Line models of the regions of a 1-D depth graph: hallway-doorway-depth-colour §3.3.1, §4.7.2
/// and §4.7.3.
///
/// Steps:
/// 1. `fit_line`: least squares y = a x + b over the valid samples of a column interval
///    (§3.3.1; x = the graph's column, y = depth in metres). The report's printed intercept
///    formula divides by a second denominator and is not least squares; the standard normal
///    equations are used (a = (k Sxy - Sx Sy) / (k Sxx - Sx^2), b = (Sy - a Sx) / k). Sums are
///    taken about the interval's mean column, which keeps them well conditioned.
/// 2. `line_models`: one line per region (§4.7.2), then the merging of §4.7.3: "Line models with
///    similar y-intercept values are combined, and the line model with gradient closer to zero is
///    chosen". Models are grouped by single linkage over their sorted keys (two keys closer than
///    `merge_tolerance_m` join a group); each group is represented by its flattest member, and
///    every region keeps the index of its group. The key is the y-intercept b itself
///    (`merge_key::intercept`, the paper) or the line's value at the region's middle column
///    (`merge_key::level`, the default: an intercept at column 0 swings with any slope far from
///    column 0, a level does not).
/// 3. The report's suggested improvement (§4.7.3, last paragraph; §7: "piecewise linear
///    regression, where two line models can be computed"): with `piecewise`, the break between
///    two neighbouring regions is placed where a two-piece fit with a free breakpoint puts it:
///    the column of the gap between their cores that minimises the squared residual of the left
///    line to its left plus the right line to its right. Without it the break is the middle of the
///    deviation window (§5.6).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/profile/depth_profile.hpp"

namespace doorgeom {

/// A fitted line y = slope x + intercept.
struct line_model {
  double slope = 0;       ///< a, m per column
  double intercept = 0;   ///< b, m (value at column 0)
  std::size_t count = 0;  ///< samples fitted
  double rms_m = 0;       ///< root-mean-square residual, m
  double at(double x) const noexcept { return slope * x + intercept; }
};

/// Least-squares line through the valid samples of `profile` in [x0, x1) (step 1); count 0 when
/// fewer than two are valid (then slope 0, intercept = the one value or 0).
inline line_model fit_line(const std::vector<float>& profile, int x0, int x1) {
  line_model m;
  x0 = std::max(0, x0);
  x1 = std::min(static_cast<int>(profile.size()), x1);
  const double xc = 0.5 * (x0 + x1 - 1);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t k = 0;
  for (int x = x0; x < x1; ++x) {
    const float y = profile[static_cast<std::size_t>(x)];
    if (!std::isfinite(y)) continue;
    const double u = x - xc;
    sx += u;
    sy += y;
    sxx += u * u;
    sxy += u * y;
    ++k;
  }
  if (k < 2) {
    m.intercept = k == 1 ? sy : 0.0;
    return m;
  }
  const double kd = static_cast<double>(k);
  const double den = kd * sxx - sx * sx;
  const double a = den > 0 ? (kd * sxy - sx * sy) / den : 0.0;
  const double bc = (sy - a * sx) / kd;  // value at xc
  m.slope = a;
  m.intercept = bc - a * xc;
  m.count = k;
  double ss = 0;
  for (int x = x0; x < x1; ++x) {
    const float y = profile[static_cast<std::size_t>(x)];
    if (!std::isfinite(y)) continue;
    const double e = y - m.at(x);
    ss += e * e;
  }
  m.rms_m = std::sqrt(ss / kd);
  return m;
}

/// What `line_models` compares when merging (step 2).
enum class merge_key : std::uint8_t {
  intercept,  ///< the y-intercept b (hallway paper §4.7.3)
  level,      ///< the line's value at the region's middle column
};

/// Parameters of `line_models`.
struct line_model_params {
  double merge_tolerance_m =
      0.02;  ///< keys closer than this are "similar" (§4.7.3; no value printed)
  merge_key key = merge_key::level;  ///< paper: merge_key::intercept
  bool piecewise = true;             ///< breakpoints by a two-piece fit (paper: window middles)
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(merge_tolerance_m) && merge_tolerance_m >= 0,
                   "line_model_params.merge_tolerance_m must be finite and >= 0");
    DOORGEOM_CHECK(key == merge_key::intercept || key == merge_key::level,
                   "line_model_params.key must be intercept or level");
  }
  static line_model_params paper() {
    line_model_params p;
    p.key = merge_key::intercept;
    p.piecewise = false;
    return p;
  }
};

/// Line models of a segmented graph.
struct line_model_result {
  std::vector<line_model> lines;         ///< one per region (fitted on its core)
  std::vector<int> group;                ///< merged model index of each region
  std::vector<line_model> merged;        ///< one per group: its flattest member
  std::vector<column_interval> extents;  ///< each region's extent after the breakpoint rule
  void clear() {
    lines.clear();
    group.clear();
    merged.clear();
    extents.clear();
  }
};

/// Reusable buffers of `line_models`.
struct line_model_workspace {
  std::vector<double> keys;
  std::vector<int> order;
};

/// Steps 1-3 on `profile` segmented by `seg`. Allocates nothing once `ws` and `out` are warm.
inline void line_models(const std::vector<float>& profile, const profile_segmentation& seg,
                        const line_model_params& p, line_model_workspace& ws,
                        line_model_result& out) {
  p.validate();
  out.clear();
  const std::size_t n = seg.regions.size();
  for (const profile_region& r : seg.regions) {
    out.lines.push_back(fit_line(profile, r.core.x0, r.core.x1));
    out.extents.push_back(r.extent);
  }
  // step 2: single-linkage grouping over sorted keys, flattest member represents
  ws.keys.resize(n);
  ws.order.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const profile_region& r = seg.regions[i];
    ws.keys[i] = p.key == merge_key::intercept ? out.lines[i].intercept
                                               : out.lines[i].at(0.5 * (r.core.x0 + r.core.x1 - 1));
    ws.order[i] = static_cast<int>(i);
  }
  std::sort(ws.order.begin(), ws.order.end(), [&](int a, int b) {
    return ws.keys[static_cast<std::size_t>(a)] < ws.keys[static_cast<std::size_t>(b)] ||
           (ws.keys[static_cast<std::size_t>(a)] == ws.keys[static_cast<std::size_t>(b)] && a < b);
  });
  out.group.assign(n, -1);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = static_cast<std::size_t>(ws.order[j]);
    if (j == 0 ||
        ws.keys[i] - ws.keys[static_cast<std::size_t>(ws.order[j - 1])] >= p.merge_tolerance_m ||
        !std::isfinite(ws.keys[i])) {
      out.merged.push_back(out.lines[i]);
    } else if (std::fabs(out.lines[i].slope) < std::fabs(out.merged.back().slope)) {
      out.merged.back() = out.lines[i];
    }
    out.group[i] = static_cast<int>(out.merged.size()) - 1;
  }
  // step 3: breakpoints between neighbouring regions
  if (!p.piecewise) return;
  for (std::size_t i = 1; i < n; ++i) {
    const line_model& l = out.lines[i - 1];
    const line_model& r = out.lines[i];
    const int a = seg.regions[i - 1].core.x1, b = seg.regions[i].core.x0;
    if (b <= a) continue;
    // cost(s) = sum_{x in [a, s)} (y - l(x))^2 + sum_{x in [s, b)} (y - r(x))^2
    double right = 0;
    for (int x = a; x < b; ++x) {
      const float y = profile[static_cast<std::size_t>(x)];
      if (std::isfinite(y)) right += (y - r.at(x)) * (y - r.at(x));
    }
    double left = 0, best = right;
    int best_s = a;
    for (int s = a; s < b; ++s) {
      const float y = profile[static_cast<std::size_t>(s)];
      if (std::isfinite(y)) {
        left += (y - l.at(s)) * (y - l.at(s));
        right -= (y - r.at(s)) * (y - r.at(s));
      }
      if (left + right < best) {
        best = left + right;
        best_s = s + 1;
      }
    }
    out.extents[i - 1].x1 = best_s;
    out.extents[i].x0 = best_s;
  }
}

/// Convenience: `line_models` by value.
[[nodiscard]] inline line_model_result line_models(const std::vector<float>& profile,
                                                   const profile_segmentation& seg,
                                                   const line_model_params& p = {}) {
  line_model_workspace ws;
  line_model_result out;
  line_models(profile, seg, p, ws, out);
  return out;
}

}  // namespace doorgeom
