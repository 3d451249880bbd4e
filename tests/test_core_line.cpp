// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/line.hpp over float and double: intersections (lines and segments), parallel and
// coincident lines, zero directions, NaN/infinite input, extension of a segment to a line.
#include <gtest/gtest.h>

#include <doorgeom/core/line.hpp>

#include <cmath>
#include <limits>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_line {

template <class Scalar>
class core_line : public ::testing::Test {
 protected:
  using ln_t = doorgeom::line<Scalar>;
  using seg_t = doorgeom::segment<Scalar>;
  using v2_t = doorgeom::vec2<Scalar>;
  static Scalar tol() { return Scalar(100) * std::numeric_limits<Scalar>::epsilon(); }
};
using scalar_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(core_line, scalar_types);

TYPED_TEST(core_line, construction_and_at) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  const typename TestFixture::ln_t def;
  EXPECT_TRUE(def.point.isZero());
  EXPECT_EQ(def.direction, v2::UnitX());
  const typename TestFixture::ln_t l(v2(S(1), S(2)), v2(S(3), S(-1)));
  EXPECT_EQ(l.at(S(0)), v2(S(1), S(2)));
  EXPECT_EQ(l.at(S(2)), v2(S(7), S(0)));
  const auto t = TestFixture::ln_t::through(typename TestFixture::seg_t(S(1), S(1), S(4), S(5)));
  EXPECT_EQ(t.point, v2(S(1), S(1)));
  EXPECT_EQ(t.direction, v2(S(3), S(4)));
  const auto u = TestFixture::ln_t::through(v2(S(1), S(1)), v2(S(0), S(3)));
  EXPECT_EQ(u.direction, v2(S(-1), S(2)));
  EXPECT_EQ(u.at(S(1)), v2(S(0), S(3)));
}

TYPED_TEST(core_line, point_line_distance) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  const typename TestFixture::ln_t l(v2(S(0), S(1)), v2(S(5), S(0)));  // y = 1, non-unit direction
  EXPECT_NEAR(doorgeom::distance(v2(S(7), S(4)), l), S(3), TestFixture::tol());
  EXPECT_NEAR(doorgeom::distance(v2(S(-7), S(-1)), l), S(2), TestFixture::tol());
  const typename TestFixture::ln_t d(v2(S(0), S(0)), v2(S(1), S(1)));
  EXPECT_NEAR(doorgeom::distance(v2(S(1), S(0)), d), std::sqrt(S(0.5)), TestFixture::tol());
  // Zero direction: distance to the point.
  const typename TestFixture::ln_t z(v2(S(1), S(1)), v2(S(0), S(0)));
  EXPECT_NEAR(doorgeom::distance(v2(S(4), S(5)), z), S(5), TestFixture::tol() * 5);
  // NaN direction: also no line; the distance to its point.
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const typename TestFixture::ln_t n(v2(S(1), S(1)), v2(nan, S(0)));
  EXPECT_NEAR(doorgeom::distance(v2(S(4), S(5)), n), S(5), TestFixture::tol() * 5);
}

TYPED_TEST(core_line, line_intersection) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  using ln = typename TestFixture::ln_t;
  const ln h(v2(S(-3), S(2)), v2(S(2), S(0)));   // y = 2
  const ln v(v2(S(5), S(-1)), v2(S(0), S(-3)));  // x = 5
  const auto p = doorgeom::intersect(h, v);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), S(5), TestFixture::tol() * 10);
  EXPECT_NEAR(p->y(), S(2), TestFixture::tol() * 10);
  const auto tu = doorgeom::intersection_parameters(h, v);
  ASSERT_TRUE(tu.has_value());
  EXPECT_NEAR((*tu)[0], S(4), TestFixture::tol() * 10);   // -3 + 2 t = 5
  EXPECT_NEAR((*tu)[1], S(-1), TestFixture::tol() * 10);  // -1 - 3 u = 2
  EXPECT_NEAR((h.at((*tu)[0]) - v.at((*tu)[1])).norm(), S(0), TestFixture::tol() * 10);
  // Symmetric in the arguments.
  const auto q = doorgeom::intersect(v, h);
  ASSERT_TRUE(q.has_value());
  EXPECT_NEAR((*q - *p).norm(), S(0), TestFixture::tol() * 10);
  // Oblique lines y = x and y = -x + 4 meet at (2, 2).
  const auto r = doorgeom::intersect(ln::through(v2(S(0), S(0)), v2(S(1), S(1))),
                                     ln::through(v2(S(0), S(4)), v2(S(4), S(0))));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->x(), S(2), TestFixture::tol() * 10);
  EXPECT_NEAR(r->y(), S(2), TestFixture::tol() * 10);
}

TYPED_TEST(core_line, parallel_and_coincident_lines_have_no_intersection) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  using ln = typename TestFixture::ln_t;
  const ln a(v2(S(0), S(0)), v2(S(1), S(2)));
  EXPECT_FALSE(doorgeom::intersect(a, ln(v2(S(1), S(0)), v2(S(2), S(4)))).has_value());  // parallel
  EXPECT_FALSE(
      doorgeom::intersect(a, ln(v2(S(1), S(0)), v2(S(-3), S(-6)))).has_value());  // antiparallel
  EXPECT_FALSE(doorgeom::intersect(a, a).has_value());                            // coincident
  EXPECT_FALSE(doorgeom::intersect(a, ln(v2(S(2), S(4)), v2(S(-1), S(-2)))).has_value());
  EXPECT_FALSE(doorgeom::intersection_parameters(a, a).has_value());
  // Nearly parallel within the relative tolerance (scale-free: also for long directions).
  const S eps = doorgeom::constants<S>::tolerance() / S(10);
  EXPECT_FALSE(doorgeom::intersect(ln(v2(S(0), S(0)), v2(S(1e6), S(0))),
                                   ln(v2(S(0), S(1)), v2(S(1e6), S(1e6) * eps)))
                   .has_value());
  // Clearly not parallel at a small angle: found.
  EXPECT_TRUE(
      doorgeom::intersect(ln(v2(S(0), S(0)), v2(S(1), S(0))), ln(v2(S(0), S(1)), v2(S(1), S(1e-2))))
          .has_value());
  // Zero direction.
  EXPECT_FALSE(doorgeom::intersect(a, ln(v2(S(1), S(0)), v2(S(0), S(0)))).has_value());
}

TYPED_TEST(core_line, nan_and_infinite_directions) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  using ln = typename TestFixture::ln_t;
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  const ln a(v2(S(0), S(0)), v2(S(1), S(0)));
  EXPECT_FALSE(doorgeom::intersect(a, ln(v2(S(0), S(0)), v2(nan, S(1)))).has_value());
  EXPECT_FALSE(doorgeom::intersect(a, ln(v2(S(0), S(0)), v2(S(0), inf))).has_value());
  EXPECT_FALSE(doorgeom::intersect(a, ln(v2(S(0), S(0)), v2(inf, inf))).has_value());
  // A NaN point with a valid direction propagates NaN (the lines are not parallel).
  const auto p = doorgeom::intersect(a, ln(v2(nan, S(0)), v2(S(0), S(1))));
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(std::isnan(p->x()));
  // Segments with a NaN or infinite endpoint never intersect anything.
  using seg = typename TestFixture::seg_t;
  const seg s(S(0), S(-1), S(0), S(1));
  EXPECT_FALSE(doorgeom::intersect(s, seg(S(-1), S(0), nan, S(0))).has_value());
  EXPECT_FALSE(doorgeom::intersect(s, seg(S(-1), S(0), inf, S(0))).has_value());
  EXPECT_FALSE(doorgeom::intersect(seg(-inf, S(0), inf, S(0)), s).has_value());
}

TYPED_TEST(core_line, segment_intersection) {
  using S = TypeParam;
  using seg = typename TestFixture::seg_t;
  const seg s(S(0), S(0), S(4), S(4)), t(S(0), S(4), S(4), S(0));
  const auto p = doorgeom::intersect(s, t);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), S(2), TestFixture::tol() * 10);
  EXPECT_NEAR(p->y(), S(2), TestFixture::tol() * 10);
  // Lines cross but outside the segments.
  EXPECT_FALSE(doorgeom::intersect(seg(S(0), S(0), S(1), S(1)), t).has_value());
  EXPECT_FALSE(doorgeom::intersect(t, seg(S(0), S(0), S(1), S(1))).has_value());
  // T-junction at an endpoint counts (parameters in the closed [0, 1]).
  const auto e = doorgeom::intersect(seg(S(0), S(0), S(2), S(0)), seg(S(2), S(-1), S(2), S(1)));
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->x(), S(2), TestFixture::tol() * 10);
  // Shared endpoint.
  const auto c = doorgeom::intersect(seg(S(0), S(0), S(1), S(0)), seg(S(1), S(0), S(1), S(5)));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR((*c - doorgeom::vec2<S>(S(1), S(0))).norm(), S(0), TestFixture::tol() * 10);
  // Parallel / overlapping collinear segments: no single point.
  EXPECT_FALSE(
      doorgeom::intersect(seg(S(0), S(0), S(2), S(0)), seg(S(1), S(0), S(3), S(0))).has_value());
  EXPECT_FALSE(
      doorgeom::intersect(seg(S(0), S(0), S(2), S(0)), seg(S(0), S(1), S(2), S(1))).has_value());
  // Zero-length segments.
  EXPECT_FALSE(doorgeom::intersect(seg(S(1), S(1), S(1), S(1)), t).has_value());
  EXPECT_FALSE(doorgeom::intersect(t, seg(S(2), S(2), S(2), S(2))).has_value());
}

TYPED_TEST(core_line, segment_intersection_scale_invariant) {
  using S = TypeParam;
  using seg = typename TestFixture::seg_t;
  for (const S k : {S(1e-6), S(1e6)}) {
    const auto p = doorgeom::intersect(seg(S(0), S(0), S(4) * k, S(4) * k),
                                       seg(S(0), S(3) * k, S(3) * k, S(0)));
    ASSERT_TRUE(p.has_value()) << "scale " << k;
    EXPECT_NEAR(p->x() / k, S(1.5), TestFixture::tol() * 10);
    EXPECT_NEAR(p->y() / k, S(1.5), TestFixture::tol() * 10);
  }
}

TYPED_TEST(core_line, extend_to_moves_the_nearer_endpoint) {
  using S = TypeParam;
  using v2 = typename TestFixture::v2_t;
  using seg = typename TestFixture::seg_t;
  using ln = typename TestFixture::ln_t;
  // A head line that stops short of a vertical line x = 10 is extended to meet it (paper 1, Alg.
  // 2).
  const seg head(S(2), S(1), S(7), S(1));
  const ln right(v2(S(10), S(0)), v2(S(0), S(1)));
  const auto e = doorgeom::extend_to(head, right);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->a, head.a);
  EXPECT_NEAR(e->b.x(), S(10), TestFixture::tol() * 10);
  EXPECT_NEAR(e->b.y(), S(1), TestFixture::tol() * 10);
  // ...and to the left line x = 0: the a endpoint moves.
  const auto f = doorgeom::extend_to(head, ln(v2(S(0), S(5)), v2(S(0), S(-2))));
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->a.x(), S(0), TestFixture::tol() * 10);
  EXPECT_EQ(f->b, head.b);
  // A segment crossing the line is trimmed at it.
  const auto g = doorgeom::extend_to(seg(S(7), S(1), S(12), S(1)), right);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->b.x(), S(10), TestFixture::tol() * 10);
  EXPECT_EQ(g->a.x(), S(7));
  // Oblique.
  const auto o =
      doorgeom::extend_to(seg(S(0), S(0), S(1), S(1)), ln(v2(S(0), S(3)), v2(S(1), S(0))));
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR((o->b - v2(S(3), S(3))).norm(), S(0), TestFixture::tol() * 10);
  // Parallel or degenerate: empty.
  EXPECT_FALSE(doorgeom::extend_to(head, ln(v2(S(0), S(5)), v2(S(1), S(0)))).has_value());
  EXPECT_FALSE(
      doorgeom::extend_to(head, ln(v2(S(2), S(1)), v2(S(1), S(0)))).has_value());  // coincident
  EXPECT_FALSE(doorgeom::extend_to(seg(S(1), S(1), S(1), S(1)), right).has_value());
  EXPECT_FALSE(
      doorgeom::extend_to(seg(S(1), S(1), std::numeric_limits<S>::quiet_NaN(), S(1)), right)
          .has_value());
}

}  // namespace test_core_line
