// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Types of the door-leaf detector (door-leaf-detection-3d-sensor, §III): one rated leaf, the
/// result and the workspace.

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/cloud/boundary.hpp"
#include "doorgeom/cloud/convex_hull.hpp"
#include "doorgeom/cloud/euclidean_cluster.hpp"
#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/cloud/normals.hpp"
#include "doorgeom/cloud/ransac_plane.hpp"
#include "doorgeom/cloud/region_growing.hpp"
#include "doorgeom/cloud/voxel_grid.hpp"
#include "doorgeom/core/plane.hpp"

namespace doorgeom {

/// One rated leaf candidate.
struct door_leaf {
  plane3f plane;                             ///< leaf plane (RANSAC, §III-C), normal to the sensor
  plane_frame frame;                         ///< u right, v up in the leaf plane
  std::array<Eigen::Vector3f, 4> corners{};  ///< bottom-left, bottom-right, top-right, top-left, m
  double width = 0, height = 0;              ///< mean leaf width and height, metres
  double width_bottom = 0, width_top = 0;    ///< width at the bottom and top of the frame lines
  double height_left = 0, height_right = 0;  ///< lengths of the two frame lines
  double visible_height = 0;                 ///< Table I "cloud-height" (see the file comment)
  double height_discrepancy = 0;             ///< heightDis as rated (see view_cut_tolerance)
  double floor_t = 0;                        ///< floor level along frame.v, metres
  bool has_handle = false;                   ///< a handle candidate was found (§III-D)
  std::array<Eigen::Vector3f, 4> handle_corners{};  ///< handle box in the leaf plane, metres
  double handle_width = 0, handle_height = 0;       ///< kwidth, kheight
  double handle_floor = 0, handle_frame = 0;        ///< dfloor, dframe
  std::array<double, 8> measured{};                 ///< Table I order (door_leaf_measure_names)
  std::array<double, 8> ratings{};                  ///< per-measure C (NaN: ignored)
  double confidence = 0;                            ///< uniform mean of the ratings (§III-E)
  std::size_t region_points = 0;                    ///< points of the grown region (downsampled)
  std::size_t leaf_points = 0;                      ///< refilled input points on the RANSAC plane
};

/// Detected doors (confidence >= threshold) and every rated candidate.
struct door_leaf_result {
  std::vector<door_leaf> doors;        ///< sorted by confidence, highest first
  std::vector<door_leaf> candidates;   ///< all rated leaves (doors included), same order, one per
                                       ///< leaf (duplicates of a better candidate dropped)
  std::size_t downsampled_points = 0;  ///< after the voxel grid
  std::size_t regions = 0;             ///< after region growing
};

/// Caller-owned scratch: repeated frames of the same size do not allocate (after the first).
struct door_leaf_workspace {
  voxel_grid_workspace voxel;
  voxel_grid_result voxels;  ///< step 1's centroids
  grid_index index;
  normals_result normals;
  normals_scratch normals_scratch_;
  neighbour_graph graph;
  region_growing_workspace growing;
  region_growing_result regions;
  hull_workspace hull;
  std::vector<Eigen::Vector2f> hull_points;
  std::vector<std::uint32_t> refill;
  ransac_plane_workspace ransac;
  ransac_plane_result plane;
  std::vector<Eigen::Vector2f> leaf_2d;
  boundary_workspace boundary;
  boundary_result borders;
  vertical_lines_workspace lines;
  vertical_lines_result frame_lines;
  std::vector<Eigen::Vector3f> inner_pts, region_pts;
  std::vector<float> edge_t;
  std::vector<double> col_sum;
  std::vector<float> split_lo, split_hi;
  std::vector<std::pair<float, float>> segments;
  std::vector<std::uint32_t> col_cnt, col_tmp;
  std::vector<double> floor_heights;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> strip_pairs;  ///< merged region pairs
  std::vector<std::uint32_t> unit_idx;                               ///< a region or pair's points
  std::vector<Eigen::Vector3f> part_pts;
  struct strip_info {
    Eigen::Vector3f normal = Eigen::Vector3f::Zero(), centroid = Eigen::Vector3f::Zero();
    bool usable = false, narrow = false;
  };
  std::vector<strip_info> strips;
  std::vector<std::size_t> cand_order;  ///< candidate ranking
  std::vector<door_leaf> cand_sorted;   ///< candidates in ranked order (swapped with the result)
  euclidean_cluster_workspace clusters;
  euclidean_cluster_result handle_clusters;
};

}  // namespace doorgeom
