// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// hallway-doorway-depth-colour §4.2 preprocessing of one frame:
/// 1. §4.2.2.1: Gaussian blur of the colour frame (13x13, sigma from the kernel size by OpenCV's
///    rule, image/gaussian.hpp). With `blur_colour` the RGB channels are blurred (the report);
///    otherwise only the grey image (BT.601 luma) that registration correlates is.
/// 2. §4.2.2.2: 3x3 median of the depth (image/median.hpp).
/// 3. §4.2.1.1: the depth brought to the colour resolution. Without calibration (the report) by
///    nearest-neighbour scaling of the whole image (image/resize_nearest.hpp). With calibration,
///    each colour pixel looks up the depth pixel its 3-D point projects to: first for the frame's
///    median depth, then once more for the depth found there (a fixed-point step; nearest
///    neighbour, no interpolation); colour pixels outside the depth camera's view get NaN.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "doorgeom/core/check.hpp"
#include "doorgeom/detect/hallway_doorway/params.hpp"
#include "doorgeom/detect/hallway_doorway/types.hpp"
#include "doorgeom/image/gaussian.hpp"
#include "doorgeom/image/median.hpp"
#include "doorgeom/image/resize_nearest.hpp"

namespace doorgeom::hallway {

/// Step 1: RGB copy (blurred when asked) and blurred grey of `f` into `rgb` and `grey`.
inline void preprocess_colour(const hallway_frame& f, const hallway_preprocess_params& p,
                              hallway_doorway_workspace& ws, std::vector<std::uint8_t>& rgb,
                              image<float>& grey) {
  const int w = f.colour.width(), h = f.colour.height();
  rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* o = rgb.data() + (static_cast<std::size_t>(y) * w + x) * 3;
      o[0] = f.colour.red(x, y);
      o[1] = f.colour.green(x, y);
      o[2] = f.colour.blue(x, y);
    }
  gaussian_params gp;
  gp.ksize = p.blur_ksize;
  if (p.blur_colour && p.blur_ksize > 1) {
    ws.plane_in.resize(w, h);
    ws.plane_out.resize(w, h);
    for (int c = 0; c < 3; ++c) {
      for (std::size_t i = 0; i < ws.plane_in.pixels().size(); ++i)
        ws.plane_in.data()[i] = rgb[i * 3 + c];
      gaussian_blur<std::uint8_t>(ws.plane_in.view(), ws.plane_out.view(), gp, ws.blur);
      for (std::size_t i = 0; i < ws.plane_in.pixels().size(); ++i)
        rgb[i * 3 + c] = ws.plane_out.data()[i];
    }
  }
  grey.resize(w, h);
  for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i)
    grey.data()[i] = 0.299f * rgb[i * 3] + 0.587f * rgb[i * 3 + 1] + 0.114f * rgb[i * 3 + 2];
  if (!p.blur_colour && p.blur_ksize > 1) {
    ws.depth_tmp.resize(w, h);  // borrowed as the blur's output
    gaussian_blur<float>(grey.view(), ws.depth_tmp.view(), gp, ws.blur);
    std::swap(grey, ws.depth_tmp);
  }
}

/// Steps 2 and 3: the depth of `f`, de-noised and registered to a w x h colour frame, into `out`.
inline void preprocess_depth(const hallway_frame& f, int w, int h,
                             const std::optional<depth_calibration>& cal,
                             const pinhole_camerad& colour_camera,
                             const hallway_preprocess_params& p, hallway_doorway_workspace& ws,
                             image<float>& out) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  image_view<const float> d = f.depth;
  if (p.median_depth) {
    ws.depth_tmp.resize(d.width(), d.height());
    median_3x3(d, ws.depth_tmp.view(), median_params{});
    d = ws.depth_tmp.view();
  }
  out.resize(w, h, nan);
  if (d.empty()) return;
  if (!(p.use_calibration && cal)) {
    resize_nearest(d, out.view());
    return;
  }
  // median depth of the frame: the first guess of the fixed point
  ws.scratch.clear();
  for (int y = 0; y < d.height(); y += 2)
    for (int x = 0; x < d.width(); x += 2)
      if (detail::depth_valid(d(x, y))) ws.scratch.push_back(d(x, y));
  if (ws.scratch.empty()) return;
  std::nth_element(ws.scratch.begin(),
                   ws.scratch.begin() + static_cast<long>(ws.scratch.size() / 2), ws.scratch.end());
  const double z0 = ws.scratch[ws.scratch.size() / 2];
  const Eigen::Isometry3d T_depth_camera = cal->T_camera_depth.inverse();
  const Eigen::Matrix3d R = T_depth_camera.linear();
  const Eigen::Vector3d t = T_depth_camera.translation();
  const pinhole_camerad& dc = cal->depth_camera;
  auto lookup = [&](const Eigen::Vector3d& ray, double z) -> float {
    const Eigen::Vector3d q = R * (ray * z) + t;
    if (!(q.z() > 0)) return nan;
    const long u = std::lround(dc.fx * q.x() / q.z() + dc.cx);
    const long v = std::lround(dc.fy * q.y() / q.z() + dc.cy);
    if (u < 0 || v < 0 || u >= d.width() || v >= d.height()) return nan;
    const float z1 = d(static_cast<int>(u), static_cast<int>(v));
    return detail::depth_valid(z1) ? z1 : nan;
  };
  for (int y = 0; y < h; ++y) {
    float* row = out.data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d ray((x - colour_camera.cx) / colour_camera.fx,
                                (y - colour_camera.cy) / colour_camera.fy, 1.0);
      const float z1 = lookup(ray, z0);
      if (!std::isfinite(z1)) continue;
      const float z2 = lookup(ray, z1);
      row[x] = std::isfinite(z2) ? z2 : z1;
    }
  }
}

}  // namespace doorgeom::hallway
