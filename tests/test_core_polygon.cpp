// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/polygon.hpp over float and double: areas, convexity, containment, hulls, corner
// ordering (bow-ties), convex clipping, IoU (identical 1, disjoint 0, nested, scale and translation
// invariance near 1e-6 and 1e6) and the exact union area, checked against hand values, against
// inclusion-exclusion over convex intersections, and against a fine scanline raster.
#include <gtest/gtest.h>

#include <doorgeom/core/polygon.hpp>
#include <doorgeom/core/random.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_polygon {

template <class S>
using poly = doorgeom::polygon<S>;
template <class S>
using quad = doorgeom::quad<S>;
template <class S>
using v2 = doorgeom::vec2<S>;

template <class S>
poly<S> rect(double x0, double y0, double x1, double y1) {
  return {v2<S>(S(x0), S(y0)), v2<S>(S(x1), S(y0)), v2<S>(S(x1), S(y1)), v2<S>(S(x0), S(y1))};
}
template <class S>
poly<S> reversed(poly<S> p) {
  std::reverse(p.begin(), p.end());
  return p;
}
template <class S>
quad<S> to_quad(const poly<S>& p) {
  return {p[0], p[1], p[2], p[3]};
}
template <class S, class In>
poly<S> transformed(const poly<In>& p, double k, double ox, double oy) {
  poly<S> out;
  for (const auto& v : p) out.emplace_back(S(double(v.x()) * k + ox), S(double(v.y()) * k + oy));
  return out;
}

// A random convex polygon: m points on a jittered ellipse at sorted angles (always in convex
// position), counter-clockwise in a y-up frame.
template <class S>
poly<S> random_convex(doorgeom::random_engine& rng, std::size_t m, double spread = 1.0) {
  const double cx = rng.uniform(-spread, spread), cy = rng.uniform(-spread, spread);
  const double rx = rng.uniform(0.1, 1.0) * spread, ry = rng.uniform(0.1, 1.0) * spread;
  const double rot = rng.uniform(0.0, 6.283185307179586);
  std::vector<double> ang(m);
  for (double& a : ang) a = rng.uniform(0.0, 6.283185307179586);
  std::sort(ang.begin(), ang.end());
  poly<S> p;
  for (const double a : ang) {
    const double x = rx * std::cos(a), y = ry * std::sin(a);
    p.emplace_back(S(cx + x * std::cos(rot) - y * std::sin(rot)),
                   S(cy + x * std::sin(rot) + y * std::cos(rot)));
  }
  return p;
}

// Union area by inclusion-exclusion over convex intersections (a different algorithm:
// Sutherland-Hodgman clipping instead of boundary integration), in double.
double union_by_inclusion_exclusion(const std::vector<poly<double>>& ps) {
  const std::size_t n = ps.size();
  double total = 0;
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    poly<double> acc;
    bool first = true;
    int bits = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(mask & (1u << i))) continue;
      ++bits;
      acc = first ? ps[i] : doorgeom::intersect_convex(acc, ps[i]);
      first = false;
    }
    total += (bits % 2 ? 1 : -1) * doorgeom::area(acc);
  }
  return total;
}

// Union area by scanlines: the union's exact cross-section length at the centre of each of `rows`
// horizontal strips of [y0, y1], times the strip height (a fine raster in y, exact in x).
template <class S>
double union_by_scanlines(const std::vector<poly<S>>& ps, double y0, double y1, int rows) {
  const double h = (y1 - y0) / rows;
  std::vector<std::pair<double, double>> iv;
  double total = 0;
  for (int j = 0; j < rows; ++j) {
    const double y = y0 + (j + 0.5) * h;
    iv.clear();
    for (const auto& p : ps) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t e = 0; e < p.size(); ++e) {
        const double ax = double(p[e].x()), ay = double(p[e].y());
        const double bx = double(p[(e + 1) % p.size()].x()), by = double(p[(e + 1) % p.size()].y());
        if ((ay <= y && y < by) || (by <= y && y < ay)) {
          const double x = ax + (y - ay) / (by - ay) * (bx - ax);
          lo = std::min(lo, x);
          hi = std::max(hi, x);
        }
      }
      if (lo < hi) iv.emplace_back(lo, hi);
    }
    std::sort(iv.begin(), iv.end());
    double end = -std::numeric_limits<double>::infinity();
    for (const auto& r : iv) {
      if (r.second <= end) continue;
      total += (r.second - std::max(r.first, end)) * h;
      end = r.second;
    }
  }
  return total;
}

template <class Scalar>
class core_polygon : public ::testing::Test {
 protected:
  static Scalar tol() { return Scalar(64) * std::numeric_limits<Scalar>::epsilon(); }
  static Scalar nan() { return std::numeric_limits<Scalar>::quiet_NaN(); }
  static Scalar inf() { return std::numeric_limits<Scalar>::infinity(); }
  // Loose tolerance for results of long computations (random polygons, scaled inputs).
  static double loose() { return std::is_same<Scalar, float>::value ? 2e-4 : 1e-10; }
};
using scalar_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(core_polygon, scalar_types);

// --- area, signed_area --------------------------------------------------------------------------

TYPED_TEST(core_polygon, signed_area_and_area) {
  using S = TypeParam;
  const poly<S> sq = rect<S>(0, 0, 2, 3);
  EXPECT_NEAR(doorgeom::signed_area(sq), S(6), TestFixture::tol());
  EXPECT_NEAR(doorgeom::signed_area(reversed(sq)), S(-6), TestFixture::tol());
  EXPECT_NEAR(doorgeom::area(reversed(sq)), S(6), TestFixture::tol());
  const poly<S> tri{v2<S>(S(0), S(0)), v2<S>(S(4), S(0)), v2<S>(S(0), S(3))};
  EXPECT_NEAR(doorgeom::area(tri), S(6), TestFixture::tol());
  // std::array overloads.
  const quad<S> q = to_quad(sq);
  EXPECT_NEAR(doorgeom::signed_area(q), S(6), TestFixture::tol());
  const std::array<v2<S>, 3> t3{tri[0], tri[2], tri[1]};
  EXPECT_NEAR(doorgeom::signed_area(t3), S(-6), TestFixture::tol());
  EXPECT_NEAR(doorgeom::area(t3), S(6), TestFixture::tol());
  // Degenerate.
  EXPECT_EQ(doorgeom::area(poly<S>{}), S(0));
  EXPECT_EQ(doorgeom::area(poly<S>{v2<S>(S(1), S(1)), v2<S>(S(2), S(2))}), S(0));
  EXPECT_EQ(doorgeom::area(poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(1)), v2<S>(S(3), S(3))}), S(0));
  // Bow-tie corner order: the shoelace formula cancels the two lobes (hence order_quad).
  const quad<S> bow{v2<S>(S(0), S(0)), v2<S>(S(1), S(1)), v2<S>(S(1), S(0)), v2<S>(S(0), S(1))};
  EXPECT_NEAR(doorgeom::area(bow), S(0), TestFixture::tol());
}

TYPED_TEST(core_polygon, area_far_from_origin_and_tiny) {
  using S = TypeParam;
  // Computed relative to the first vertex: a unit square at 1e6 keeps its area exactly in double
  // and to float's resolution (0.0625 at 1e6) in float.
  const poly<S> far = rect<S>(1e6, 1e6, 1e6 + 1, 1e6 + 1);
  const S far_tol = std::is_same<S, float>::value ? S(0) : TestFixture::tol();
  EXPECT_NEAR(doorgeom::area(far), S(1), far_tol);
  const poly<S> tiny = rect<S>(1e-6, 1e-6, 3e-6, 2e-6);
  EXPECT_NEAR(doorgeom::area(tiny) / S(2e-12), S(1), TestFixture::tol() * 4);
}

// --- is_convex ----------------------------------------------------------------------------------

TYPED_TEST(core_polygon, is_convex_cases) {
  using S = TypeParam;
  EXPECT_TRUE(doorgeom::is_convex(rect<S>(0, 0, 1, 1)));
  EXPECT_TRUE(doorgeom::is_convex(reversed(rect<S>(0, 0, 1, 1))));
  // A collinear vertex on an edge is allowed.
  EXPECT_TRUE(doorgeom::is_convex(poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(S(2), S(0)),
                                          v2<S>(S(2), S(2)), v2<S>(S(0), S(2))}));
  // Concave L.
  EXPECT_FALSE(
      doorgeom::is_convex(poly<S>{v2<S>(S(0), S(0)), v2<S>(S(2), S(0)), v2<S>(S(2), S(1)),
                                  v2<S>(S(1), S(1)), v2<S>(S(1), S(2)), v2<S>(S(0), S(2))}));
  // Bow-tie order.
  EXPECT_FALSE(doorgeom::is_convex(
      poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(1)), v2<S>(S(1), S(0)), v2<S>(S(0), S(1))}));
  // Pentagram: every turn has the same sign, but the boundary winds twice.
  poly<S> star;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * 3.141592653589793 * (2 * i % 5) / 5;
    star.emplace_back(S(std::cos(a)), S(std::sin(a)));
  }
  EXPECT_FALSE(doorgeom::is_convex(star));
  EXPECT_FALSE(doorgeom::is_convex(reversed(star)));
  // Spike that doubles back along an edge.
  EXPECT_FALSE(doorgeom::is_convex(
      poly<S>{v2<S>(S(0), S(0)), v2<S>(S(2), S(0)), v2<S>(S(1), S(0)), v2<S>(S(1), S(1))}));
  // No area.
  EXPECT_FALSE(doorgeom::is_convex(poly<S>{}));
  EXPECT_FALSE(doorgeom::is_convex(poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(0))}));
  EXPECT_FALSE(
      doorgeom::is_convex(poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(S(3), S(0))}));
  EXPECT_FALSE(doorgeom::is_convex(poly<S>(3, v2<S>(S(1), S(1)))));
  EXPECT_FALSE(doorgeom::is_convex(
      poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(TestFixture::nan(), S(1))}));
  // Random convex polygons are convex.
  doorgeom::random_engine rng(41);
  for (int i = 0; i < 200; ++i) {
    const auto p = random_convex<S>(rng, 3 + rng.uniform_index(4));
    S shortest = std::numeric_limits<S>::max();
    for (std::size_t e = 0; e < p.size(); ++e)
      shortest = std::min(shortest, (p[(e + 1) % p.size()] - p[e]).norm());
    if (shortest > S(1e-2)) {
      EXPECT_TRUE(doorgeom::is_convex(p)) << "polygon " << i;
    }
  }
}

// --- contains -----------------------------------------------------------------------------------

TYPED_TEST(core_polygon, contains_cases) {
  using S = TypeParam;
  for (const poly<S>& p : {rect<S>(0, 0, 2, 1), reversed(rect<S>(0, 0, 2, 1))}) {
    EXPECT_TRUE(doorgeom::contains(p, v2<S>(S(1), S(0.5))));
    EXPECT_TRUE(doorgeom::contains(p, v2<S>(S(0), S(0))));    // vertex
    EXPECT_TRUE(doorgeom::contains(p, v2<S>(S(2), S(0.3))));  // edge
    EXPECT_FALSE(doorgeom::contains(p, v2<S>(S(2.01), S(0.5))));
    EXPECT_FALSE(doorgeom::contains(p, v2<S>(S(1), S(-0.01))));
    EXPECT_FALSE(doorgeom::contains(p, v2<S>(TestFixture::nan(), S(0.5))));
    EXPECT_FALSE(doorgeom::contains(p, v2<S>(TestFixture::inf(), S(0.5))));
  }
  const poly<S> tri{v2<S>(S(0), S(0)), v2<S>(S(4), S(0)), v2<S>(S(0), S(4))};
  EXPECT_TRUE(doorgeom::contains(tri, v2<S>(S(2), S(2))));  // on the hypotenuse
  EXPECT_FALSE(doorgeom::contains(tri, v2<S>(S(2.1), S(2.1))));
}

TYPED_TEST(core_polygon, contains_nothing_without_area) {
  using S = TypeParam;
  const v2<S> far(S(100), S(-50));
  EXPECT_FALSE(doorgeom::contains(poly<S>{}, far));
  EXPECT_FALSE(doorgeom::contains(poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(1))}, far));
  // Three coincident vertices: every edge is zero, which used to "contain" the whole plane.
  EXPECT_FALSE(doorgeom::contains(poly<S>(3, v2<S>(S(1), S(1))), far));
  EXPECT_FALSE(doorgeom::contains(poly<S>(4, v2<S>(S(1), S(1))), v2<S>(S(1), S(1))));
  // Collinear vertices.
  EXPECT_FALSE(doorgeom::contains(poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(S(2), S(0))},
                                  v2<S>(S(1), S(0))));
  // A NaN vertex: NaN comparisons used to pass every edge test.
  const poly<S> bad{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(TestFixture::nan(), S(1))};
  EXPECT_FALSE(doorgeom::contains(bad, v2<S>(S(0.5), S(0.1))));
  EXPECT_FALSE(doorgeom::contains(bad, far));
}

// --- convex_hull and order_quad -----------------------------------------------------------------

TYPED_TEST(core_polygon, convex_hull_cases) {
  using S = TypeParam;
  // Square with interior, duplicate and edge-collinear points, in scrambled order.
  const poly<S> pts{v2<S>(S(1), S(1)), v2<S>(S(0), S(0)),     v2<S>(S(2), S(2)),
                    v2<S>(S(2), S(0)), v2<S>(S(1), S(0)),     v2<S>(S(0), S(2)),
                    v2<S>(S(0), S(0)), v2<S>(S(0.5), S(1.5)), v2<S>(S(2), S(1))};
  const poly<S> h = doorgeom::convex_hull(pts);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_GT(doorgeom::signed_area(h), S(0));  // positive orientation
  EXPECT_NEAR(doorgeom::area(h), S(4), TestFixture::tol());
  EXPECT_TRUE(doorgeom::is_convex(h));
  EXPECT_EQ(h[0], v2<S>(S(0), S(0)));  // starts at the lexicographically smallest point
  // Non-finite points are ignored.
  poly<S> with_bad = pts;
  with_bad.emplace_back(TestFixture::nan(), S(0));
  with_bad.emplace_back(S(5), TestFixture::inf());
  with_bad.emplace_back(-TestFixture::inf(), -TestFixture::inf());
  EXPECT_EQ(doorgeom::convex_hull(with_bad), h);
  // Fewer than three distinct points come back as they are (sorted, deduplicated).
  EXPECT_TRUE(doorgeom::convex_hull(poly<S>{}).empty());
  EXPECT_EQ(doorgeom::convex_hull(poly<S>{v2<S>(S(3), S(3))}).size(), 1u);
  EXPECT_EQ(doorgeom::convex_hull(poly<S>(5, v2<S>(S(3), S(3)))).size(), 1u);
  EXPECT_EQ(doorgeom::convex_hull(poly<S>{v2<S>(S(3), S(3)), v2<S>(S(1), S(1))}),
            (poly<S>{v2<S>(S(1), S(1)), v2<S>(S(3), S(3))}));
  EXPECT_TRUE(doorgeom::convex_hull(poly<S>{v2<S>(TestFixture::nan(), S(0))}).empty());
  // All collinear: the two extremes.
  const poly<S> line{v2<S>(S(2), S(2)), v2<S>(S(0), S(0)), v2<S>(S(3), S(3)), v2<S>(S(1), S(1))};
  EXPECT_EQ(doorgeom::convex_hull(line), (poly<S>{v2<S>(S(0), S(0)), v2<S>(S(3), S(3))}));
}

TYPED_TEST(core_polygon, convex_hull_of_random_points_contains_them) {
  using S = TypeParam;
  doorgeom::random_engine rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    poly<S> pts;
    const std::size_t n = 3 + rng.uniform_index(60);
    for (std::size_t i = 0; i < n; ++i) {
      const S x = rng.uniform(S(-1), S(1));
      pts.emplace_back(x, rng.uniform(S(-1), S(1)));
    }
    const poly<S> h = doorgeom::convex_hull(pts);
    ASSERT_GE(h.size(), 3u) << "trial " << trial;
    EXPECT_TRUE(doorgeom::is_convex(h)) << "trial " << trial;
    EXPECT_GT(doorgeom::signed_area(h), S(0));
    for (const auto& p : pts) {
      // Hull vertices are input points; every input point is inside (within rounding).
      bool inside = doorgeom::contains(h, p);
      if (!inside)
        for (std::size_t e = 0; e < h.size(); ++e) {
          const v2<S> a = h[e], b = h[(e + 1) % h.size()];
          inside =
              inside || std::abs(doorgeom::cross2<S>(b - a, p - a)) <= S(8) * TestFixture::tol();
        }
      EXPECT_TRUE(inside) << "trial " << trial;
    }
    for (const auto& v : h) EXPECT_NE(std::find(pts.begin(), pts.end(), v), pts.end());
    // Permuting the input does not change the hull.
    poly<S> shuffled = pts;
    rng.shuffle(shuffled.begin(), shuffled.end());
    EXPECT_EQ(doorgeom::convex_hull(shuffled), h) << "trial " << trial;
  }
}

TYPED_TEST(core_polygon, order_quad_bow_tie_and_any_order) {
  using S = TypeParam;
  const quad<S> convex{v2<S>(S(0), S(0)), v2<S>(S(2), S(0)), v2<S>(S(2), S(1)), v2<S>(S(0), S(1))};
  std::array<int, 4> perm{0, 1, 2, 3};
  int orders = 0;
  do {  // all 24 corner orders (bow-ties and clockwise included)
    const quad<S> in{convex[std::size_t(perm[0])], convex[std::size_t(perm[1])],
                     convex[std::size_t(perm[2])], convex[std::size_t(perm[3])]};
    quad<S> out;
    ASSERT_EQ(doorgeom::order_quad(in, out), 4u);
    EXPECT_NEAR(doorgeom::signed_area(out), S(2), TestFixture::tol());
    EXPECT_TRUE(doorgeom::is_convex(poly<S>(out.begin(), out.end())));
    EXPECT_EQ(out[0], convex[0]);
    ++orders;
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_EQ(orders, 24);
}

TYPED_TEST(core_polygon, order_quad_degenerate) {
  using S = TypeParam;
  quad<S> out;
  // One corner inside the triangle of the others: the hull is a triangle; the 4th slot repeats.
  const quad<S> tri{v2<S>(S(0), S(0)), v2<S>(S(4), S(0)), v2<S>(S(1), S(1)), v2<S>(S(0), S(4))};
  ASSERT_EQ(doorgeom::order_quad(tri, out), 3u);
  EXPECT_NEAR(doorgeom::area(out), S(8), TestFixture::tol());
  EXPECT_EQ(out[3], out[2]);
  // A NaN corner is dropped.
  const quad<S> nan{v2<S>(S(0), S(0)), v2<S>(S(4), S(0)), v2<S>(TestFixture::nan(), S(1)),
                    v2<S>(S(0), S(4))};
  EXPECT_EQ(doorgeom::order_quad(nan, out), 3u);
  // Coincident corners.
  EXPECT_EQ(
      doorgeom::order_quad(
          quad<S>{v2<S>(S(1), S(2)), v2<S>(S(1), S(2)), v2<S>(S(1), S(2)), v2<S>(S(1), S(2))}, out),
      1u);
  for (const auto& c : out) EXPECT_EQ(c, v2<S>(S(1), S(2)));
  // Collinear corners: the two extremes.
  EXPECT_EQ(
      doorgeom::order_quad(
          quad<S>{v2<S>(S(1), S(0)), v2<S>(S(3), S(0)), v2<S>(S(0), S(0)), v2<S>(S(2), S(0))}, out),
      2u);
  EXPECT_EQ(out[0], v2<S>(S(0), S(0)));
  EXPECT_EQ(out[1], v2<S>(S(3), S(0)));
  // All corners non-finite: zero hull, zero corners.
  const S n = TestFixture::nan();
  EXPECT_EQ(doorgeom::order_quad(quad<S>{v2<S>(n, n), v2<S>(n, S(0)), v2<S>(S(0), n),
                                         v2<S>(TestFixture::inf(), S(0))},
                                 out),
            0u);
  for (const auto& c : out) EXPECT_TRUE(c.isZero());
}

// --- intersect_convex, intersection_area --------------------------------------------------------

TYPED_TEST(core_polygon, intersect_convex_cases) {
  using S = TypeParam;
  const poly<S> a = rect<S>(0, 0, 2, 2), b = rect<S>(1, 1, 3, 4);
  for (const auto& p : {a, reversed(a)})
    for (const auto& q : {b, reversed(b)}) {
      const poly<S> x = doorgeom::intersect_convex(p, q);
      ASSERT_GE(x.size(), 3u);
      EXPECT_GT(doorgeom::signed_area(x), S(0));
      EXPECT_NEAR(doorgeom::area(x), S(1), TestFixture::tol() * 4);
      for (const auto& v : x) {
        EXPECT_GE(v.x(), S(1) - TestFixture::tol());
        EXPECT_LE(v.x(), S(2) + TestFixture::tol());
      }
      EXPECT_NEAR(doorgeom::intersection_area(p, q), S(1), TestFixture::tol() * 4);
    }
  // Nested: the inner polygon.
  const poly<S> inner = rect<S>(0.5, 0.5, 1, 1.5);
  EXPECT_NEAR(doorgeom::area(doorgeom::intersect_convex(a, inner)), S(0.5), TestFixture::tol());
  EXPECT_NEAR(doorgeom::area(doorgeom::intersect_convex(inner, a)), S(0.5), TestFixture::tol());
  // Identical.
  EXPECT_NEAR(doorgeom::intersection_area(a, a), S(4), TestFixture::tol() * 4);
  // Disjoint, touching along an edge, touching at a corner: empty, zero area.
  for (const auto& q : {rect<S>(5, 5, 6, 6), rect<S>(2, 0, 3, 2), rect<S>(2, 2, 3, 3)}) {
    EXPECT_TRUE(doorgeom::intersect_convex(a, q).empty());
    EXPECT_EQ(doorgeom::intersection_area(a, q), S(0));
  }
  // Degenerate inputs.
  EXPECT_TRUE(doorgeom::intersect_convex(a, poly<S>{}).empty());
  EXPECT_TRUE(doorgeom::intersect_convex(poly<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(1))}, a).empty());
  EXPECT_EQ(doorgeom::intersection_area(poly<S>{}, a), S(0));
  const poly<S> flat{v2<S>(S(0), S(1)), v2<S>(S(1), S(1)), v2<S>(S(2), S(1))};
  EXPECT_TRUE(doorgeom::intersect_convex(a, flat).empty());
  EXPECT_EQ(doorgeom::intersection_area(a, flat), S(0));
  const poly<S> bad{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(TestFixture::nan(), S(1))};
  EXPECT_TRUE(doorgeom::intersect_convex(a, bad).empty());
  EXPECT_TRUE(doorgeom::intersect_convex(bad, a).empty());
}

TYPED_TEST(core_polygon, intersect_convex_triangle_and_hexagon) {
  using S = TypeParam;
  // Triangle (0,0),(4,0),(0,4) with the unit-offset square [1,3]^2: the part under x + y <= 4
  // is the square minus the triangle above the diagonal: 4 - 2 = 2.
  const poly<S> tri{v2<S>(S(0), S(0)), v2<S>(S(4), S(0)), v2<S>(S(0), S(4))};
  EXPECT_NEAR(doorgeom::intersection_area(tri, rect<S>(1, 1, 3, 3)), S(2), TestFixture::tol() * 8);
  // Two triangles forming a star of David: the intersection is a hexagon of 2/3 the triangle area.
  poly<S> up, down;
  for (int i = 0; i < 3; ++i) {
    const double a = 3.141592653589793 / 2 + 2 * 3.141592653589793 * i / 3;
    up.emplace_back(S(std::cos(a)), S(std::sin(a)));
    down.emplace_back(S(-std::cos(a)), S(-std::sin(a)));
  }
  const poly<S> hex = doorgeom::intersect_convex(up, down);
  EXPECT_EQ(hex.size(), 6u);
  EXPECT_NEAR(doorgeom::area(hex), doorgeom::area(up) * S(2) / S(3), TestFixture::tol() * 8);
}

// --- iou ----------------------------------------------------------------------------------------

TYPED_TEST(core_polygon, iou_hand_values) {
  using S = TypeParam;
  const poly<S> a = rect<S>(0, 0, 1, 1);
  EXPECT_NEAR(doorgeom::iou(a, a), S(1), TestFixture::tol());            // identical
  EXPECT_NEAR(doorgeom::iou(a, reversed(a)), S(1), TestFixture::tol());  // orientation
  EXPECT_EQ(doorgeom::iou(a, rect<S>(3, 3, 4, 4)), S(0));                // disjoint
  EXPECT_EQ(doorgeom::iou(a, rect<S>(1, 0, 2, 1)), S(0));                // adjacent
  EXPECT_NEAR(doorgeom::iou(a, rect<S>(0.5, 0, 1.5, 1)), S(1) / S(3), TestFixture::tol());  // half
  EXPECT_NEAR(doorgeom::iou(a, rect<S>(0.25, 0.25, 0.75, 0.75)), S(0.25),
              TestFixture::tol());  // nested
  EXPECT_NEAR(doorgeom::iou(rect<S>(0.25, 0.25, 0.75, 0.75), a), S(0.25), TestFixture::tol());
  EXPECT_NEAR(doorgeom::iou(a, rect<S>(0, 0, 1, 2)), S(0.5),
              TestFixture::tol());  // nested, sharing edges
  // Empty and zero-area polygons: 0 (never NaN).
  EXPECT_EQ(doorgeom::iou(a, poly<S>{}), S(0));
  EXPECT_EQ(doorgeom::iou(poly<S>{}, poly<S>{}), S(0));
  const poly<S> flat{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(S(2), S(0))};
  EXPECT_EQ(doorgeom::iou(flat, flat), S(0));
  EXPECT_EQ(doorgeom::iou(a, flat), S(0));
  // NaN / infinite vertices: 0, never NaN.
  const poly<S> bad{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(TestFixture::nan(), S(1))};
  EXPECT_EQ(doorgeom::iou(a, bad), S(0));
  EXPECT_EQ(doorgeom::iou(bad, bad), S(0));
  const poly<S> huge{v2<S>(S(0), S(0)), v2<S>(TestFixture::inf(), S(0)), v2<S>(S(0), S(1))};
  EXPECT_FALSE(std::isnan(doorgeom::iou(a, huge)));
  EXPECT_FALSE(std::isnan(doorgeom::iou(huge, huge)));
}

TYPED_TEST(core_polygon, quad_iou_hand_values_and_corner_order) {
  using S = TypeParam;
  const quad<S> a = to_quad(rect<S>(0, 0, 1, 1)), b = to_quad(rect<S>(0.5, 0, 1.5, 1));
  EXPECT_NEAR(doorgeom::iou(a, b), S(1) / S(3), TestFixture::tol());
  EXPECT_NEAR(doorgeom::iou(a, a), S(1), TestFixture::tol());
  EXPECT_EQ(doorgeom::iou(a, to_quad(rect<S>(2, 2, 3, 3))), S(0));
  // Bow-tie order of a: same IoU; every one of the 24 corner orders gives the same value.
  const quad<S> bow{a[0], a[2], a[1], a[3]};
  EXPECT_NEAR(doorgeom::iou(bow, a), S(1), TestFixture::tol());
  EXPECT_NEAR(doorgeom::iou(bow, b), S(1) / S(3), TestFixture::tol());
  std::array<int, 4> perm{0, 1, 2, 3};
  do {
    const quad<S> p{b[std::size_t(perm[0])], b[std::size_t(perm[1])], b[std::size_t(perm[2])],
                    b[std::size_t(perm[3])]};
    EXPECT_NEAR(doorgeom::iou(a, p), S(1) / S(3), TestFixture::tol());
    EXPECT_NEAR(doorgeom::iou(p, bow), S(1) / S(3), TestFixture::tol());
  } while (std::next_permutation(perm.begin(), perm.end()));
  // Nested.
  EXPECT_NEAR(doorgeom::iou(a, to_quad(rect<S>(0.25, 0.25, 0.75, 0.75))), S(0.25),
              TestFixture::tol());
  // Degenerate quads: all collinear, all coincident, all NaN: 0.
  const quad<S> flat{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(S(2), S(0)), v2<S>(S(3), S(0))};
  EXPECT_EQ(doorgeom::iou(flat, flat), S(0));
  EXPECT_EQ(doorgeom::iou(a, flat), S(0));
  const quad<S> point{a[0], a[0], a[0], a[0]};
  EXPECT_EQ(doorgeom::iou(point, point), S(0));
  const S n = TestFixture::nan();
  const quad<S> nans{v2<S>(n, n), v2<S>(n, n), v2<S>(n, n), v2<S>(n, n)};
  EXPECT_EQ(doorgeom::iou(nans, a), S(0));
  // One NaN corner: dropped, the other three form a triangle (half of a).
  const quad<S> one_nan{a[0], a[1], a[2], v2<S>(n, S(0))};
  EXPECT_NEAR(doorgeom::iou(one_nan, a), S(0.5), TestFixture::tol());
  const quad<S> one_inf{a[0], a[1], a[2], v2<S>(TestFixture::inf(), S(0))};
  EXPECT_NEAR(doorgeom::iou(one_inf, a), S(0.5), TestFixture::tol());
}

TYPED_TEST(core_polygon, quad_iou_matches_polygon_iou_and_is_symmetric) {
  using S = TypeParam;
  doorgeom::random_engine rng(77);
  int overlapping = 0;
  for (int i = 0; i < 500; ++i) {
    const poly<S> p = random_convex<S>(rng, 4, 1.0), q = random_convex<S>(rng, 4, 1.0);
    const S pq = doorgeom::iou(p, q), qp = doorgeom::iou(q, p);
    const S quad_pq = doorgeom::iou(to_quad(p), to_quad(q));
    // Shuffled corners (mostly non-convex orders) go through the hull and give the same value.
    quad<S> sp = to_quad(p), sq = to_quad(q);
    rng.shuffle(sp.begin(), sp.end());
    rng.shuffle(sq.begin(), sq.end());
    EXPECT_NEAR(pq, qp, TestFixture::loose()) << "pair " << i;
    EXPECT_NEAR(quad_pq, pq, TestFixture::loose()) << "pair " << i;
    EXPECT_NEAR(doorgeom::iou(sp, sq), pq, TestFixture::loose()) << "pair " << i;
    EXPECT_GE(pq, S(0));
    EXPECT_LE(pq, S(1));
    overlapping += pq > S(0);
  }
  EXPECT_GT(overlapping, 100);
}

TYPED_TEST(core_polygon, iou_scale_invariance_near_1e_minus6_and_1e6) {
  using S = TypeParam;
  doorgeom::random_engine rng(2718);
  for (int i = 0; i < 300; ++i) {
    const poly<double> p = random_convex<double>(rng, 4), q = random_convex<double>(rng, 4);
    const double ref = double(doorgeom::iou(p, q));
    for (const double k : {1e-6, 1e6}) {
      const poly<S> ps = transformed<S>(p, k, 0, 0), qs = transformed<S>(q, k, 0, 0);
      EXPECT_NEAR(double(doorgeom::iou(ps, qs)), ref, TestFixture::loose())
          << "pair " << i << " k " << k;
      EXPECT_NEAR(double(doorgeom::iou(to_quad(ps), to_quad(qs))), ref, TestFixture::loose())
          << "pair " << i << " k " << k;
    }
  }
}

TYPED_TEST(core_polygon, iou_translation_invariance_far_from_origin) {
  using S = TypeParam;
  // Door-sized polygons (unit scale) at 1e6 in double; in float the polygon must be large enough
  // to be represented at 1e6 (float resolves 0.0625 there), so use 1e4-sized polygons.
  const double size = std::is_same<S, float>::value ? 1e4 : 1.0;
  const double tol = std::is_same<S, float>::value ? 1e-4 : 1e-8;
  doorgeom::random_engine rng(314);
  for (int i = 0; i < 300; ++i) {
    const poly<double> p = random_convex<double>(rng, 4), q = random_convex<double>(rng, 4);
    const double ref = double(doorgeom::iou(p, q));
    const poly<S> ps = transformed<S>(p, size, 1e6, -1e6), qs = transformed<S>(q, size, 1e6, -1e6);
    // Reference from the rounded coordinates themselves, in double, relative to the origin.
    EXPECT_NEAR(double(doorgeom::iou(ps, qs)), ref, tol) << "pair " << i;
    EXPECT_NEAR(double(doorgeom::iou(to_quad(ps), to_quad(qs))), ref, tol) << "pair " << i;
  }
  // A tiny polygon near 1e-6 offset by 1e-6.
  const poly<S> t1 = transformed<S>(rect<double>(0, 0, 1, 1), 1e-6, 1e-6, 1e-6);
  const poly<S> t2 = transformed<S>(rect<double>(0.5, 0, 1.5, 1), 1e-6, 1e-6, 1e-6);
  EXPECT_NEAR(double(doorgeom::iou(t1, t2)), 1.0 / 3.0, TestFixture::loose());
}

// --- union_area ---------------------------------------------------------------------------------

TYPED_TEST(core_polygon, union_area_hand_values) {
  using S = TypeParam;
  using P = std::vector<poly<S>>;
  const S t = TestFixture::tol() * 8;
  const poly<S> a = rect<S>(0, 0, 1, 1);
  EXPECT_EQ(doorgeom::union_area(P{}), S(0));
  EXPECT_NEAR(doorgeom::union_area(P{a}), S(1), t);
  EXPECT_NEAR(doorgeom::union_area(P{reversed(a)}), S(1), t);
  // Overlapping: 1 + 1 - 1/4.
  EXPECT_NEAR(doorgeom::union_area(P{a, rect<S>(0.5, 0.5, 1.5, 1.5)}), S(1.75), t);
  EXPECT_NEAR(doorgeom::union_area(P{a, reversed(rect<S>(0.5, 0.5, 1.5, 1.5))}), S(1.75), t);
  // Adjacent along a full edge, along part of an edge, at a corner: areas add up.
  EXPECT_NEAR(doorgeom::union_area(P{a, rect<S>(1, 0, 2, 1)}), S(2), t);
  EXPECT_NEAR(doorgeom::union_area(P{a, rect<S>(1, 0.5, 2, 1.5)}), S(2), t);
  EXPECT_NEAR(doorgeom::union_area(P{a, rect<S>(1, 1, 2, 2)}), S(2), t);
  EXPECT_NEAR(doorgeom::union_area(P{a, reversed(rect<S>(1, 0, 2, 1))}), S(2), t);
  // Identical, twice and three times, with other start vertices and orientations.
  const poly<S> rot{a[2], a[3], a[0], a[1]};
  EXPECT_NEAR(doorgeom::union_area(P{a, a}), S(1), t);
  EXPECT_NEAR(doorgeom::union_area(P{a, rot, reversed(a)}), S(1), t);
  // Nested, strictly and sharing two edges.
  EXPECT_NEAR(doorgeom::union_area(P{rect<S>(0.2, 0.2, 0.4, 0.6), a}), S(1), t);
  EXPECT_NEAR(doorgeom::union_area(P{a, rect<S>(0, 0, 0.5, 0.5)}), S(1), t);
  EXPECT_NEAR(doorgeom::union_area(P{rect<S>(0, 0, 0.5, 0.5), a}), S(1), t);
  // Plus sign from a 3x1 and a 1x3 bar: 3 + 3 - 1.
  EXPECT_NEAR(doorgeom::union_area(P{rect<S>(0, 1, 3, 2), rect<S>(1, 0, 2, 3)}), S(5), t);
  // Collinear overlapping edges running the same way: [0,2]x[0,1] and [1,3]x[0,1].
  EXPECT_NEAR(doorgeom::union_area(P{rect<S>(0, 0, 2, 1), rect<S>(1, 0, 3, 1)}), S(3), t);
  // Three in a row, the middle one overlapping both.
  EXPECT_NEAR(doorgeom::union_area(P{a, rect<S>(2, 0, 3, 1), rect<S>(0.5, 0, 2.5, 1)}), S(3), t);
  // Four quadrants of a square, plus the whole square.
  EXPECT_NEAR(doorgeom::union_area(P{rect<S>(0, 0, 1, 1), rect<S>(1, 0, 2, 1), rect<S>(0, 1, 1, 2),
                                     rect<S>(1, 1, 2, 2)}),
              S(4), t);
  EXPECT_NEAR(doorgeom::union_area(P{rect<S>(0, 0, 1, 1), rect<S>(1, 0, 2, 1), rect<S>(0, 1, 1, 2),
                                     rect<S>(1, 1, 2, 2), rect<S>(0, 0, 2, 2)}),
              S(4), t);
  // Degenerate and non-finite polygons are ignored.
  const poly<S> flat{v2<S>(S(0), S(0)), v2<S>(S(5), S(0)), v2<S>(S(9), S(0))};
  const poly<S> bad{v2<S>(S(0), S(0)), v2<S>(S(1), S(0)), v2<S>(TestFixture::nan(), S(1))};
  const poly<S> huge{v2<S>(S(0), S(0)), v2<S>(TestFixture::inf(), S(0)), v2<S>(S(0), S(1))};
  EXPECT_NEAR(doorgeom::union_area(P{flat, a, poly<S>{}, bad, huge, poly<S>(3, a[0])}), S(1), t);
}

TYPED_TEST(core_polygon, union_area_scale_invariance) {
  using S = TypeParam;
  using P = std::vector<poly<S>>;
  for (const double k : {1e-6, 1e6}) {
    auto r = [k](double x0, double y0, double x1, double y1) {
      return transformed<S>(rect<double>(x0, y0, x1, y1), k, 0, 0);
    };
    const double u = k * k;
    EXPECT_NEAR(double(doorgeom::union_area(P{r(0, 0, 1, 1), r(0.5, 0.5, 1.5, 1.5)})) / u, 1.75,
                1e-5)
        << k;
    EXPECT_NEAR(double(doorgeom::union_area(P{r(0, 0, 1, 1), r(1, 0, 2, 1)})) / u, 2.0, 1e-5) << k;
    EXPECT_NEAR(double(doorgeom::union_area(P{r(0, 0, 1, 1), r(0, 0, 1, 1)})) / u, 1.0, 1e-5) << k;
    EXPECT_NEAR(double(doorgeom::union_area(P{r(0, 0, 1, 1), r(0, 0, 0.5, 0.5)})) / u, 1.0, 1e-5)
        << k;
  }
  // Door-sized polygons far from the origin (double only has the precision for that).
  if (std::is_same<S, double>::value) {
    auto r = [](double x0, double y0, double x1, double y1) {
      return transformed<S>(rect<double>(x0, y0, x1, y1), 1, 1e6, 1e6);
    };
    EXPECT_NEAR(double(doorgeom::union_area(P{r(0, 0, 1, 1), r(0.5, 0.5, 1.5, 1.5)})), 1.75, 1e-9);
    EXPECT_NEAR(double(doorgeom::union_area(P{r(0, 0, 1, 1), r(1, 0, 2, 1)})), 2.0, 1e-9);
    EXPECT_NEAR(double(doorgeom::union_area(P{r(0, 0, 1, 1), r(0, 0, 1, 1)})), 1.0, 1e-9);
  }
}

TYPED_TEST(core_polygon, union_area_matches_inclusion_exclusion) {
  using S = TypeParam;
  doorgeom::random_engine rng(1618);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng.uniform_index(4);
    std::vector<poly<S>> ps;
    std::vector<poly<double>> pd;
    for (std::size_t i = 0; i < n; ++i) {
      poly<S> p = random_convex<S>(rng, 3 + rng.uniform_index(5), 1.0);
      if (rng.uniform01() < 0.5) p = reversed(p);
      ps.push_back(p);
      pd.push_back(transformed<double>(p, 1, 0, 0));
    }
    const double ref = union_by_inclusion_exclusion(pd);
    EXPECT_NEAR(double(doorgeom::union_area(ps)), ref, 10 * TestFixture::loose() * (1 + ref))
        << "trial " << trial << " n " << n;
  }
}

TYPED_TEST(core_polygon, union_area_matches_a_fine_raster) {
  using S = TypeParam;
  doorgeom::random_engine rng(99);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<poly<S>> ps;
    const std::size_t n = 2 + rng.uniform_index(4);
    for (std::size_t i = 0; i < n; ++i)
      ps.push_back(random_convex<S>(rng, 3 + rng.uniform_index(4), 1.0));
    const double raster = union_by_scanlines(ps, -2.5, 2.5, 4000);
    const double exact = double(doorgeom::union_area(ps));
    EXPECT_NEAR(exact, raster, 1e-4 * std::max(1.0, exact)) << "trial " << trial;
  }
  // The plus sign: the strips are exact.
  const std::vector<poly<S>> plus{rect<S>(0, 1, 3, 2), rect<S>(1, 0, 2, 3)};
  EXPECT_NEAR(union_by_scanlines(plus, 0, 3, 300), 5.0, 1e-9);
  EXPECT_NEAR(double(doorgeom::union_area(plus)), 5.0, 1e-5);
}

}  // namespace test_core_polygon
