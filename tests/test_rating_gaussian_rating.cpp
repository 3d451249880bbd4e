// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <doorgeom/rating/gaussian_rating.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_rating_gaussian_rating {

template <class T>
class rating_typed : public ::testing::Test {};
using scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(rating_typed, scalars);

TYPED_TEST(rating_typed, formula_nearest_ideal_and_ignore) {
  using S = TypeParam;
  const auto m = doorgeom::gaussian_measure<S>::make({S(0.735), S(0.86), S(0.985)}, S(0.06));
  EXPECT_NEAR(doorgeom::gaussian_rate(m, S(0.86)), S(1), S(1e-6));
  // One deviation away from the nearest ideal: exp(-1/2).
  EXPECT_NEAR(doorgeom::gaussian_rate(m, S(0.92)), std::exp(S(-0.5)), S(1e-5));
  EXPECT_NEAR(doorgeom::gaussian_rate(m, S(0.675)), std::exp(S(-0.5)), S(1e-5));
  EXPECT_NEAR(doorgeom::gaussian_rate(m, S(0.985 + 0.12)), std::exp(S(-2)), S(1e-5));
  // An extra ideal (Table I's "cloud-height").
  const auto h = doorgeom::gaussian_measure<S>::make({S(1.9)}, S(0.1));
  EXPECT_LT(doorgeom::gaussian_rate(h, S(1.2)), S(1e-10));
  EXPECT_NEAR(doorgeom::gaussian_rate(h, S(1.2), S(1.2)), S(1), S(1e-6));
  // Variance 0 ignores the measure; NaN measured rates 0.
  auto z = h;
  z.deviation = 0;
  EXPECT_TRUE(std::isnan(doorgeom::gaussian_rate(z, S(1.9))));
  EXPECT_EQ(doorgeom::gaussian_rate(h, std::numeric_limits<S>::quiet_NaN()), S(0));
  auto neg = h;
  neg.deviation = S(-1);
  EXPECT_THROW((void)doorgeom::gaussian_rate(neg, S(1)), doorgeom::invalid_argument);
  EXPECT_THROW((void)(doorgeom::gaussian_measure<S>::make({}, S(1))), doorgeom::invalid_argument);
  // Up to six ideals (the improved preset rates against all five DIN 18101 widths, §II-C).
  const auto din =
      doorgeom::gaussian_measure<S>::make({S(0.61), S(0.735), S(0.86), S(0.985), S(1.11)}, S(0.06));
  EXPECT_EQ(din.ideal_count, 5u);
  EXPECT_NEAR(doorgeom::gaussian_rate(din, S(1.11)), S(1), S(1e-6));
  EXPECT_NEAR(doorgeom::gaussian_rate(din, S(0.55)), std::exp(S(-0.5)), S(1e-4));
  EXPECT_THROW(
      (void)(doorgeom::gaussian_measure<S>::make({S(1), S(2), S(3), S(4), S(5), S(6), S(7)}, S(1))),
      doorgeom::invalid_argument);
}

TEST(rating_gaussian, uniform_combination_skips_ignored) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> r = {1.0, 0.5, nan, 0.0};
  EXPECT_NEAR(doorgeom::combine_ratings(r.begin(), r.end()), 0.5, 1e-12);
  const std::vector<double> none = {nan, nan};
  EXPECT_EQ(doorgeom::combine_ratings(none.begin(), none.end()), 0.0);
  EXPECT_EQ(doorgeom::combine_ratings(r.begin(), r.begin()), 0.0);
}

TEST(rating_gaussian, table_one_defaults) {
  const doorgeom::door_leaf_measures<double> m;
  EXPECT_EQ(m.door_width.ideal_count, 3u);
  EXPECT_DOUBLE_EQ(m.door_width.ideals[0], 0.735);
  EXPECT_DOUBLE_EQ(m.door_width.ideals[1], 0.86);
  EXPECT_DOUBLE_EQ(m.door_width.ideals[2], 0.985);
  EXPECT_DOUBLE_EQ(m.door_width.deviation, 0.06);
  EXPECT_DOUBLE_EQ(m.door_height.ideals[0], 1.9);
  EXPECT_DOUBLE_EQ(m.door_height.deviation, 0.10);
  EXPECT_TRUE(m.visible_height_ideal);
  EXPECT_DOUBLE_EQ(m.handle_width.ideals[0], 0.11);
  EXPECT_DOUBLE_EQ(m.handle_width.deviation, 0.08);
  EXPECT_DOUBLE_EQ(m.handle_height.ideals[0], 0.08);
  EXPECT_DOUBLE_EQ(m.handle_height.deviation, 0.06);
  EXPECT_DOUBLE_EQ(m.handle_floor.ideals[0], 1.05);
  EXPECT_DOUBLE_EQ(m.handle_floor.deviation, 0.01);
  EXPECT_DOUBLE_EQ(m.handle_frame.ideals[0], 0.02);
  EXPECT_DOUBLE_EQ(m.handle_frame.deviation, 0.04);
  EXPECT_DOUBLE_EQ(m.height_discrepancy.ideals[0], 0.0);
  EXPECT_DOUBLE_EQ(m.height_discrepancy.deviation, 0.04);
  EXPECT_DOUBLE_EQ(m.width_discrepancy.ideals[0], 0.0);
  EXPECT_DOUBLE_EQ(m.width_discrepancy.deviation, 0.03);
  EXPECT_STREQ(doorgeom::door_leaf_measure_names[0], "dwidth");
  EXPECT_STREQ(doorgeom::door_leaf_measure_names[7], "widthDis");
}

}  // namespace test_rating_gaussian_rating
