// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Seeded, deterministic k-means (Lloyd's iterations from k-means++ seeds): the dominant-colour
/// extraction of hallway-doorway-depth-colour §4.6.1 and §4.7.4 ("The windowed area can be
/// reduced into its two dominant colour using K-means clustering"), for points of any small
/// dimension.
///
/// Steps:
/// 1. Seeding, k-means++ (Arthur and Vassilvitskii 2007): the first centre is a uniformly drawn
///    point; each further centre is a point drawn with probability proportional to its squared
///    distance to the nearest centre so far. When every remaining point coincides with a centre
///    (fewer distinct points than k), seeding stops: the result has fewer than k centres.
/// 2. Assignment: each point to its nearest centre (squared Euclidean distance; the lowest
///    centre index on ties).
/// 3. Update: each centre becomes the mean of its points (sums in double, in point order); a
///    centre that lost all its points stays where it was.
/// 4. Repeat 2-3 until no centre moves by more than `tolerance` or `max_iterations` is reached.
///
/// Randomness comes only from `doorgeom::random_engine(seed)`, so the same points and seed give
/// the same centres and labels everywhere.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/random.hpp"

namespace doorgeom {

/// n points of `dim` floats each, stored row after row (non-owning).
struct point_rows_view {
  const float* data = nullptr;  ///< n * dim floats
  std::size_t rows = 0;         ///< number of points n
  int dim = 1;                  ///< values per point
};

/// Parameters of `kmeans`.
struct kmeans_params {
  int k = 2;                ///< number of clusters (hallway paper §4.6.1: two dominant colours)
  int max_iterations = 30;  ///< Lloyd iterations at most
  double tolerance = 1e-3;  ///< stop when no centre moves farther (point units)
  std::uint64_t seed = 0;   ///< k-means++ seeding
  void validate() const {
    DOORGEOM_CHECK(k >= 1 && k <= 256, "kmeans_params.k must be in [1, 256]");
    DOORGEOM_CHECK(max_iterations >= 1 && max_iterations <= 10000,
                   "kmeans_params.max_iterations must be in [1, 10000]");
    DOORGEOM_CHECK(std::isfinite(tolerance) && tolerance >= 0,
                   "kmeans_params.tolerance must be finite and >= 0");
  }
};

/// Result of `kmeans`.
struct kmeans_result {
  std::vector<float> centres;       ///< clusters() * dim values, centre after centre
  std::vector<int> labels;          ///< cluster of each point
  std::vector<std::size_t> counts;  ///< points per cluster
  int dim = 0;
  double cost = 0;     ///< sum of squared distances of the points to their centres
  int iterations = 0;  ///< Lloyd iterations run
  std::size_t clusters() const noexcept {
    return dim > 0 ? centres.size() / static_cast<std::size_t>(dim) : 0;
  }
  /// Index of the cluster with the most points (the lowest index on ties); -1 when empty.
  int largest() const noexcept {
    int best = -1;
    for (std::size_t c = 0; c < counts.size(); ++c)
      if (best < 0 || counts[c] > counts[static_cast<std::size_t>(best)])
        best = static_cast<int>(c);
    return best;
  }
  void clear() {
    centres.clear();
    labels.clear();
    counts.clear();
    dim = 0;
    cost = 0;
    iterations = 0;
  }
};

/// Reusable buffers of `kmeans`.
struct kmeans_workspace {
  std::vector<double> d2;    ///< squared distance to the nearest seed
  std::vector<double> sums;  ///< per-centre coordinate sums
};

namespace detail {
inline double kmeans_d2(const float* a, const float* b, int dim) noexcept {
  double s = 0;
  for (int i = 0; i < dim; ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    s += d * d;
  }
  return s;
}

// The centre of `centres` (k of them, `dim` floats each) nearest to x, and its squared distance.
inline int nearest_centre(const float* x, const float* centres, std::size_t k, int dim,
                          double& d2) noexcept {
  d2 = std::numeric_limits<double>::infinity();
  int best = 0;
  for (std::size_t c = 0; c < k; ++c) {
    const double d = kmeans_d2(x, centres + c * static_cast<std::size_t>(dim), dim);
    if (d < d2) {
      d2 = d;
      best = static_cast<int>(c);
    }
  }
  return best;
}
}  // namespace detail

/// k-means of `pts` (file comment). Non-finite coordinates are a precondition violation (throws).
/// Zero points give an empty result. Allocates nothing once `ws` and `out` are warm.
inline void kmeans(point_rows_view pts, const kmeans_params& p, kmeans_workspace& ws,
                   kmeans_result& out) {
  p.validate();
  DOORGEOM_CHECK(pts.dim >= 1 && pts.dim <= 64, "kmeans: point dimension must be in [1, 64]");
  DOORGEOM_CHECK(pts.data != nullptr || pts.rows == 0, "kmeans: data must not be null");
  out.clear();
  out.dim = pts.dim;
  const std::size_t n = pts.rows, dim = static_cast<std::size_t>(pts.dim);
  for (std::size_t i = 0; i < n * dim; ++i)
    DOORGEOM_CHECK(std::isfinite(pts.data[i]), "kmeans: point coordinates must be finite");
  if (n == 0) return;
  auto point = [&](std::size_t i) { return pts.data + i * dim; };
  // 1. k-means++ seeding
  random_engine rng(p.seed);
  const std::size_t first = static_cast<std::size_t>(rng.uniform_index(n));
  out.centres.insert(out.centres.end(), point(first), point(first) + dim);
  ws.d2.resize(n);
  for (std::size_t i = 0; i < n; ++i) ws.d2[i] = detail::kmeans_d2(point(i), point(first), pts.dim);
  while (out.clusters() < static_cast<std::size_t>(p.k)) {
    double total = 0;
    for (double v : ws.d2) total += v;
    if (!(total > 0)) break;  // every point sits on a centre
    const double r = rng.uniform01() * total;
    double acc = 0;
    std::size_t pick = n - 1;
    for (std::size_t i = 0; i < n; ++i) {
      acc += ws.d2[i];
      if (acc > r && ws.d2[i] > 0) {
        pick = i;
        break;
      }
    }
    while (ws.d2[pick] <= 0) --pick;  // rounding at the very end of the sum
    out.centres.insert(out.centres.end(), point(pick), point(pick) + dim);
    const float* c = point(pick);
    for (std::size_t i = 0; i < n; ++i)
      ws.d2[i] = std::min(ws.d2[i], detail::kmeans_d2(point(i), c, pts.dim));
  }
  const std::size_t k = out.clusters();
  out.labels.assign(n, 0);
  out.counts.assign(k, 0);
  ws.sums.resize(k * dim);
  for (int it = 0; it < p.max_iterations; ++it) {
    // 2. assignment
    out.cost = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double best = 0;
      out.labels[i] = detail::nearest_centre(point(i), out.centres.data(), k, pts.dim, best);
      out.cost += best;
    }
    // 3. update
    std::fill(ws.sums.begin(), ws.sums.end(), 0.0);
    std::fill(out.counts.begin(), out.counts.end(), std::size_t(0));
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = static_cast<std::size_t>(out.labels[i]);
      ++out.counts[c];
      for (std::size_t d = 0; d < dim; ++d) ws.sums[c * dim + d] += point(i)[d];
    }
    double shift = 0;
    for (std::size_t c = 0; c < k; ++c) {
      if (out.counts[c] == 0) continue;
      double s2 = 0;
      for (std::size_t d = 0; d < dim; ++d) {
        const float v =
            static_cast<float>(ws.sums[c * dim + d] / static_cast<double>(out.counts[c]));
        const double dd = static_cast<double>(v) - out.centres[c * dim + d];
        s2 += dd * dd;
        out.centres[c * dim + d] = v;
      }
      shift = std::max(shift, std::sqrt(s2));
    }
    out.iterations = it + 1;
    if (shift <= p.tolerance) break;
  }
  // final cost and labels against the final centres
  out.cost = 0;
  std::fill(out.counts.begin(), out.counts.end(), std::size_t(0));
  for (std::size_t i = 0; i < n; ++i) {
    double best = 0;
    const int bc = detail::nearest_centre(point(i), out.centres.data(), k, pts.dim, best);
    out.labels[i] = bc;
    ++out.counts[static_cast<std::size_t>(bc)];
    out.cost += best;
  }
}

/// Convenience: `kmeans` by value.
[[nodiscard]] inline kmeans_result kmeans(point_rows_view pts, const kmeans_params& p = {}) {
  kmeans_workspace ws;
  kmeans_result out;
  kmeans(pts, p, ws, out);
  return out;
}

}  // namespace doorgeom
