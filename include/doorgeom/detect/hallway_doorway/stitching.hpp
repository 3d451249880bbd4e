// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// hallway-doorway-depth-colour §4.3 and §5.5 stitching: the frames are placed at their
/// accumulated offsets (rounded to whole pixels) into one colour and one depth panorama; panorama
/// column 0 is the left edge of the leftmost frame. No blending: a later frame overwrites an
/// earlier one ("the seam between the two images are ignored", §4.3.1), except that a missing
/// depth pixel never overwrites a measured one. With exposure gains (registration.hpp), each
/// frame's colour is multiplied by its gain divided by the geometric mean of all gains.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/detect/hallway_doorway/params.hpp"
#include "doorgeom/detect/hallway_doorway/types.hpp"

namespace doorgeom::hallway {

/// Places and paints the frames (file comment); fills frame_x/y, width, height, the panoramas.
inline void stitch(int w, int h, const hallway_doorway_params& p, hallway_doorway_workspace& ws,
                   hallway_doorway_result& out) {
  const std::size_t n = ws.grey.size();
  out.frame_x.assign(n, 0);
  out.frame_y.assign(n, 0);
  double cx = 0, cy = 0;
  for (std::size_t k = 1; k < n; ++k) {
    cx += out.offsets_px[k - 1];
    cy += out.offsets_y_px[k - 1];
    out.frame_x[k] = static_cast<int>(std::lround(cx));
    out.frame_y[k] = static_cast<int>(std::lround(cy));
  }
  const int mx = *std::min_element(out.frame_x.begin(), out.frame_x.end());
  const int my = *std::min_element(out.frame_y.begin(), out.frame_y.end());
  for (std::size_t k = 0; k < n; ++k) {
    out.frame_x[k] -= mx;
    out.frame_y[k] -= my;
  }
  out.width = *std::max_element(out.frame_x.begin(), out.frame_x.end()) + w;
  out.height = *std::max_element(out.frame_y.begin(), out.frame_y.end()) + h;
  DOORGEOM_CHECK(out.width <= p.max_panorama_width_px,
                 "detect_hallway_doorways: the panorama must be at most "
                 "hallway_doorway_params.max_panorama_width_px wide");
  const std::size_t area =
      static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height);
  out.panorama_rgb.assign(area * 3, 0);
  ws.covered.assign(area, 0);
  out.panorama_depth.resize(out.width, out.height, std::numeric_limits<float>::quiet_NaN());
  double log_mean = 0;
  for (double g : out.gains) log_mean += std::log(g);
  log_mean /= static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const float g = static_cast<float>(std::exp(std::log(out.gains[k]) - log_mean));
    const std::vector<std::uint8_t>& rgb = ws.colour[k];
    const image<float>& d = ws.depth[k];
    for (int y = 0; y < h; ++y) {
      const std::size_t row =
          static_cast<std::size_t>(y + out.frame_y[k]) * out.width + out.frame_x[k];
      const std::uint8_t* src = rgb.data() + static_cast<std::size_t>(y) * w * 3;
      std::uint8_t* dst = out.panorama_rgb.data() + row * 3;
      if (g == 1.0f) {
        std::copy(src, src + static_cast<std::size_t>(w) * 3, dst);
      } else {
        for (int i = 0; i < 3 * w; ++i)
          dst[i] = static_cast<std::uint8_t>(std::min(255.0f, std::round(src[i] * g)));
      }
      std::uint8_t* cov = ws.covered.data() + row;
      for (int x = 0; x < w; ++x) cov[x] = 1;
      const float* ds = d.data() + static_cast<std::size_t>(y) * w;
      float* dd = out.panorama_depth.data() + row;
      for (int x = 0; x < w; ++x)
        if (std::isfinite(ds[x])) dd[x] = ds[x];
    }
  }
}

}  // namespace doorgeom::hallway
