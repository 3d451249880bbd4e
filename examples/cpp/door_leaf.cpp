// SPDX-License-Identifier: BSD-3-Clause
// Closed door leaves in a point cloud by the 3-D door-leaf detector (README, "Calling the
// detectors"). usage: example_door_leaf [CLOUD.pcd]
// Without a file the cloud is rendered by doorgeom's scene generator (a door 0.9 m ahead).
#include <cstdio>

#include <doorgeom/doorgeom.hpp>
#include <doorgeom/io/pcd_read.hpp>
#include <doorgeom/synth.hpp>

namespace dg = doorgeom;

int main(int argc, char** argv) {
  dg::point_cloud cloud;
  if (argc == 2)
    cloud = dg::read_pcd(argv[1]);  // throws std::invalid_argument naming the file
  else
    cloud = dg::synth::render(dg::synth::presets::make("door_leaf_3d", 1, 8)).cloud;

  // Metres in the sensor frame, NaN = missing; organized or not. `up` says which way is up:
  // the default (0, -1, 0) is a camera's optical frame; a z-up robot frame sets (0, 0, 1).
  dg::door_leaf_params params;  // or dg::door_leaf_params::paper()
  params.up = Eigen::Vector3f(0.0f, -1.0f, 0.0f);
  auto leaves = dg::detect_door_leaves(cloud.view(), params);
  for (const auto& d : leaves.doors)
    std::printf("door leaf: confidence %.2f, %.2f x %.2f m, handle %s\n", d.confidence, d.width,
                d.height, d.has_handle ? "yes" : "no");
  std::printf("%zu door leaf(s) in %zu points\n", leaves.doors.size(), cloud.points.size());
  return 0;
}
