// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the door-leaf detector (detect/door_leaf_detector.hpp: voxel grid, normals,
// region growing, planes, hulls, ratings) on small random clouds. Bytes: a flag byte (bit 0:
// paper preset, bit 1: organized as 8 columns), then 6 bytes per point: x, y, z as int16 in
// millimetres (INT16_MIN = NaN). At most 1500 points.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <doorgeom/detect/door_leaf_detector.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t flags = data[0];
  std::size_t n = std::min<std::size_t>((size - 1) / 6, 1500);
  const bool organized = (flags & 2) && n >= 16;
  if (organized) n -= n % 8;
  std::vector<Eigen::Vector3f> pts(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      std::int16_t v;
      std::memcpy(&v, data + 1 + 6 * i + 2 * k, 2);
      pts[i][k] = v == std::numeric_limits<std::int16_t>::min()
                      ? std::numeric_limits<float>::quiet_NaN()
                      : static_cast<float>(v) * 0.001f;
    }
  const doorgeom::cloud_view view =
      organized ? doorgeom::make_cloud_view(pts, 8, n / 8) : doorgeom::make_cloud_view(pts);
  static doorgeom::door_leaf_workspace ws;
  static doorgeom::door_leaf_result out;
  const auto params =
      (flags & 1) ? doorgeom::door_leaf_params::paper() : doorgeom::door_leaf_params{};
  doorgeom::detect_door_leaves(view, params, ws, out);
  return 0;
}
