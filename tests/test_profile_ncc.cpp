// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <doorgeom/core/random.hpp>
#include <doorgeom/profile/ncc.hpp>

#include "allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_profile_ncc {

namespace {
using namespace doorgeom;

image<float> noise_image(int w, int h, std::uint64_t seed) {
  random_engine rng(seed);
  image<float> im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) im(x, y) = static_cast<float>(rng.uniform(0.0, 255.0));
  return im;
}
image<float> crop(const image<float>& im, int x, int y, int w, int h) {
  image<float> out(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) out(i, j) = im(x + i, y + j);
  return out;
}

// brute-force E_NCC of §3.1.3 at one position
double ncc_at(const image<float>& im, const image<float>& t, int x, int y) {
  const int n = t.width() * t.height();
  double mt = 0, mi = 0;
  for (int j = 0; j < t.height(); ++j)
    for (int i = 0; i < t.width(); ++i) {
      mt += t(i, j);
      mi += im(x + i, y + j);
    }
  mt /= n;
  mi /= n;
  double num = 0, dt = 0, di = 0;
  for (int j = 0; j < t.height(); ++j)
    for (int i = 0; i < t.width(); ++i) {
      const double a = t(i, j) - mt, b = im(x + i, y + j) - mi;
      num += a * b;
      dt += a * a;
      di += b * b;
    }
  return num / std::sqrt(dt * di);
}

TEST(ProfileNcc, FindsTheCropAndEqualsBruteForce) {
  const image<float> im = noise_image(80, 60, 3);
  const image<float> t = crop(im, 23, 17, 15, 11);
  const ncc_result r = ncc_match(im.view(), t.view());
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.x, 23);
  EXPECT_EQ(r.y, 17);
  EXPECT_NEAR(r.score, 1.0, 1e-5);
  ASSERT_EQ(r.scores.width(), 80 - 15 + 1);
  ASSERT_EQ(r.scores.height(), 60 - 11 + 1);
  for (int y = 0; y < r.scores.height(); y += 7)
    for (int x = 0; x < r.scores.width(); x += 5)
      EXPECT_NEAR(r.scores(x, y), ncc_at(im, t, x, y), 1e-4) << x << "," << y;
}

TEST(ProfileNcc, PeakIsTheHighestScoreNotTheFirstNearlyAsHigh) {  // §4.3.1: the maximum
  // the template's exact copy at x 50, and a copy perturbed by +-7 grey levels (NCC about 0.995)
  // earlier in scan order at x 10 of the same row
  image<float> im = noise_image(80, 30, 11);
  const image<float> t = crop(im, 50, 10, 12, 10);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 12; ++x) im(10 + x, 10 + y) = t(x, y) + ((x + y) % 2 ? 7.0f : -7.0f);
  const double near_copy = ncc_at(im, t, 10, 10);
  ASSERT_GT(near_copy, 0.99);
  ASSERT_LT(near_copy, 0.9999);
  const ncc_result r = ncc_match(im.view(), t.view(), ncc_params::paper());
  EXPECT_EQ(r.x, 50);
  EXPECT_EQ(r.y, 10);
  EXPECT_NEAR(r.score, 1.0, 1e-5);
}

TEST(ProfileNcc, GainAndOffsetCancel) {  // §3.1.3 / §4.3.1: exposure normalization
  const image<float> im = noise_image(60, 40, 5);
  image<float> t = crop(im, 30, 9, 12, 12);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) t(x, y) = 0.6f * t(x, y) + 40.0f;
  const ncc_result r = ncc_match(im.view(), t.view());
  EXPECT_EQ(r.x, 30);
  EXPECT_EQ(r.y, 9);
  EXPECT_NEAR(r.score, 1.0, 1e-5);
}

TEST(ProfileNcc, SearchRangeIsHonouredAndClipped) {
  const image<float> im = noise_image(70, 50, 7);
  const image<float> t = crop(im, 40, 20, 10, 10);
  ncc_params p;
  p.min_x = 0;
  p.max_x = 30;  // the true position is outside
  const ncc_result r = ncc_match(im.view(), t.view(), p);
  ASSERT_TRUE(r.found);
  EXPECT_LE(r.x, 30);
  EXPECT_LT(r.score, 0.9);
  p.min_x = 35;
  p.max_x = 1000;  // clipped to 60
  const ncc_result q = ncc_match(im.view(), t.view(), p);
  EXPECT_EQ(q.scores.width(), 60 - 35 + 1);
  EXPECT_EQ(q.origin_x, 35);
  EXPECT_EQ(q.x, 40);
}

TEST(ProfileNcc, SubpixelParabolaRecoversAHalfPixelShift) {
  // a smooth, non-periodic pattern shifted by 0.5 px: the integer peak is off by half a pixel
  const int w = 120, h = 20;
  auto f = [](double x, int y) {
    return 100 + 60 * std::exp(-(x - 70) * (x - 70) / 60) +
           30 * std::exp(-(x - 58) * (x - 58) / 20) + 0.05 * y;
  };
  image<float> im(w, h), t(30, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) im(x, y) = static_cast<float>(f(x, y));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 30; ++x) t(x, y) = static_cast<float>(f(x + 50.5, y));
  ncc_params p;
  p.max_y = 0;
  const ncc_result r = ncc_match(im.view(), t.view(), p);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.sub_x, 50.5, 0.05);
  EXPECT_TRUE(r.x == 50 || r.x == 51);
  const ncc_result q = ncc_match(im.view(), t.view(), [] {
    ncc_params pp = ncc_params::paper();
    pp.max_y = 0;
    return pp;
  }());
  EXPECT_EQ(q.sub_x, static_cast<double>(q.x));  // paper: integer offsets
}

TEST(ProfileNcc, FlatPatchesAreUndefined) {
  image<float> im(30, 20, 7.0f), t(5, 5, 3.0f);
  EXPECT_FALSE(ncc_match(im.view(), t.view()).found);  // flat template
  const image<float> n = noise_image(5, 5, 1);
  const ncc_result r = ncc_match(im.view(), n.view());  // flat image windows
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(std::isnan(r.scores(0, 0)));
  // half flat: the peak is on the textured half
  image<float> half = noise_image(30, 20, 9);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 15; ++x) half(x, y) = 50.0f;
  const image<float> t2 = crop(half, 20, 5, 6, 6);
  const ncc_result h = ncc_match(half.view(), t2.view());
  EXPECT_EQ(h.x, 20);
  EXPECT_TRUE(std::isnan(h.scores(0, 0)));
}

TEST(ProfileNcc, DegenerateInputsAndBadParameters) {
  image<float> im(10, 10, 1.0f), big(20, 20, 1.0f), empty;
  EXPECT_FALSE(ncc_match(im.view(), big.view()).found);
  EXPECT_FALSE(ncc_match(empty.view(), im.view()).found);
  EXPECT_FALSE(ncc_match(im.view(), empty.view()).found);
  ncc_params p;
  p.min_x = -1;
  EXPECT_THROW((void)ncc_match(im.view(), im.view(), p), invalid_argument);
  p = {};
  p.min_variance = std::nan("");
  EXPECT_THROW((void)ncc_match(im.view(), im.view(), p), invalid_argument);
  p = {};
  p.max_positions = 4;
  const image<float> t(3, 3, 0.0f);
  EXPECT_THROW((void)ncc_match(im.view(), t.view(), p), invalid_argument);
}

TEST(ProfileNcc, WarmCallAllocatesNothing) {
  const image<float> im = noise_image(64, 48, 11);
  const image<float> t = crop(im, 10, 10, 16, 16);
  ncc_workspace ws;
  ncc_result out;
  ncc_match(im.view(), t.view(), {}, ws, out);
  test::count_allocations scope;
  ncc_match(im.view(), t.view(), {}, ws, out);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(out.x, 10);
}

}  // namespace

}  // namespace test_profile_ncc
