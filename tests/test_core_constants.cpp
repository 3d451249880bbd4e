// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/constants.hpp and types.hpp: constants per scalar, angle conversions, cross2 and
// all_finite.
#include <gtest/gtest.h>

#include <doorgeom/core/constants.hpp>
#include <doorgeom/core/types.hpp>

#include <cmath>
#include <limits>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_constants {

template <class Scalar>
class core_constants : public ::testing::Test {};
using scalar_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(core_constants, scalar_types);

TYPED_TEST(core_constants, values) {
  using S = TypeParam;
  using c = doorgeom::constants<S>;
  EXPECT_EQ(c::pi(), S(3.141592653589793238462643383279502884L));
  EXPECT_EQ(c::pi(), static_cast<S>(std::acos(-1.0L)));
  EXPECT_EQ(c::two_pi(), S(2) * c::pi());
  EXPECT_EQ(c::half_pi(), c::pi() / S(2));
  EXPECT_NEAR(c::deg_to_rad() * S(180), c::pi(), std::numeric_limits<S>::epsilon() * 4);
  EXPECT_NEAR(c::rad_to_deg() * c::pi(), S(180), S(180) * std::numeric_limits<S>::epsilon() * 4);
  EXPECT_EQ(c::tolerance(), S(1000) * std::numeric_limits<S>::epsilon());
  EXPECT_GT(c::tolerance(), S(0));
  EXPECT_LT(c::tolerance(), S(1e-3));
  EXPECT_TRUE(std::isnan(c::nan()));
  EXPECT_TRUE(std::isinf(c::infinity()));
  EXPECT_GT(c::infinity(), S(0));
  static_assert(c::pi() > S(3), "constexpr");
}

TYPED_TEST(core_constants, angle_conversions) {
  using S = TypeParam;
  const S eps = std::numeric_limits<S>::epsilon() * 8;
  EXPECT_NEAR(doorgeom::deg2rad(S(90)), doorgeom::constants<S>::half_pi(), eps);
  EXPECT_NEAR(doorgeom::deg2rad(S(-45)), -doorgeom::constants<S>::pi() / S(4), eps);
  EXPECT_NEAR(doorgeom::rad2deg(doorgeom::constants<S>::pi()), S(180), S(180) * eps);
  EXPECT_NEAR(doorgeom::rad2deg(doorgeom::deg2rad(S(37.5))), S(37.5), S(37.5) * eps);
  EXPECT_EQ(doorgeom::deg2rad(S(0)), S(0));
  EXPECT_TRUE(std::isnan(doorgeom::deg2rad(doorgeom::constants<S>::nan())));
}

TYPED_TEST(core_constants, cross2_and_all_finite) {
  using S = TypeParam;
  using v2 = doorgeom::vec2<S>;
  EXPECT_EQ(doorgeom::cross2(v2(S(1), S(0)), v2(S(0), S(1))), S(1));  // counter-clockwise, y up
  EXPECT_EQ(doorgeom::cross2(v2(S(0), S(1)), v2(S(1), S(0))), S(-1));
  EXPECT_EQ(doorgeom::cross2(v2(S(2), S(3)), v2(S(4), S(6))), S(0));  // parallel
  EXPECT_EQ(doorgeom::cross2(v2(S(2), S(3)), v2(S(5), S(-1))), S(-17));
  EXPECT_TRUE(doorgeom::all_finite(v2(S(1), S(2))));
  EXPECT_FALSE(doorgeom::all_finite(v2(doorgeom::constants<S>::nan(), S(2))));
  EXPECT_FALSE(doorgeom::all_finite(v2(S(1), -doorgeom::constants<S>::infinity())));
  EXPECT_TRUE(doorgeom::all_finite(doorgeom::vec3<S>(S(1), S(2), std::numeric_limits<S>::max())));
  EXPECT_FALSE(doorgeom::all_finite(doorgeom::vec3<S>(S(1), S(2), doorgeom::constants<S>::nan())));
  EXPECT_TRUE(doorgeom::all_finite(Eigen::Matrix<S, Eigen::Dynamic, 1>(0)));  // empty: vacuously
  EXPECT_TRUE(doorgeom::all_finite(doorgeom::mat3<S>::Identity()));
  // The float overflow of a huge double is not at stake: all_finite tests the stored values.
  EXPECT_TRUE(doorgeom::all_finite(Eigen::Vector2d(1e300, -1e300)));
}

}  // namespace test_core_constants
