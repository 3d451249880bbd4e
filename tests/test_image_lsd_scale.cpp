// SPDX-License-Identifier: BSD-3-Clause
// LSD step 1, Gaussian sub-sampling (IPOL 2012 §4.1; include/doorgeom/detail/lsd/scale.hpp): the
// sub-sampled size, the kernel's width and normalisation, the mirrored border, and the samples of
// constant and linear images, on both the 7-tap (S = 0.8) and the general paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <doorgeom/detail/lsd/scale.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_scale {

using namespace doorgeom;
using detail::lsd_scale;

namespace {

template <class T>
image<T> ramp(int w, int h, double a, double b, double c) {
  image<T> img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img(x, y) = static_cast<T>(a * x + b * y + c);
  return img;
}

}  // namespace

TEST(image_lsd_scale, mirror_is_half_sample_symmetric) {
  // ... c b a | a b c ... : index -1 is 0, n is n - 1, period 2n.
  EXPECT_EQ(detail::lsd_mirror(-1, 5), 0);
  EXPECT_EQ(detail::lsd_mirror(-2, 5), 1);
  EXPECT_EQ(detail::lsd_mirror(5, 5), 4);
  EXPECT_EQ(detail::lsd_mirror(6, 5), 3);
  EXPECT_EQ(detail::lsd_mirror(10, 5), 0);
  EXPECT_EQ(detail::lsd_mirror(3, 5), 3);
}

TEST(image_lsd_scale, size_and_kernel_follow_section_4_1) {
  lsd_scale s;
  ASSERT_TRUE(detail::prepare_scale(s, 101, 50, 0.8, 0.6));
  EXPECT_EQ(s.sub_w, 81);  // ceil(101 * 0.8)
  EXPECT_EQ(s.sub_h, 40);
  // sigma = 0.6 / 0.8 = 0.75, half-width ceil(0.75 sqrt(2 ln 1000)) = ceil(2.79) = 3.
  EXPECT_EQ(s.kernel_taps, 7);
  EXPECT_FALSE(detail::prepare_scale(s, 101, 50, 0.8, 0.6));  // cached
  for (int i = 0; i < s.sub_w; ++i) {
    double sum = 0;
    for (int t = 0; t < 7; ++t) sum += s.kernel_x[static_cast<std::size_t>(i) * 7 + t];
    EXPECT_NEAR(sum, 1.0, 1e-6) << i;
  }
  // Output 0 sits on input 0: a symmetric kernel exp(-d^2 / (2 sigma^2)) / sum.
  const float* k0 = s.kernel_x.data();
  EXPECT_FLOAT_EQ(k0[2], k0[4]);
  EXPECT_FLOAT_EQ(k0[1], k0[5]);
  EXPECT_NEAR(k0[4] / k0[3], std::exp(-1.0 / (2 * 0.75 * 0.75)), 1e-6);
  // Output 5 sits on input 6.25: centre tap 6 (start 3), its taps mirrored nowhere.
  EXPECT_EQ(s.start_x[5], 3);
  EXPECT_GT(s.kernel_x[5 * 7 + 4], s.kernel_x[5 * 7 + 2]);  // 7 is nearer 6.25 than 5 is
  // The first output's taps -3..-1 are mirrored to 2, 1, 0.
  EXPECT_EQ(s.tap_x[0], 2);
  EXPECT_EQ(s.tap_x[1], 1);
  EXPECT_EQ(s.tap_x[2], 0);
  EXPECT_TRUE(s.x_phase_0134);  // S = 0.8: groups of 4 outputs start at 0, 1, 3, 4
  // Scale 0.5, Σ = 0.6: sigma 1.2, half-width ceil(4.46) = 5.
  ASSERT_TRUE(detail::prepare_scale(s, 40, 30, 0.5, 0.6));
  EXPECT_EQ(s.kernel_taps, 11);
  EXPECT_EQ(s.sub_w, 20);
  EXPECT_EQ(s.sub_h, 15);
}

TEST(image_lsd_scale, constant_image_stays_constant) {
  for (double scale : {0.8, 0.5}) {
    lsd_scale s;
    const image<std::uint8_t> img(37, 23, 100);
    ASSERT_TRUE(detail::prepare_scale(s, 37, 23, scale, 0.6));
    detail::gaussian_subsample(img.view(), s);
    for (float v : s.sub) EXPECT_NEAR(v, 100.0f, 1e-3f) << scale;
  }
}

TEST(image_lsd_scale, a_ramp_is_sampled_at_i_over_s) {
  // A linear image i(x, y) = 2x + 3y: the Gaussian keeps it linear, so the sample of output
  // (i, j) is (nearly: the kernel is truncated around the nearest input) 2 i / S + 3 j / S.
  for (double scale : {0.8, 0.5}) {
    lsd_scale s;
    const auto img = ramp<float>(60, 40, 2, 3, 1);
    ASSERT_TRUE(detail::prepare_scale(s, 60, 40, scale, 0.6));
    detail::gaussian_subsample(img.view(), s);
    const int half = s.kernel_taps / 2 + 1;
    for (int j = half; j < s.sub_h - half; ++j)
      for (int i = half; i < s.sub_w - half; ++i)
        EXPECT_NEAR(s.sub[static_cast<std::size_t>(j) * s.sub_w + i],
                    2 * i / scale + 3 * j / scale + 1, 0.03)
            << scale << " " << i << "," << j;
  }
}

TEST(image_lsd_scale, every_path_gives_the_same_samples) {
  // uint8 (rows converted to float once, 7 taps) and float (the 7-tap loop on the input) are the
  // same computation; S = 1 copies the input.
  image<std::uint8_t> u8(45, 33);
  image<float> f32(45, 33);
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 45; ++x) {
      u8(x, y) = static_cast<std::uint8_t>((x * 37 + y * 11 + x * y) % 251);
      f32(x, y) = u8(x, y);
    }
  lsd_scale a, b;
  detail::prepare_scale(a, 45, 33, 0.8, 0.6);
  detail::prepare_scale(b, 45, 33, 0.8, 0.6);
  detail::gaussian_subsample<std::uint8_t>(u8.view(), a);
  detail::gaussian_subsample<float>(f32.view(), b);
  ASSERT_EQ(a.sub.size(), b.sub.size());
  for (std::size_t i = 0; i < a.sub.size(); ++i) ASSERT_EQ(a.sub[i], b.sub[i]) << i;
  lsd_scale c;
  ASSERT_TRUE(detail::prepare_scale(c, 45, 33, 1.0, 0.6));
  EXPECT_EQ(c.kernel_taps, 0);
  detail::gaussian_subsample<std::uint8_t>(u8.view(), c);
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 45; ++x) ASSERT_EQ(c.sub[static_cast<std::size_t>(y) * 45 + x], u8(x, y));
}

TEST(image_lsd_scale, border_samples_see_the_mirrored_image) {
  // i(x) = x on 20 columns, S = 0.5 (11 taps): output 0 averages x = -5..5 mirrored to
  // 4 3 2 1 0 | 0 1 2 3 4 5, so it is above 0 (a mirrored, not zero, border) and below 2.
  lsd_scale s;
  const auto img = ramp<float>(20, 20, 1, 0, 0);
  detail::prepare_scale(s, 20, 20, 0.5, 0.6);
  detail::gaussian_subsample(img.view(), s);
  double expect = 0;
  for (int t = 0; t < 11; ++t)
    expect += s.kernel_x[static_cast<std::size_t>(t)] * detail::lsd_mirror(t - 5, 20);
  EXPECT_NEAR(s.sub[0], expect, 1e-4);
  EXPECT_GT(s.sub[0], 0.5f);
  EXPECT_LT(s.sub[0], 2.0f);
}

}  // namespace test_image_lsd_scale
