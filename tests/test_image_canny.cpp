// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include <doorgeom/image/canny.hpp>

#include "image_scenes.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_canny {

using namespace doorgeom;

namespace {
int count_edges(const image<std::uint8_t>& e) {
  int n = 0;
  for (int y = 0; y < e.height(); ++y)
    for (int x = 0; x < e.width(); ++x) n += e(x, y) == 255 ? 1 : (e(x, y) == 0 ? 0 : 1000000);
  return n;
}
}  // namespace

TEST(image_canny, step_edge_is_one_pixel_wide) {
  const auto img = test_scenes::step_edge(40, 30, 20);
  const auto e = canny(img.view());
  for (int y = 0; y < 30; ++y) {
    int n = 0;
    for (int x = 0; x < 40; ++x) n += e(x, y) ? 1 : 0;
    EXPECT_EQ(n, 1) << "row " << y;
    EXPECT_TRUE(e(19, y) || e(20, y));
  }
}

TEST(image_canny, constant_and_empty) {
  const image<std::uint8_t> c(30, 20, 99);
  EXPECT_EQ(count_edges(canny(c.view())), 0);
  const image<std::uint8_t> empty;
  EXPECT_TRUE(canny(empty.view()).empty());
  const image<std::uint8_t> one(1, 1, 5);
  EXPECT_EQ(count_edges(canny(one.view())), 0);
}

TEST(image_canny, hysteresis_keeps_weak_pixels_connected_to_strong_ones) {
  // A vertical edge whose contrast fades from strong (top) to weak (bottom), and an isolated weak
  // edge elsewhere: the fading edge survives whole, the isolated one does not.
  image<std::uint8_t> img(60, 40, 100);
  for (int y = 0; y < 40; ++y) {
    const int contrast = y < 10 ? 60 : 12;
    for (int x = 20; x < 60; ++x) img(x, y) = static_cast<std::uint8_t>(100 + contrast);
  }
  for (int y = 20; y < 35; ++y)
    for (int x = 45; x < 60; ++x) img(x, y) = static_cast<std::uint8_t>(img(x, y) + 12);
  canny_params p;
  p.low_threshold = 30;    // L1 Sobel of a 12-level step: 48
  p.high_threshold = 100;  // of a 60-level step: 240
  const auto e = canny(img.view(), p);
  for (int y = 1; y < 39; ++y) EXPECT_TRUE(e(19, y) || e(20, y)) << "row " << y;
  for (int y = 22; y < 33; ++y) EXPECT_FALSE(e(44, y) || e(45, y)) << "row " << y;
  // Swapped thresholds mean the same.
  canny_params q = p;
  std::swap(q.low_threshold, q.high_threshold);
  const auto e2 = canny(img.view(), q);
  EXPECT_EQ(e.pixels(), e2.pixels());
}

TEST(image_canny, l2_norm_and_checks) {
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  const auto sc = test_scenes::quads(sp);
  canny_params p;
  p.l2_gradient = true;
  const auto e = canny(sc.img.view(), p);
  EXPECT_GT(count_edges(e), 1000);
  EXPECT_LT(count_edges(e), 1000000);
  canny_params bad;
  bad.aperture = 5;
  EXPECT_THROW((void)canny(sc.img.view(), bad), doorgeom::invalid_argument);
  image<std::uint8_t> wrong(3, 3);
  canny_workspace ws;
  EXPECT_THROW((void)canny(sc.img.view(), wrong.view(), canny_params{}, ws),
               doorgeom::invalid_argument);
}

TEST(image_canny, depth_variant) {
  // A door-like depth step: wall at 3 m, a recess at 3.3 m; a NaN hole elsewhere.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  image<float> d(80, 60, 3.0f);
  for (int y = 10; y < 60; ++y)
    for (int x = 30; x < 50; ++x) d(x, y) = 3.3f;
  for (int y = 5; y < 15; ++y)
    for (int x = 60; x < 70; ++x) d(x, y) = nan;
  const auto e = canny_depth<float>(d.view());
  EXPECT_TRUE(e(29, 30) || e(30, 30));
  EXPECT_TRUE(e(49, 30) || e(50, 30));
  for (int y = 4; y < 16; ++y)
    for (int x = 58; x < 72; ++x) EXPECT_EQ(e(x, y), 0) << x << "," << y;  // holes are not edges
  const image<float> flat(20, 20, 2.0f);
  EXPECT_EQ(count_edges(canny_depth<float>(flat.view())), 0);
  const image<float> none(20, 20, nan);
  EXPECT_EQ(count_edges(canny_depth<float>(none.view())), 0);
  // uint16 millimetres, 0 = no data.
  image<std::uint16_t> mm(80, 60, 3000);
  for (int y = 10; y < 60; ++y)
    for (int x = 30; x < 50; ++x) mm(x, y) = 3300;
  mm(5, 5) = 0;
  const auto e16 = canny_depth<std::uint16_t>(mm.view());
  EXPECT_TRUE(e16(29, 30) || e16(30, 30));
  EXPECT_EQ(e16(5, 5), 0);
}

// Thresholds that would overflow the integer conversion (1e300) or make no sense (negative, NaN)
// are rejected by canny_params::validate naming the field.
TEST(image_canny, thresholds_validated_before_the_integer_conversion) {
  const image<std::uint8_t> img(8, 8, 0);
  for (const double bad : {1e300, -1.0, std::numeric_limits<double>::quiet_NaN(), 1e7}) {
    canny_params p;
    p.high_threshold = bad;
    try {
      (void)canny(img.view(), p);
      ADD_FAILURE() << "accepted high_threshold " << bad;
    } catch (const doorgeom::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("canny_params.high_threshold"), std::string::npos);
    }
    p = canny_params{};
    p.low_threshold = bad;
    EXPECT_THROW((void)canny(img.view(), p), doorgeom::invalid_argument);
  }
  canny_params max;
  max.low_threshold = max.high_threshold = canny_params::max_threshold;
  max.l2_gradient = true;
  EXPECT_EQ(count_edges(canny(img.view(), max)), 0);
}

}  // namespace test_image_canny
