// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Line prototypes from segment clusters by RANSAC (monocular-depth thesis §4.2.5 "Prototyping"):
/// each cluster's segments are interpolated by points spaced uniformly along them (so the number
/// of points is proportional to the segment length), a line is fitted to the points by RANSAC
/// (Fischler and Bolles 1981), and the prototype segment spans the inliers; prototypes shorter
/// than a threshold are dropped.
///
/// Differences from the thesis, on purpose: the thesis used scikit-learn's RANSACRegressor, which
/// models y = f(x) and so cannot fit a vertical line (x = const: every sample is degenerate for
/// a regression on x). doorgeom's line model is orientation-free -- a point and a unit direction,
/// a two-point minimal solver and a total-least-squares refit on the inliers (residual = the
/// perpendicular distance) -- so vertical clusters, the door's side edges, fit exactly as well as
/// horizontal ones.
///
/// The RANSAC loop (`ransac`) is generic over a model; the concept (checked by a mock model in
/// tests/test_segments_ransac_line.cpp):
/// \code
/// struct my_model {
///   using model_type = ...;                       // the estimated model
///   static constexpr std::size_t sample_size = 2;  // minimal sample size s
///   std::size_t size() const;                     // number of data items
///   // Fit to a minimal sample of `sample_size` distinct indices; false = degenerate sample.
///   bool fit_minimal(const std::size_t* sample, model_type& out) const;
///   double residual(const model_type& m, std::size_t i) const;  // inlier when <= threshold
///   // Refit to `count` inlier indices; false = keep the minimal-sample model.
///   bool refit(const std::size_t* inliers, std::size_t count, model_type& out) const;
/// };
/// \endcode
/// Control flow: iteration k draws a minimal sample uniformly (doorgeom::random_engine, seeded),
/// fits it (a degenerate sample still counts as an iteration), counts inliers and keeps the model
/// with the most inliers (ties: the earlier one). Whenever the best count grows to w * n, the
/// required number of iterations becomes N = ceil(log(1 - p) / log(1 - w^s)) (p = confidence),
/// clamped to [min_iterations, max_iterations]; the loop stops after N iterations. The best model
/// is then refitted on its inliers and the inliers recounted under the refitted model, repeated
/// until the inlier set no longer changes (at most `refit_rounds` times); when it converges, the
/// returned model is exactly the refit (total least squares for lines) of the returned inliers.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "doorgeom/cluster/dbscan.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

/// RANSAC control parameters. Defaults follow scikit-learn's RANSACRegressor (the thesis'
/// implementation, §4.2.5): stop_probability 0.99; max_trials is raised from 100 to 1000 because
/// the adaptive bound stops far earlier on clean clusters anyway.
struct ransac_params {
  double inlier_threshold = 1.0;      ///< residual <= this is an inlier (px for lines); > 0
  double confidence = 0.99;           ///< p: probability of drawing one all-inlier sample; (0, 1]
  std::size_t max_iterations = 1000;  ///< hard cap on iterations; >= 1
  std::size_t min_iterations = 1;     ///< iterations run even when the adaptive bound is lower
  std::uint64_t seed = 0;             ///< seed of doorgeom::random_engine
  std::size_t refit_rounds = 4;       ///< refit-and-recount rounds on the best model's inliers
};

/// Outcome of a RANSAC run.
template <class Model>
struct ransac_result {
  Model model{};                        ///< the refitted best model (valid when success)
  std::vector<std::size_t> inliers;     ///< indices with residual <= threshold under `model`
  std::size_t iterations = 0;           ///< iterations run (samples drawn)
  std::size_t required_iterations = 0;  ///< the final adaptive bound N
  std::size_t refits = 0;               ///< refits accepted
  bool converged = false;  ///< the last refit kept the inlier set: model = refit(inliers)
  bool success = false;    ///< false: fewer items than a sample, or no model found
};

/// N = ceil(log(1 - p) / log(1 - w^s)) for inlier ratio w, sample size s, confidence p, before
/// clamping; returns SIZE_MAX when no finite bound exists (w^s == 0 or p == 1) and 0 when w == 1.
inline std::size_t ransac_required_iterations(double inlier_ratio, std::size_t sample_size,
                                              double confidence) noexcept {
  const double ws = std::pow(inlier_ratio, double(sample_size));
  if (!(ws > 0) || !(confidence < 1)) return std::numeric_limits<std::size_t>::max();
  if (ws >= 1) return 0;
  const double n = std::ceil(std::log(1 - confidence) / std::log1p(-ws));
  if (!(n < 1e18)) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(std::max(0.0, n));
}

/// Caller-owned scratch memory for ransac.
struct ransac_workspace {
  std::vector<std::size_t> inliers;
  std::vector<std::size_t> previous;
};

/// Generic RANSAC (see the file comment for the model concept and the control flow). Throws on a
/// bad parameter (naming it).
/// This overload writes into `r` (its inlier vector's capacity is reused: no allocation once warm).
template <class Model>
void ransac(const Model& model, const ransac_params& params, ransac_workspace& ws,
            ransac_result<typename Model::model_type>& r) {
  DOORGEOM_CHECK(params.inlier_threshold > 0, "inlier_threshold must be > 0");
  DOORGEOM_CHECK(params.confidence > 0 && params.confidence <= 1, "confidence must be in (0, 1]");
  DOORGEOM_CHECK(params.max_iterations >= 1, "max_iterations must be >= 1");
  DOORGEOM_CHECK(params.min_iterations <= params.max_iterations,
                 "min_iterations must be <= max_iterations");
  using model_type = typename Model::model_type;
  constexpr std::size_t s = Model::sample_size;
  r.model = model_type{};
  r.inliers.clear();
  r.iterations = r.required_iterations = r.refits = 0;
  r.converged = r.success = false;
  const std::size_t n = model.size();
  if (n < s) return;
  random_engine rng(params.seed);
  std::size_t sample[s > 0 ? s : 1];
  std::size_t best_count = 0;
  model_type best{}, candidate{};
  std::size_t required = params.max_iterations;
  while (r.iterations < required) {
    ++r.iterations;
    rng.sample_distinct(n, s, sample);
    if (!model.fit_minimal(sample, candidate)) continue;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (model.residual(candidate, i) <= params.inlier_threshold) ++count;
    if (count > best_count) {
      best_count = count;
      best = candidate;
      const std::size_t need =
          ransac_required_iterations(double(count) / double(n), s, params.confidence);
      required = std::clamp(need, params.min_iterations, params.max_iterations);
    }
  }
  r.required_iterations = required;
  if (best_count == 0) return;
  auto collect = [&](const model_type& m) {
    ws.inliers.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (model.residual(m, i) <= params.inlier_threshold) ws.inliers.push_back(i);
  };
  collect(best);
  // Refit on the inliers and recount, until the inlier set stops changing (at most
  // refit_rounds times); a refit that loses every inlier is discarded.
  for (std::size_t round = 0; round < params.refit_rounds; ++round) {
    model_type refined = best;
    if (!model.refit(ws.inliers.data(), ws.inliers.size(), refined)) break;
    ws.previous.swap(ws.inliers);
    collect(refined);
    if (ws.inliers.empty()) {
      ws.inliers.swap(ws.previous);
      break;
    }
    best = refined;
    ++r.refits;
    if (ws.inliers == ws.previous) {
      r.converged = true;
      break;
    }
  }
  r.model = best;
  r.inliers.assign(ws.inliers.begin(), ws.inliers.end());
  r.success = !r.inliers.empty();
}

/// Generic RANSAC, by value (see the overload above).
template <class Model>
[[nodiscard]] ransac_result<typename Model::model_type> ransac(const Model& model,
                                                               const ransac_params& params,
                                                               ransac_workspace& ws) {
  ransac_result<typename Model::model_type> r;
  ransac(model, params, ws, r);
  return r;
}

/// Total-least-squares line through the points with the given indices (all points when `indices`
/// is null): the centroid and the principal direction of the 2x2 scatter matrix, in closed form
/// (the direction angle is atan2(2 Sxy, Sxx - Syy) / 2), which is orientation-free. Empty when
/// there are no points or they all coincide. The direction is unit length.
template <class Scalar>
[[nodiscard]] std::optional<line<Scalar>> fit_line_tls(const vec2<Scalar>* points,
                                                       const std::size_t* indices,
                                                       std::size_t count) noexcept {
  if (count == 0) return std::nullopt;
  auto at = [&](std::size_t k) -> const vec2<Scalar>& { return points[indices ? indices[k] : k]; };
  double cx = 0, cy = 0;
  for (std::size_t k = 0; k < count; ++k) cx += double(at(k).x()), cy += double(at(k).y());
  cx /= double(count);
  cy /= double(count);
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = double(at(k).x()) - cx, dy = double(at(k).y()) - cy;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
  }
  if (!(sxx + syy > 0)) return std::nullopt;
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return line<Scalar>(vec2<Scalar>(Scalar(cx), Scalar(cy)),
                      vec2<Scalar>(Scalar(std::cos(theta)), Scalar(std::sin(theta))));
}

/// The orientation-free RANSAC line model over 2-D points (file comment): a two-point minimal
/// solver, residual = perpendicular distance, TLS refit. Non-owning.
template <class Scalar>
struct line_model {
  using model_type = line<Scalar>;
  static constexpr std::size_t sample_size = 2;
  const vec2<Scalar>* points = nullptr;
  std::size_t count = 0;

  std::size_t size() const noexcept { return count; }
  bool fit_minimal(const std::size_t* sample, model_type& out) const noexcept {
    const vec2<Scalar> d = points[sample[1]] - points[sample[0]];
    const Scalar len = d.norm();
    if (!(len > Scalar(0))) return false;
    out = model_type(points[sample[0]], d / len);
    return true;
  }
  double residual(const model_type& m, std::size_t i) const noexcept {
    return static_cast<double>(std::abs(cross2(m.direction, vec2<Scalar>(points[i] - m.point))));
  }
  bool refit(const std::size_t* inliers, std::size_t n, model_type& out) const noexcept {
    const auto l = fit_line_tls(points, inliers, n);
    if (!l) return false;
    out = *l;
    return true;
  }
};

/// Prototype parameters (§4.2.5). The thesis gives no values; these are doorgeom's.
struct line_prototype_params {
  double point_spacing = 1.0;  ///< px between the points interpolated along a segment; > 0
  double min_length = 20.0;    ///< px: prototypes shorter than this are dropped (§4.2.5); >= 0
  ransac_params ransac{};      ///< RANSAC control; inlier_threshold in px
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
  std::vector<std::size_t> members, start, fill, cluster;
  ransac_result<line<Scalar>> result;  ///< the last cluster's RANSAC outcome (capacity reused)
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
/// min_length. `cluster_seed` is mixed into params.ransac.seed so each cluster has its own stream.
/// Throws on bad parameters.
template <class Scalar>
[[nodiscard]] std::optional<line_prototype<Scalar>> fit_line_prototype(
    const std::vector<segment<Scalar>>& segments, const std::vector<std::size_t>& members,
    const line_prototype_params& params, line_prototype_workspace<Scalar>& ws,
    std::uint64_t cluster_seed = 0) {
  DOORGEOM_CHECK(params.point_spacing > 0, "point_spacing must be > 0");
  DOORGEOM_CHECK(params.min_length >= 0, "min_length must be >= 0");
  ws.points.clear();
  for (const std::size_t i : members) {
    DOORGEOM_CHECK(i < segments.size(), "members must be < segments.size()");
    interpolate_segment(segments[i], params.point_spacing, ws.points);
  }
  ransac_params rp = params.ransac;
  std::uint64_t mix = params.ransac.seed ^ (cluster_seed * 0x9E3779B97F4A7C15ull);
  rp.seed = splitmix64(mix);
  const line_model<Scalar> model{ws.points.data(), ws.points.size()};
  ransac(model, rp, ws.ransac, ws.result);
  const auto& r = ws.result;
  if (!r.success) return std::nullopt;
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
/// Cluster c uses seed params.ransac.seed mixed with c, so a cluster's prototype does not depend
/// on the other clusters. Throws if labels.size() != segments.size() or on bad parameters.
template <class Scalar>
[[nodiscard]] std::vector<line_prototype<Scalar>> line_prototypes(
    const std::vector<segment<Scalar>>& segments, const std::vector<int>& labels,
    const line_prototype_params& params, line_prototype_workspace<Scalar>& ws) {
  DOORGEOM_CHECK(labels.size() == segments.size(), "labels must have one entry per segment");
  int max_label = -1;
  for (const int l : labels) max_label = std::max(max_label, l);
  std::vector<line_prototype<Scalar>> out;
  // Bucket members by label (counting sort into ws.members), no per-cluster allocation.
  auto& start = ws.start;
  start.assign(static_cast<std::size_t>(max_label + 2), 0);
  for (const int l : labels)
    if (l >= 0) ++start[static_cast<std::size_t>(l) + 1];
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  ws.members.resize(start.back());
  ws.fill.assign(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] >= 0) ws.members[ws.fill[static_cast<std::size_t>(labels[i])]++] = i;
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
  return out;
}

/// One prototype per cluster; see the workspace overload.
template <class Scalar>
[[nodiscard]] std::vector<line_prototype<Scalar>> line_prototypes(
    const std::vector<segment<Scalar>>& segments, const std::vector<int>& labels,
    const line_prototype_params& params = {}) {
  line_prototype_workspace<Scalar> ws;
  return line_prototypes(segments, labels, params, ws);
}

}  // namespace doorgeom
