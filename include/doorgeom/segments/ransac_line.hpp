// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Line prototypes from segment clusters by RANSAC (monocular-depth thesis §4.2.5 "Prototyping"):
/// each cluster's segments are interpolated by points spaced uniformly along them (so the number
/// of points is proportional to the segment length), a line is fitted to the points by RANSAC
/// (robust/ransac.hpp with the orientation-free robust/line_model.hpp, so vertical clusters fit
/// as well as horizontal ones), and the prototype segment spans the inliers; prototypes shorter
/// than a threshold are dropped.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "doorgeom/cluster/labels.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/core/types.hpp"
#include "doorgeom/robust/line_model.hpp"
#include "doorgeom/robust/ransac.hpp"

namespace doorgeom {

/// Prototype parameters (§4.2.5). The thesis gives no values; these are doorgeom's.
struct line_prototype_params {
  double point_spacing =
      1.0;  ///< px between the points interpolated along a segment; in [0.01, 10^6]
  double min_length = 20.0;  ///< px: prototypes shorter than this are dropped (§4.2.5); >= 0
  ransac_params ransac{};    ///< RANSAC control; inlier_threshold in px

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(point_spacing) && point_spacing >= 0.01 && point_spacing <= 1e6,
                   "line_prototype_params.point_spacing must be in [0.01, 10^6]");
    DOORGEOM_CHECK(std::isfinite(min_length) && min_length >= 0,
                   "line_prototype_params.min_length must be finite and >= 0");
    ransac.validate();
  }
};

/// One line prototype.
template <class Scalar>
struct line_prototype {
  segment<Scalar> seg;           ///< spans the inliers' projections onto the fitted line
  line<Scalar> fitted;           ///< the refitted line (unit direction)
  int cluster = dbscan_noise;    ///< the cluster label it was fitted to
  std::size_t point_count = 0;   ///< interpolated points of the cluster
  std::size_t inlier_count = 0;  ///< of those, inliers of the line
  std::size_t iterations = 0;    ///< RANSAC iterations run
};

/// Caller-owned scratch memory for prototype fitting.
template <class Scalar>
struct line_prototype_workspace {
  std::vector<vec2<Scalar>> points;
  ransac_workspace ransac;
  ransac_result<line<Scalar>> fit;
  std::vector<std::size_t> members, start, fill, cluster;
};

/// Append the points interpolated along `s` (§4.2.5): k = max(1, ceil(length / spacing))
/// intervals, i.e. k + 1 uniformly spaced points including both endpoints. A zero-length segment
/// contributes its one point, a non-finite one nothing.
template <class Scalar>
inline void interpolate_segment(const segment<Scalar>& s, double spacing,
                                std::vector<vec2<Scalar>>& out) {
  if (!all_finite(s.a) || !all_finite(s.b)) return;
  const double len = static_cast<double>(length(s));
  if (!(len > 0)) {
    out.push_back(s.a);
    return;
  }
  const double k = std::max(1.0, std::ceil(len / spacing));
  const auto steps = static_cast<std::size_t>(std::min(k, 1e7));
  for (std::size_t j = 0; j <= steps; ++j) {
    const double t = double(j) / double(steps);
    out.push_back(s.a + Scalar(t) * (s.b - s.a));
  }
}

/// Fit one prototype to the segments with indices `members` (§4.2.5). Empty when the cluster has
/// fewer than two distinct points, RANSAC finds no line, or the prototype is shorter than
/// min_length. The RANSAC stream is derive_seed(params.ransac.seed, cluster_seed), so each
/// cluster has its own. Throws on bad parameters.
template <class Scalar>
[[nodiscard]] std::optional<line_prototype<Scalar>> fit_line_prototype(
    const std::vector<segment<Scalar>>& segments, const std::vector<std::size_t>& members,
    const line_prototype_params& params, line_prototype_workspace<Scalar>& ws,
    std::uint64_t cluster_seed = 0) {
  params.validate();
  ws.points.clear();
  for (const std::size_t i : members) {
    DOORGEOM_CHECK(i < segments.size(), "members must be < segments.size()");
    interpolate_segment(segments[i], params.point_spacing, ws.points);
  }
  ransac_params rp = params.ransac;
  rp.seed = derive_seed(params.ransac.seed, cluster_seed);
  const line_estimator<Scalar> model{ws.points.data(), ws.points.size()};
  auto& r = ws.fit;
  ransac(model, rp, ws.ransac, r);
  if (!r.found) return std::nullopt;
  const line<Scalar>& l = r.model;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const std::size_t i : r.inliers) {
    const double t = static_cast<double>(l.direction.dot(ws.points[i] - l.point));
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  if (!(hi - lo >= params.min_length)) return std::nullopt;
  line_prototype<Scalar> p;
  p.fitted = l;
  p.seg = segment<Scalar>(l.at(Scalar(lo)), l.at(Scalar(hi)));
  p.point_count = ws.points.size();
  p.inlier_count = r.inliers.size();
  p.iterations = r.iterations;
  return p;
}

/// One prototype per cluster of a DBSCAN labelling (§4.2.5), in increasing label order; noise
/// (negative labels) is ignored, clusters whose prototype is empty or too short are dropped.
/// Cluster c uses the stream derive_seed(params.ransac.seed, c), so a cluster's prototype does not
/// depend on the other clusters. Labels are compact cluster ids as dbscan gives them: throws if
/// labels.size() != segments.size(), a label is >= labels.size(), or on bad parameters. Clears
/// `out`.
template <class Scalar>
void line_prototypes(const std::vector<segment<Scalar>>& segments, const std::vector<int>& labels,
                     const line_prototype_params& params, line_prototype_workspace<Scalar>& ws,
                     std::vector<line_prototype<Scalar>>& out) {
  DOORGEOM_CHECK(labels.size() == segments.size(),
                 "line_prototypes: labels must have one entry per segment");
  params.validate();
  out.clear();
  auto& start = ws.start;
  group_by_label(labels, start, ws.members, ws.fill);  // no per-cluster allocation
  const int max_label = static_cast<int>(start.size()) - 2;
  for (int c = 0; c <= max_label; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    if (start[cu] == start[cu + 1]) continue;
    ws.cluster.assign(ws.members.begin() + static_cast<std::ptrdiff_t>(start[cu]),
                      ws.members.begin() + static_cast<std::ptrdiff_t>(start[cu + 1]));
    auto p = fit_line_prototype(segments, ws.cluster, params, ws, static_cast<std::uint64_t>(c));
    if (!p) continue;
    p->cluster = c;
    out.push_back(*p);
  }
}

/// One prototype per cluster; see the workspace overload.
template <class Scalar>
[[nodiscard]] std::vector<line_prototype<Scalar>> line_prototypes(
    const std::vector<segment<Scalar>>& segments, const std::vector<int>& labels,
    const line_prototype_params& params = {}) {
  line_prototype_workspace<Scalar> ws;
  std::vector<line_prototype<Scalar>> out;
  line_prototypes(segments, labels, params, ws, out);
  return out;
}

}  // namespace doorgeom
