// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: segment DBSCAN (segments/dbscan.hpp) and the RANSAC line prototypes of its
// clusters (segments/ransac_line.hpp) on random segments. Bytes: eps (1..64 px), min_pts (1..8),
// then 8 bytes per segment (x1, y1, x2, y2 as int16: (v % 2048) quarter pixels, so within
// +-512 px, an image's range; INT16_MIN = NaN). At most 512 segments.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <doorgeom/segments/dbscan.hpp>
#include <doorgeom/segments/ransac_line.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  doorgeom::segment_dbscan_params p;
  p.eps = 1.0 + (data[0] & 63);
  p.min_pts = 1 + (data[1] & 7);
  const std::size_t n = std::min<std::size_t>((size - 2) / 8, 512);
  std::vector<doorgeom::segment<float>> segs;
  segs.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    float c[4];
    for (int k = 0; k < 4; ++k) {
      std::int16_t v;
      std::memcpy(&v, data + 2 + 8 * i + 2 * k, 2);
      c[k] = v == std::numeric_limits<std::int16_t>::min() ? std::numeric_limits<float>::quiet_NaN()
                                                           : static_cast<float>(v % 2048) * 0.25f;
    }
    segs.push_back(doorgeom::segment<float>({c[0], c[1]}, {c[2], c[3]}));
  }
  const auto clusters = doorgeom::segment_dbscan(segs, p);
  if (clusters.labels.size() != segs.size()) __builtin_trap();
  (void)doorgeom::line_prototypes(segs, clusters.labels);
  return 0;
}
