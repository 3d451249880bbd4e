// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Normal-based region growing (door-leaf-detection-3d-sensor §III-C).
///
/// The paper: "a region seed is set to the point with the lowest curvature ... all surface normals
/// from the points in a given neighborhood get compared to the normal of the region seed. If the
/// normal differs more than a given threshold, that normal gets selected as a new region seed.
/// Otherwise this point gets the same label as the seed." The sentence is garbled (a point whose
/// normal differs would never join); the paper used PCL 1.7's RegionGrowing, whose rule we take:
/// - seeds are tried in increasing curvature; an unlabelled seed starts a new region;
/// - a neighbour j (within `radius`) of a front point i joins when the angle between their normals
///   is below `angle_threshold` (normals are oriented towards the sensor, so the signed cosine is
///   used; PCL takes its absolute value because its normals may flip);
/// - a joined point becomes a front point itself only when its curvature is below
///   `curvature_threshold` (so growth stops at creases and edges);
/// - regions smaller than `min_region_size` are dropped (their points keep label -1).
/// Regions are returned largest first (ties by smallest seed curvature), deterministic.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/cloud/normals.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/detail/radix_sort.hpp"

namespace doorgeom {

/// Parameters of region_growing (§III-C; the paper gives no values).
struct region_growing_params {
  float radius = 0.03f;                 ///< neighbourhood of a front point, metres (1.5 voxels);
                                        ///< used by the graph builders, <= the normals' radius
  float angle_threshold_rad = 0.0873f;  ///< theta, max angle between neighbouring normals (5 deg)
  float curvature_threshold = 0.05f;    ///< c_th, max curvature of a point that keeps growing
  std::size_t min_region_size = 50;     ///< regions with fewer points are discarded (§III-C)
  std::size_t max_region_size = std::numeric_limits<std::size_t>::max();  ///< larger: discarded

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(radius) && radius > 0.0f,
                   "region_growing_params.radius must be finite and > 0");
    DOORGEOM_CHECK(angle_threshold_rad >= 0.0f && angle_threshold_rad <= constants<float>::pi(),
                   "region_growing_params.angle_threshold_rad must be in [0, pi]");
    DOORGEOM_CHECK(!std::isnan(curvature_threshold),
                   "region_growing_params.curvature_threshold must not be NaN");
    DOORGEOM_CHECK(min_region_size <= max_region_size,
                   "region_growing_params.min_region_size must be <= max_region_size");
  }
};

/// Regions as lists of point indices (CSR: region r is indices[offsets[r] .. offsets[r+1])).
struct region_growing_result {
  std::vector<std::int32_t> labels;    ///< region of each point, -1 = none
  std::vector<std::uint32_t> indices;  ///< point indices, region by region
  std::vector<std::uint32_t> offsets;  ///< size regions() + 1
  std::size_t regions() const noexcept { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t region_size(std::size_t r) const noexcept { return offsets[r + 1] - offsets[r]; }
  const std::uint32_t* region_begin(std::size_t r) const noexcept {
    return indices.data() + offsets[r];
  }
  const std::uint32_t* region_end(std::size_t r) const noexcept {
    return indices.data() + offsets[r + 1];
  }
};

/// Caller-owned scratch for region_growing.
struct region_growing_workspace {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order,
      order_tmp;  ///< seeds: curvature key, point
  std::vector<std::uint32_t> queue, members, raw_offsets, sizes_order;
  std::vector<std::int32_t> raw_labels;
};

/// Grow regions over the points of `normals` (one entry per cloud point) with the neighbourhoods
/// of `graph` (a radius graph of params.radius over the same points, e.g. from
/// estimate_normals or build_radius_graph), §III-C. Clears `out`; allocates only while the
/// workspace and `out` grow.
inline void region_growing(const normals_result& normals, const neighbour_graph& graph,
                           const region_growing_params& params, region_growing_workspace& ws,
                           region_growing_result& out) {
  params.validate();
  DOORGEOM_CHECK(normals.curvature.size() == normals.normals.size(),
                 "region_growing: normals and curvature must have the same size");
  DOORGEOM_CHECK(graph.size() == normals.normals.size(),
                 "region_growing: graph must have one entry per point");
  const std::size_t n = normals.normals.size();
  const float cos_th = std::cos(params.angle_threshold_rad);
  auto& res = out;
  // Seeds by increasing curvature, ties by index: a stable LSD radix sort (from index order) of
  // the curvature's bits mapped to an order-preserving unsigned key (-0 taken as +0).
  ws.order.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const float c = normals.curvature[i];
    if (!std::isfinite(c)) continue;
    std::uint32_t b;
    const float c0 = c + 0.0f;  // -0 -> +0
    std::memcpy(&b, &c0, sizeof b);
    b = (b & 0x80000000u) ? ~b : (b | 0x80000000u);
    ws.order.emplace_back(b, static_cast<std::uint32_t>(i));
  }
  detail::radix_sort_pairs(ws.order, ws.order_tmp, 32);
  ws.raw_labels.assign(n, -1);
  ws.members.clear();
  ws.raw_offsets.assign(1, 0);
  for (const auto& seed : ws.order) {
    if (ws.raw_labels[seed.second] >= 0) continue;
    const auto label = static_cast<std::int32_t>(ws.raw_offsets.size() - 1);
    ws.queue.clear();
    ws.queue.push_back(seed.second);
    ws.raw_labels[seed.second] = label;
    ws.members.push_back(seed.second);
    for (std::size_t head = 0; head < ws.queue.size(); ++head) {
      const std::uint32_t i = ws.queue[head];
      const Eigen::Vector3f ni = normals.normals[i];
      for (const std::uint32_t* it = graph.begin(i); it != graph.end(i); ++it) {
        const std::uint32_t j = *it;
        if (ws.raw_labels[j] >= 0 || !std::isfinite(normals.curvature[j])) continue;
        if (ni.dot(normals.normals[j]) < cos_th) continue;
        ws.raw_labels[j] = label;
        ws.members.push_back(j);
        if (normals.curvature[j] < params.curvature_threshold) ws.queue.push_back(j);
      }
    }
    ws.raw_offsets.push_back(static_cast<std::uint32_t>(ws.members.size()));
  }
  // Keep regions within the size bounds, largest first (stable: ties keep seed order).
  const std::size_t raw = ws.raw_offsets.size() - 1;
  ws.sizes_order.clear();
  for (std::size_t k = 0; k < raw; ++k) {
    const std::size_t s = ws.raw_offsets[k + 1] - ws.raw_offsets[k];
    if (s >= params.min_region_size && s <= params.max_region_size)
      ws.sizes_order.push_back(static_cast<std::uint32_t>(k));
  }
  // (std::sort with the seed order as the tie-break: the stable order without stable_sort's
  // temporary buffer, so a reused workspace allocates nothing.)
  std::sort(ws.sizes_order.begin(), ws.sizes_order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t sa = ws.raw_offsets[a + 1] - ws.raw_offsets[a],
                        sb = ws.raw_offsets[b + 1] - ws.raw_offsets[b];
    return sa != sb ? sa > sb : a < b;
  });
  res.labels.assign(n, -1);
  res.indices.clear();
  res.offsets.assign(1, 0);
  for (std::size_t r2 = 0; r2 < ws.sizes_order.size(); ++r2) {
    const std::uint32_t k = ws.sizes_order[r2];
    for (std::uint32_t m = ws.raw_offsets[k]; m < ws.raw_offsets[k + 1]; ++m) {
      res.indices.push_back(ws.members[m]);
      res.labels[ws.members[m]] = static_cast<std::int32_t>(r2);
    }
    res.offsets.push_back(static_cast<std::uint32_t>(res.indices.size()));
  }
}

/// Convenience overload that allocates: builds the radius graph of params.radius from `index`
/// (a grid_index over the cloud the normals belong to).
[[nodiscard]] inline region_growing_result region_growing(
    const normals_result& normals, const grid_index& index,
    const region_growing_params& params = {}) {
  params.validate();
  neighbour_graph g;
  std::vector<std::uint32_t> scratch;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  build_radius_graph(index, normals.normals.size(), params.radius, g, scratch, pairs);
  region_growing_workspace ws;
  region_growing_result out;
  region_growing(normals, g, params, ws, out);
  return out;
}

}  // namespace doorgeom
