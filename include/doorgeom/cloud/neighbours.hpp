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
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/voxel_grid.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"

namespace doorgeom {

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
    cells_ = 0;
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
    if (lo[0] > hi[0]) {
      table_.assign(1, empty_slot());
      mask_ = 0;
      return;
    }
    for (int k = 0; k < 3; ++k) {
      base_[k] = static_cast<std::int64_t>(std::floor(lo[k] * inv_));
      const auto top = static_cast<std::int64_t>(std::floor(hi[k] * inv_));
      dim_[k] = top - base_[k] + 1;
    }
    // Cell keys use 21 bits per axis (wrapping beyond 2^21 cells per axis only merges far
    // cells in a lookup bucket; distances are always checked exactly).
    for (std::size_t i = 0; i < n; ++i) {
      if (!cloud.is_valid(i)) continue;
      keys_.emplace_back(key_of(cloud[i]), static_cast<std::uint32_t>(i));
    }
    detail::radix_sort_pairs(keys_, tmp_, 63);
    const std::size_t m = keys_.size();
    pts_.resize(m);
    idx_.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      pts_[j] = cloud[keys_[j].second];
      idx_[j] = keys_[j].second;
    }
    // Open-addressing table: cell key -> [begin, end) in pts_.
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
      table_[h] = slot{keys_[j].first, static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(e)};
      j = e;
    }
    cells_ = occupied;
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
      c0[k] = std::max<std::int64_t>(static_cast<std::int64_t>(std::floor((q[k] - radius) * inv_)), base_[k]);
      c1[k] = std::min<std::int64_t>(static_cast<std::int64_t>(std::floor((q[k] + radius) * inv_)),
                                     base_[k] + dim_[k] - 1);
    }
    for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
      for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
        for (std::int64_t x = c0[0]; x <= c1[0]; ++x) {
          const slot* s = find(cell_key(x, y, z));
          if (!s) continue;
          for (std::uint32_t j = s->begin; j < s->end; ++j) {
            const float d2 = (pts_[j] - q).squaredNorm();
            if (d2 <= r2) f(idx_[j], d2, pts_[j]);
          }
        }
  }

  /// Cell-batched traversal for all-points queries (normals, neighbour graphs): for every
  /// occupied cell, `cand` receives the sorted positions of all points in the cells that a query
  /// of `radius` from inside the cell can reach, then f(begin, end, cand) is called with the
  /// cell's own sorted positions [begin, end). Use sorted_point(j) / sorted_index(j) on them.
  /// One table lookup per neighbouring cell and cell instead of per point.
  template <class F>
  void for_each_cell_block(float radius, std::vector<std::uint32_t>& cand, F&& f) const {
    const std::size_t m = pts_.size();
    const auto reach = static_cast<std::int64_t>(std::ceil(radius * inv_));
    for (std::size_t j = 0; j < m;) {
      std::size_t e = j;
      const std::uint64_t key = keys_[j].first;
      while (e < m && keys_[e].first == key) ++e;
      const std::int64_t cx = static_cast<std::int64_t>(std::floor(pts_[j].x() * inv_));
      const std::int64_t cy = static_cast<std::int64_t>(std::floor(pts_[j].y() * inv_));
      const std::int64_t cz = static_cast<std::int64_t>(std::floor(pts_[j].z() * inv_));
      cand.clear();
      for (std::int64_t z = std::max(cz - reach, base_[2]); z <= std::min(cz + reach, base_[2] + dim_[2] - 1); ++z)
        for (std::int64_t y = std::max(cy - reach, base_[1]); y <= std::min(cy + reach, base_[1] + dim_[1] - 1); ++y)
          for (std::int64_t x = std::max(cx - reach, base_[0]); x <= std::min(cx + reach, base_[0] + dim_[0] - 1); ++x) {
            const slot* s = find(cell_key(x, y, z));
            if (!s) continue;
            for (std::uint32_t k = s->begin; k < s->end; ++k) cand.push_back(k);
          }
      f(static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(e), cand);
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
    for_each_in_radius(q, radius, [&](std::uint32_t i, float, const Eigen::Vector3f&) { out.push_back(i); });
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
    for (int a = 0; a < 3; ++a) qc[a] = static_cast<std::int64_t>(std::floor(q[a] * inv_));
    std::int64_t max_ring = 0;
    for (int a = 0; a < 3; ++a)
      max_ring = std::max({max_ring, std::abs(qc[a] - base_[a]), std::abs(base_[a] + dim_[a] - 1 - qc[a])});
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
              const std::pair<float, std::uint32_t> c((pts_[j] - q).squaredNorm(), idx_[j]);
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
  static std::uint64_t cell_key(std::int64_t x, std::int64_t y, std::int64_t z) noexcept {
    constexpr std::uint64_t m = (std::uint64_t(1) << 21) - 1;
    return (static_cast<std::uint64_t>(x) & m) | ((static_cast<std::uint64_t>(y) & m) << 21) |
           ((static_cast<std::uint64_t>(z) & m) << 42);
  }
  std::uint64_t key_of(const Eigen::Vector3f& p) const noexcept {
    return cell_key(static_cast<std::int64_t>(std::floor(p.x() * inv_)),
                    static_cast<std::int64_t>(std::floor(p.y() * inv_)),
                    static_cast<std::int64_t>(std::floor(p.z() * inv_)));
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
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys_, tmp_;
  std::vector<Eigen::Vector3f> pts_;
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

/// Build the radius graph of the `n` points indexed by `index` (n = the indexed cloud's size;
/// invalid points get no neighbours). `scratch` is reused memory.
inline void build_radius_graph(const grid_index& index, std::size_t n, float radius,
                               neighbour_graph& g, std::vector<std::uint32_t>& scratch,
                               std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  DOORGEOM_CHECK(std::isfinite(radius) && radius >= 0.0f, "build_radius_graph: radius must be >= 0");
  pairs.clear();
  const float r2 = radius * radius;
  index.for_each_cell_block(radius, scratch, [&](std::uint32_t b, std::uint32_t e,
                                                 const std::vector<std::uint32_t>& cand) {
    for (std::uint32_t j = b; j < e; ++j) {
      const Eigen::Vector3f& p = index.sorted_point(j);
      const std::uint32_t ij = index.sorted_index(j);
      for (const std::uint32_t k : cand)
        if (k != j && (index.sorted_point(k) - p).squaredNorm() <= r2) pairs.emplace_back(ij, index.sorted_index(k));
    }
  });
  g.offsets.assign(n + 1, 0);
  for (const auto& pr : pairs) ++g.offsets[pr.first + 1];
  for (std::size_t i = 0; i < n; ++i) g.offsets[i + 1] += g.offsets[i];
  g.indices.resize(pairs.size());
  scratch.assign(g.offsets.begin(), g.offsets.end() - 1);
  for (const auto& pr : pairs) g.indices[scratch[pr.first]++] = pr.second;
  for (std::size_t i = 0; i < n; ++i) std::sort(g.indices.begin() + g.offsets[i], g.indices.begin() + g.offsets[i + 1]);
}

/// Image-neighbourhood search on an organized cloud: the valid points in the
/// (2 half_window + 1)^2 pixel window around pixel `index` that lie within `radius` (metres) of
/// it, written to `out` (cleared first; the centre included). Returns the count; 0 when the
/// centre is invalid. Throws when the cloud is not organized.
inline std::size_t organized_neighbours(const cloud_view& cloud, std::size_t index,
                                        int half_window, float radius,
                                        std::vector<std::uint32_t>& out) {
  DOORGEOM_CHECK(cloud.is_organized(), "organized_neighbours: cloud must be organized (height > 1)");
  DOORGEOM_CHECK(half_window >= 0, "organized_neighbours: half_window must be >= 0");
  out.clear();
  if (index >= cloud.size() || !cloud.is_valid(index)) return 0;
  const auto w = static_cast<std::int64_t>(cloud.width()), h = static_cast<std::int64_t>(cloud.height());
  const auto u = static_cast<std::int64_t>(index) % w, v = static_cast<std::int64_t>(index) / w;
  const Eigen::Vector3f c = cloud[index];
  const float r2 = radius * radius;
  for (std::int64_t y = std::max<std::int64_t>(0, v - half_window); y <= std::min(h - 1, v + half_window); ++y)
    for (std::int64_t x = std::max<std::int64_t>(0, u - half_window); x <= std::min(w - 1, u + half_window); ++x) {
      const auto j = static_cast<std::size_t>(y * w + x);
      if (!cloud.is_valid(j)) continue;
      if ((cloud[j] - c).squaredNorm() <= r2) out.push_back(static_cast<std::uint32_t>(j));
    }
  return out.size();
}

}  // namespace doorgeom
