// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <doorgeom/image/median.hpp>
#include <doorgeom/image/resize_nearest.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_median {

namespace {
using namespace doorgeom;
const float nan = std::numeric_limits<float>::quiet_NaN();

TEST(ImageMedian, RemovesSaltKeepsSteps) {
  image<float> d(7, 5, 1.0f);
  for (int y = 0; y < 5; ++y)
    for (int x = 4; x < 7; ++x) d(x, y) = 2.0f;
  d(1, 2) = 9.0f;  // an outlier
  const image<float> m = median_3x3(d.view());
  EXPECT_FLOAT_EQ(m(1, 2), 1.0f);
  EXPECT_FLOAT_EQ(m(3, 2), 1.0f);
  EXPECT_FLOAT_EQ(m(4, 2), 2.0f);
  EXPECT_FLOAT_EQ(m(0, 0), 1.0f);  // replicated border
  EXPECT_FLOAT_EQ(m(6, 4), 2.0f);
}

TEST(ImageMedian, MissingDepthSkippedOrCountedAsZero) {
  image<float> d(3, 3, 1.0f);
  d(0, 0) = nan;
  d(1, 0) = nan;
  d(2, 0) = 0.0f;
  d(0, 1) = nan;
  d(1, 1) = nan;  // 5 of 9 missing around the centre
  const image<float> a = median_3x3(d.view());
  EXPECT_FLOAT_EQ(a(1, 1), 1.0f);  // median of the valid four
  const image<float> b = median_3x3(d.view(), median_params::paper());
  EXPECT_TRUE(std::isnan(b(1, 1)));  // zeros win: missing
  image<float> all(4, 4, nan);
  const image<float> c = median_3x3(all.view());
  for (float v : c.pixels()) EXPECT_TRUE(std::isnan(v));
}

TEST(ImageMedian, LowerMedianOfEvenCount) {
  image<float> d(1, 2);
  d(0, 0) = 1.0f;
  d(0, 1) = 3.0f;  // window at (0,0): 1,1,1 (replicated) 1,1,1 3,3,3 -> sorted 1*6, 3*3
  const image<float> m = median_3x3(d.view());
  EXPECT_FLOAT_EQ(m(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(m(0, 1), 3.0f);
  EXPECT_THROW((void)median_3x3(d.view(), image<float>(2, 2).view()), invalid_argument);
  image<float> e;
  EXPECT_NO_THROW((void)median_3x3(e.view()));
}

TEST(ImageResizeNearest, OpenCvRule) {
  image<float> s(3, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) s(x, y) = static_cast<float>(10 * y + x);
  const image<float> d = resize_nearest(s.view(), 8, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_FLOAT_EQ(d(x, y), static_cast<float>(10 * ((y * 2) / 5) + (x * 3) / 8))
          << x << "," << y;
  s(1, 1) = nan;
  const image<float> e = resize_nearest(s.view(), 6, 4);
  EXPECT_TRUE(std::isnan(e(2, 2)) && std::isnan(e(3, 3)) && !std::isnan(e(1, 2)));
  image<float> empty;
  EXPECT_THROW((void)resize_nearest(empty.view(), 2, 2), invalid_argument);
}

}  // namespace

}  // namespace test_image_median
