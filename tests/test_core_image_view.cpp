// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/image_view.hpp: zero-copy views (raw buffers with strides, std::vector, Eigen
// matrices and maps), const conversion, sub-views, bounds checks, interleaved RGB/BGR views and
// the owning image.
#include <gtest/gtest.h>

#include <doorgeom/core/image_view.hpp>

#include <cstdint>
#include <type_traits>
#include <vector>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_image_view {

namespace {
std::vector<int> iota_image(int w, int h, int stride) {
  std::vector<int> v(std::size_t(stride * h), -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) v[std::size_t(y * stride + x)] = 100 * y + x;
  return v;
}
}  // namespace

TEST(core_image_view, is_a_trivially_copyable_view) {
  static_assert(std::is_trivially_copyable<doorgeom::image_view<float>>::value, "");
  static_assert(std::is_trivially_copyable<doorgeom::image_view<const std::uint16_t>>::value, "");
  static_assert(std::is_trivially_copyable<doorgeom::interleaved_view<const std::uint8_t>>::value,
                "");
  static_assert(std::is_same<doorgeom::image_view<const float>::value_type, float>::value, "");
  static_assert(std::is_same<doorgeom::image_view<const float>::element_type, const float>::value,
                "");
  // Only mutable -> const converts, not the other way.
  static_assert(
      std::is_convertible<doorgeom::image_view<float>, doorgeom::image_view<const float>>::value,
      "");
  static_assert(
      !std::is_convertible<doorgeom::image_view<const float>, doorgeom::image_view<float>>::value,
      "");
  static_assert(
      !std::is_convertible<doorgeom::image_view<int>, doorgeom::image_view<const float>>::value,
      "");
  const doorgeom::image_view<float> empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_EQ(empty.data(), nullptr);
}

TEST(core_image_view, raw_buffer_with_stride) {
  auto buf = iota_image(4, 3, 6);
  const doorgeom::image_view<int> v(buf.data(), 4, 3, 6);
  EXPECT_EQ(v.width(), 4);
  EXPECT_EQ(v.height(), 3);
  EXPECT_EQ(v.stride(), 6);
  EXPECT_EQ(v.size(), 12u);
  EXPECT_FALSE(v.empty());
  EXPECT_EQ(v.data(), buf.data());
  EXPECT_EQ(v.row(2), buf.data() + 12);
  EXPECT_EQ(v(3, 2), 203);
  EXPECT_EQ(v.at(0, 1), 100);
  v(1, 1) = 42;  // writes through
  EXPECT_EQ(buf[7], 42);
  EXPECT_TRUE(v.contains(3, 2));
  EXPECT_FALSE(v.contains(4, 2));
  EXPECT_FALSE(v.contains(0, 3));
  EXPECT_FALSE(v.contains(-1, 0));
  EXPECT_THROW((void)v.at(4, 0), doorgeom::invalid_argument);
  EXPECT_THROW((void)v.at(0, -1), doorgeom::invalid_argument);
  // Default stride = width.
  const doorgeom::image_view<int> d(buf.data(), 3, 2);
  EXPECT_EQ(d.stride(), 3);
  EXPECT_EQ(d(0, 1), buf[3]);
  // Const conversion.
  const doorgeom::image_view<const int> c = v;
  EXPECT_EQ(c(1, 1), 42);
  EXPECT_EQ(c.stride(), 6);
}

TEST(core_image_view, constructor_errors) {
  int px[4] = {};
  EXPECT_THROW((void)doorgeom::image_view<int>(px, -1, 2), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::image_view<int>(px, 2, -1), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::image_view<int>(px, 4, 1, 3),
               doorgeom::invalid_argument);  // stride < width
  EXPECT_THROW((void)doorgeom::image_view<int>(nullptr, 2, 2), doorgeom::invalid_argument);
  EXPECT_NO_THROW((void)doorgeom::image_view<int>(nullptr, 0, 5));  // empty: null allowed
  EXPECT_NO_THROW((void)doorgeom::image_view<int>(nullptr, 5, 0));
  try {
    doorgeom::image_view<int>(px, 4, 1, 3);
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stride"), std::string::npos);
  }
}

TEST(core_image_view, subview) {
  auto buf = iota_image(5, 4, 5);
  const doorgeom::image_view<const int> v(buf.data(), 5, 4);
  const auto s = v.subview(1, 2, 3, 2);
  EXPECT_EQ(s.width(), 3);
  EXPECT_EQ(s.height(), 2);
  EXPECT_EQ(s.stride(), 5);
  EXPECT_EQ(s(0, 0), 201);
  EXPECT_EQ(s(2, 1), 303);
  const auto full = v.subview(0, 0, 5, 4);
  EXPECT_EQ(full(4, 3), 304);
  EXPECT_TRUE(v.subview(5, 4, 0, 0).empty());  // empty at the corner is fine
  EXPECT_TRUE(v.subview(2, 1, 0, 3).empty());
  EXPECT_THROW((void)v.subview(3, 0, 3, 1), doorgeom::invalid_argument);
  EXPECT_THROW((void)v.subview(0, 3, 1, 2), doorgeom::invalid_argument);
  EXPECT_THROW((void)v.subview(-1, 0, 1, 1), doorgeom::invalid_argument);
  EXPECT_THROW((void)v.subview(0, 0, -1, 1), doorgeom::invalid_argument);
  // Sub-view of a sub-view.
  EXPECT_EQ(s.subview(1, 1, 2, 1)(1, 0), 303);
}

TEST(core_image_view, as_eigen_maps_the_same_pixels) {
  auto buf = iota_image(4, 3, 6);
  const doorgeom::image_view<int> v(buf.data(), 4, 3, 6);
  auto m = v.as_eigen();
  EXPECT_EQ(m.rows(), 3);
  EXPECT_EQ(m.cols(), 4);
  EXPECT_EQ(m(2, 3), 203);
  m(0, 2) = -7;  // mutable view -> writable map
  EXPECT_EQ(buf[2], -7);
  EXPECT_EQ(m.sum(), (0 + 1 - 7 + 3) + (100 + 101 + 102 + 103) + (200 + 201 + 202 + 203));
  const doorgeom::image_view<const int> c = v;
  const auto cm = c.as_eigen();
  static_assert(!bool(std::remove_reference_t<decltype(cm)>::Flags & Eigen::LvalueBit),
                "const view maps read-only");
  EXPECT_EQ(cm(1, 1), 101);
  EXPECT_EQ(doorgeom::image_view<float>().as_eigen().size(), 0);
}

TEST(core_image_view, make_view_from_vector) {
  std::vector<float> px(12, 1.0f);
  auto v = doorgeom::make_view(px, 4, 3);
  static_assert(std::is_same<decltype(v), doorgeom::image_view<float>>::value, "");
  v(3, 2) = 5.0f;
  EXPECT_EQ(px[11], 5.0f);
  const std::vector<float>& cpx = px;
  auto c = doorgeom::make_view(cpx, 4, 3);
  static_assert(std::is_same<decltype(c), doorgeom::image_view<const float>>::value, "");
  EXPECT_EQ(c(3, 2), 5.0f);
  EXPECT_NO_THROW((void)doorgeom::make_view(px, 2, 2));  // larger buffers are fine
  EXPECT_THROW((void)doorgeom::make_view(px, 5, 3), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::make_view(cpx, -1, 3), doorgeom::invalid_argument);
  std::vector<float> none;
  EXPECT_TRUE(doorgeom::make_view(none, 0, 0).empty());
}

TEST(core_image_view, make_view_from_eigen_row_major_matrix_and_map) {
  using rm = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  rm m(3, 4);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = float(10 * r + c);
  auto v = doorgeom::make_view(m);
  static_assert(std::is_same<decltype(v), doorgeom::image_view<float>>::value, "");
  EXPECT_EQ(v.width(), 4);
  EXPECT_EQ(v.height(), 3);
  EXPECT_EQ(v(3, 2), 23.0f);
  v(0, 1) = -1.0f;
  EXPECT_EQ(m(1, 0), -1.0f);
  const rm& cm = m;
  auto cv = doorgeom::make_view(cm);
  static_assert(std::is_same<decltype(cv), doorgeom::image_view<const float>>::value, "");
  EXPECT_EQ(cv(2, 1), 12.0f);
  // A fixed-size row-major matrix.
  Eigen::Matrix<std::uint8_t, 2, 3, Eigen::RowMajor> f;
  f << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(doorgeom::make_view(f)(2, 1), 6);
  // A map with an outer stride (a window into a wider buffer).
  std::vector<float> buf(20);
  for (int i = 0; i < 20; ++i) buf[std::size_t(i)] = float(i);
  Eigen::Map<rm, Eigen::Unaligned, Eigen::OuterStride<>> map(buf.data(), 3, 4,
                                                             Eigen::OuterStride<>(5));
  const auto mv = doorgeom::make_view(map);
  EXPECT_EQ(mv.stride(), 5);
  EXPECT_EQ(mv(3, 2), 13.0f);
  Eigen::Map<const rm> cmap(buf.data(), 4, 5);
  const auto cmv = doorgeom::make_view(cmap);
  static_assert(
      std::is_same<std::remove_const_t<decltype(cmv)>, doorgeom::image_view<const float>>::value,
      "");
  EXPECT_EQ(cmv(4, 3), 19.0f);
}

TEST(core_image_view, make_view_from_eigen_column_vector) {
  // A column vector is an image one pixel wide; consecutive rows are consecutive elements.
  Eigen::VectorXf col(5);
  col << 0, 1, 2, 3, 4;
  const auto v = doorgeom::make_view(col);
  EXPECT_EQ(v.width(), 1);
  EXPECT_EQ(v.height(), 5);
  EXPECT_EQ(v.stride(), 1);
  for (int y = 0; y < 5; ++y) EXPECT_EQ(v(0, y), float(y));
  const Eigen::Vector3d fixed(7, 8, 9);
  const auto f = doorgeom::make_view(fixed);
  EXPECT_EQ(f.stride(), 1);
  EXPECT_EQ(f(0, 2), 9.0);
  // A row vector is one row.
  Eigen::RowVectorXf row(4);
  row << 5, 6, 7, 8;
  const auto r = doorgeom::make_view(row);
  EXPECT_EQ(r.width(), 4);
  EXPECT_EQ(r.height(), 1);
  EXPECT_EQ(r(3, 0), 8.0f);
}

TEST(core_image_view, interleaved_rgb_and_bgr) {
  // 2 x 2 RGB image with one padding byte per row (stride 7).
  std::vector<std::uint8_t> rgb{10, 20, 30, 11, 21, 31, 0,  //
                                12, 22, 32, 13, 23, 33, 0};
  const doorgeom::rgb8_view v(rgb.data(), 2, 2, 3, 7);
  EXPECT_EQ(v.width(), 2);
  EXPECT_EQ(v.height(), 2);
  EXPECT_EQ(v.channels(), 3);
  EXPECT_EQ(v.stride(), 7);
  EXPECT_EQ(v.order(), doorgeom::channel_order::rgb);
  EXPECT_FALSE(v.empty());
  EXPECT_EQ(v.pixel(1, 1), rgb.data() + 10);
  EXPECT_EQ(v.red(1, 0), 11);
  EXPECT_EQ(v.green(1, 0), 21);
  EXPECT_EQ(v.blue(1, 0), 31);
  EXPECT_EQ(v.red(0, 1), 12);
  // The same bytes read as BGR swap red and blue.
  const doorgeom::interleaved_view<const std::uint8_t> b(rgb.data(), 2, 2, 3, 7,
                                                         doorgeom::channel_order::bgr);
  EXPECT_EQ(b.red(1, 0), 31);
  EXPECT_EQ(b.blue(1, 0), 11);
  EXPECT_EQ(b.green(1, 0), 21);
  // Mutable view writes; converts to const.
  doorgeom::interleaved_view<std::uint8_t> m(rgb.data(), 2, 2, 3, 7);
  m.blue(0, 0) = 99;
  EXPECT_EQ(rgb[2], 99);
  const doorgeom::interleaved_view<const std::uint8_t> mc = m;
  EXPECT_EQ(mc.blue(0, 0), 99);
  // Default stride is width * channels; four channels (RGBA).
  std::vector<std::uint8_t> rgba(2 * 1 * 4);
  const doorgeom::interleaved_view<std::uint8_t> a(rgba.data(), 2, 1, 4);
  EXPECT_EQ(a.stride(), 8);
  EXPECT_EQ(a.pixel(1, 0), rgba.data() + 4);
  // Errors.
  EXPECT_THROW((void)doorgeom::rgb8_view(rgb.data(), 2, 2, 0), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::rgb8_view(rgb.data(), 3, 2, 3, 7), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::rgb8_view(rgb.data(), -1, 2, 3), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::rgb8_view(rgb.data(), 1, -2, 3), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::rgb8_view(nullptr, 1, 1, 3), doorgeom::invalid_argument);
  EXPECT_TRUE(doorgeom::rgb8_view(nullptr, 0, 0, 3).empty());
  EXPECT_TRUE(doorgeom::rgb8_view().empty());
}

TEST(core_image_view, owning_image) {
  doorgeom::image<float> img(4, 3, 1.5f);
  EXPECT_EQ(img.width(), 4);
  EXPECT_EQ(img.height(), 3);
  EXPECT_FALSE(img.empty());
  EXPECT_EQ(img.pixels().size(), 12u);
  EXPECT_EQ(img(3, 2), 1.5f);
  img(2, 1) = 7.0f;
  EXPECT_EQ(img.data()[6], 7.0f);
  const auto& cimg = img;
  EXPECT_EQ(cimg(2, 1), 7.0f);
  EXPECT_EQ(cimg.data(), img.data());
  auto v = img.view();
  static_assert(std::is_same<decltype(v), doorgeom::image_view<float>>::value, "");
  v(0, 0) = 3.0f;
  EXPECT_EQ(img(0, 0), 3.0f);
  const doorgeom::image_view<const float> cv = cimg;  // implicit conversion
  EXPECT_EQ(cv(2, 1), 7.0f);
  EXPECT_EQ(cimg.view().stride(), 4);
  img.fill(-1.0f);
  EXPECT_EQ(img(1, 1), -1.0f);
  // Resizing to a smaller size keeps the allocation.
  const float* before = img.data();
  img.resize(2, 2, 0.5f);
  EXPECT_EQ(img.data(), before);
  EXPECT_EQ(img.width(), 2);
  EXPECT_EQ(img(1, 1), 0.5f);
  EXPECT_THROW((void)img.resize(-1, 2), doorgeom::invalid_argument);
  img.resize(0, 0);
  EXPECT_TRUE(img.empty());
  EXPECT_TRUE(img.view().empty());
  EXPECT_TRUE(doorgeom::image<int>().empty());
}

}  // namespace test_core_image_view
