// SPDX-License-Identifier: BSD-3-Clause
// LSD step 2, gradient and level-line field (IPOL 2012 §4.2; detail/lsd/gradient.hpp): on a ramp
// i = a x + b y the 2x2 gradient is exactly (a, b), the level-line vector (-b, a) / |g| in Q14,
// |g| = sqrt(a^2 + b^2); the threshold ρ = q / sin τ; the last row and column have no angle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <doorgeom/detail/lsd/gradient.hpp>

#include "lsd_grid_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_gradient {

using namespace doorgeom;

namespace {

// A w x h sub-sampled image i(x, y) = a x + b y + c, and its gradient.
detail::lsd_grid gradient_of_ramp(int w, int h, float a, float b, double quant, double tau_deg,
                                  std::vector<float>& sub) {
  sub.assign(static_cast<std::size_t>(w) * h, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) sub[static_cast<std::size_t>(y) * w + x] = a * x + b * y + 50.0f;
  auto g = test_lsd::empty_grid(w, h);
  detail::compute_gradient(sub.data(), quant, tau_deg, g);
  return g;
}

}  // namespace

TEST(image_lsd_gradient, ramp_gives_its_slope_and_level_line) {
  std::vector<float> sub;
  // 11 columns: 10 gradient pixels per row, two 4-wide SIMD steps and a scalar tail.
  const auto g = gradient_of_ramp(11, 6, 6.0f, 8.0f, 2.0, 22.5, sub);
  EXPECT_EQ(g.n_defined, 10u * 5u);
  EXPECT_FLOAT_EQ(g.max_mag, 10.0f);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 10; ++x) {
      const std::size_t i = g.index(x, y);
      EXPECT_FLOAT_EQ(g.mag[i], 10.0f);
      // g = (6, 8); level-line angle atan2(g_x, -g_y): unit vector (-g_y, g_x) / |g| = (-0.8, 0.6).
      EXPECT_EQ(g.dir[2 * i], static_cast<std::int16_t>(std::lrint(-0.8 * 16384)));
      EXPECT_EQ(g.dir[2 * i + 1], static_cast<std::int16_t>(std::lrint(0.6 * 16384)));
      EXPECT_EQ(g.status[i], detail::lsd_unused);
    }
  // The last row and column (no 2x2 window) and the frame have no angle.
  for (int y = 0; y < 6; ++y) EXPECT_EQ(g.status[g.index(10, y)], detail::lsd_notdef);
  for (int x = 0; x < 11; ++x) EXPECT_EQ(g.status[g.index(x, 5)], detail::lsd_notdef);
  EXPECT_EQ(g.status[g.index(-1, 0)], detail::lsd_notdef);
  // Candidates in raster order.
  for (std::size_t c = 0; c < g.n_defined; ++c)
    EXPECT_EQ(g.candidates[c], test_lsd::at(g, static_cast<int>(c % 10), static_cast<int>(c / 10)));
}

TEST(image_lsd_gradient, brighter_side_is_left_of_the_level_line) {
  // i = x (brighter to the right): g = (1, 0) scaled, level line (0, 1) = downwards on screen;
  // walking down with y down, +x is on the left.
  std::vector<float> sub;
  const auto g = gradient_of_ramp(6, 6, 10.0f, 0.0f, 2.0, 22.5, sub);
  const std::size_t i = g.index(2, 2);
  EXPECT_EQ(g.dir[2 * i], 0);
  EXPECT_EQ(g.dir[2 * i + 1], 16384);
  const auto h = gradient_of_ramp(6, 6, 0.0f, 10.0f, 2.0, 22.5, sub);  // brighter downwards
  EXPECT_EQ(h.dir[2 * i], -16384);
  EXPECT_EQ(h.dir[2 * i + 1], 0);
}

TEST(image_lsd_gradient, threshold_is_q_over_sin_tau) {
  // ρ = 2 / sin 22.5° = 5.2263: |g| = 5.2 has no angle, 5.25 has one.
  std::vector<float> sub;
  EXPECT_EQ(gradient_of_ramp(9, 5, 5.2f, 0.0f, 2.0, 22.5, sub).n_defined, 0u);
  EXPECT_EQ(gradient_of_ramp(9, 5, 5.25f, 0.0f, 2.0, 22.5, sub).n_defined, 32u);
  // τ = 45°: ρ = 2 / sin 45° = 2.83.
  EXPECT_EQ(gradient_of_ramp(9, 5, 2.8f, 0.0f, 2.0, 45.0, sub).n_defined, 0u);
  EXPECT_EQ(gradient_of_ramp(9, 5, 2.9f, 0.0f, 2.0, 45.0, sub).n_defined, 32u);
  const auto g = gradient_of_ramp(9, 5, 5.2f, 0.0f, 2.0, 22.5, sub);
  EXPECT_EQ(g.mag[g.index(1, 1)], 0.0f);  // no angle: |g| and the vector are 0
  EXPECT_EQ(g.dir[2 * g.index(1, 1) + 1], 0);
  EXPECT_EQ(g.max_mag, 0.0f);
}

TEST(image_lsd_gradient, uses_the_2x2_window_formula) {
  // One window A B / C D = 0 4 / 2 10: g_x = (B + D - A - C) / 2 = 6, g_y = (C + D - A - B) / 2
  // = 4, |g| = sqrt(52); the other pixels are 0.
  std::vector<float> sub(5 * 5, 0.0f);
  sub[1 * 5 + 1] = 0;
  sub[1 * 5 + 2] = 4;
  sub[2 * 5 + 1] = 2;
  sub[2 * 5 + 2] = 10;
  auto g = test_lsd::empty_grid(5, 5);
  detail::compute_gradient(sub.data(), 0.0, 22.5, g);  // q = 0: every non-flat window
  const std::size_t i = g.index(1, 1);
  EXPECT_FLOAT_EQ(g.mag[i], std::sqrt(52.0f));
  EXPECT_EQ(g.dir[2 * i], static_cast<std::int16_t>(std::lrint(-4 / std::sqrt(52.0) * 16384)));
  EXPECT_EQ(g.dir[2 * i + 1], static_cast<std::int16_t>(std::lrint(6 / std::sqrt(52.0) * 16384)));
}

}  // namespace test_image_lsd_gradient
