// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Pinhole camera: projection, back-projection and depth image to organized point cloud.
///
/// Camera frame: x right, y down, z forward (optical axis), metres. Pixel coordinates: integer
/// values are pixel centres, x to the right, y down (OpenCV's convention). No lens distortion:
/// undistort before, or plug in a rectified image.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/image_view.hpp"
#include "doorgeom/core/types.hpp"

namespace doorgeom {

template <class Scalar>
struct pinhole_camera {
  using scalar = Scalar;
  Scalar fx = 525;    ///< focal length in pixels along x
  Scalar fy = 525;    ///< focal length in pixels along y
  Scalar cx = 319.5;  ///< principal point x, pixels
  Scalar cy = 239.5;  ///< principal point y, pixels
  int width = 640;    ///< image width, pixels
  int height = 480;   ///< image height, pixels

  /// Throws when a focal length is not positive and finite, or the size is negative.
  void validate() const {
    DOORGEOM_CHECK(std::isfinite(fx) && fx > 0, "pinhole_camera: fx must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(fy) && fy > 0, "pinhole_camera: fy must be finite and > 0");
    DOORGEOM_CHECK(std::isfinite(cx) && std::isfinite(cy), "pinhole_camera: cx, cy must be finite");
    DOORGEOM_CHECK(width >= 0 && height >= 0, "pinhole_camera: width, height must be >= 0");
  }

  /// A camera of the given size with horizontal field of view `hfov` (radians) and square
  /// pixels, principal point at the image centre.
  static pinhole_camera from_hfov(int w, int h, Scalar hfov) {
    DOORGEOM_CHECK(hfov > 0 && hfov < Scalar(3.14159),
                   "pinhole_camera::from_hfov: hfov in (0, pi)");
    DOORGEOM_CHECK(w > 0 && h > 0, "pinhole_camera::from_hfov: w and h must be > 0");
    pinhole_camera c;
    c.fx = c.fy = Scalar(w) / (Scalar(2) * std::tan(hfov / Scalar(2)));
    c.cx = (Scalar(w) - 1) / Scalar(2);
    c.cy = (Scalar(h) - 1) / Scalar(2);
    c.width = w;
    c.height = h;
    return c;
  }

  /// Intrinsic matrix K.
  mat3<Scalar> K() const {
    mat3<Scalar> k;
    k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
    return k;
  }

  /// Pixel of a camera-frame point; empty when the point is not in front of the camera (z <= 0)
  /// or not finite. The pixel may lie outside the image: test with `in_image`.
  std::optional<vec2<Scalar>> project(const vec3<Scalar>& p) const noexcept {
    if (!(p.z() > Scalar(0)) || !all_finite(p)) return std::nullopt;
    return vec2<Scalar>(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
  }

  /// True when the pixel lies inside [-0.5, width - 0.5) x [-0.5, height - 0.5).
  bool in_image(const vec2<Scalar>& px) const noexcept {
    return px.x() >= Scalar(-0.5) && px.y() >= Scalar(-0.5) &&
           px.x() < Scalar(width) - Scalar(0.5) && px.y() < Scalar(height) - Scalar(0.5);
  }

  /// The camera-frame point at pixel `px` with depth z (distance along the optical axis, not
  /// along the ray).
  vec3<Scalar> unproject(const vec2<Scalar>& px, Scalar z) const noexcept {
    return vec3<Scalar>((px.x() - cx) / fx * z, (px.y() - cy) / fy * z, z);
  }

  /// Unit direction of the ray through pixel `px`.
  vec3<Scalar> ray(const vec2<Scalar>& px) const noexcept {
    return vec3<Scalar>((px.x() - cx) / fx, (px.y() - cy) / fy, Scalar(1)).normalized();
  }
};

using pinhole_cameraf = pinhole_camera<float>;
using pinhole_camerad = pinhole_camera<double>;

/// Back-project a depth image into an organized cloud of the same size (row-major, camera frame,
/// metres). Depth values are multiplied by `depth_scale` (1 for metres in float, 0.001 for
/// millimetres in uint16). A pixel whose scaled depth is not finite or not > 0 becomes a NaN point.
/// `out` keeps its allocation across calls. A 0x0 image gives an empty cloud.
template <class T, class Scalar>
inline void depth_to_cloud(image_view<T> depth, const pinhole_camera<Scalar>& camera,
                           double depth_scale, point_cloud& out) {
  camera.validate();
  DOORGEOM_CHECK(std::isfinite(depth_scale) && depth_scale > 0,
                 "depth_to_cloud: depth_scale must be finite and > 0");
  const int w = depth.width(), h = depth.height();
  out.points.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  out.width = static_cast<std::size_t>(w);
  out.height = static_cast<std::size_t>(h);
  if (w == 0 || h == 0) {
    out.points.clear();
    out.width = 0;
    out.height = 1;
    return;
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double ifx = 1.0 / static_cast<double>(camera.fx),
               ify = 1.0 / static_cast<double>(camera.fy);
  const double cx = static_cast<double>(camera.cx), cy = static_cast<double>(camera.cy);
  for (int v = 0; v < h; ++v) {
    const std::remove_const_t<T>* row = depth.row(v);
    Eigen::Vector3f* dst =
        out.points.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(w);
    const double yn = (v - cy) * ify;
    for (int u = 0; u < w; ++u) {
      const double z = static_cast<double>(row[u]) * depth_scale;
      if (std::isfinite(z) && z > 0)
        dst[u] = Eigen::Vector3f(static_cast<float>((u - cx) * ifx * z), static_cast<float>(yn * z),
                                 static_cast<float>(z));
      else
        dst[u] = Eigen::Vector3f(nan, nan, nan);
    }
  }
}

/// Convenience overload returning the cloud.
template <class T, class Scalar>
inline point_cloud depth_to_cloud(image_view<T> depth, const pinhole_camera<Scalar>& camera,
                                  double depth_scale = 1.0) {
  point_cloud out;
  depth_to_cloud(depth, camera, depth_scale, out);
  return out;
}

}  // namespace doorgeom
