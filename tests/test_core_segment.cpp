// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/segment.hpp over float and double: every measure on hand-computed cases, plus the
// documented behaviour on degenerate data (zero length, NaN, infinity, tiny and huge scales).
#include <gtest/gtest.h>

#include <doorgeom/core/segment.hpp>

#include <cmath>
#include <limits>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_segment {

template <class Scalar>
class core_segment : public ::testing::Test {
 protected:
  using seg_t = doorgeom::segment<Scalar>;
  using v2_t = doorgeom::vec2<Scalar>;
  static Scalar tol() { return Scalar(100) * std::numeric_limits<Scalar>::epsilon(); }
  static Scalar pi() { return doorgeom::constants<Scalar>::pi(); }
  static Scalar nan() { return std::numeric_limits<Scalar>::quiet_NaN(); }
  static Scalar inf() { return std::numeric_limits<Scalar>::infinity(); }
};
using scalar_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(core_segment, scalar_types);

TYPED_TEST(core_segment, construction_and_cast) {
  using S = TypeParam;
  const typename TestFixture::seg_t s(S(1), S(2), S(3), S(4));
  EXPECT_EQ(s.a, typename TestFixture::v2_t(S(1), S(2)));
  EXPECT_EQ(s.b, typename TestFixture::v2_t(S(3), S(4)));
  const typename TestFixture::seg_t z;
  EXPECT_TRUE(z.a.isZero());
  EXPECT_TRUE(z.b.isZero());
  const auto d = s.template cast<double>();
  EXPECT_EQ(d.b.y(), 4.0);
  const doorgeom::segment<S> t(s.a, s.b);
  EXPECT_EQ(t.a, s.a);
  static_assert(std::is_same<typename TestFixture::seg_t::scalar, S>::value, "");
}

TYPED_TEST(core_segment, length_direction_midpoint) {
  using S = TypeParam;
  const typename TestFixture::seg_t s(S(1), S(1), S(4), S(5));  // 3-4-5
  EXPECT_NEAR(doorgeom::length(s), S(5), TestFixture::tol());
  EXPECT_NEAR(doorgeom::squared_length(s), S(25), S(25) * TestFixture::tol());
  const auto d = doorgeom::direction(s);
  EXPECT_NEAR(d.x(), S(0.6), TestFixture::tol());
  EXPECT_NEAR(d.y(), S(0.8), TestFixture::tol());
  EXPECT_NEAR(d.norm(), S(1), TestFixture::tol());
  const auto m = doorgeom::midpoint(s);
  EXPECT_EQ(m, typename TestFixture::v2_t(S(2.5), S(3)));
  EXPECT_FALSE(doorgeom::is_degenerate(s));
  // Reversed segment: same length, opposite direction, same midpoint.
  const typename TestFixture::seg_t r(s.b, s.a);
  EXPECT_NEAR(doorgeom::length(r), S(5), TestFixture::tol());
  EXPECT_NEAR(doorgeom::direction(r).x(), S(-0.6), TestFixture::tol());
  EXPECT_EQ(doorgeom::midpoint(r), m);
}

TYPED_TEST(core_segment, zero_length_segment) {
  using S = TypeParam;
  const typename TestFixture::seg_t z(S(2), S(3), S(2), S(3));
  const typename TestFixture::seg_t h(S(0), S(0), S(10), S(0));
  EXPECT_TRUE(doorgeom::is_degenerate(z));
  EXPECT_EQ(doorgeom::length(z), S(0));
  EXPECT_TRUE(doorgeom::direction(z).isZero());
  EXPECT_EQ(doorgeom::midpoint(z), z.a);
  EXPECT_TRUE(std::isnan(doorgeom::angle(z)));
  EXPECT_TRUE(std::isnan(doorgeom::angle_to_horizontal(z)));
  EXPECT_TRUE(std::isnan(doorgeom::angle_to_vertical(z)));
  EXPECT_TRUE(std::isnan(doorgeom::angle_between(z, h)));
  EXPECT_TRUE(std::isnan(doorgeom::angle_between(h, z)));
  // Distances fall back to the single point.
  EXPECT_NEAR(doorgeom::distance_to_line(typename TestFixture::v2_t(S(5), S(7)), z), S(5),
              TestFixture::tol() * 5);
  EXPECT_NEAR(doorgeom::distance_to_segment(typename TestFixture::v2_t(S(5), S(7)), z), S(5),
              TestFixture::tol() * 5);
  // Never collinear, not even with itself.
  EXPECT_FALSE(doorgeom::collinear(z, z, S(1), S(1)));
  EXPECT_FALSE(doorgeom::collinear(z, h, S(1), S(100)));
  // Overlap of a point with a segment it lies on: zero length shared.
  EXPECT_NEAR(doorgeom::overlap_along(z, h, typename TestFixture::v2_t(S(1), S(0))), S(0),
              TestFixture::tol());
}

TYPED_TEST(core_segment, tiny_segments_keep_their_direction) {
  using S = TypeParam;
  // Scale-free degeneracy: a 1e-9 px segment still has a direction.
  const typename TestFixture::seg_t s(S(1), S(1), S(1) + S(0), S(1) + S(1e-6));
  EXPECT_FALSE(doorgeom::is_degenerate(s));
  const typename TestFixture::seg_t t(S(0), S(0), S(0), S(1e-9));
  EXPECT_FALSE(doorgeom::is_degenerate(t));
  EXPECT_NEAR(doorgeom::angle(t), TestFixture::pi() / 2, TestFixture::tol());
  EXPECT_NEAR(doorgeom::direction(t).y(), S(1), TestFixture::tol());
}

TYPED_TEST(core_segment, nan_and_infinite_coordinates) {
  using S = TypeParam;
  const S nan = TestFixture::nan(), inf = TestFixture::inf();
  const typename TestFixture::seg_t n(S(0), S(0), nan, S(1));
  const typename TestFixture::seg_t h(S(0), S(0), S(10), S(0));
  EXPECT_TRUE(doorgeom::is_degenerate(n));
  EXPECT_TRUE(doorgeom::direction(n).isZero());
  EXPECT_TRUE(std::isnan(doorgeom::angle(n)));
  EXPECT_TRUE(std::isnan(doorgeom::angle_between(n, h)));
  EXPECT_TRUE(std::isnan(doorgeom::length(n)));
  EXPECT_FALSE(doorgeom::collinear(n, h, S(3), S(1e9)));
  EXPECT_TRUE(std::isnan(doorgeom::distance_to_segment(typename TestFixture::v2_t(nan, S(0)), h)));
  EXPECT_TRUE(std::isnan(doorgeom::distance_to_line(typename TestFixture::v2_t(nan, S(0)), h)));
  // NaN propagates whatever the endpoint order (std::min alone would drop it in some orders).
  const typename TestFixture::seg_t nr(n.b, n.a);
  EXPECT_TRUE(std::isnan(doorgeom::endpoint_distances(n, h)[2]));
  EXPECT_TRUE(std::isnan(doorgeom::min_endpoint_distance(n, h)));
  EXPECT_TRUE(std::isnan(doorgeom::min_endpoint_distance(nr, h)));
  EXPECT_TRUE(std::isnan(doorgeom::min_endpoint_distance(h, n)));
  EXPECT_TRUE(std::isnan(doorgeom::min_endpoint_distance(h, nr)));
  const typename TestFixture::v2_t x(S(1), S(0));
  EXPECT_TRUE(std::isnan(doorgeom::projection_interval(n, x)[0]));
  EXPECT_TRUE(std::isnan(doorgeom::projection_interval(nr, x)[1]));
  EXPECT_TRUE(std::isnan(doorgeom::overlap_along(n, h, x)));
  EXPECT_TRUE(std::isnan(doorgeom::overlap_along(h, n, x)));
  EXPECT_TRUE(std::isnan(doorgeom::overlap_along(h, nr, x)));
  EXPECT_TRUE(std::isnan(doorgeom::overlap_along(nr, h, x)));
  // An infinitely long segment is not degenerate and has an infinite length.
  const typename TestFixture::seg_t i(S(0), S(0), inf, S(0));
  EXPECT_FALSE(doorgeom::is_degenerate(i));
  EXPECT_TRUE(std::isinf(doorgeom::length(i)));
  // Huge but finite coordinates (squared length still representable in float).
  const typename TestFixture::seg_t big(S(0), S(0), S(1e15), S(0));
  EXPECT_NEAR(doorgeom::distance_to_line(typename TestFixture::v2_t(S(3), S(4)), big), S(4),
              S(4) * TestFixture::tol());
}

TYPED_TEST(core_segment, angles_in_image_axes) {
  using S = TypeParam;
  using seg = typename TestFixture::seg_t;
  const S pi = TestFixture::pi(), tol = TestFixture::tol() * 10;
  EXPECT_NEAR(doorgeom::angle(seg(S(0), S(0), S(1), S(0))), S(0), tol);
  EXPECT_NEAR(doorgeom::angle(seg(S(1), S(0), S(0), S(0))), S(0), tol);  // undirected
  EXPECT_NEAR(doorgeom::angle(seg(S(0), S(0), S(1), S(1))), pi / 4, tol);
  EXPECT_NEAR(doorgeom::angle(seg(S(1), S(1), S(0), S(0))), pi / 4, tol);
  EXPECT_NEAR(doorgeom::angle(seg(S(0), S(0), S(-1), S(1))), 3 * pi / 4, tol);
  EXPECT_NEAR(doorgeom::angle(seg(S(0), S(0), S(1), S(-1))), 3 * pi / 4, tol);
  EXPECT_NEAR(doorgeom::angle(seg(S(0), S(0), S(0), S(-2))), pi / 2, tol);
  // Directions just below the negative x axis wrap into [0, pi), never to pi.
  for (const S eps : {S(1e-3), S(1e-7), S(0)}) {
    const S a = doorgeom::angle(seg(S(0), S(0), S(-1), -eps));
    EXPECT_GE(a, S(0));
    EXPECT_LT(a, pi);
  }
  EXPECT_EQ(doorgeom::angle(seg(S(0), S(0), S(-1), S(-0.0))), S(0));

  EXPECT_NEAR(doorgeom::angle_to_horizontal(seg(S(0), S(0), S(5), S(0))), S(0), tol);
  EXPECT_NEAR(doorgeom::angle_to_horizontal(seg(S(0), S(0), S(0), S(5))), pi / 2, tol);
  EXPECT_NEAR(doorgeom::angle_to_horizontal(seg(S(0), S(0), S(-1), S(1))), pi / 4, tol);
  EXPECT_NEAR(doorgeom::angle_to_horizontal(seg(S(3), S(0), S(0), std::sqrt(S(3)))), pi / 6, tol);
  EXPECT_NEAR(doorgeom::angle_to_vertical(seg(S(0), S(0), S(0), S(5))), S(0), tol);
  EXPECT_NEAR(doorgeom::angle_to_vertical(seg(S(0), S(0), S(5), S(0))), pi / 2, tol);
  EXPECT_NEAR(doorgeom::angle_to_vertical(seg(S(0), S(0), S(1), std::sqrt(S(3)))), pi / 6, tol);
}

TYPED_TEST(core_segment, angle_between_is_orientation_free) {
  using S = TypeParam;
  using seg = typename TestFixture::seg_t;
  const S pi = TestFixture::pi(), tol = TestFixture::tol() * 10;
  const seg h(S(0), S(0), S(1), S(0)), v(S(5), S(5), S(5), S(9)), d(S(0), S(0), S(1), S(1));
  EXPECT_NEAR(doorgeom::angle_between(h, v), pi / 2, tol);
  EXPECT_NEAR(doorgeom::angle_between(v, h), pi / 2, tol);
  EXPECT_NEAR(doorgeom::angle_between(h, d), pi / 4, tol);
  EXPECT_NEAR(doorgeom::angle_between(h, seg(d.b, d.a)), pi / 4, tol);
  EXPECT_NEAR(doorgeom::angle_between(h, seg(S(0), S(0), S(-1), S(1))), pi / 4, tol);  // 135 deg
  EXPECT_NEAR(doorgeom::angle_between(h, seg(S(9), S(1), S(-3), S(1))), S(0), tol);  // antiparallel
  // Accurate for tiny angles (atan2 form): 1e-6 rad, not lost to acos rounding.
  const S small = S(1e-6);
  EXPECT_NEAR(doorgeom::angle_between(h, seg(S(0), S(0), std::cos(small), std::sin(small))), small,
              small * S(1e-3));
}

TYPED_TEST(core_segment, point_distances) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  const S tol = TestFixture::tol() * 10;
  const typename TestFixture::seg_t s(S(0), S(0), S(4), S(0));
  EXPECT_NEAR(doorgeom::distance_to_line(v2(S(2), S(3)), s), S(3), tol);
  EXPECT_NEAR(doorgeom::distance_to_line(v2(S(10), S(-3)), s), S(3), tol);  // beyond the end
  EXPECT_NEAR(doorgeom::distance_to_segment(v2(S(2), S(3)), s), S(3), tol);
  EXPECT_NEAR(doorgeom::distance_to_segment(v2(S(10), S(-3)), s), std::sqrt(S(36 + 9)), tol);
  EXPECT_NEAR(doorgeom::distance_to_segment(v2(S(-3), S(4)), s), S(5), tol);
  EXPECT_NEAR(doorgeom::distance_to_segment(v2(S(1), S(0)), s), S(0), tol);
  // Oblique: distance from the origin to the line x + y = 2 is sqrt(2).
  const typename TestFixture::seg_t o(S(2), S(0), S(0), S(2));
  EXPECT_NEAR(doorgeom::distance_to_line(v2(S(0), S(0)), o), std::sqrt(S(2)), tol);
  EXPECT_NEAR(doorgeom::distance_to_segment(v2(S(0), S(0)), o), std::sqrt(S(2)), tol);
  EXPECT_NEAR(doorgeom::distance_to_segment(v2(S(3), S(-1)), o), std::sqrt(S(2)), tol);
}

TYPED_TEST(core_segment, distances_scale_with_coordinates) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  for (const S k : {S(1e-6), S(1e6)}) {
    const typename TestFixture::seg_t s(S(0), S(0), S(4) * k, S(0));
    EXPECT_NEAR(doorgeom::distance_to_line(v2(S(2) * k, S(3) * k), s) / k, S(3),
                TestFixture::tol() * 30);
    EXPECT_NEAR(doorgeom::distance_to_segment(v2(S(-3) * k, S(4) * k), s) / k, S(5),
                TestFixture::tol() * 30);
  }
}

TYPED_TEST(core_segment, endpoint_distances_in_order) {
  using S = TypeParam;
  const typename TestFixture::seg_t s(S(0), S(0), S(1), S(0)), t(S(4), S(4), S(1), S(1));
  const auto d = doorgeom::endpoint_distances(s, t);
  const S tol = TestFixture::tol() * 10;
  EXPECT_NEAR(d[0], std::sqrt(S(32)), tol);  // s.a - t.a
  EXPECT_NEAR(d[1], std::sqrt(S(2)), tol);   // s.a - t.b
  EXPECT_NEAR(d[2], S(5), tol);              // s.b - t.a
  EXPECT_NEAR(d[3], S(1), tol);              // s.b - t.b
  EXPECT_NEAR(doorgeom::min_endpoint_distance(s, t), S(1), tol);
  EXPECT_NEAR(doorgeom::min_endpoint_distance(t, s), S(1), tol);
  EXPECT_EQ(doorgeom::min_endpoint_distance(s, s), S(0));
}

TYPED_TEST(core_segment, projection_interval_and_overlap) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  const S tol = TestFixture::tol() * 10;
  const typename TestFixture::seg_t s(S(3), S(1), S(0), S(1));
  const auto i = doorgeom::projection_interval(s, v2(S(1), S(0)));
  EXPECT_EQ(i[0], S(0));
  EXPECT_EQ(i[1], S(3));
  const auto j = doorgeom::projection_interval(s, v2(S(2), S(0)));  // in units of |dir|
  EXPECT_EQ(j[1], S(6));
  const typename TestFixture::seg_t t(S(2), S(5), S(7), S(5));
  const v2 x(S(1), S(0));
  EXPECT_NEAR(doorgeom::overlap_along(s, t, x), S(1), tol);
  EXPECT_NEAR(doorgeom::overlap_along(t, s, x), S(1), tol);
  const typename TestFixture::seg_t u(S(5), S(0), S(6), S(0));
  EXPECT_NEAR(doorgeom::overlap_along(s, u, x), S(-2), tol);  // gap of 2
  const typename TestFixture::seg_t inner(S(1), S(9), S(2), S(9));
  EXPECT_NEAR(doorgeom::overlap_along(s, inner, x), S(1), tol);  // nested: inner length
  // Along y every horizontal segment projects to a point.
  EXPECT_NEAR(doorgeom::overlap_along(s, t, v2(S(0), S(1))), S(-4), tol);
  // Along the diagonal.
  const S r = std::sqrt(S(0.5));
  EXPECT_NEAR(
      doorgeom::overlap_along(typename TestFixture::seg_t(S(0), S(0), S(2), S(2)),
                              typename TestFixture::seg_t(S(1), S(1), S(3), S(3)), v2(r, r)),
      std::sqrt(S(2)), tol);
}

TYPED_TEST(core_segment, collinearity) {
  using S = TypeParam;
  using seg = typename TestFixture::seg_t;
  const seg s(S(0), S(0), S(10), S(0));
  const S deg = doorgeom::constants<S>::deg_to_rad();
  EXPECT_TRUE(doorgeom::collinear(s, seg(S(12), S(0.1), S(20), S(0.2)), S(2) * deg, S(0.5)));
  EXPECT_TRUE(
      doorgeom::collinear(s, seg(S(20), S(0), S(12), S(0)), S(0), S(0)));  // exact, reversed
  EXPECT_TRUE(doorgeom::collinear(s, s, S(0), S(0)));
  // Parallel but offset: distance fails.
  EXPECT_FALSE(doorgeom::collinear(s, seg(S(0), S(3), S(10), S(3)), S(2) * deg, S(0.5)));
  // On the line but rotated: angle fails.
  EXPECT_FALSE(doorgeom::collinear(s, seg(S(5), S(0), S(6), S(1)), S(2) * deg, S(5)));
  // Symmetric: the short segment's line is checked too (s's endpoints are far from t's line).
  const seg t(S(4), S(0), S(5), S(0.05));  // 2.9 degrees; s's far endpoint is 0.3 off t's line
  EXPECT_FALSE(doorgeom::collinear(s, t, S(3) * deg, S(0.1)));
  EXPECT_FALSE(doorgeom::collinear(t, s, S(3) * deg, S(0.1)));
  EXPECT_FALSE(doorgeom::collinear(s, seg(S(0), S(0), S(10), S(0)), S(-1), S(1)));
}

}  // namespace test_core_segment
