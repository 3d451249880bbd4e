// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include <doorgeom/image/gaussian.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_gaussian {

using namespace doorgeom;

TEST(image_gaussian, kernel_is_normalised_and_symmetric) {
  for (int k : {1, 3, 5, 7, 11}) {
    const auto g = gaussian_kernel(k, 0.0);
    ASSERT_EQ(g.size(), static_cast<std::size_t>(k));
    EXPECT_NEAR(std::accumulate(g.begin(), g.end(), 0.0), 1.0, 1e-12);
    for (int i = 0; i < k; ++i)
      EXPECT_DOUBLE_EQ(g[static_cast<std::size_t>(i)], g[static_cast<std::size_t>(k - 1 - i)]);
  }
  // sigma <= 0: OpenCV's fixed kernels for 3, 5, 7 (the paper's 5x5 is the binomial one), the
  // size rule beyond.
  EXPECT_EQ(gaussian_kernel(5, 0.0),
            (std::vector<double>{1 / 16.0, 4 / 16.0, 6 / 16.0, 4 / 16.0, 1 / 16.0}));
  EXPECT_NEAR(effective_sigma(gaussian_params{9, 0.0}), 0.3 * 3 + 0.8, 1e-12);
  const auto g9 = gaussian_kernel(9, 0.0);
  EXPECT_NEAR(g9[3] / g9[4], std::exp(-1.0 / (2 * 1.7 * 1.7)), 1e-12);
  const auto g5 = gaussian_kernel(5, 1.1);
  EXPECT_NEAR(g5[1] / g5[2], std::exp(-1.0 / (2 * 1.21)), 1e-12);
  EXPECT_THROW((void)gaussian_kernel(4, 1.0), doorgeom::invalid_argument);
  EXPECT_THROW((void)gaussian_kernel(0, 1.0), doorgeom::invalid_argument);
}

TEST(image_gaussian, constant_images_stay_constant) {
  const image<std::uint8_t> a(37, 23, 200);
  const image<std::uint16_t> b(37, 23, 40000);
  const image<float> c(37, 23, 3.25f);
  const auto ra = gaussian_blur<std::uint8_t>(a.view());
  const auto rb = gaussian_blur<std::uint16_t>(b.view(), {7, 2.0});
  const auto rc = gaussian_blur<float>(c.view(), {9, 0.0});
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 37; ++x) {
      EXPECT_EQ(ra(x, y), 200);
      EXPECT_EQ(rb(x, y), 40000);
      EXPECT_NEAR(rc(x, y), 3.25f, 1e-5f);
    }
}

TEST(image_gaussian, impulse_response_is_the_outer_product) {
  image<float> img(21, 21, 0.0f);
  img(10, 10) = 1.0f;
  const auto k = gaussian_kernel(5, 1.3);
  const auto out = gaussian_blur<float>(img.view(), {5, 1.3});
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 21; ++x) {
      const int dx = x - 10 + 2, dy = y - 10 + 2;
      const double expect = (dx >= 0 && dx < 5 && dy >= 0 && dy < 5)
                                ? k[static_cast<std::size_t>(dx)] * k[static_cast<std::size_t>(dy)]
                                : 0.0;
      EXPECT_NEAR(out(x, y), expect, 1e-6) << x << "," << y;
    }
}

TEST(image_gaussian, uint8_fixed_point_matches_float_within_one_level) {
  image<std::uint8_t> img(64, 48);
  image<float> f(64, 48);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x)
      f(x, y) = img(x, y) = static_cast<std::uint8_t>((x * 37 + y * 91 + x * y) % 256);
  const auto a = gaussian_blur<std::uint8_t>(img.view());
  const auto b = gaussian_blur<float>(f.view());
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) EXPECT_LE(std::abs(a(x, y) - b(x, y)), 1.0f) << x << "," << y;
}

TEST(image_gaussian, reflect101_border) {
  // A ramp is preserved in the interior; at the border the mirror bends it toward the inside.
  image<float> img(16, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 16; ++x) img(x, y) = static_cast<float>(x);
  const auto out = gaussian_blur<float>(img.view(), {3, 1.0});
  const auto k = gaussian_kernel(3, 1.0);
  EXPECT_NEAR(out(8, 1), 8.0f, 1e-5f);
  // x = 0: taps at -1 (mirrors to 1), 0, 1.
  EXPECT_NEAR(out(0, 1), static_cast<float>(2 * k[0] * 1.0), 1e-5f);
}

TEST(image_gaussian, nan_is_no_data) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  image<float> img(9, 9, 10.0f);
  for (int y = 0; y < 9; ++y)
    for (int x = 5; x < 9; ++x) img(x, y) = 30.0f;
  img(2, 2) = nan;
  for (int y = 0; y < 9; ++y) img(7, y) = nan;
  const auto out = gaussian_blur<float>(img.view());
  EXPECT_TRUE(std::isnan(out(2, 2)));  // no data stays no data
  EXPECT_TRUE(std::isnan(out(7, 4)));
  EXPECT_NEAR(out(1, 2), 10.0f, 1e-5f);  // valid neighbours only: still exactly 10
  EXPECT_TRUE(std::isfinite(out(6, 4)));
  EXPECT_GT(out(6, 4), 20.0f);
  EXPECT_NEAR(out(8, 4), 30.0f, 1e-4f);  // its valid neighbours are all 30
  const image<float> all_nan(4, 4, nan);
  const auto o2 = gaussian_blur<float>(all_nan.view());
  EXPECT_TRUE(std::isnan(o2(1, 1)));
}

TEST(image_gaussian, degenerate_sizes_and_checks) {
  const image<std::uint8_t> empty;
  EXPECT_TRUE(gaussian_blur<std::uint8_t>(empty.view()).empty());
  const image<std::uint8_t> one(1, 1, 9);
  EXPECT_EQ(gaussian_blur<std::uint8_t>(one.view())(0, 0), 9);
  const image<std::uint8_t> row(5, 1, 9);
  EXPECT_EQ(gaussian_blur<std::uint8_t>(row.view(), {7, 0.0})(4, 0), 9);
  image<std::uint8_t> wrong(3, 3);
  gaussian_workspace ws;
  EXPECT_THROW((void)gaussian_blur<std::uint8_t>(one.view(), wrong.view(), {}, ws),
               doorgeom::invalid_argument);
  EXPECT_THROW((void)gaussian_blur<std::uint8_t>(one.view(), {4, 1.0}), doorgeom::invalid_argument);
}

}  // namespace test_image_gaussian
