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
/// Keys are sorted by an LSD radix sort on the bits actually used, so the output is ordered by
/// key (as PCL's is) and the result is deterministic. Centroids are accumulated in double.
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
  float leaf_size = 0.02f;            ///< l, edge of the cubic voxels, metres (§III-B); > 0
  std::size_t min_points_per_voxel = 1;  ///< voxels with fewer points are dropped (PCL's default: 0 = 1)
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
                             std::vector<std::pair<std::uint64_t, std::uint32_t>>& tmp,
                             int bits) {
  const std::size_t n = a.size();
  if (n < 2 || bits <= 0) return;
  if (n < 256) {
    std::stable_sort(a.begin(), a.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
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

/// Number of bits needed to hold values < n (n >= 1).
inline int bits_for(std::uint64_t n) noexcept {
  int b = 0;
  while (b < 64 && (n - 1) >> b) ++b;
  return b;
}

}  // namespace detail

/// Caller-owned scratch for voxel_grid: repeated calls on same-sized clouds do not allocate.
struct voxel_grid_workspace {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys, tmp;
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
    lo[0] = std::min(lo[0], x); lo[1] = std::min(lo[1], y); lo[2] = std::min(lo[2], z);
    hi[0] = std::max(hi[0], x); hi[1] = std::max(hi[1], y); hi[2] = std::max(hi[2], z);
    ++valid;
  }
  if (valid == 0) return res;
  const float inv = 1.0f / params.leaf_size;
  std::int64_t base[3];
  std::uint64_t dim[3];
  for (int k = 0; k < 3; ++k) {
    base[k] = static_cast<std::int64_t>(std::floor(lo[k] * inv));
    const auto top = static_cast<std::int64_t>(std::floor(hi[k] * inv));
    dim[k] = static_cast<std::uint64_t>(top - base[k]) + 1u;
  }
  const std::uint64_t max64 = std::numeric_limits<std::uint64_t>::max();
  DOORGEOM_CHECK(dim[0] <= max64 / dim[1] && dim[0] * dim[1] <= max64 / dim[2],
                 "voxel_grid: leaf_size too small for the cloud's extent (more than 2^64 voxels)");
  const std::uint64_t mul1 = dim[0], mul2 = dim[0] * dim[1];
  const int bits = detail::bits_for(mul2 * dim[2]);
  ws.keys.reserve(valid);
  for (std::size_t i = 0; i < n; ++i) {
    const float x = cloud.coord(i, 0), y = cloud.coord(i, 1), z = cloud.coord(i, 2);
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) continue;
    const auto ix = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x * inv)) - base[0]);
    const auto iy = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(y * inv)) - base[1]);
    const auto iz = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(z * inv)) - base[2]);
    ws.keys.emplace_back(ix + iy * mul1 + iz * mul2, static_cast<std::uint32_t>(i));
  }
  detail::radix_sort_pairs(ws.keys, ws.tmp, bits);
  const std::size_t m = ws.keys.size();
  const std::size_t min_pts = std::max<std::size_t>(1, params.min_points_per_voxel);
  for (std::size_t a = 0; a < m;) {
    std::size_t b = a;
    double sx = 0, sy = 0, sz = 0;
    while (b < m && ws.keys[b].first == ws.keys[a].first) {
      const std::uint32_t i = ws.keys[b].second;
      sx += cloud.coord(i, 0);
      sy += cloud.coord(i, 1);
      sz += cloud.coord(i, 2);
      ++b;
    }
    const std::size_t c = b - a;
    if (c >= min_pts) {
      const double w = 1.0 / static_cast<double>(c);
      res.points.emplace_back(static_cast<float>(sx * w), static_cast<float>(sy * w),
                              static_cast<float>(sz * w));
      res.counts.push_back(static_cast<std::uint32_t>(c));
    }
    a = b;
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
