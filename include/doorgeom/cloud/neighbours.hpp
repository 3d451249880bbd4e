// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Neighbour search in point clouds: radius and k-nearest queries on unorganized clouds through
/// a uniform grid, and image-neighbourhood search on organized clouds (door-leaf-detection-3d-
/// sensor §III-B: "for each of the points its euclidean local neighborhood is taken into account").
///
/// Why a grid rather than a k-d tree (nanoflann, FLANN): every query of the door-leaf pipeline
/// has a fixed, small radius of a few voxel edges on a voxel-downsampled cloud, so a grid with
/// cell edge = radius answers each query from 27 cells with O(1) lookups, needs no dependency,
/// builds in one radix sort, and keeps the points of a cell contiguous in memory. k-nearest
/// queries expand shells of cells until the k-th distance is covered, which is exact but slower
/// than a k-d tree when the radius is badly chosen for the density.
///
/// Ties: radius results are in grid order (cell by cell); k-nearest results are sorted by
/// distance, ties broken by the smaller index. Non-finite points are never returned.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/detail/cell_coords.hpp"
#include "doorgeom/detail/cloud_lanes.hpp"
#include "doorgeom/detail/radix_sort.hpp"

namespace doorgeom {

/// Candidates of one cell block in structure-of-arrays form (see grid_index::for_each_cell_block):
/// x[k], y[k], z[k] and the cloud index index[k] for k < size; from size to padded (a multiple
/// of detail::cloud_lanes) NaN coordinates and index UINT32_MAX.
struct cell_block {
  std::vector<float> x, y, z;
  std::vector<std::uint32_t> index;
  std::size_t size = 0, padded = 0;
  /// Make room for `count` entries (keeping the first `size`); grows geometrically.
  void reserve_for(std::size_t count) {
    if (count <= x.size()) return;
    const std::size_t c = std::max<std::size_t>(count, 2 * x.size());
    x.resize(c);
    y.resize(c);
    z.resize(c);
    index.resize(c);
  }
};

/// A uniform grid over the finite points of an unorganized (or organized) cloud. Rebuilding on a
/// cloud of the same size reuses memory. The index copies the points (sorted by cell), so it does
/// not keep a reference to the cloud.
class grid_index {
 public:
  grid_index() = default;
  grid_index(const cloud_view& cloud, float cell_size) { build(cloud, cell_size); }

  /// Build over `cloud` with cubic cells of edge `cell_size` (> 0, metres). A good choice is the
  /// radius of the queries that follow. Throws on a non-positive cell size.
  void build(const cloud_view& cloud, float cell_size) {
    DOORGEOM_CHECK(std::isfinite(cell_size) && cell_size > 0.0f,
                   "grid_index: cell_size must be finite and > 0");
    DOORGEOM_CHECK(cloud.size() <= std::numeric_limits<std::uint32_t>::max(),
                   "grid_index: cloud too large");
    cell_ = cell_size;
    inv_ = 1.0f / cell_size;
    keys_.clear();
    pts_.clear();
    idx_.clear();
    xs_.clear();
    ys_.clear();
    zs_.clear();
    cells_ = 0;
    dense_ = false;
    if (!set_frame(cloud)) {
      table_.assign(1, empty_slot());
      mask_ = 0;
      return;
    }
    sort_points(cloud);
    build_table();
    build_directory();
  }

  std::size_t size() const noexcept { return pts_.size(); }
  float cell_size() const noexcept { return cell_; }
  std::size_t occupied_cells() const noexcept { return cells_; }

  /// Call f(index, squared_distance, point) for every point within `radius` of q (inclusive).
  template <class F>
  void for_each_in_radius(const Eigen::Vector3f& q, float radius, F&& f) const {
    if (pts_.empty() || !(radius >= 0.0f) || !std::isfinite(q.x() + q.y() + q.z())) return;
    const float r2 = radius * radius;
    std::int64_t c0[3], c1[3];
    for (int k = 0; k < 3; ++k) {
      c0[k] = std::max<std::int64_t>(detail::floor_clamped((q[k] - radius) * inv_), base_[k]);
      c1[k] = std::min<std::int64_t>(detail::floor_clamped((q[k] + radius) * inv_),
                                     base_[k] + dim_[k] - 1);
    }
    for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
      for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
        for_each_row_run(y, z, c0[0], c1[0], [&](std::uint32_t rb, std::uint32_t re) {
          for (std::uint32_t j = rb; j < re; ++j) {
            const float d2 =
                detail::squared_distance(xs_[j] - q.x(), ys_[j] - q.y(), zs_[j] - q.z());
            if (d2 <= r2) f(idx_[j], d2, pts_[j]);
          }
        });
  }

  /// Cell-batched traversal for all-points queries (normals, neighbour graphs): for every
  /// occupied cell, `blk` receives the coordinates and cloud indices of all points in the cells
  /// that a query of `radius` from inside the cell can reach (contiguous arrays, padded with NaN
  /// coordinates to a multiple of detail::cloud_lanes, so that a fixed-width loop over them
  /// vectorizes and the padding never passes a distance test), then f(begin, end, blk) is called
  /// with the cell's own sorted positions [begin, end); use sorted_point(j) / sorted_index(j) on
  /// them. One table lookup per neighbouring cell and cell instead of per point; `blk` keeps its
  /// memory between calls.
  template <class F>
  void for_each_cell_block(float radius, cell_block& blk, F&& f) const {
    const std::size_t m = pts_.size();
    const auto reach = -detail::floor_clamped(-(radius * inv_));  // ceil, clamped
    constexpr std::size_t lanes = detail::cloud_lanes;
    for (std::size_t j = 0; j < m;) {
      std::size_t e = j;
      const std::uint64_t key = keys_[j].first;
      while (e < m && keys_[e].first == key) ++e;
      const std::int64_t cx = static_cast<std::int64_t>(std::floor(pts_[j].x() * inv_));
      const std::int64_t cy = static_cast<std::int64_t>(std::floor(pts_[j].y() * inv_));
      const std::int64_t cz = static_cast<std::int64_t>(std::floor(pts_[j].z() * inv_));
      blk.size = 0;
      const std::int64_t x0 = std::max(cx - reach, base_[0]),
                         x1 = std::min(cx + reach, base_[0] + dim_[0] - 1);
      for (std::int64_t z = std::max(cz - reach, base_[2]);
           z <= std::min(cz + reach, base_[2] + dim_[2] - 1); ++z)
        for (std::int64_t y = std::max(cy - reach, base_[1]);
             y <= std::min(cy + reach, base_[1] + dim_[1] - 1); ++y)
          for_each_row_run(y, z, x0, x1, [&](std::uint32_t rb, std::uint32_t re) {
            const std::size_t len = re - rb;
            blk.reserve_for(blk.size + len + lanes);
            const auto at = static_cast<std::ptrdiff_t>(blk.size);
            std::copy(xs_.begin() + rb, xs_.begin() + re, blk.x.begin() + at);
            std::copy(ys_.begin() + rb, ys_.begin() + re, blk.y.begin() + at);
            std::copy(zs_.begin() + rb, zs_.begin() + re, blk.z.begin() + at);
            std::copy(idx_.begin() + rb, idx_.begin() + re, blk.index.begin() + at);
            blk.size += len;
          });
      blk.reserve_for(blk.size + lanes);
      blk.padded = (blk.size + lanes - 1) / lanes * lanes;
      const float nan = std::numeric_limits<float>::quiet_NaN();
      for (std::size_t k = blk.size; k < blk.padded; ++k) {
        blk.x[k] = blk.y[k] = blk.z[k] = nan;
        blk.index[k] = std::numeric_limits<std::uint32_t>::max();
      }
      f(static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(e),
        static_cast<const cell_block&>(blk));
      j = e;
    }
  }
  /// Point at sorted position j (see for_each_cell_block).
  const Eigen::Vector3f& sorted_point(std::uint32_t j) const noexcept { return pts_[j]; }
  /// Cloud index of the point at sorted position j.
  std::uint32_t sorted_index(std::uint32_t j) const noexcept { return idx_[j]; }

  /// Indices of the points within `radius` of q into `out` (cleared first); returns the count.
  std::size_t radius_search(const Eigen::Vector3f& q, float radius,
                            std::vector<std::uint32_t>& out) const {
    out.clear();
    for_each_in_radius(q, radius,
                       [&](std::uint32_t i, float, const Eigen::Vector3f&) { out.push_back(i); });
    return out.size();
  }

  /// The k nearest points of q (sorted by distance, ties by index) into `out` and their squared
  /// distances into `sq_dist`; returns the count (< k only when the cloud has fewer points).
  std::size_t knn_search(const Eigen::Vector3f& q, std::size_t k, std::vector<std::uint32_t>& out,
                         std::vector<float>& sq_dist) const {
    out.clear();
    sq_dist.clear();
    if (k == 0 || pts_.empty() || !std::isfinite(q.x() + q.y() + q.z())) return 0;
    heap_.clear();
    const auto worse = [](const std::pair<float, std::uint32_t>& a,
                          const std::pair<float, std::uint32_t>& b) { return a < b; };
    std::int64_t qc[3];
    for (int a = 0; a < 3; ++a) qc[a] = detail::floor_clamped(q[a] * inv_);
    std::int64_t max_ring = 0;
    for (int a = 0; a < 3; ++a)
      max_ring = std::max(
          {max_ring, std::abs(qc[a] - base_[a]), std::abs(base_[a] + dim_[a] - 1 - qc[a])});
    for (std::int64_t ring = 0; ring <= max_ring; ++ring) {
      for (std::int64_t z = qc[2] - ring; z <= qc[2] + ring; ++z)
        for (std::int64_t y = qc[1] - ring; y <= qc[1] + ring; ++y)
          for (std::int64_t x = qc[0] - ring; x <= qc[0] + ring; ++x) {
            const bool shell = std::abs(x - qc[0]) == ring || std::abs(y - qc[1]) == ring ||
                               std::abs(z - qc[2]) == ring;
            if (!shell) continue;
            if (x < base_[0] || y < base_[1] || z < base_[2] || x >= base_[0] + dim_[0] ||
                y >= base_[1] + dim_[1] || z >= base_[2] + dim_[2])
              continue;
            const slot* s = find(cell_key(x, y, z));
            if (!s) continue;
            for (std::uint32_t j = s->begin; j < s->end; ++j) {
              const std::pair<float, std::uint32_t> c(
                  detail::squared_distance(xs_[j] - q.x(), ys_[j] - q.y(), zs_[j] - q.z()),
                  idx_[j]);
              if (heap_.size() < k) {
                heap_.push_back(c);
                std::push_heap(heap_.begin(), heap_.end(), worse);
              } else if (c < heap_.front()) {
                std::pop_heap(heap_.begin(), heap_.end(), worse);
                heap_.back() = c;
                std::push_heap(heap_.begin(), heap_.end(), worse);
              }
            }
          }
      if (heap_.size() == k) {
        // Every point closer than the distance from q to the searched cube's faces was seen.
        float covered = std::numeric_limits<float>::max();
        for (int a = 0; a < 3; ++a) {
          const float lo = static_cast<float>(qc[a] - ring) * cell_;
          const float hi = static_cast<float>(qc[a] + ring + 1) * cell_;
          covered = std::min({covered, q[a] - lo, hi - q[a]});
        }
        if (heap_.front().first <= covered * covered) break;
      }
    }
    std::sort(heap_.begin(), heap_.end());
    for (const auto& c : heap_) {
      out.push_back(c.second);
      sq_dist.push_back(c.first);
    }
    return out.size();
  }

 private:
  /// The grid's corner, extent and key layout from the finite points' bounding box; false when
  /// the cloud has no finite point.
  bool set_frame(const cloud_view& cloud) {
    const std::size_t n = cloud.size();
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    float hi[3] = {-lo[0], -lo[1], -lo[2]};
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud.is_valid(i)) continue;
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], cloud.coord(i, k));
        hi[k] = std::max(hi[k], cloud.coord(i, k));
      }
    }
    if (lo[0] > hi[0]) return false;
    for (int k = 0; k < 3; ++k) {
      // Cell coordinates must fit before they become integers (see detail::fits_cell_range).
      DOORGEOM_CHECK(detail::fits_cell_range(lo[k] * inv_) && detail::fits_cell_range(hi[k] * inv_),
                     "grid_index: cell_size too small for the cloud's coordinates (|p / cell_size| "
                     "must be < 2^61)");
      base_[k] = static_cast<std::int64_t>(std::floor(lo[k] * inv_));
      const auto top = static_cast<std::int64_t>(std::floor(hi[k] * inv_));
      dim_[k] = top - base_[k] + 1;
    }
    // Cell keys pack the cell coordinates relative to the grid's corner with just the bits the
    // extent needs (so the radix sort has few passes); beyond 63 bits in all they use 21 bits
    // per axis, and wrapping then only merges far cells in a lookup bucket (distances are always
    // checked exactly).
    const int bx = detail::bits_for(static_cast<std::uint64_t>(dim_[0]));
    const int by = detail::bits_for(static_cast<std::uint64_t>(dim_[1]));
    const int bz = detail::bits_for(static_cast<std::uint64_t>(dim_[2]));
    packed_ = bx + by + bz <= 63;
    shift_y_ = packed_ ? bx : 21;
    shift_z_ = packed_ ? bx + by : 42;
    key_bits_ = packed_ ? std::max(1, bx + by + bz) : 63;
    return true;
  }

  /// The finite points as (cell key, index) pairs sorted by key, and their coordinates in that
  /// order (pts_ and the structure-of-arrays copies xs_, ys_, zs_).
  void sort_points(const cloud_view& cloud) {
    const std::size_t n = cloud.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud.is_valid(i)) continue;
      keys_.emplace_back(key_of(cloud[i]), static_cast<std::uint32_t>(i));
    }
    detail::radix_sort_pairs(keys_, tmp_, key_bits_);
    const std::size_t m = keys_.size();
    pts_.resize(m);
    idx_.resize(m);
    xs_.resize(m);
    ys_.resize(m);
    zs_.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      const Eigen::Vector3f p = cloud[keys_[j].second];
      pts_[j] = p;
      idx_[j] = keys_[j].second;
      xs_[j] = p.x();
      ys_[j] = p.y();
      zs_[j] = p.z();
    }
  }

  /// The open-addressing table from cell key to the cell's range of sorted positions.
  void build_table() {
    const std::size_t m = keys_.size();
    // slot: cell key -> [begin, end) in pts_
    std::size_t occupied = 0;
    for (std::size_t j = 0; j < m; ++j)
      if (j == 0 || keys_[j].first != keys_[j - 1].first) ++occupied;
    std::size_t cap = 16;
    while (cap < 2 * occupied) cap <<= 1;
    table_.assign(cap, empty_slot());
    mask_ = cap - 1;
    for (std::size_t j = 0; j < m;) {
      std::size_t e = j;
      while (e < m && keys_[e].first == keys_[j].first) ++e;
      std::size_t h = hash(keys_[j].first) & mask_;
      while (table_[h].begin != empty) h = (h + 1) & mask_;
      table_[h] =
          slot{keys_[j].first, static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(e)};
      j = e;
    }
    cells_ = occupied;
  }

  /// A dense directory of the cells (first sorted position of each cell in z-y-x order) when
  /// the grid's box is not much larger than the cloud: a row of cells is then one contiguous
  /// range found with two reads instead of a hash lookup per cell.
  void build_directory() {
    const std::size_t m = keys_.size();
    const std::uint64_t box = static_cast<std::uint64_t>(dim_[0]) *
                              static_cast<std::uint64_t>(dim_[1]) *
                              static_cast<std::uint64_t>(dim_[2]);
    dense_ = packed_ && dim_[0] <= (std::int64_t(1) << 21) && dim_[1] <= (std::int64_t(1) << 21) &&
             dim_[2] <= (std::int64_t(1) << 21) &&
             box <= std::max<std::uint64_t>(std::uint64_t(1) << 16, 16 * std::uint64_t(m));
    if (dense_) {
      dense_start_.resize(static_cast<std::size_t>(box) + 1);
      std::size_t c = 0;
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t lin = linear_cell(pts_[j]);
        while (c <= lin) dense_start_[c++] = static_cast<std::uint32_t>(j);
      }
      while (c <= box) dense_start_[c++] = static_cast<std::uint32_t>(m);
    }
  }

  struct slot {
    std::uint64_t key;
    std::uint32_t begin, end;
  };
  static constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();
  static slot empty_slot() noexcept { return slot{0, empty, empty}; }
  static std::uint64_t hash(std::uint64_t k) noexcept {
    k ^= k >> 31;
    k *= 0x9E3779B97F4A7C15ull;
    return k ^ (k >> 29);
  }
  std::uint64_t cell_key(std::int64_t x, std::int64_t y, std::int64_t z) const noexcept {
    const auto rx = static_cast<std::uint64_t>(x - base_[0]);
    const auto ry = static_cast<std::uint64_t>(y - base_[1]);
    const auto rz = static_cast<std::uint64_t>(z - base_[2]);
    if (packed_) return rx | (ry << shift_y_) | (rz << shift_z_);
    constexpr std::uint64_t m = (std::uint64_t(1) << 21) - 1;
    return (rx & m) | ((ry & m) << 21) | ((rz & m) << 42);
  }
  std::uint64_t key_of(const Eigen::Vector3f& p) const noexcept {
    return cell_key(static_cast<std::int64_t>(std::floor(p.x() * inv_)),
                    static_cast<std::int64_t>(std::floor(p.y() * inv_)),
                    static_cast<std::int64_t>(std::floor(p.z() * inv_)));
  }
  std::size_t linear_cell(const Eigen::Vector3f& p) const noexcept {
    const auto rx =
        static_cast<std::size_t>(static_cast<std::int64_t>(std::floor(p.x() * inv_)) - base_[0]);
    const auto ry =
        static_cast<std::size_t>(static_cast<std::int64_t>(std::floor(p.y() * inv_)) - base_[1]);
    const auto rz =
        static_cast<std::size_t>(static_cast<std::int64_t>(std::floor(p.z() * inv_)) - base_[2]);
    return rx + static_cast<std::size_t>(dim_[0]) * (ry + static_cast<std::size_t>(dim_[1]) * rz);
  }
  /// g(begin, end) for the sorted ranges of the cells x0..x1 (within the grid) of row (y, z):
  /// one range with the dense directory, else one per occupied cell.
  template <class G>
  void for_each_row_run(std::int64_t y, std::int64_t z, std::int64_t x0, std::int64_t x1,
                        G&& g) const {
    if (x0 > x1) return;  // the query's x range misses the grid (the dense lookup would overrun)
    if (dense_) {
      const auto row = static_cast<std::size_t>(dim_[0]) *
                       (static_cast<std::size_t>(y - base_[1]) +
                        static_cast<std::size_t>(dim_[1]) * static_cast<std::size_t>(z - base_[2]));
      const std::uint32_t b = dense_start_[row + static_cast<std::size_t>(x0 - base_[0])];
      const std::uint32_t e = dense_start_[row + static_cast<std::size_t>(x1 - base_[0]) + 1];
      if (b < e) g(b, e);
      return;
    }
    for (std::int64_t x = x0; x <= x1; ++x) {
      const slot* s = find(cell_key(x, y, z));
      if (s) g(s->begin, s->end);
    }
  }
  const slot* find(std::uint64_t key) const noexcept {
    std::size_t h = hash(key) & mask_;
    while (table_[h].begin != empty) {
      if (table_[h].key == key) return &table_[h];
      h = (h + 1) & mask_;
    }
    return nullptr;
  }

  float cell_ = 1.0f, inv_ = 1.0f;
  std::int64_t base_[3] = {0, 0, 0};
  std::int64_t dim_[3] = {0, 0, 0};
  bool packed_ = true, dense_ = false;
  int shift_y_ = 21, shift_z_ = 42;
  int key_bits_ = 63;  // bits of the cell keys the radix sort orders
  std::vector<std::uint32_t> dense_start_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys_, tmp_;
  std::vector<Eigen::Vector3f> pts_;
  std::vector<float> xs_, ys_, zs_;  // the same points, structure of arrays
  std::vector<std::uint32_t> idx_;
  std::vector<slot> table_ = std::vector<slot>(1, empty_slot());
  std::size_t mask_ = 0;
  std::size_t cells_ = 0;
  mutable std::vector<std::pair<float, std::uint32_t>> heap_;  // knn scratch (not thread-safe)
};

/// All-pairs radius neighbourhoods in CSR form: the neighbours of point i (within the radius,
/// i itself excluded) are indices[offsets[i] .. offsets[i+1]), sorted by index.
struct neighbour_graph {
  std::vector<std::uint32_t> offsets;  ///< size() + 1 entries
  std::vector<std::uint32_t> indices;
  std::size_t size() const noexcept { return offsets.empty() ? 0 : offsets.size() - 1; }
  const std::uint32_t* begin(std::size_t i) const noexcept { return indices.data() + offsets[i]; }
  const std::uint32_t* end(std::size_t i) const noexcept { return indices.data() + offsets[i + 1]; }
};

/// Caller-owned scratch of the radius-graph builders (build_radius_graph, estimate_normals with
/// a graph): repeated calls on same-sized input do not allocate. A builder visits the sorted
/// positions of a grid_index in cell-block order, calls append_row for each, then finish.
struct radius_graph_workspace {
  cell_block block;                    ///< candidates of the current cell block
  std::vector<float> d2;               ///< their squared distances from the current point
  std::vector<std::uint32_t> rows;     ///< rows by sorted position, concatenated (self included)
  std::vector<std::uint32_t> row_end;  ///< end of each sorted position's row in `rows`
  std::vector<std::uint32_t> pos_of, cursor;  ///< sorted position of each point; write cursors
  std::size_t used = 0;                       ///< entries of `rows` in use

  /// Start a graph over an index of `m` sorted positions.
  void begin_rows(std::size_t m) {
    used = 0;
    row_end.resize(m);
  }

  /// Append the row of sorted position j: the cloud indices of the candidates with d2 <= r2
  /// (branch-free compaction; the point itself is included and removed by finish).
  void append_row(const cell_block& blk, const float* dist2, float r2, std::uint32_t j) {
    if (rows.size() < used + blk.size) rows.resize(std::max(used + blk.size, 2 * rows.size()));
    std::uint32_t* out = rows.data() + used;
    const std::uint32_t* idx = blk.index.data();
    std::size_t c = 0;
    for (std::size_t k = 0; k < blk.size; ++k) {
      out[c] = idx[k];
      c += dist2[k] <= r2 ? 1u : 0u;
    }
    used += c;
    row_end[j] = static_cast<std::uint32_t>(used);
  }

  /// The CSR graph over cloud indices from the rows appended for every sorted position of
  /// `index`, each point's own index removed. Built as the transpose of the rows (row v receives
  /// every point i whose row holds v, visited in increasing i), which equals the graph because
  /// the distance test is symmetric, and leaves every row sorted by index without a sort.
  void finish(const grid_index& index, std::size_t n, neighbour_graph& g) {
    const std::size_t m = index.size();
    constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    pos_of.assign(n, none);
    for (std::size_t j = 0; j < m; ++j)
      pos_of[index.sorted_index(static_cast<std::uint32_t>(j))] = static_cast<std::uint32_t>(j);
    g.offsets.assign(n + 1, 0);
    for (std::size_t j = 0; j < m; ++j) {
      const std::uint32_t i = index.sorted_index(static_cast<std::uint32_t>(j));
      for (std::uint32_t k = j == 0 ? 0u : row_end[j - 1]; k < row_end[j]; ++k)
        if (rows[k] != i) ++g.offsets[rows[k] + 1];
    }
    for (std::size_t i = 0; i < n; ++i) g.offsets[i + 1] += g.offsets[i];
    g.indices.resize(g.offsets[n]);
    cursor.assign(g.offsets.begin(), g.offsets.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t j = pos_of[i];
      if (j == none) continue;
      for (std::uint32_t k = j == 0 ? 0u : row_end[j - 1]; k < row_end[j]; ++k) {
        const std::uint32_t v = rows[k];
        if (v != i) g.indices[cursor[v]++] = static_cast<std::uint32_t>(i);
      }
    }
  }
};

namespace detail {

/// Squared distances of the block's candidates from (px, py, pz) into d2[0 .. blk.padded).
inline void block_distances(const cell_block& blk, float px, float py, float pz,
                            float* d2) noexcept {
  constexpr std::size_t lanes = cloud_lanes;
  const float* X = blk.x.data();
  const float* Y = blk.y.data();
  const float* Z = blk.z.data();
  for (std::size_t k = 0; k < blk.padded; k += lanes) {
#ifdef DOORGEOM_CLOUD_VECTOR_EXTENSIONS
    const cloud_vf dx = cloud_load(X + k) - px, dy = cloud_load(Y + k) - py,
                   dz = cloud_load(Z + k) - pz;
    const cloud_vf q = (dx * dx + dy * dy) + dz * dz;
    std::memcpy(d2 + k, &q, sizeof q);
#else
    for (std::size_t l = 0; l < lanes; ++l)
      d2[k + l] = squared_distance(X[k + l] - px, Y[k + l] - py, Z[k + l] - pz);
#endif
  }
}

}  // namespace detail

/// Build the radius graph of the `n` points indexed by `index` (n = the indexed cloud's size;
/// invalid points get no neighbours): neighbours within `radius`, the point itself excluded,
/// each row sorted by index. Reuses the memory of `ws`.
inline void build_radius_graph(const grid_index& index, std::size_t n, float radius,
                               neighbour_graph& g, radius_graph_workspace& ws) {
  DOORGEOM_CHECK(std::isfinite(radius) && radius >= 0.0f,
                 "build_radius_graph: radius must be >= 0");
  DOORGEOM_CHECK(index.size() <= n, "build_radius_graph: n must be the indexed cloud's size");
  const float r2 = radius * radius;
  ws.begin_rows(index.size());
  index.for_each_cell_block(radius, ws.block,
                            [&](std::uint32_t b, std::uint32_t e, const cell_block& blk) {
                              if (ws.d2.size() < blk.padded)
                                ws.d2.resize(std::max(blk.padded, 2 * ws.d2.size()));
                              for (std::uint32_t j = b; j < e; ++j) {
                                const Eigen::Vector3f& p = index.sorted_point(j);
                                detail::block_distances(blk, p.x(), p.y(), p.z(), ws.d2.data());
                                ws.append_row(blk, ws.d2.data(), r2, j);
                              }
                            });
  ws.finish(index, n, g);
}

/// Convenience overload of build_radius_graph with its own scratch (allocates on every call;
/// `scratch` and `pairs` are not used and kept for source compatibility).
inline void build_radius_graph(const grid_index& index, std::size_t n, float radius,
                               neighbour_graph& g, std::vector<std::uint32_t>& /*scratch*/,
                               std::vector<std::pair<std::uint32_t, std::uint32_t>>& /*pairs*/) {
  radius_graph_workspace ws;
  build_radius_graph(index, n, radius, g, ws);
}

/// Image-neighbourhood search on an organized cloud: the valid points in the
/// (2 half_window + 1)^2 pixel window around pixel `index` that lie within `radius` (metres) of
/// it, written to `out` (cleared first; the centre included). Returns the count; 0 when the
/// centre is invalid. Throws when the cloud is not organized.
inline std::size_t organized_neighbours(const cloud_view& cloud, std::size_t index, int half_window,
                                        float radius, std::vector<std::uint32_t>& out) {
  DOORGEOM_CHECK(cloud.is_organized(),
                 "organized_neighbours: cloud must be organized (height > 1)");
  DOORGEOM_CHECK(half_window >= 0, "organized_neighbours: half_window must be >= 0");
  out.clear();
  if (index >= cloud.size() || !cloud.is_valid(index)) return 0;
  const auto w = static_cast<std::int64_t>(cloud.width()),
             h = static_cast<std::int64_t>(cloud.height());
  const auto u = static_cast<std::int64_t>(index) % w, v = static_cast<std::int64_t>(index) / w;
  const Eigen::Vector3f c = cloud[index];
  const float r2 = radius * radius;
  for (std::int64_t y = std::max<std::int64_t>(0, v - half_window);
       y <= std::min(h - 1, v + half_window); ++y)
    for (std::int64_t x = std::max<std::int64_t>(0, u - half_window);
         x <= std::min(w - 1, u + half_window); ++x) {
      const auto j = static_cast<std::size_t>(y * w + x);
      if (!cloud.is_valid(j)) continue;
      if ((cloud[j] - c).squaredNorm() <= r2) out.push_back(static_cast<std::uint32_t>(j));
    }
  return out.size();
}

}  // namespace doorgeom
