// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Zero-copy image views and an owning image.
///
/// `image_view<T>` is a non-owning, trivially copyable window on a row-major raster: a pointer, a
/// width, a height and a row stride in *elements*. `image_view<const T>` reads, `image_view<T>`
/// writes; a mutable view converts to a const one. Integer pixel coordinates are pixel centres,
/// x to the right, y down. A 0x0 view is valid and empty.
///
/// `interleaved_view<T>` views multi-channel rasters (RGB, BGR) without copying.
/// `image<T>` owns its pixels (for outputs); `resize` keeps the allocation when it can.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "doorgeom/core/check.hpp"

namespace doorgeom {

/// Non-owning view of a single-channel row-major raster.
template <class T>
class image_view {
 public:
  using value_type = std::remove_const_t<T>;
  using element_type = T;

  constexpr image_view() noexcept = default;

  /// View `height` rows of `width` pixels starting at `data`, rows `stride` elements apart
  /// (stride < 0 means `width`). Throws when width or height is negative, the stride is smaller
  /// than the width, or data is null for a non-empty view.
  image_view(T* data, int width, int height, std::ptrdiff_t stride = -1)
      : data_(data), width_(width), height_(height), stride_(stride < 0 ? width : stride) {
    DOORGEOM_CHECK(width >= 0, "image_view: width must be >= 0");
    DOORGEOM_CHECK(height >= 0, "image_view: height must be >= 0");
    DOORGEOM_CHECK(stride_ >= width, "image_view: stride must be >= width");
    DOORGEOM_CHECK(data != nullptr || width == 0 || height == 0,
                   "image_view: data must not be null for a non-empty image");
  }

  /// A mutable view converts to a const view.
  template <class U,
            class = std::enable_if_t<std::is_same<const U, T>::value && !std::is_same<U, T>::value>>
  image_view(const image_view<U>& other) noexcept
      : data_(other.data()),
        width_(other.width()),
        height_(other.height()),
        stride_(other.stride()) {}

  T* data() const noexcept { return data_; }
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  /// Row stride in elements.
  std::ptrdiff_t stride() const noexcept { return stride_; }
  std::size_t size() const noexcept {
    return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  }
  bool empty() const noexcept { return width_ == 0 || height_ == 0; }
  bool contains(int x, int y) const noexcept {
    return x >= 0 && y >= 0 && x < width_ && y < height_;
  }

  /// Pointer to the first pixel of row y (checked only by DOORGEOM_ASSERT).
  T* row(int y) const noexcept {
    DOORGEOM_ASSERT(y >= 0 && y <= height_);
    return data_ + static_cast<std::ptrdiff_t>(y) * stride_;
  }
  /// Pixel (x, y) (checked only by DOORGEOM_ASSERT).
  T& operator()(int x, int y) const noexcept {
    DOORGEOM_ASSERT(contains(x, y));
    return row(y)[x];
  }
  /// Pixel (x, y); throws when outside.
  T& at(int x, int y) const {
    DOORGEOM_CHECK(contains(x, y), "image_view::at: (x, y) outside the image");
    return (*this)(x, y);
  }

  /// The sub-rectangle [x, x + w) x [y, y + h); throws when it does not fit.
  image_view subview(int x, int y, int w, int h) const {
    DOORGEOM_CHECK(x >= 0 && y >= 0 && w >= 0 && h >= 0 && x + w <= width_ && y + h <= height_,
                   "image_view::subview: rectangle outside the image");
    return image_view(w > 0 && h > 0 ? data_ + static_cast<std::ptrdiff_t>(y) * stride_ + x : data_,
                      w, h, stride_);
  }

  /// Eigen map (rows = height, cols = width, row-major) over the same pixels, no copy.
  auto as_eigen() const {
    using matrix = Eigen::Matrix<value_type, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    using mapped = std::conditional_t<std::is_const<T>::value, const matrix, matrix>;
    return Eigen::Map<mapped, Eigen::Unaligned, Eigen::OuterStride<>>(
        data_, height_, width_, Eigen::OuterStride<>(stride_));
  }

 private:
  T* data_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::ptrdiff_t stride_ = 0;
};

/// View a contiguous std::vector as a width x height image; throws when it is too small.
template <class T, class A>
inline image_view<T> make_view(std::vector<T, A>& pixels, int width, int height) {
  DOORGEOM_CHECK(width >= 0 && height >= 0, "make_view: width and height must be >= 0");
  DOORGEOM_CHECK(
      pixels.size() >= static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
      "make_view: pixels.size() must be >= width * height");
  return image_view<T>(pixels.data(), width, height);
}
template <class T, class A>
inline image_view<const T> make_view(const std::vector<T, A>& pixels, int width, int height) {
  DOORGEOM_CHECK(width >= 0 && height >= 0, "make_view: width and height must be >= 0");
  DOORGEOM_CHECK(
      pixels.size() >= static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
      "make_view: pixels.size() must be >= width * height");
  return image_view<const T>(pixels.data(), width, height);
}

/// View an Eigen matrix or map (rows = height, cols = width). The matrix must be row-major with
/// contiguous rows (inner stride 1): a column-major matrix would need a pixel stride that
/// image_view does not have, so it is rejected at compile time (transpose into a row-major
/// matrix, or view its transpose's storage).
template <class Derived>
inline auto make_view(Eigen::PlainObjectBase<Derived>& m) {
  static_assert(Derived::IsRowMajor || Derived::ColsAtCompileTime == 1,
                "doorgeom: make_view needs a row-major Eigen matrix (Eigen::RowMajor)");
  using T = typename Derived::Scalar;
  // rowStride(), not outerStride(): a column vector's outer stride is its length, but its rows
  // are consecutive elements.
  return image_view<T>(m.data(), static_cast<int>(m.cols()), static_cast<int>(m.rows()),
                       static_cast<std::ptrdiff_t>(m.rowStride()));
}
template <class Derived>
inline auto make_view(const Eigen::PlainObjectBase<Derived>& m) {
  static_assert(Derived::IsRowMajor || Derived::ColsAtCompileTime == 1,
                "doorgeom: make_view needs a row-major Eigen matrix (Eigen::RowMajor)");
  using T = const typename Derived::Scalar;
  // rowStride(), not outerStride(): a column vector's outer stride is its length, but its rows
  // are consecutive elements.
  return image_view<T>(m.data(), static_cast<int>(m.cols()), static_cast<int>(m.rows()),
                       static_cast<std::ptrdiff_t>(m.rowStride()));
}
template <class M, int Options, class Stride>
inline auto make_view(const Eigen::Map<M, Options, Stride>& m) {
  static_assert(M::IsRowMajor, "doorgeom: make_view needs a row-major Eigen map");
  using T =
      std::conditional_t<std::is_const<M>::value, const typename M::Scalar, typename M::Scalar>;
  DOORGEOM_CHECK(m.innerStride() == 1, "make_view: the map's inner stride must be 1");
  return image_view<T>(const_cast<T*>(m.data()), static_cast<int>(m.cols()),
                       static_cast<int>(m.rows()), static_cast<std::ptrdiff_t>(m.outerStride()));
}

/// Channel order of an interleaved colour raster.
enum class channel_order { rgb, bgr };

/// Non-owning view of an interleaved multi-channel raster (e.g. 8-bit RGB or OpenCV's BGR).
template <class T>
class interleaved_view {
 public:
  constexpr interleaved_view() noexcept = default;

  /// `stride` is the row stride in elements (< 0 means width * channels).
  interleaved_view(T* data, int width, int height, int channels, std::ptrdiff_t stride = -1,
                   channel_order order = channel_order::rgb)
      : data_(data),
        width_(width),
        height_(height),
        channels_(channels),
        stride_(stride < 0 ? static_cast<std::ptrdiff_t>(width) * channels : stride),
        order_(order) {
    DOORGEOM_CHECK(width >= 0, "interleaved_view: width must be >= 0");
    DOORGEOM_CHECK(height >= 0, "interleaved_view: height must be >= 0");
    DOORGEOM_CHECK(channels >= 1, "interleaved_view: channels must be >= 1");
    DOORGEOM_CHECK(stride_ >= static_cast<std::ptrdiff_t>(width) * channels,
                   "interleaved_view: stride must be >= width * channels");
    DOORGEOM_CHECK(data != nullptr || width == 0 || height == 0,
                   "interleaved_view: data must not be null for a non-empty image");
  }

  template <class U,
            class = std::enable_if_t<std::is_same<const U, T>::value && !std::is_same<U, T>::value>>
  interleaved_view(const interleaved_view<U>& o) noexcept
      : data_(o.data()),
        width_(o.width()),
        height_(o.height()),
        channels_(o.channels()),
        stride_(o.stride()),
        order_(o.order()) {}

  T* data() const noexcept { return data_; }
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  int channels() const noexcept { return channels_; }
  std::ptrdiff_t stride() const noexcept { return stride_; }
  channel_order order() const noexcept { return order_; }
  bool empty() const noexcept { return width_ == 0 || height_ == 0; }

  /// Pointer to the `channels()` values of pixel (x, y) (unchecked).
  T* pixel(int x, int y) const noexcept {
    return data_ + static_cast<std::ptrdiff_t>(y) * stride_ +
           static_cast<std::ptrdiff_t>(x) * channels_;
  }
  /// Red, green and blue of pixel (x, y) whatever the storage order (needs >= 3 channels).
  T& red(int x, int y) const noexcept { return pixel(x, y)[order_ == channel_order::rgb ? 0 : 2]; }
  T& green(int x, int y) const noexcept { return pixel(x, y)[1]; }
  T& blue(int x, int y) const noexcept { return pixel(x, y)[order_ == channel_order::rgb ? 2 : 0]; }

 private:
  T* data_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  int channels_ = 1;
  std::ptrdiff_t stride_ = 0;
  channel_order order_ = channel_order::rgb;
};

using rgb8_view = interleaved_view<const std::uint8_t>;

/// An owning single-channel image, for results. Contiguous (stride == width).
template <class T>
class image {
 public:
  image() = default;
  image(int width, int height, const T& value = T()) { resize(width, height, value); }

  /// Resize to width x height, filling with `value`; keeps the allocation when it is big enough.
  void resize(int width, int height, const T& value = T()) {
    DOORGEOM_CHECK(width >= 0 && height >= 0, "image::resize: width and height must be >= 0");
    width_ = width;
    height_ = height;
    pixels_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), value);
  }
  void fill(const T& value) { std::fill(pixels_.begin(), pixels_.end(), value); }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  bool empty() const noexcept { return width_ == 0 || height_ == 0; }
  T* data() noexcept { return pixels_.data(); }
  const T* data() const noexcept { return pixels_.data(); }
  T& operator()(int x, int y) noexcept { return pixels_[index(x, y)]; }
  const T& operator()(int x, int y) const noexcept { return pixels_[index(x, y)]; }
  const std::vector<T>& pixels() const noexcept { return pixels_; }

  image_view<T> view() noexcept { return image_view<T>(pixels_.data(), width_, height_); }
  image_view<const T> view() const noexcept {
    return image_view<const T>(pixels_.data(), width_, height_);
  }
  operator image_view<const T>() const noexcept { return view(); }

 private:
  std::size_t index(int x, int y) const noexcept {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  std::vector<T> pixels_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace doorgeom
