// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Voxel-grid downsampling to per-voxel centroids (door-leaf-detection-3d-sensor §III-B: "a grid
/// of cuboids is placed in the point cloud space ... these points are considered for calculating
/// the centroid").
///
/// Voxel (i, j, k) of point p is (floor(p_x / l) - floor(min_x / l), ...) with l the leaf size and
/// min the bounding-box minimum of the finite points, the same cell assignment as PCL's VoxelGrid.
/// Its key is i + j n_x + k n_x n_y in 64 bits: PCL's 32-bit keys overflow beyond 2^31 voxels (a
/// 22 m cube at 1 cm) and PCL then returns the input unfiltered; here a 1 km extent at 1 cm
/// leaves (10^15 voxels) is fine. Only when n_x n_y n_z exceeds 2^64 does the call throw.
/// Points are accumulated per voxel through an open-addressing hash table (consecutive points of
/// an organized cloud mostly fall into the voxel of their predecessor, which is checked first),
/// then the occupied voxels are sorted by key with an LSD radix sort on the bits actually used,
/// so the output is ordered by key (as PCL's is) and the result is deterministic. Centroids are
/// accumulated in double, each voxel's points in input order.
/// Non-finite points are skipped; an empty or all-NaN cloud gives an empty result.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/detail/cell_coords.hpp"
#include "doorgeom/detail/radix_sort.hpp"

namespace doorgeom {

/// Parameters of voxel_grid (§III-B). The paper gives no leaf size; 0.02 m keeps the handle's
/// shadow (about 0.11 x 0.08 m, Table I) several voxels wide at every distance of §IV-A.
struct voxel_grid_params {
  float leaf_size = 0.02f;               ///< l, edge of the cubic voxels, metres (§III-B); > 0
  std::size_t min_points_per_voxel = 1;  ///< voxels with fewer points are dropped (0 acts as 1)

  /// Throws doorgeom::invalid_argument naming the first invalid field.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(leaf_size) && leaf_size > 0.0f,
                   "voxel_grid_params.leaf_size must be finite and > 0");
  }
};

/// Result: one centroid per occupied voxel, ordered by voxel key.
struct voxel_grid_result {
  std::vector<Eigen::Vector3f> points;  ///< voxel centroids, metres
  std::vector<std::uint32_t> counts;    ///< input points per voxel
  /// View of the centroids (unorganized).
  cloud_view view() const { return make_cloud_view(points); }
};

/// Caller-owned scratch for voxel_grid: repeated calls on same-sized clouds do not allocate.
struct voxel_grid_workspace {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys, tmp;  ///< occupied voxels: key, slot
  std::vector<std::uint32_t> table;  ///< hash table: slot of a key, or UINT32_MAX
  std::vector<std::uint64_t> slot_key;
  std::vector<double> slot_sum;  ///< x, y, z sums per slot
  std::vector<std::uint32_t> slot_count;
};

namespace detail {

/// The voxel lattice of a cloud: cell of the bounding-box minimum, voxels per axis, and the
/// multipliers of the 64-bit key i + j n_x + k n_x n_y.
struct voxel_frame {
  float inv = 1.0f;  ///< 1 / leaf size
  std::int64_t base[3] = {0, 0, 0};
  std::uint64_t mul1 = 1, mul2 = 1;
  int bits = 0;  ///< bits of the keys (for the radix sort)
};

/// The lattice over the finite points of `cloud`; false when there is none. Throws when a cell
/// coordinate would not fit in 61 bits or the grid would need more than 2^64 voxels.
inline bool make_voxel_frame(const cloud_view& cloud, float leaf_size, voxel_frame& f) {
  float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                 std::numeric_limits<float>::max()};
  float hi[3] = {-lo[0], -lo[1], -lo[2]};
  std::size_t valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float x = cloud.coord(i, 0), y = cloud.coord(i, 1), z = cloud.coord(i, 2);
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) continue;
    lo[0] = std::min(lo[0], x);
    lo[1] = std::min(lo[1], y);
    lo[2] = std::min(lo[2], z);
    hi[0] = std::max(hi[0], x);
    hi[1] = std::max(hi[1], y);
    hi[2] = std::max(hi[2], z);
    ++valid;
  }
  if (valid == 0) return false;
  f.inv = 1.0f / leaf_size;
  std::uint64_t dim[3];
  for (int k = 0; k < 3; ++k) {
    // Cell coordinates must fit in 62 bits before they are converted to integers (every point's
    // x / l lies between lo / l and hi / l: the float product is monotone).
    DOORGEOM_CHECK(fits_cell_range(lo[k] * f.inv) && fits_cell_range(hi[k] * f.inv),
                   "voxel_grid: voxel_grid_params.leaf_size too small for the cloud's coordinates "
                   "(|p / leaf_size| must be < 2^61)");
    f.base[k] = static_cast<std::int64_t>(std::floor(lo[k] * f.inv));
    const auto top = static_cast<std::int64_t>(std::floor(hi[k] * f.inv));
    dim[k] = static_cast<std::uint64_t>(top - f.base[k]) + 1u;
  }
  const std::uint64_t max64 = std::numeric_limits<std::uint64_t>::max();
  DOORGEOM_CHECK(dim[0] <= max64 / dim[1] && dim[0] * dim[1] <= max64 / dim[2],
                 "voxel_grid: voxel_grid_params.leaf_size too small for the cloud's extent (more "
                 "than 2^64 voxels)");
  f.mul1 = dim[0];
  f.mul2 = dim[0] * dim[1];
  f.bits = bits_for(f.mul2 * dim[2]);
  return true;
}

inline std::uint64_t voxel_hash(std::uint64_t k) noexcept {
  k ^= k >> 31;
  k *= 0x9E3779B97F4A7C15ull;
  return k ^ (k >> 29);
}

/// Sum the finite points of `cloud` per voxel into slots of `ws` (open-addressing hash table from
/// key to slot; the voxels of the last two points are checked first). Returns the slot count.
inline std::uint32_t accumulate_voxels(const cloud_view& cloud, const voxel_frame& f,
                                       voxel_grid_workspace& ws) {
  constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();
  if (ws.table.size() < 1024) ws.table.resize(1024);
  std::fill(ws.table.begin(), ws.table.end(), empty);
  std::size_t mask = ws.table.size() - 1;
  std::uint32_t slots = 0;
  const auto grow = [&]() {  // double the table and reinsert the slots
    ws.table.assign(2 * ws.table.size(), empty);
    mask = ws.table.size() - 1;
    for (std::uint32_t q = 0; q < slots; ++q) {
      std::size_t h = voxel_hash(ws.slot_key[q]) & mask;
      while (ws.table[h] != empty) h = (h + 1) & mask;
      ws.table[h] = q;
    }
  };
  const auto new_slot = [&](std::uint64_t key, std::size_t h) {
    if (ws.slot_key.size() <= slots) {
      const std::size_t c = std::max<std::size_t>(1024, 2 * ws.slot_key.size());
      ws.slot_key.resize(c);
      ws.slot_sum.resize(3 * c);
      ws.slot_count.resize(c);
    }
    const std::uint32_t q = slots++;
    ws.slot_key[q] = key;
    ws.slot_sum[3 * q] = ws.slot_sum[3 * q + 1] = ws.slot_sum[3 * q + 2] = 0.0;
    ws.slot_count[q] = 0;
    ws.table[h] = q;
    if (2 * static_cast<std::size_t>(slots) > ws.table.size()) grow();
    return q;
  };
  std::uint64_t last_key = 0, prev_key = 0;
  std::uint32_t last = empty, prev = empty;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float x = cloud.coord(i, 0), y = cloud.coord(i, 1), z = cloud.coord(i, 2);
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) continue;
    const auto ix = static_cast<std::uint64_t>(floor_to_int(x * f.inv) - f.base[0]);
    const auto iy = static_cast<std::uint64_t>(floor_to_int(y * f.inv) - f.base[1]);
    const auto iz = static_cast<std::uint64_t>(floor_to_int(z * f.inv) - f.base[2]);
    const std::uint64_t key = ix + iy * f.mul1 + iz * f.mul2;
    std::uint32_t q = last;
    if (prev != empty && key == prev_key) {  // the voxel before the last one (depth noise flips)
      std::swap(last, prev);
      std::swap(last_key, prev_key);
      q = last;
    } else if (q == empty || key != last_key) {
      std::size_t h = voxel_hash(key) & mask;
      while (ws.table[h] != empty && ws.slot_key[ws.table[h]] != key) h = (h + 1) & mask;
      q = ws.table[h] == empty ? new_slot(key, h) : ws.table[h];
      prev = last;
      prev_key = last_key;
      last = q;
      last_key = key;
    }
    ws.slot_sum[3 * q] += x;
    ws.slot_sum[3 * q + 1] += y;
    ws.slot_sum[3 * q + 2] += z;
    ++ws.slot_count[q];
  }
  return slots;
}

}  // namespace detail

/// Downsample `cloud` to voxel centroids (§III-B) into `out` (cleared first; no allocation once
/// `ws` and `out` are warm). Throws when params are invalid, or when the grid would need more
/// than 2^64 voxels (or a cell coordinate more than 61 bits).
inline void voxel_grid(const cloud_view& cloud, const voxel_grid_params& params,
                       voxel_grid_workspace& ws, voxel_grid_result& out) {
  params.validate();
  out.points.clear();
  out.counts.clear();
  ws.keys.clear();
  DOORGEOM_CHECK(cloud.size() <= std::numeric_limits<std::uint32_t>::max(),
                 "voxel_grid: cloud too large (more than 2^32 - 1 points)");
  detail::voxel_frame frame;
  if (!detail::make_voxel_frame(cloud, params.leaf_size, frame)) return;
  const std::uint32_t slots = detail::accumulate_voxels(cloud, frame, ws);
  // Centroids in key order (sorted with an LSD radix sort on the bits in use).
  ws.keys.resize(slots);
  for (std::uint32_t q = 0; q < slots; ++q) ws.keys[q] = {ws.slot_key[q], q};
  detail::radix_sort_pairs(ws.keys, ws.tmp, frame.bits);
  const std::size_t min_pts = std::max<std::size_t>(1, params.min_points_per_voxel);
  out.points.reserve(slots);
  out.counts.reserve(slots);
  for (const auto& kq : ws.keys) {
    const std::uint32_t q = kq.second;
    const std::size_t c = ws.slot_count[q];
    if (c < min_pts) continue;
    const double w = 1.0 / static_cast<double>(c);
    out.points.emplace_back(static_cast<float>(ws.slot_sum[3 * q] * w),
                            static_cast<float>(ws.slot_sum[3 * q + 1] * w),
                            static_cast<float>(ws.slot_sum[3 * q + 2] * w));
    out.counts.push_back(static_cast<std::uint32_t>(c));
  }
}

/// Convenience overload that allocates its own workspace.
[[nodiscard]] inline voxel_grid_result voxel_grid(const cloud_view& cloud,
                                                  const voxel_grid_params& params = {}) {
  voxel_grid_workspace ws;
  voxel_grid_result out;
  voxel_grid(cloud, params, ws, out);
  return out;
}

}  // namespace doorgeom
