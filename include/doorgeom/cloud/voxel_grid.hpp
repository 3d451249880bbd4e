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

namespace doorgeom {

/// Parameters of voxel_grid (§III-B). The paper gives no leaf size; 0.02 m keeps the handle's
/// shadow (about 0.11 x 0.08 m, Table I) several voxels wide at every distance of §IV-A.
struct voxel_grid_params {
  float leaf_size = 0.02f;  ///< l, edge of the cubic voxels, metres (§III-B); > 0
  std::size_t min_points_per_voxel =
      1;  ///< voxels with fewer points are dropped (PCL's default: 0 = 1)
};

/// Result: one centroid per occupied voxel, ordered by voxel key.
struct voxel_grid_result {
  std::vector<Eigen::Vector3f> points;  ///< voxel centroids, metres
  std::vector<std::uint32_t> counts;    ///< input points per voxel
  /// View of the centroids (unorganized).
  cloud_view view() const { return make_cloud_view(points); }
};

namespace detail {

/// LSD radix sort of (key, value) pairs on the low `bits` bits of the key, 11 bits per pass.
/// `tmp` is scratch of the same size. Stable; the result is in `a`.
inline void radix_sort_pairs(std::vector<std::pair<std::uint64_t, std::uint32_t>>& a,
                             std::vector<std::pair<std::uint64_t, std::uint32_t>>& tmp, int bits) {
  const std::size_t n = a.size();
  if (n < 2 || bits <= 0) return;
  if (n < 256) {  // insertion sort: stable, in place (no temporary buffer)
    for (std::size_t i = 1; i < n; ++i) {
      const auto v = a[i];
      std::size_t j = i;
      for (; j > 0 && v.first < a[j - 1].first; --j) a[j] = a[j - 1];
      a[j] = v;
    }
    return;
  }
  tmp.resize(n);
  constexpr int digit = 11;
  constexpr std::size_t buckets = std::size_t(1) << digit;
  std::array<std::uint32_t, buckets> count;
  for (int shift = 0; shift < bits; shift += digit) {
    count.fill(0);
    for (std::size_t i = 0; i < n; ++i) ++count[(a[i].first >> shift) & (buckets - 1)];
    std::uint32_t sum = 0;
    for (auto& c : count) {
      const std::uint32_t t = c;
      c = sum;
      sum += t;
    }
    for (std::size_t i = 0; i < n; ++i) tmp[count[(a[i].first >> shift) & (buckets - 1)]++] = a[i];
    a.swap(tmp);
  }
}

/// floor(v) as an integer for |v| < 2^62 (the same value as std::floor, without the library
/// call that a baseline x86-64 build makes for it).
inline std::int64_t floor_to_int(float v) noexcept {
  const auto t = static_cast<std::int64_t>(v);
  return t - (static_cast<float>(t) > v ? 1 : 0);
}

/// True when v is finite and |v| < 2^61, so floor(v) converts to int64 and differences of two
/// such values do not overflow (the guard of every float-to-cell conversion).
inline bool fits_cell_range(double v) noexcept {
  constexpr double limit = 2305843009213693952.0;  // 2^61
  return v > -limit && v < limit;
}

/// floor(v) as int64 for any v: NaN gives 0, values beyond +-2^61 are clamped to +-2^61 (for
/// query coordinates, which are clamped to the grid anyway).
inline std::int64_t floor_clamped(double v) noexcept {
  constexpr double limit = 2305843009213693952.0;  // 2^61
  if (!(v > -limit)) return v != v ? 0 : -static_cast<std::int64_t>(limit);
  if (!(v < limit)) return static_cast<std::int64_t>(limit);
  return static_cast<std::int64_t>(std::floor(v));
}

/// Number of bits needed to hold values < n (n >= 1).
inline int bits_for(std::uint64_t n) noexcept {
  int b = 0;
  while (b < 64 && (n - 1) >> b) ++b;
  return b;
}

}  // namespace detail

/// Caller-owned scratch for voxel_grid: repeated calls on same-sized clouds do not allocate.
struct voxel_grid_workspace {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys, tmp;  ///< occupied voxels: key, slot
  std::vector<std::uint32_t> table;  ///< hash table: slot of a key, or UINT32_MAX
  std::vector<std::uint64_t> slot_key;
  std::vector<double> slot_sum;  ///< x, y, z sums per slot
  std::vector<std::uint32_t> slot_count;
  voxel_grid_result result;
};

/// Downsample `cloud` to voxel centroids (§III-B) into `ws.result` and return it. Throws when
/// leaf_size is not positive and finite, or when the grid would need more than 2^64 voxels.
inline const voxel_grid_result& voxel_grid(const cloud_view& cloud, const voxel_grid_params& params,
                                           voxel_grid_workspace& ws) {
  DOORGEOM_CHECK(std::isfinite(params.leaf_size) && params.leaf_size > 0.0f,
                 "voxel_grid: leaf_size must be finite and > 0");
  auto& res = ws.result;
  res.points.clear();
  res.counts.clear();
  ws.keys.clear();
  const std::size_t n = cloud.size();
  DOORGEOM_CHECK(n <= std::numeric_limits<std::uint32_t>::max(), "voxel_grid: cloud too large");
  float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                 std::numeric_limits<float>::max()};
  float hi[3] = {-lo[0], -lo[1], -lo[2]};
  std::size_t valid = 0;
  for (std::size_t i = 0; i < n; ++i) {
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
  if (valid == 0) return res;
  const float inv = 1.0f / params.leaf_size;
  std::int64_t base[3];
  std::uint64_t dim[3];
  for (int k = 0; k < 3; ++k) {
    // Cell coordinates must fit in 62 bits before they are converted to integers (every point's
    // x / l lies between lo / l and hi / l: the float product is monotone).
    DOORGEOM_CHECK(detail::fits_cell_range(lo[k] * inv) && detail::fits_cell_range(hi[k] * inv),
                   "voxel_grid: leaf_size too small for the cloud's coordinates (|p / leaf_size| "
                   "must be < 2^61)");
    base[k] = static_cast<std::int64_t>(std::floor(lo[k] * inv));
    const auto top = static_cast<std::int64_t>(std::floor(hi[k] * inv));
    dim[k] = static_cast<std::uint64_t>(top - base[k]) + 1u;
  }
  const std::uint64_t max64 = std::numeric_limits<std::uint64_t>::max();
  DOORGEOM_CHECK(dim[0] <= max64 / dim[1] && dim[0] * dim[1] <= max64 / dim[2],
                 "voxel_grid: leaf_size too small for the cloud's extent (more than 2^64 voxels)");
  const std::uint64_t mul1 = dim[0], mul2 = dim[0] * dim[1];
  const int bits = detail::bits_for(mul2 * dim[2]);
  constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();
  const auto hash = [](std::uint64_t k) noexcept {
    k ^= k >> 31;
    k *= 0x9E3779B97F4A7C15ull;
    return k ^ (k >> 29);
  };
  if (ws.table.size() < 1024) ws.table.resize(1024);
  std::fill(ws.table.begin(), ws.table.end(), empty);
  std::size_t mask = ws.table.size() - 1;
  std::uint32_t slots = 0;
  const auto grow = [&]() {  // double the table and reinsert the slots
    ws.table.assign(2 * ws.table.size(), empty);
    mask = ws.table.size() - 1;
    for (std::uint32_t q = 0; q < slots; ++q) {
      std::size_t h = hash(ws.slot_key[q]) & mask;
      while (ws.table[h] != empty) h = (h + 1) & mask;
      ws.table[h] = q;
    }
  };
  std::uint64_t last_key = 0, prev_key = 0;
  std::uint32_t last = empty, prev = empty;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = cloud.coord(i, 0), y = cloud.coord(i, 1), z = cloud.coord(i, 2);
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) continue;
    const auto ix = static_cast<std::uint64_t>(detail::floor_to_int(x * inv) - base[0]);
    const auto iy = static_cast<std::uint64_t>(detail::floor_to_int(y * inv) - base[1]);
    const auto iz = static_cast<std::uint64_t>(detail::floor_to_int(z * inv) - base[2]);
    const std::uint64_t key = ix + iy * mul1 + iz * mul2;
    std::uint32_t q = last;
    if (prev != empty && key == prev_key) {  // the voxel before the last one (depth noise flips)
      std::swap(last, prev);
      std::swap(last_key, prev_key);
      q = last;
    } else if (q == empty || key != last_key) {
      std::size_t h = hash(key) & mask;
      while (ws.table[h] != empty && ws.slot_key[ws.table[h]] != key) h = (h + 1) & mask;
      if (ws.table[h] == empty) {  // a new voxel
        if (ws.slot_key.size() <= slots) {
          const std::size_t c = std::max<std::size_t>(1024, 2 * ws.slot_key.size());
          ws.slot_key.resize(c);
          ws.slot_sum.resize(3 * c);
          ws.slot_count.resize(c);
        }
        q = slots++;
        ws.slot_key[q] = key;
        ws.slot_sum[3 * q] = ws.slot_sum[3 * q + 1] = ws.slot_sum[3 * q + 2] = 0.0;
        ws.slot_count[q] = 0;
        ws.table[h] = q;
        if (2 * static_cast<std::size_t>(slots) > ws.table.size()) grow();
      } else {
        q = ws.table[h];
      }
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
  ws.keys.resize(slots);
  for (std::uint32_t q = 0; q < slots; ++q) ws.keys[q] = {ws.slot_key[q], q};
  detail::radix_sort_pairs(ws.keys, ws.tmp, bits);
  const std::size_t min_pts = std::max<std::size_t>(1, params.min_points_per_voxel);
  res.points.reserve(slots);
  res.counts.reserve(slots);
  for (const auto& kq : ws.keys) {
    const std::uint32_t q = kq.second;
    const std::size_t c = ws.slot_count[q];
    if (c < min_pts) continue;
    const double w = 1.0 / static_cast<double>(c);
    res.points.emplace_back(static_cast<float>(ws.slot_sum[3 * q] * w),
                            static_cast<float>(ws.slot_sum[3 * q + 1] * w),
                            static_cast<float>(ws.slot_sum[3 * q + 2] * w));
    res.counts.push_back(static_cast<std::uint32_t>(c));
  }
  return res;
}

/// Convenience overload that allocates its own workspace.
[[nodiscard]] inline voxel_grid_result voxel_grid(const cloud_view& cloud,
                                                  const voxel_grid_params& params = {}) {
  voxel_grid_workspace ws;
  voxel_grid(cloud, params, ws);
  return std::move(ws.result);
}

}  // namespace doorgeom
