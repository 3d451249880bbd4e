// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include <doorgeom/image/gradient.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_gradient {

using namespace doorgeom;

TEST(image_gradient, ramp_has_sobel_gain_eight) {
  image<std::uint8_t> img(12, 10);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 12; ++x) img(x, y) = static_cast<std::uint8_t>(3 * x + 5 * y);
  image<std::int16_t> gx(12, 10), gy(12, 10);
  sobel<std::uint8_t>(img.view(), gx.view(), gy.view());
  EXPECT_EQ(gx(5, 5), 8 * 3);
  EXPECT_EQ(gy(5, 5), 8 * 5);
  // Replicated border: at x = 0 the left neighbour is the pixel itself, half the slope.
  EXPECT_EQ(gx(0, 5), 4 * 3);
  const auto g = sobel_gradient<std::uint8_t>(img.view());
  EXPECT_NEAR(g.magnitude(5, 5), std::hypot(24.0f, 40.0f), 1e-4f);
  EXPECT_NEAR(g.orientation(5, 5), std::atan2(40.0f, 24.0f), 1e-6f);
  const auto g1 = sobel_gradient<std::uint8_t>(img.view(), gradient_norm::l1);
  EXPECT_NEAR(g1.magnitude(5, 5), 64.0f, 1e-4f);
}

TEST(image_gradient, float_nan_and_uint16) {
  image<float> img(8, 8, 1.0f);
  img(4, 4) = std::numeric_limits<float>::quiet_NaN();
  image<float> gx(8, 8), gy(8, 8);
  sobel<float>(img.view(), gx.view(), gy.view());
  EXPECT_TRUE(std::isnan(gx(3, 3)));
  EXPECT_TRUE(std::isnan(gy(4, 4)));
  EXPECT_EQ(gx(1, 1), 0.0f);
  image<std::uint16_t> d(6, 6);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 6; ++x) d(x, y) = static_cast<std::uint16_t>(1000 * x);
  const auto g = sobel_gradient<std::uint16_t>(d.view());
  EXPECT_NEAR(g.magnitude(2, 2), 8000.0f, 1e-2f);
  EXPECT_NEAR(g.orientation(2, 2), 0.0f, 1e-6f);
}

TEST(image_gradient, sizes) {
  const image<std::uint8_t> empty;
  EXPECT_TRUE(sobel_gradient<std::uint8_t>(empty.view()).magnitude.empty());
  const image<std::uint8_t> one(1, 1, 4);
  EXPECT_EQ(sobel_gradient<std::uint8_t>(one.view()).magnitude(0, 0), 0.0f);
  image<std::int16_t> a(2, 2), b(1, 1);
  EXPECT_THROW((void)sobel<std::uint8_t>(one.view(), a.view(), b.view()),
               doorgeom::invalid_argument);
}

}  // namespace test_image_gradient
