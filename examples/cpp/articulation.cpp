// SPDX-License-Identifier: BSD-3-Clause
// The joint of a door or drawer from one tracked point (README, "Calling the detectors"):
// rigid, prismatic or revolute, chosen by BIC. usage: example_articulation [TRACK.log]
// TRACK.log has one "x y z" line per sample in metres (examples/data/track_door_arc.log); without
// a file the track is a door handle swinging 60 degrees about a hinge 0.35 m away.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include <doorgeom/doorgeom.hpp>

namespace dg = doorgeom;

int main(int argc, char** argv) {
  std::vector<Eigen::Vector3d> track;
  if (argc == 2) {
    std::ifstream in(argv[1]);
    double x, y, z;
    while (in >> x >> y >> z) track.emplace_back(x, y, z);
  } else {
    for (int k = 0; k <= 30; ++k) {
      const double a = 1.0471975511965976 * k / 30;  // 0 to 60 degrees
      track.emplace_back(0.2 + 0.35 * std::cos(a), -0.1, 1.5 + 0.35 * std::sin(a));
    }
  }

  auto fit = dg::fit_articulation(track);  // found = false for fewer than 3 finite points
  if (!fit.found) {
    std::printf("too few points\n");
    return 1;
  }
  std::printf("joint: %s, rms %.4f m", dg::to_string(fit.best.kind), fit.best.rms_m);
  if (fit.best.kind == dg::joint_kind::revolute) std::printf(", radius %.3f m", fit.best.radius_m);
  std::printf("\n");
  return 0;
}
