// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Opt-in OpenCV adapter: `cv::Mat` <-> doorgeom views, no pixel copies. Only this header includes
/// OpenCV; it is not part of doorgeom.hpp.
///
/// A Mat of the wrong depth or channel count is rejected with doorgeom::invalid_argument naming
/// the expected type (e.g. "mat: expected CV_32FC1, got depth 0 with 3 channels").

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "doorgeom/core/check.hpp"
#include "doorgeom/core/cloud_view.hpp"
#include "doorgeom/core/image_view.hpp"

namespace doorgeom {
namespace detail {
template <class T>
struct cv_depth;
template <>
struct cv_depth<std::uint8_t> {
  static constexpr int value = CV_8U;
  static constexpr const char* name = "CV_8U";
};
template <>
struct cv_depth<std::int8_t> {
  static constexpr int value = CV_8S;
  static constexpr const char* name = "CV_8S";
};
template <>
struct cv_depth<std::uint16_t> {
  static constexpr int value = CV_16U;
  static constexpr const char* name = "CV_16U";
};
template <>
struct cv_depth<std::int16_t> {
  static constexpr int value = CV_16S;
  static constexpr const char* name = "CV_16S";
};
template <>
struct cv_depth<std::int32_t> {
  static constexpr int value = CV_32S;
  static constexpr const char* name = "CV_32S";
};
template <>
struct cv_depth<float> {
  static constexpr int value = CV_32F;
  static constexpr const char* name = "CV_32F";
};
template <>
struct cv_depth<double> {
  static constexpr int value = CV_64F;
  static constexpr const char* name = "CV_64F";
};

inline void check_mat(const cv::Mat& m, int depth, int channels, const char* depth_name) {
  if (m.empty()) return;
  if (m.dims != 2 || m.depth() != depth || m.channels() != channels)
    throw_invalid_argument(std::string("mat: expected ") + depth_name + "C" +
                           std::to_string(channels) + ", got depth " + std::to_string(m.depth()) +
                           " with " + std::to_string(m.channels()) + " channels");
  if (m.step[0] % m.elemSize1() != 0)
    throw_invalid_argument("mat: row step is not a multiple of the element size");
}
}  // namespace detail

/// Read-only single-channel view of a Mat of type T (CV_8UC1 for uint8_t, CV_32FC1 for float...).
template <class T>
inline image_view<const T> view_of(const cv::Mat& m) {
  detail::check_mat(m, detail::cv_depth<T>::value, 1, detail::cv_depth<T>::name);
  if (m.empty()) return {};
  return image_view<const T>(m.ptr<T>(), m.cols, m.rows,
                             static_cast<std::ptrdiff_t>(m.step[0] / sizeof(T)));
}

/// Writable single-channel view of a Mat of type T.
template <class T>
inline image_view<T> mutable_view_of(cv::Mat& m) {
  detail::check_mat(m, detail::cv_depth<T>::value, 1, detail::cv_depth<T>::name);
  if (m.empty()) return {};
  return image_view<T>(m.ptr<T>(), m.cols, m.rows,
                       static_cast<std::ptrdiff_t>(m.step[0] / sizeof(T)));
}

/// View of an 8-bit 3-channel Mat; OpenCV stores BGR, so the order defaults to bgr.
inline rgb8_view colour_view_of(const cv::Mat& m, channel_order order = channel_order::bgr) {
  detail::check_mat(m, CV_8U, 3, "CV_8U");
  if (m.empty()) return {};
  return rgb8_view(m.ptr<std::uint8_t>(), m.cols, m.rows, 3, static_cast<std::ptrdiff_t>(m.step[0]),
                   order);
}

/// Organized cloud view of a CV_32FC3 Mat (as returned by cv::rgbd::depthTo3d, NaN = no data).
inline cloud_view cloud_view_of(const cv::Mat& m) {
  detail::check_mat(m, CV_32F, 3, "CV_32F");
  if (m.empty()) return {};
  DOORGEOM_CHECK(m.isContinuous(), "mat: a cloud Mat must be continuous");
  return cloud_view::from_xyz(m.ptr<float>(), m.total(), 3 * sizeof(float),
                              static_cast<std::size_t>(m.cols), static_cast<std::size_t>(m.rows));
}

/// A Mat header over a doorgeom view (no copy): for handing doorgeom images to OpenCV.
template <class T>
inline cv::Mat to_mat(image_view<T> v) {
  using U = std::remove_const_t<T>;
  if (v.empty()) return cv::Mat();
  return cv::Mat(v.height(), v.width(), CV_MAKETYPE(detail::cv_depth<U>::value, 1),
                 const_cast<U*>(v.data()), static_cast<std::size_t>(v.stride()) * sizeof(U));
}

}  // namespace doorgeom
