// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// DBSCAN (Ester, Kriegel, Sander, Xu, KDD 1996), generic over a neighbour query, with a grid
/// index for 2-D and 3-D points (monocular-depth thesis §4.2.4 uses DBSCAN [34] for segments; the
/// segment front-end is segments/dbscan.hpp).
///
/// Semantics (Ester et al.): N_eps(p) = { q : d(p, q) <= eps } includes p itself. p is a *core*
/// item when |N_eps(p)| >= MinPts (`min_pts`, scikit-learn's `min_samples`). A cluster is a maximal
/// set of items density-connected through core items; a non-core item within eps of a core item
/// is a *border* item of that cluster; every other item is *noise* (label -1).
///
/// Labels and border ties: clusters are numbered 0, 1, ... in the order of their lowest-index
/// core item, and each cluster is expanded completely before the next is started. A border item
/// within eps of core items of two clusters therefore belongs to the cluster with the lower
/// number, i.e. the one whose lowest-index core item is smaller. This is exactly the order
/// scikit-learn's `dbscan_inner` produces, so the labels are not only equal to scikit-learn's up to
/// relabelling but identical (tests/peers/test_sklearn_dbscan.py checks both). The result does not
/// depend on the order in which a query reports the neighbours of an item.
///
/// Invalid items: a query never reports an item with non-finite coordinates, not even as its own
/// neighbour, so such items are always noise and never connect clusters (scikit-learn rejects NaN
/// input instead).
///
/// The neighbour query concept (\c Query) that `dbscan` is generic over:
/// \code
/// struct my_query {
///   std::size_t size() const;                  // number of items
///   // Calls visit(j) (returning bool) for every item j with d(i, j) <= eps, i itself included
///   when
///   // i is valid, each j once, in any order; stops as soon as visit returns false.
///   // Must be symmetric: j is reported for i exactly when i is reported for j.
///   template <class Visit> void for_each_neighbour(std::size_t i, Visit&& visit) const;
/// };
/// \endcode
/// `point_grid_query` (uniform grid, cell side eps) and `brute_force_query` (any distance functor,
/// O(n) per query: the reference) are provided.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cluster/labels.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

/// DBSCAN parameters (Ester et al. 1996; the thesis §4.2.4 gives no values, these are
/// scikit-learn's defaults, the implementation the thesis used).
struct dbscan_params {
  double eps = 0.5;         ///< eps: neighbourhood radius, same unit as the coordinates; > 0
  std::size_t min_pts = 5;  ///< MinPts: |N_eps(p)| >= min_pts makes p core, p counted; >= 1

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(eps) && eps > 0, "dbscan_params.eps must be finite and > 0");
    DOORGEOM_CHECK(min_pts >= 1, "dbscan_params.min_pts must be >= 1");
  }
};

/// Result of a DBSCAN run.
struct dbscan_result {
  std::vector<int> labels;            ///< cluster id in [0, cluster_count), or dbscan_noise
  std::vector<std::uint8_t> is_core;  ///< 1 for core items
  std::size_t cluster_count = 0;      ///< number of clusters
};

/// Caller-owned scratch memory: repeated calls on same-sized input do not allocate.
struct dbscan_workspace {
  std::vector<std::size_t> stack;
};

namespace detail {
template <class Q, class = void>
struct has_label_tracking : std::false_type {};
template <class Q>
struct has_label_tracking<
    Q, std::void_t<decltype(std::declval<const Q&>().reset_labels()),
                   decltype(std::declval<const Q&>().on_labelled(std::size_t{})),
                   decltype(bool(std::declval<const Q&>().may_reach_unlabelled(std::size_t{})))>>
    : std::true_type {};
template <class Q, class = void>
struct has_core_pass : std::false_type {};
template <class Q>
struct has_core_pass<Q, std::void_t<decltype(std::declval<const Q&>().mark_core(
                            std::size_t{}, std::declval<std::vector<std::uint8_t>&>()))>>
    : std::true_type {};
}  // namespace detail

/// DBSCAN over any neighbour query (see the file comment for the concept), writing into `out` so
/// that repeated calls reuse its memory. Two passes: core flags (each query stops at min_pts
/// neighbours), then expansion from every unlabelled core item in index order.
/// Optional query hooks (used by point_grid_query): `mark_core(min_pts, is_core)` computes the
/// core flags itself (in whatever order is fastest; same flags), `reset_labels()`, `on_labelled(j)`
/// and `may_reach_unlabelled(p)` (false only when every neighbour of p is already labelled) let the
/// expansion skip queries that cannot label anything; the labels are the same.
/// Throws if min_pts < 1.
template <class Query>
void dbscan(const Query& query, std::size_t min_pts, dbscan_workspace& ws, dbscan_result& out) {
  DOORGEOM_CHECK(min_pts >= 1, "dbscan: min_pts must be >= 1");
  const std::size_t n = query.size();
  out.labels.assign(n, dbscan_noise);
  out.is_core.assign(n, 0);
  out.cluster_count = 0;
  if constexpr (detail::has_core_pass<Query>::value) {
    query.mark_core(min_pts, out.is_core);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t count = 0;
      query.for_each_neighbour(i, [&](std::size_t) { return ++count < min_pts; });
      out.is_core[i] = count >= min_pts ? 1 : 0;
    }
  }
  constexpr bool tracking = detail::has_label_tracking<Query>::value;
  if constexpr (tracking) query.reset_labels();
  int cluster = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (out.labels[i] != dbscan_noise || !out.is_core[i]) continue;
    ws.stack.clear();
    out.labels[i] = cluster;
    if constexpr (tracking) query.on_labelled(i);
    ws.stack.push_back(i);
    while (!ws.stack.empty()) {
      const std::size_t p = ws.stack.back();
      ws.stack.pop_back();
      if constexpr (tracking) {
        if (!query.may_reach_unlabelled(p)) continue;
      }
      query.for_each_neighbour(p, [&](std::size_t j) {
        if (out.labels[j] == dbscan_noise) {
          out.labels[j] = cluster;
          if constexpr (tracking) query.on_labelled(j);
          if (out.is_core[j]) ws.stack.push_back(j);
        }
        return true;
      });
    }
    ++cluster;
  }
  out.cluster_count = static_cast<std::size_t>(cluster);
}

/// DBSCAN over any neighbour query, by value; see above.
template <class Query>
[[nodiscard]] dbscan_result dbscan(const Query& query, std::size_t min_pts) {
  dbscan_result out;
  dbscan_workspace ws;
  dbscan(query, min_pts, ws, out);
  return out;
}

/// Precomputed neighbour lists (compressed sparse rows), a query for dbscan when the
/// neighbour relation is expensive to evaluate: each pair is evaluated once instead of once per
/// direction and pass. `build(n, scan)` calls `scan(i, visit)` for every i; scan must call
/// `visit(j)` (returning bool; the result is ignored) for i itself when i is its own neighbour
/// and for every neighbour j > i, each once. The relation is stored symmetrically. Memory is
/// reused across builds.
class precomputed_neighbours {
 public:
  template <class Scan>
  void build(std::size_t n, Scan&& scan) {
    n_ = n;
    start_.assign(n + 1, 0);
    self_.assign(n, 0);
    edges_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      scan(i, [&](std::size_t j) {
        if (j == i) {
          if (!self_[i]) ++start_[i + 1];
          self_[i] = 1;
        } else if (j > i && j < n) {
          ++start_[i + 1];
          ++start_[j + 1];
          edges_.push_back({i, j});
        }
        return true;
      });
    }
    for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
    adj_.resize(start_[n]);
    fill_.assign(start_.begin(), start_.end() - 1);
    // Self first (the core test stops early), then the pairs in both directions.
    for (std::size_t i = 0; i < n; ++i)
      if (self_[i]) adj_[fill_[i]++] = i;
    for (const auto& [i, j] : edges_) {
      adj_[fill_[i]++] = j;
      adj_[fill_[j]++] = i;
    }
  }

  std::size_t size() const noexcept { return n_; }

  template <class Visit>
  void for_each_neighbour(std::size_t i, Visit&& visit) const {
    for (std::size_t k = start_[i]; k < start_[i + 1]; ++k)
      if (!visit(adj_[k])) return;
  }

  /// Core flags for dbscan: the degree (self included) against min_pts.
  void mark_core(std::size_t min_pts, std::vector<std::uint8_t>& is_core) const {
    for (std::size_t i = 0; i < n_; ++i) is_core[i] = start_[i + 1] - start_[i] >= min_pts ? 1 : 0;
  }

 private:
  std::size_t n_ = 0;
  std::vector<std::size_t> start_, adj_, fill_;
  std::vector<std::pair<std::size_t, std::size_t>> edges_;
  std::vector<std::uint8_t> self_;
};

/// The O(n) per item reference query: every valid j with distance(i, j) <= eps. `distance(i, j)`
/// takes two indices; it is always called with i <= j so that a distance that is symmetric only
/// up to rounding still gives a symmetric neighbour relation. `valid(i)` excludes items.
template <class Distance, class Valid>
struct brute_force_query {
  std::size_t n = 0;
  double eps = 0;
  Distance distance;
  Valid valid;

  std::size_t size() const noexcept { return n; }
  template <class Visit>
  void for_each_neighbour(std::size_t i, Visit&& visit) const {
    if (!valid(i)) return;
    for (std::size_t j = 0; j < n; ++j) {
      if (!valid(j)) continue;
      const double d = static_cast<double>(i <= j ? distance(i, j) : distance(j, i));
      if (d <= eps && !visit(j)) return;
    }
  }
};

template <class Distance, class Valid>
brute_force_query<Distance, Valid> make_brute_force_query(std::size_t n, double eps,
                                                          Distance distance, Valid valid) {
  DOORGEOM_CHECK(eps > 0, "eps must be > 0");
  return {n, eps, std::move(distance), std::move(valid)};
}

/// Uniform-grid neighbour query for points in D = 2 or 3 dimensions: cells of side eps, so the
/// neighbours of a point lie in the 3^D cells around its own; only occupied cells are stored
/// (sorted keys, no hash), so memory is O(n) whatever the extent. Points with a non-finite
/// coordinate are left out (always noise). Squared distances are compared with eps^2.
///
/// Layout: the valid points are copied and sorted by cell key (a stable LSD radix sort on the
/// key bytes that vary, so equal keys keep index order); the key packs the cell coordinates with
/// the last dimension lowest, so the cells of one "row" (fixed leading coordinates) that a query
/// needs, last coordinate c-1..c+1, are consecutive in key order and their points consecutive in
/// memory. Each occupied cell stores at most 3^(D-1) such runs (3 in 2-D, 9 in 3-D), found in
/// O(cells) by one monotone cursor per row offset; a query scans those runs as flat arrays.
/// The query also tracks unlabelled points per cell so that dbscan skips expanding core
/// points whose whole neighbourhood is already labelled (same labels, far fewer distance tests in
/// dense clusters). Build is O(n) after the bounding box; memory is reused across builds.
template <class Scalar, int D>
class point_grid_query {
  static_assert(D == 2 || D == 3, "doorgeom: point_grid_query supports 2-D and 3-D points");

 public:
  using point = Eigen::Matrix<Scalar, D, 1>;
  using key = std::uint64_t;

  point_grid_query() = default;
  point_grid_query(const point* points, std::size_t n, double eps) { build(points, n, eps); }
  point_grid_query(const std::vector<point>& points, double eps) {
    build(points.data(), points.size(), eps);
  }

  /// (Re)build on new points; reuses the memory of a previous build. Throws if eps <= 0.
  void build(const point* points, std::size_t n, double eps) {
    DOORGEOM_CHECK(eps > 0 && std::isfinite(eps), "eps must be > 0 and finite");
    n_ = n;
    eps2_ = eps * eps;
    cell_of_.assign(n, invalid_cell);
    pos_of_.assign(n, 0);
    std::array<double, D> lo;
    lo.fill(std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i) {
      if (!all_finite(points[i])) continue;
      for (int d = 0; d < D; ++d) lo[d] = std::min(lo[d], static_cast<double>(points[i][d]));
    }
    // Cell coordinates floor((x - lo) / eps), clamped to `bits` bits and packed into one 64-bit
    // key (last dimension lowest): clamping is monotone and keeps points within eps in cells at
    // most one apart, so it only costs speed on absurd extents, never exactness.
    const double inv = 1.0 / eps, cap = double(max_coord);
    keys_.clear();
    order_.clear();
    key any_bits = 0, first = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!all_finite(points[i])) continue;
      key k = 0;
      for (int d = 0; d < D; ++d) {
        const double c = std::floor((static_cast<double>(points[i][d]) - lo[d]) * inv);
        k = (k << bits) | static_cast<key>(std::clamp(c, 0.0, cap));
      }
      if (keys_.empty()) first = k;
      any_bits |= k ^ first;
      keys_.push_back(k);
      order_.push_back(i);
    }
    radix_sort(any_bits);
    const std::size_t m = keys_.size();
    cell_keys_.clear();
    cell_start_.clear();
    sorted_points_.resize(m);
    sorted_index_.resize(m);
    for (std::size_t e = 0; e < m; ++e) {
      const std::size_t i = order_[e];
      if (e == 0 || keys_[e] != keys_[e - 1]) {
        cell_keys_.push_back(keys_[e]);
        cell_start_.push_back(e);
      }
      sorted_points_[e] = points[i];
      sorted_index_[e] = i;
      cell_of_[i] = cell_keys_.size() - 1;
      pos_of_[i] = e;
    }
    cell_start_.push_back(m);
    // Per cell and row offset, the run [first, last) of occupied cells with the row's leading
    // coordinates and last coordinate within +-1. For a fixed offset, both run ends are
    // non-decreasing in the cell's key, so one pair of cursors per offset walks cell_keys_ once.
    const std::size_t cells = cell_keys_.size();
    runs_.clear();
    run_start_.assign(1, 0);
    std::array<std::size_t, rows> a{}, b{};
    const key mask = max_coord;
    for (std::size_t c = 0; c < cells; ++c) {
      const key k = cell_keys_[c];
      const key last = k & mask;
      for (int r = 0; r < rows; ++r) {
        const std::int64_t c0 = std::int64_t((k >> (bits * (D - 1))) & mask) + (r % 3 - 1);
        if (c0 < 0 || c0 > std::int64_t(max_coord)) continue;
        key prefix = key(c0);
        if constexpr (D == 3) {
          const std::int64_t c1 = std::int64_t((k >> bits) & mask) + (r / 3 - 1);
          if (c1 < 0 || c1 > std::int64_t(max_coord)) continue;
          prefix = (prefix << bits) | key(c1);
        }
        const key lo_key = (prefix << bits) | (last > 0 ? last - 1 : 0);
        const key hi_key = (prefix << bits) | (last < max_coord ? last + 1 : max_coord);
        while (a[r] < cells && cell_keys_[a[r]] < lo_key) ++a[r];
        if (b[r] < a[r]) b[r] = a[r];
        while (b[r] < cells && cell_keys_[b[r]] <= hi_key) ++b[r];
        if (b[r] > a[r]) runs_.push_back({a[r], b[r]});
      }
      // Own row first: the core test (which stops at min_pts) usually ends there.
      for (std::size_t q = run_start_.back(); q < runs_.size(); ++q)
        if (runs_[q].first <= c && c < runs_[q].last) std::swap(runs_[q], runs_[run_start_.back()]);
      run_start_.push_back(runs_.size());
    }
  }

  /// Label-tracking hooks for dbscan (see there): per-cell counts of unlabelled points.
  /// They mutate internal counters: one dbscan at a time per query object.
  void reset_labels() const {
    unlabelled_.resize(cell_keys_.size());
    for (std::size_t c = 0; c < cell_keys_.size(); ++c)
      unlabelled_[c] = cell_start_[c + 1] - cell_start_[c];
  }
  void on_labelled(std::size_t i) const {
    if (cell_of_[i] != invalid_cell) --unlabelled_[cell_of_[i]];
  }
  bool may_reach_unlabelled(std::size_t i) const {
    const std::size_t c = cell_of_[i];
    if (c == invalid_cell) return false;
    for (std::size_t q = run_start_[c]; q < run_start_[c + 1]; ++q)
      for (std::size_t k = runs_[q].first; k < runs_[q].last; ++k)
        if (unlabelled_[k] != 0) return true;
    return false;
  }

  std::size_t size() const noexcept { return n_; }

  /// Core flags for dbscan: |N_eps(p)| >= min_pts, p counted, computed in the sorted
  /// (cell) order for locality. `is_core` has size() entries, all 0 on entry.
  void mark_core(std::size_t min_pts, std::vector<std::uint8_t>& is_core) const {
    for (std::size_t c = 0; c < cell_keys_.size(); ++c)
      for (std::size_t e0 = cell_start_[c]; e0 < cell_start_[c + 1]; ++e0) {
        std::size_t count = 0;
        scan(c, sorted_points_[e0], [&](std::size_t) { return ++count < min_pts; });
        is_core[sorted_index_[e0]] = count >= min_pts ? 1 : 0;
      }
  }

  template <class Visit>
  void for_each_neighbour(std::size_t i, Visit&& visit) const {
    const std::size_t c = cell_of_[i];
    if (c == invalid_cell) return;
    // The query point is read from the sorted copy (bitwise the input value).
    scan(c, sorted_points_[pos_of_[i]], [&](std::size_t e) { return visit(sorted_index_[e]); });
  }

  /// Number of occupied cells (for tests and benchmarks).
  std::size_t cell_count() const noexcept { return cell_keys_.size(); }

 private:
  static constexpr std::size_t invalid_cell = std::numeric_limits<std::size_t>::max();
  static constexpr int bits = D == 2 ? 32 : 21;
  static constexpr int rows = D == 2 ? 3 : 9;
  static constexpr key max_coord = (key(1) << bits) - 1;
  struct run {
    std::size_t first, last;  // cell indices [first, last)
  };

  // Visits the sorted positions e of the points within eps of p, p in cell c, in storage order,
  // until visit(e) returns false.
  template <class Visit>
  void scan(std::size_t c, const point& p, Visit&& visit) const {
    for (std::size_t q = run_start_[c]; q < run_start_[c + 1]; ++q) {
      const std::size_t end = cell_start_[runs_[q].last];
      for (std::size_t e = cell_start_[runs_[q].first]; e < end; ++e)
        if (within(sorted_points_[e], p, eps2_) && !visit(e)) return;
    }
  }

  // |a - b|^2 <= eps2, written out (the same sum, in the same order, as squaredNorm(), and
  // compared in double like the brute-force reference).
  static bool within(const point& a, const point& b, double eps2) noexcept {
    const Scalar dx = a[0] - b[0], dy = a[1] - b[1];
    if constexpr (D == 3) {
      const Scalar dz = a[2] - b[2];
      return static_cast<double>(dx * dx + dy * dy + dz * dz) <= eps2;
    } else {
      return static_cast<double>(dx * dx + dy * dy) <= eps2;
    }
  }

  // Stable LSD radix sort of (keys_, order_) by key, 8 bits per pass, skipping the bytes in
  // which no key differs from the first (`any_bits`); equal keys keep their index order.
  void radix_sort(key any_bits) {
    const std::size_t m = keys_.size();
    keys_tmp_.resize(m);
    order_tmp_.resize(m);
    for (int shift = 0; shift < 64; shift += 8) {
      if (((any_bits >> shift) & 0xff) == 0) continue;
      std::array<std::size_t, 257> count{};
      for (std::size_t e = 0; e < m; ++e) ++count[((keys_[e] >> shift) & 0xff) + 1];
      for (int d = 0; d < 256; ++d) count[d + 1] += count[d];
      for (std::size_t e = 0; e < m; ++e) {
        const std::size_t to = count[(keys_[e] >> shift) & 0xff]++;
        keys_tmp_[to] = keys_[e];
        order_tmp_[to] = order_[e];
      }
      keys_.swap(keys_tmp_);
      order_.swap(order_tmp_);
    }
  }

  std::size_t n_ = 0;
  double eps2_ = 0;
  std::vector<key> keys_, keys_tmp_;
  std::vector<std::size_t> order_, order_tmp_;
  std::vector<key> cell_keys_;
  std::vector<std::size_t> cell_start_;
  std::vector<point> sorted_points_;
  std::vector<std::size_t> sorted_index_;
  std::vector<std::size_t> cell_of_;
  std::vector<std::size_t> pos_of_;
  std::vector<run> runs_;
  std::vector<std::size_t> run_start_;
  mutable std::vector<std::size_t> unlabelled_;
};

/// Workspace for point DBSCAN: the grid index and the expansion stack.
template <class Scalar, int D>
struct point_dbscan_workspace {
  point_grid_query<Scalar, D> grid;
  dbscan_workspace dbscan;
};

/// DBSCAN on 2-D or 3-D points with Euclidean distance and a grid index (file comment). Labels
/// equal scikit-learn's `DBSCAN(eps, min_samples=min_pts).fit(points).labels_` for finite input.
/// Empty input gives no clusters. Throws if eps <= 0 or min_pts < 1.
template <class Scalar, int D>
void dbscan_points(const std::vector<Eigen::Matrix<Scalar, D, 1>>& points,
                   const dbscan_params& params, point_dbscan_workspace<Scalar, D>& ws,
                   dbscan_result& out) {
  params.validate();
  ws.grid.build(points.data(), points.size(), params.eps);
  dbscan(ws.grid, params.min_pts, ws.dbscan, out);
}

/// DBSCAN on 2-D or 3-D points, by value; see above.
template <class Scalar, int D>
[[nodiscard]] dbscan_result dbscan_points(const std::vector<Eigen::Matrix<Scalar, D, 1>>& points,
                                          const dbscan_params& params) {
  dbscan_result out;
  point_dbscan_workspace<Scalar, D> ws;
  dbscan_points(points, params, ws, out);
  return out;
}

/// The O(n^2) reference for dbscan_points (same neighbour predicate, no index).
template <class Scalar, int D>
[[nodiscard]] dbscan_result dbscan_points_brute_force(
    const std::vector<Eigen::Matrix<Scalar, D, 1>>& points, const dbscan_params& params) {
  params.validate();
  const double eps2 = params.eps * params.eps;
  // Distances are squared distances compared against eps^2 (as in the grid): pass sqrt-free
  // values through a query whose eps is eps^2.
  auto q = make_brute_force_query(
      points.size(), eps2,
      [&](std::size_t i, std::size_t j) { return (points[i] - points[j]).squaredNorm(); },
      [&](std::size_t i) { return all_finite(points[i]); });
  return dbscan(q, params.min_pts);
}

}  // namespace doorgeom
