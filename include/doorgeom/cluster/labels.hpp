// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Cluster labellings shared by every clustering in doorgeom (DBSCAN on points and on segments,
/// k-means, region growing): one `int` label per item, cluster ids 0, 1, ... and `dbscan_noise`
/// (-1) for items in no cluster.

#include <cstddef>
#include <vector>

#include "doorgeom/core/check.hpp"

namespace doorgeom {

/// Label of items that belong to no cluster.
inline constexpr int dbscan_noise = -1;

/// Members of each cluster of a labelling, grouped in compressed rows: the items of cluster c are
/// members[start[c]] ... members[start[c + 1] - 1], in increasing item order. Negative labels
/// (noise) are left out. Labels must be compact (< labels.size(), as every doorgeom clustering
/// gives them); throws doorgeom::invalid_argument otherwise. Allocates only while the vectors
/// grow; `fill` is scratch.
inline void group_by_label(const std::vector<int>& labels, std::vector<std::size_t>& start,
                           std::vector<std::size_t>& members, std::vector<std::size_t>& fill) {
  int max_label = -1;
  for (const int l : labels) max_label = l > max_label ? l : max_label;
  DOORGEOM_CHECK(max_label < 0 || static_cast<std::size_t>(max_label) < labels.size(),
                 "group_by_label: labels must be < labels.size() (compact cluster ids)");
  const std::size_t clusters = static_cast<std::size_t>(max_label + 1);
  start.assign(clusters + 1, 0);
  for (const int l : labels)
    if (l >= 0) ++start[static_cast<std::size_t>(l) + 1];
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  members.resize(start.back());
  fill.assign(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] >= 0) members[fill[static_cast<std::size_t>(labels[i])]++] = i;
}

/// Number of clusters of a compact labelling: 1 + the largest label (0 when all are noise).
inline std::size_t cluster_count(const std::vector<int>& labels) noexcept {
  int max_label = -1;
  for (const int l : labels) max_label = l > max_label ? l : max_label;
  return static_cast<std::size_t>(max_label + 1);
}

}  // namespace doorgeom
