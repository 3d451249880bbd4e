// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Euclidean clustering (door-leaf-detection-3d-sensor §III-D: "the inlying border points are
/// grouped with euclidean clustering to subsequently rate its size, shape and position").
///
/// Clusters are the connected components of the graph linking points closer than `tolerance`
/// (single linkage), found by breadth-first search over a grid_index of cell = tolerance.
/// Clusters outside [min_size, max_size] are dropped. Order: by the smallest point index of each
/// cluster (deterministic); points inside a cluster in BFS order from that point.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"

namespace doorgeom {

/// Parameters of euclidean_cluster (§III-D; the paper gives no values).
struct euclidean_cluster_params {
  float tolerance = 0.02f;                                         ///< link distance, metres
  std::size_t min_size = 1;                                        ///< smaller clusters are dropped
  std::size_t max_size = std::numeric_limits<std::size_t>::max();  ///< larger: dropped

  /// Throws doorgeom::invalid_argument naming the first field out of range.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(tolerance) && tolerance > 0.0f,
                   "euclidean_cluster_params.tolerance must be finite and > 0");
    DOORGEOM_CHECK(min_size <= max_size, "euclidean_cluster_params.min_size must be <= max_size");
  }
};

/// Clusters in CSR form: cluster c is indices[offsets[c] .. offsets[c+1]).
struct euclidean_cluster_result {
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> offsets;
  std::size_t clusters() const noexcept { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t cluster_size(std::size_t c) const noexcept { return offsets[c + 1] - offsets[c]; }
};

/// Scratch for euclidean_cluster.
struct euclidean_cluster_workspace {
  grid_index index;
  std::vector<std::uint8_t> seen;
  std::vector<std::uint32_t> queue;
};

/// Cluster the finite points of `cloud` (§III-D) into `out` (cleared first).
inline void euclidean_cluster(const cloud_view& cloud, const euclidean_cluster_params& params,
                              euclidean_cluster_workspace& ws, euclidean_cluster_result& out) {
  params.validate();
  auto& res = out;
  res.indices.clear();
  res.offsets.assign(1, 0);
  const std::size_t n = cloud.size();
  ws.index.build(cloud, params.tolerance);
  ws.seen.assign(n, 0);
  for (std::size_t s = 0; s < n; ++s) {
    if (ws.seen[s] || !cloud.is_valid(s)) continue;
    ws.queue.clear();
    ws.queue.push_back(static_cast<std::uint32_t>(s));
    ws.seen[s] = 1;
    for (std::size_t h = 0; h < ws.queue.size(); ++h) {
      ws.index.for_each_in_radius(cloud[ws.queue[h]], params.tolerance,
                                  [&](std::uint32_t j, float, const Eigen::Vector3f&) {
                                    if (ws.seen[j]) return;
                                    ws.seen[j] = 1;
                                    ws.queue.push_back(j);
                                  });
    }
    if (ws.queue.size() < params.min_size || ws.queue.size() > params.max_size) continue;
    res.indices.insert(res.indices.end(), ws.queue.begin(), ws.queue.end());
    res.offsets.push_back(static_cast<std::uint32_t>(res.indices.size()));
  }
}

/// Convenience overload that allocates.
[[nodiscard]] inline euclidean_cluster_result euclidean_cluster(
    const cloud_view& cloud, const euclidean_cluster_params& params = {}) {
  euclidean_cluster_workspace ws;
  euclidean_cluster_result out;
  euclidean_cluster(cloud, params, ws, out);
  return out;
}

}  // namespace doorgeom
