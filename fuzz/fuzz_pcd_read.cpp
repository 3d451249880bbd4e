// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the PCD reader (io/pcd_read.hpp) on arbitrary bytes, then the voxel grid and
// the neighbour grid on whatever cloud it accepts. Malformed input must throw
// doorgeom::invalid_argument; anything else (a crash, a sanitizer report, another exception, a
// runaway allocation caught by -rss_limit_mb / -malloc_limit_mb) is a finding.
#include <cstddef>
#include <cstdint>

#include <doorgeom/cloud/neighbours.hpp>
#include <doorgeom/cloud/voxel_grid.hpp>
#include <doorgeom/io/pcd_read.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  doorgeom::pcd_read_params limits;
  limits.max_points = 1u << 20;  // keeps each run small; the size checks are what is fuzzed
  doorgeom::point_cloud cloud;
  try {
    cloud = doorgeom::parse_pcd(data, size, limits);
  } catch (const doorgeom::invalid_argument&) {
    return 0;
  }
  try {
    (void)doorgeom::voxel_grid(cloud.view());
  } catch (const doorgeom::invalid_argument&) {
  }
  try {
    doorgeom::grid_index g(cloud.view(), 0.05f);
    std::vector<std::uint32_t> out;
    if (!cloud.points.empty()) (void)g.radius_search(cloud.points[0], 0.1f, out);
  } catch (const doorgeom::invalid_argument&) {
  }
  return 0;
}
