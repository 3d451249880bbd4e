// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include <doorgeom/profile/colour.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_profile_colour {

namespace {
using namespace doorgeom;

// The 34 CIEDE2000 test pairs of Sharma, Wu and Dalal, "The CIEDE2000 color-difference formula:
// implementation notes, supplementary test data, and mathematical observations", Color Research
// and Application 30(1):21-30, 2005, Table 1 (L1 a1 b1, L2 a2 b2, delta E00), typed in by hand.
struct pair_row {
  double l1, a1, b1, l2, a2, b2, de;
};
const pair_row sharma[] = {
    {50.0000, 2.6772, -79.7751, 50.0000, 0.0000, -82.7485, 2.0425},
    {50.0000, 3.1571, -77.2803, 50.0000, 0.0000, -82.7485, 2.8615},
    {50.0000, 2.8361, -74.0200, 50.0000, 0.0000, -82.7485, 3.4412},
    {50.0000, -1.3802, -84.2814, 50.0000, 0.0000, -82.7485, 1.0000},
    {50.0000, -1.1848, -84.8006, 50.0000, 0.0000, -82.7485, 1.0000},
    {50.0000, -0.9009, -85.5211, 50.0000, 0.0000, -82.7485, 1.0000},
    {50.0000, 0.0000, 0.0000, 50.0000, -1.0000, 2.0000, 2.3669},
    {50.0000, -1.0000, 2.0000, 50.0000, 0.0000, 0.0000, 2.3669},
    {50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0009, 7.1792},
    {50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0010, 7.1792},
    {50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0011, 7.2195},
    {50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0012, 7.2195},
    {50.0000, -0.0010, 2.4900, 50.0000, 0.0009, -2.4900, 4.8045},
    {50.0000, -0.0010, 2.4900, 50.0000, 0.0010, -2.4900, 4.8045},
    {50.0000, -0.0010, 2.4900, 50.0000, 0.0011, -2.4900, 4.7461},
    {50.0000, 2.5000, 0.0000, 50.0000, 0.0000, -2.5000, 4.3065},
    {50.0000, 2.5000, 0.0000, 73.0000, 25.0000, -18.0000, 27.1492},
    {50.0000, 2.5000, 0.0000, 61.0000, -5.0000, 29.0000, 22.8977},
    {50.0000, 2.5000, 0.0000, 56.0000, -27.0000, -3.0000, 31.9030},
    {50.0000, 2.5000, 0.0000, 58.0000, 24.0000, 15.0000, 19.4535},
    {50.0000, 2.5000, 0.0000, 50.0000, 3.1736, 0.5854, 1.0000},
    {50.0000, 2.5000, 0.0000, 50.0000, 3.2972, 0.0000, 1.0000},
    {50.0000, 2.5000, 0.0000, 50.0000, 1.8634, 0.5757, 1.0000},
    {50.0000, 2.5000, 0.0000, 50.0000, 3.2592, 0.3350, 1.0000},
    {60.2574, -34.0099, 36.2677, 60.4626, -34.1751, 39.4387, 1.2644},
    {63.0109, -31.0961, -5.8663, 62.8187, -29.7946, -4.0864, 1.2630},
    {61.2901, 3.7196, -5.3901, 61.4292, 2.2480, -4.9620, 1.8731},
    {35.0831, -44.1164, 3.7933, 35.0232, -40.0716, 1.5901, 1.8645},
    {22.7233, 20.0904, -46.6940, 23.0331, 14.9730, -42.5619, 2.0373},
    {36.4612, 47.8580, 18.3852, 36.2715, 50.5065, 21.2231, 1.4146},
    {90.8027, -2.0831, 1.4410, 91.1528, -1.6435, 0.0447, 1.4441},
    {90.9257, -0.5406, -0.9208, 88.6381, -0.8985, -0.7239, 1.5381},
    {6.7747, -0.2908, -2.4247, 5.8714, -0.0985, -2.2286, 0.6377},
    {2.0776, 0.0795, -1.1350, 0.9033, -0.0636, -0.5514, 0.9082},
};

TEST(ProfileColour, Ciede2000MatchesSharmaWuDalalTable1) {
  int i = 1;
  for (const pair_row& r : sharma) {
    const lab_colour c1{r.l1, r.a1, r.b1}, c2{r.l2, r.a2, r.b2};
    EXPECT_NEAR(ciede2000(c1, c2), r.de, 5e-5) << "pair " << i;
    EXPECT_NEAR(ciede2000(c2, c1), r.de, 5e-5) << "pair " << i << " swapped";
    ++i;
  }
}

TEST(ProfileColour, RgbDeltaEIsEuclidean) {  // §3.3.2
  EXPECT_DOUBLE_EQ(delta_e_rgb({10, 20, 30}, {13, 24, 30}), 5.0);
  EXPECT_DOUBLE_EQ(delta_e_rgb({0, 0, 0}, {0, 0, 0}), 0.0);
}

TEST(ProfileColour, SrgbToLabReferenceColours) {
  const lab_colour w = srgb_to_lab({255, 255, 255});
  EXPECT_NEAR(w.L, 100.0, 1e-3);
  EXPECT_NEAR(w.a, 0.0, 1e-3);
  EXPECT_NEAR(w.b, 0.0, 1e-3);
  const lab_colour k = srgb_to_lab({0, 0, 0});
  EXPECT_NEAR(k.L, 0.0, 1e-9);
  const lab_colour r = srgb_to_lab({255, 0, 0});  // sRGB red: L 53.24, a 80.09, b 67.20
  EXPECT_NEAR(r.L, 53.24, 0.02);
  EXPECT_NEAR(r.a, 80.09, 0.05);
  EXPECT_NEAR(r.b, 67.20, 0.05);
  const lab_colour g = srgb_to_lab({119, 119, 119});  // mid grey, L about 50
  EXPECT_NEAR(g.L, 50.0, 0.5);
  EXPECT_NEAR(g.a, 0.0, 1e-3);
  EXPECT_NEAR(delta_e_76(r, r), 0.0, 1e-12);
  EXPECT_NEAR(delta_e_2000_srgb({120, 60, 30}, {120, 60, 30}), 0.0, 1e-12);
}

TEST(ProfileColour, Ciede2000DampsLightnessAgainstRgb) {
  // a 20 % exposure change of a grey wall is a large RGB delta-E but a moderate CIEDE2000
  const double rgb = delta_e_rgb({150, 150, 150}, {180, 180, 180});
  const double de00 = delta_e_2000_srgb({150, 150, 150}, {180, 180, 180});
  EXPECT_GT(rgb, 50.0);
  EXPECT_LT(de00, 12.0);
}

}  // namespace

}  // namespace test_profile_colour
