// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Umbrella header: all of doorgeom except the opt-in adapters (adapters/opencv.hpp,
/// adapters/pcl.hpp), which need the foreign libraries.

#include "doorgeom/version.hpp"

#include "doorgeom/core/camera.hpp"
#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/constants.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/line.hpp"
#include "doorgeom/core/plane.hpp"
#include "doorgeom/core/polygon.hpp"
#include "doorgeom/core/random.hpp"
#include "doorgeom/core/segment.hpp"
#include "doorgeom/core/traits.hpp"
#include "doorgeom/core/types.hpp"

#include "doorgeom/image/canny.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/image/gradient.hpp"
#include "doorgeom/image/lsd.hpp"
#include "doorgeom/image/median.hpp"
#include "doorgeom/image/resize_nearest.hpp"

#include "doorgeom/segments/angle_filter.hpp"
#include "doorgeom/segments/dbscan.hpp"
#include "doorgeom/segments/fill_ratio.hpp"
#include "doorgeom/segments/merge.hpp"
#include "doorgeom/segments/ransac_line.hpp"

#include "doorgeom/cluster/dbscan.hpp"
#include "doorgeom/cluster/labels.hpp"

#include "doorgeom/cluster/kmeans.hpp"
#include "doorgeom/robust/line_model.hpp"
#include "doorgeom/robust/plane_model.hpp"
#include "doorgeom/robust/ransac.hpp"
#include "doorgeom/robust/vertical_line_model.hpp"

#include "doorgeom/profile/colour.hpp"
#include "doorgeom/profile/depth_profile.hpp"
#include "doorgeom/profile/line_models.hpp"
#include "doorgeom/profile/ncc.hpp"

#include "doorgeom/cloud/boundary.hpp"
#include "doorgeom/cloud/convex_hull.hpp"
#include "doorgeom/cloud/euclidean_cluster.hpp"
#include "doorgeom/cloud/neighbours.hpp"
#include "doorgeom/cloud/normals.hpp"
#include "doorgeom/cloud/ransac_plane.hpp"
#include "doorgeom/cloud/region_growing.hpp"
#include "doorgeom/cloud/voxel_grid.hpp"

#include "doorgeom/articulation/fit.hpp"
#include "doorgeom/articulation/hypothesis_cost.hpp"
#include "doorgeom/articulation/integrate.hpp"
#include "doorgeom/articulation/joint_axis.hpp"
#include "doorgeom/articulation/model.hpp"
#include "doorgeom/articulation/moving_part.hpp"
#include "doorgeom/articulation/state.hpp"
#include "doorgeom/articulation/teach.hpp"

#include "doorgeom/rating/gaussian_rating.hpp"

#include "doorgeom/detect/door_leaf_detector.hpp"
#include "doorgeom/detect/hallway_doorway_detector.hpp"
#include "doorgeom/detect/line_door_detector.hpp"
#include "doorgeom/detect/rgbd_door_detector.hpp"

#include "doorgeom/eval/cluster_metrics.hpp"
#include "doorgeom/eval/detection_metrics.hpp"
#include "doorgeom/eval/segment_metrics.hpp"

#include "doorgeom/io/pcd_read.hpp"
#include "doorgeom/io/pcd_write.hpp"
