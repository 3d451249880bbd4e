// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Zero-copy point-cloud views.
///
/// `cloud_view` is a non-owning, trivially copyable view of `size()` float 3-D points. Point i's
/// coordinate k (0 = x, 1 = y, 2 = z) is the float at byte offset i * point_stride + k *
/// coord_stride from the base pointer, which covers every common layout without a copy:
///
/// | source                                   | point stride  | coord stride |
/// |------------------------------------------|---------------|--------------|
/// | std::vector<Eigen::Vector3f>, float[3N]  | 12            | 4            |
/// | pcl::PointXYZ (x y z pad)                | 16            | 4            |
/// | ROS sensor_msgs/PointCloud2              | point_step    | 4            |
/// | Eigen::Matrix3Xf (3 x N, column-major)   | 12            | 4            |
/// | Eigen::MatrixX3f (N x 3, column-major)   | 4             | 4 N          |
///
/// Organized clouds (height > 1) keep the sensor's width x height grid, row-major, and mark
/// missing measurements with NaN (as PCL and ROS do). Unorganized clouds have height 1.
/// Reads go through memcpy, so unaligned buffers and foreign structs are fine.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/traits.hpp"

namespace doorgeom {

class cloud_view {
 public:
  constexpr cloud_view() noexcept = default;

  /// General constructor. `width * height` must equal `size` when `height > 1` (organized);
  /// `width = 0, height = 0` means unorganized (width = size, height = 1).
  cloud_view(const void* base, std::size_t size, std::ptrdiff_t point_stride_bytes,
             std::ptrdiff_t coord_stride_bytes = static_cast<std::ptrdiff_t>(sizeof(float)),
             std::size_t width = 0, std::size_t height = 0)
      : base_(static_cast<const unsigned char*>(base)),
        size_(size),
        point_stride_(point_stride_bytes),
        coord_stride_(coord_stride_bytes),
        width_(width == 0 && height == 0 ? size : width),
        height_(height == 0 ? 1 : height) {
    DOORGEOM_CHECK(base != nullptr || size == 0, "cloud_view: base must not be null");
    // width_ <= size_ / height_ first: the product cannot wrap past 2^64 (height_ >= 1 here).
    DOORGEOM_CHECK(width_ <= size_ / height_ && width_ * height_ == size_,
                   "cloud_view: width * height must equal size");
  }

  /// Points stored as consecutive floats x y z with `point_stride_bytes` between points (12 for
  /// packed xyz, 16 for PCL's PointXYZ, point_step for PointCloud2).
  static cloud_view from_xyz(const float* xyz, std::size_t size,
                             std::ptrdiff_t point_stride_bytes = 3 * sizeof(float),
                             std::size_t width = 0, std::size_t height = 0) {
    DOORGEOM_CHECK(point_stride_bytes >= static_cast<std::ptrdiff_t>(3 * sizeof(float)),
                   "cloud_view::from_xyz: point_stride_bytes must be >= 12");
    return cloud_view(xyz, size, point_stride_bytes, sizeof(float), width, height);
  }

  /// A byte buffer of records (e.g. a ROS PointCloud2 `data` with `point_step` and the offset of
  /// the float field x; y and z must follow x as floats, as they do in every ROS driver).
  static cloud_view from_bytes(const void* data, std::size_t size, std::size_t point_step,
                               std::size_t x_offset, std::size_t width = 0,
                               std::size_t height = 0) {
    DOORGEOM_CHECK(x_offset + 3 * sizeof(float) <= point_step,
                   "cloud_view::from_bytes: x_offset + 12 must be <= point_step");
    return cloud_view(static_cast<const unsigned char*>(data) + (size ? x_offset : 0), size,
                      static_cast<std::ptrdiff_t>(point_step), sizeof(float), width, height);
  }

  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  std::size_t width() const noexcept { return width_; }
  std::size_t height() const noexcept { return height_; }
  bool is_organized() const noexcept { return height_ > 1; }
  std::ptrdiff_t point_stride() const noexcept { return point_stride_; }
  std::ptrdiff_t coord_stride() const noexcept { return coord_stride_; }

  /// Coordinate k of point i (unchecked).
  float coord(std::size_t i, int k) const noexcept {
    DOORGEOM_ASSERT(i < size_ && k >= 0 && k < 3);
    float v;
    std::memcpy(&v, base_ + static_cast<std::ptrdiff_t>(i) * point_stride_ + k * coord_stride_,
                sizeof(float));
    return v;
  }
  /// Point i (unchecked).
  Eigen::Vector3f operator[](std::size_t i) const noexcept {
    return Eigen::Vector3f(coord(i, 0), coord(i, 1), coord(i, 2));
  }
  /// Point i; throws when i >= size().
  Eigen::Vector3f at(std::size_t i) const {
    DOORGEOM_CHECK(i < size_, "cloud_view::at: index out of range");
    return (*this)[i];
  }
  /// Point at column u, row v of an organized cloud (unchecked).
  Eigen::Vector3f at(std::size_t u, std::size_t v) const noexcept {
    return (*this)[v * width_ + u];
  }
  /// True when all three coordinates of point i are finite.
  bool is_valid(std::size_t i) const noexcept {
    return std::isfinite(coord(i, 0)) && std::isfinite(coord(i, 1)) && std::isfinite(coord(i, 2));
  }

 private:
  const unsigned char* base_ = nullptr;
  std::size_t size_ = 0;
  std::ptrdiff_t point_stride_ = 3 * sizeof(float);
  std::ptrdiff_t coord_stride_ = sizeof(float);
  std::size_t width_ = 0;
  std::size_t height_ = 1;
};

/// View a std::vector<Eigen::Vector3f> (unorganized, or organized with width x height).
template <class A>
inline cloud_view make_cloud_view(const std::vector<Eigen::Vector3f, A>& pts, std::size_t width = 0,
                                  std::size_t height = 0) {
  return cloud_view::from_xyz(pts.empty() ? nullptr : pts[0].data(), pts.size(),
                              sizeof(Eigen::Vector3f), width, height);
}

/// View an Eigen float matrix with 3 rows (one point per column) or 3 columns (one point per row),
/// any storage order, without a copy.
template <class Derived>
inline cloud_view make_cloud_view(const Eigen::DenseBase<Derived>& m) {
  static_assert(std::is_same<typename Derived::Scalar, float>::value,
                "doorgeom: cloud_view holds float points; cast the matrix to float first");
  static_assert(bool(Eigen::internal::traits<Derived>::Flags & Eigen::DirectAccessBit),
                "doorgeom: make_cloud_view needs a matrix with direct memory access");
  const auto& d = m.derived();
  const auto fs = static_cast<std::ptrdiff_t>(sizeof(float));
  const bool three_rows =
      Derived::RowsAtCompileTime == 3 || (Derived::RowsAtCompileTime == Eigen::Dynamic &&
                                          d.rows() == 3 && Derived::ColsAtCompileTime != 3);
  if (three_rows) {
    return cloud_view(d.data(), static_cast<std::size_t>(d.cols()), d.colStride() * fs,
                      d.rowStride() * fs);
  }
  DOORGEOM_CHECK(d.cols() == 3, "make_cloud_view: the matrix must have 3 rows or 3 columns");
  return cloud_view(d.data(), static_cast<std::size_t>(d.rows()), d.rowStride() * fs,
                    d.colStride() * fs);
}

/// View a std::vector of a registered user point type whose x, y, z are consecutive floats.
template <class T, class A, class = std::enable_if_t<!std::is_same<T, Eigen::Vector3f>::value>>
inline cloud_view make_cloud_view(const std::vector<T, A>& pts, std::size_t width = 0,
                                  std::size_t height = 0) {
  static_assert(is_point_adapted_v<T>,
                "doorgeom: point_traits<T> must provide `using scalar`, x(p), y(p) and z(p)");
  static_assert(is_point_layout_compatible_v<T>,
                "doorgeom: a zero-copy cloud_view needs float x, y, z stored consecutively "
                "(offset_x/offset_y/offset_z in point_traits); copy with doorgeom::to_points()");
  const unsigned char* base =
      pts.empty() ? nullptr : reinterpret_cast<const unsigned char*>(pts.data());
  return cloud_view(base ? base + point_traits<T>::offset_x : nullptr, pts.size(), sizeof(T),
                    sizeof(float), width, height);
}

/// Copy any adapted point type into float points (for layouts that cannot be viewed in place).
template <class T, class A>
inline std::vector<Eigen::Vector3f> to_points(const std::vector<T, A>& pts) {
  static_assert(is_point_adapted_v<T>,
                "doorgeom: point_traits<T> must provide `using scalar`, x(p), y(p) and z(p)");
  std::vector<Eigen::Vector3f> out;
  out.reserve(pts.size());
  for (const auto& p : pts)
    out.emplace_back(static_cast<float>(point_traits<T>::x(p)),
                     static_cast<float>(point_traits<T>::y(p)),
                     static_cast<float>(point_traits<T>::z(p)));
  return out;
}

/// An owning cloud (organized when height > 1), e.g. from depth_to_cloud.
struct point_cloud {
  std::vector<Eigen::Vector3f> points;
  std::size_t width = 0;
  std::size_t height = 1;
  cloud_view view() const {
    return width == 0 ? make_cloud_view(points) : make_cloud_view(points, width, height);
  }
};

}  // namespace doorgeom
