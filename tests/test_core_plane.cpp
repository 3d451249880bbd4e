// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/plane.hpp over float and double: plane construction, distances, projection,
// frame changes, the total-least-squares fit (against an SVD reference, with noise, NaN points,
// degenerate sets and rigid motions) and ray-plane intersection.
#include <gtest/gtest.h>

#include <doorgeom/core/plane.hpp>
#include <doorgeom/core/random.hpp>

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <vector>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_plane {

template <class Scalar>
class core_plane : public ::testing::Test {
 protected:
  static Scalar tol() { return Scalar(200) * std::numeric_limits<Scalar>::epsilon(); }
  static Scalar nan() { return std::numeric_limits<Scalar>::quiet_NaN(); }
};
using scalar_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(core_plane, scalar_types);

template <class S>
using v3 = doorgeom::vec3<S>;

template <class S>
doorgeom::isometry3<S> random_pose(doorgeom::random_engine& rng) {
  const v3<double> axis{rng.normal(), rng.normal(), rng.normal()};
  const Eigen::AngleAxisd aa(rng.uniform(-3.0, 3.0), axis.normalized());
  const v3<double> t{rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)};
  return doorgeom::make_isometry<S>(aa.toRotationMatrix().cast<S>(), t.cast<S>());
}

TYPED_TEST(core_plane, make_isometry) {
  using S = TypeParam;
  const doorgeom::mat3<S> R = Eigen::AngleAxis<S>(S(0.5), v3<S>::UnitZ()).toRotationMatrix();
  const v3<S> t(S(1), S(2), S(3));
  const auto T = doorgeom::make_isometry(R, t);
  const v3<S> x(S(-1), S(0.5), S(2));
  EXPECT_LT((T * x - (R * x + t)).norm(), TestFixture::tol());
  EXPECT_LT((T.inverse() * (T * x) - x).norm(), TestFixture::tol() * 4);
  EXPECT_EQ(T.translation(), t);
}

TYPED_TEST(core_plane, construction_distance_projection) {
  using S = TypeParam;
  const doorgeom::plane<S> def;
  EXPECT_EQ(def.normal, v3<S>::UnitZ());
  EXPECT_EQ(def.d, S(0));
  // z = 2, normal +z: n.x - 2 = 0.
  const auto p =
      doorgeom::plane<S>::from_point_normal(v3<S>(S(5), S(-1), S(2)), v3<S>(S(0), S(0), S(7)));
  EXPECT_NEAR(p.normal.norm(), S(1), TestFixture::tol());
  EXPECT_NEAR(p.d, S(-2), TestFixture::tol());
  EXPECT_NEAR(p.signed_distance(v3<S>(S(3), S(3), S(5))), S(3), TestFixture::tol());
  EXPECT_NEAR(p.signed_distance(v3<S>(S(3), S(3), S(-1))), S(-3), TestFixture::tol());
  EXPECT_NEAR(p.distance(v3<S>(S(3), S(3), S(-1))), S(3), TestFixture::tol());
  const v3<S> q = p.project(v3<S>(S(3), S(4), S(9)));
  EXPECT_LT((q - v3<S>(S(3), S(4), S(2))).norm(), TestFixture::tol() * 10);
  EXPECT_LT((p.origin_point() - v3<S>(S(0), S(0), S(2))).norm(), TestFixture::tol());
  // Oblique: the plane x + y + z = 3 through (1, 1, 1).
  const auto o =
      doorgeom::plane<S>::from_point_normal(v3<S>(S(1), S(1), S(1)), v3<S>(S(1), S(1), S(1)));
  EXPECT_NEAR(o.signed_distance(v3<S>::Zero()), -std::sqrt(S(3)), TestFixture::tol() * 4);
  const v3<S> x(S(4), S(-2), S(7));
  const v3<S> px = o.project(x);
  EXPECT_NEAR(o.distance(px), S(0), TestFixture::tol() * 40);
  EXPECT_LT((x - px).normalized().cross(o.normal).norm(), TestFixture::tol() * 10);
  EXPECT_NEAR(o.distance(o.origin_point()), S(0), TestFixture::tol() * 10);
  EXPECT_NEAR(o.origin_point().norm(), std::abs(o.d), TestFixture::tol() * 10);
  // Explicit constructor keeps its arguments.
  const doorgeom::plane<S> e(v3<S>::UnitX(), S(-4));
  EXPECT_EQ(e.signed_distance(v3<S>(S(6), S(0), S(0))), S(2));
  // A zero normal gives a NaN plane (documented), whose distances are NaN.
  const auto z = doorgeom::plane<S>::from_point_normal(v3<S>::Zero(), v3<S>::Zero());
  EXPECT_TRUE(std::isnan(z.signed_distance(v3<S>(S(1), S(2), S(3)))));
}

TYPED_TEST(core_plane, through_three_points) {
  using S = TypeParam;
  const auto p = doorgeom::plane<S>::through(v3<S>(S(0), S(0), S(1)), v3<S>(S(1), S(0), S(1)),
                                             v3<S>(S(0), S(1), S(1)));
  ASSERT_TRUE(p.has_value());
  EXPECT_LT((p->normal - v3<S>::UnitZ()).norm(), TestFixture::tol());  // (q-p) x (r-p)
  EXPECT_NEAR(p->d, S(-1), TestFixture::tol());
  // Reversed winding flips the normal.
  const auto r = doorgeom::plane<S>::through(v3<S>(S(0), S(0), S(1)), v3<S>(S(0), S(1), S(1)),
                                             v3<S>(S(1), S(0), S(1)));
  ASSERT_TRUE(r.has_value());
  EXPECT_LT((r->normal + v3<S>::UnitZ()).norm(), TestFixture::tol());
  // Collinear, coincident, NaN: empty.
  EXPECT_FALSE(doorgeom::plane<S>::through(v3<S>(S(0), S(0), S(0)), v3<S>(S(1), S(1), S(1)),
                                           v3<S>(S(3), S(3), S(3)))
                   .has_value());
  EXPECT_FALSE(
      doorgeom::plane<S>::through(v3<S>::Ones(), v3<S>::Ones(), v3<S>::Ones()).has_value());
  EXPECT_FALSE(doorgeom::plane<S>::through(v3<S>::Zero(), v3<S>::UnitX(),
                                           v3<S>(TestFixture::nan(), S(1), S(0)))
                   .has_value());
  // Tiny but well-shaped triangles still define a plane (relative test).
  EXPECT_TRUE(
      doorgeom::plane<S>::through(v3<S>::Zero(), v3<S>::UnitX() * S(1e-6), v3<S>::UnitY() * S(1e-6))
          .has_value());
}

TYPED_TEST(core_plane, transform_between_frames) {
  using S = TypeParam;
  doorgeom::random_engine rng(3);
  for (int i = 0; i < 20; ++i) {
    const auto T_b_a = random_pose<S>(rng);
    const v3<S> point{rng.uniform(S(-1), S(1)), rng.uniform(S(-1), S(1)), rng.uniform(S(-1), S(1))};
    const v3<S> normal{rng.uniform(S(-1), S(1)), rng.uniform(S(-1), S(1)), S(1)};
    const auto p_a = doorgeom::plane<S>::from_point_normal(point, normal);
    const auto p_b = doorgeom::transform(p_a, T_b_a);
    EXPECT_NEAR(p_b.normal.norm(), S(1), TestFixture::tol() * 4);
    for (int k = 0; k < 5; ++k) {
      const v3<S> x_a{rng.uniform(S(-3), S(3)), rng.uniform(S(-3), S(3)), rng.uniform(S(-3), S(3))};
      // Signed distances are preserved by rigid motions.
      EXPECT_NEAR(p_b.signed_distance(T_b_a * x_a), p_a.signed_distance(x_a),
                  TestFixture::tol() * 40);
    }
  }
}

TYPED_TEST(core_plane, fit_exact_points) {
  using S = TypeParam;
  // Points on z = 2 in a sensor frame: the normal points back to the sensor, (0, 0, -1), d = 2.
  std::vector<v3<S>> pts;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) pts.emplace_back(S(i) * S(0.3), S(j) * S(0.2) - S(0.5), S(2));
  const auto f = doorgeom::fit_plane<S>(pts.begin(), pts.end());
  ASSERT_TRUE(f.has_value());
  EXPECT_LT((f->model.normal - v3<S>(S(0), S(0), S(-1))).norm(), TestFixture::tol() * 10);
  EXPECT_NEAR(f->model.d, S(2), TestFixture::tol() * 20);
  EXPECT_LT((f->centroid - v3<S>(S(0.6), S(-0.2), S(2))).norm(), TestFixture::tol() * 10);
  EXPECT_NEAR(f->rms, S(0), TestFixture::tol() * 20);
  EXPECT_NEAR(f->curvature, S(0), TestFixture::tol());
  EXPECT_EQ(f->count, 20u);
  // Points behind the origin (z = -2): the normal still points to the origin, now +z.
  for (auto& p : pts) p.z() = S(-2);
  const auto g = doorgeom::fit_plane<S>(pts.begin(), pts.end());
  ASSERT_TRUE(g.has_value());
  EXPECT_GT(g->model.normal.z(), S(0.99));
  EXPECT_GT(g->model.signed_distance(v3<S>::Zero()), S(0));
}

TYPED_TEST(core_plane, fit_noisy_points_against_svd_reference) {
  using S = TypeParam;
  doorgeom::random_engine rng(8);
  for (int trial = 0; trial < 10; ++trial) {
    const auto T = random_pose<double>(rng);
    std::vector<v3<S>> pts;
    const double sigma = 0.01;
    for (int i = 0; i < 400; ++i) {
      const v3<double> local{rng.uniform(-1.0, 1.0), rng.uniform(-0.5, 0.5),
                             rng.normal(0.0, sigma)};
      pts.push_back((T * (local + v3<double>(0, 0, 3))).template cast<S>());
    }
    const auto f = doorgeom::fit_plane<S>(pts.begin(), pts.end());
    ASSERT_TRUE(f.has_value());
    // Reference: the smallest right singular vector of the centred points.
    Eigen::MatrixXd A(pts.size(), 3);
    v3<double> c = v3<double>::Zero();
    for (const auto& p : pts) c += p.template cast<double>();
    c /= double(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
      A.row(Eigen::Index(i)) = (pts[i].template cast<double>() - c).transpose();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinV);
    const v3<double> n_ref = svd.matrixV().col(2);
    const double tol = std::is_same<S, float>::value ? 2e-3 : 1e-9;
    EXPECT_NEAR(std::abs(f->model.normal.template cast<double>().dot(n_ref)), 1.0, tol)
        << "trial " << trial;
    EXPECT_NEAR(double(f->rms), svd.singularValues()[2] / std::sqrt(double(pts.size())), tol)
        << "trial " << trial;
    EXPECT_NEAR(double(f->rms), sigma, 0.2 * sigma);
    const double s2 = svd.singularValues().array().square().sum();
    EXPECT_NEAR(double(f->curvature), svd.singularValues()[2] * svd.singularValues()[2] / s2, tol);
    EXPECT_GE(double(f->model.normal.dot(-f->centroid)), 0.0);  // faces the origin
    EXPECT_NEAR(double(f->model.signed_distance(f->centroid)), 0.0, 1e-4);
  }
}

TYPED_TEST(core_plane, fit_is_equivariant_under_rigid_motion) {
  using S = TypeParam;
  doorgeom::random_engine rng(19);
  std::vector<v3<S>> pts;
  for (int i = 0; i < 100; ++i)
    pts.push_back(v3<S>{rng.uniform(S(-1), S(1)), rng.uniform(S(-1), S(1)),
                        S(2) + rng.normal(S(0), S(0.02))});
  const auto f = doorgeom::fit_plane<S>(pts.begin(), pts.end());
  ASSERT_TRUE(f.has_value());
  const auto T = random_pose<S>(rng);
  std::vector<v3<S>> moved;
  for (const auto& p : pts) moved.push_back(T * p);
  const auto g = doorgeom::fit_plane<S>(moved.begin(), moved.end());
  ASSERT_TRUE(g.has_value());
  const auto expected = doorgeom::transform(f->model, T);
  const S tol = std::is_same<S, float>::value ? S(1e-3) : S(1e-10);
  // Same plane up to the sign of the normal (which depends on where the origin is).
  EXPECT_NEAR(std::abs(g->model.normal.dot(expected.normal)), S(1), tol);
  EXPECT_NEAR(std::abs(g->model.signed_distance(T * f->centroid)), S(0), tol);
  EXPECT_NEAR(g->rms, f->rms, tol);
  // Permuting the points changes nothing but rounding.
  rng.shuffle(pts.begin(), pts.end());
  const auto h = doorgeom::fit_plane<S>(pts.begin(), pts.end());
  EXPECT_NEAR(h->model.normal.dot(f->model.normal), S(1), tol);
}

TYPED_TEST(core_plane, fit_far_from_origin_and_mixed_types) {
  using S = TypeParam;
  // A door-sized leaf 1e3 m away (float) / 1e6 m away (double): centred before the scatter matrix.
  const S off = std::is_same<S, float>::value ? S(1e3) : S(1e6);
  std::vector<v3<S>> pts;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      pts.emplace_back(off + S(i) * S(0.1), S(j) * S(0.2), off + S(i) * S(0.1));
  const auto f = doorgeom::fit_plane<S>(pts.begin(), pts.end());
  ASSERT_TRUE(f.has_value());
  const S r = std::sqrt(S(0.5));
  EXPECT_NEAR(std::abs(f->model.normal.dot(v3<S>(r, S(0), -r))), S(1), S(1e-3));
  // Float points fitted in double (iterator over Eigen::Vector3f).
  std::vector<Eigen::Vector3f> fp{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const auto d = doorgeom::fit_plane<double>(fp.begin(), fp.end());
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->model.d, 1.0, 1e-12);
}

TYPED_TEST(core_plane, fit_degenerate_sets) {
  using S = TypeParam;
  const S n = TestFixture::nan();
  std::vector<v3<S>> none;
  EXPECT_FALSE(doorgeom::fit_plane<S>(none.begin(), none.end()).has_value());
  std::vector<v3<S>> two{v3<S>::Zero(), v3<S>::UnitX()};
  EXPECT_FALSE(doorgeom::fit_plane<S>(two.begin(), two.end()).has_value());
  std::vector<v3<S>> same(10, v3<S>(S(1), S(2), S(3)));
  EXPECT_FALSE(doorgeom::fit_plane<S>(same.begin(), same.end()).has_value());
  std::vector<v3<S>> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(S(i), S(2 * i), S(-i));
  EXPECT_FALSE(doorgeom::fit_plane<S>(line.begin(), line.end()).has_value());
  // NaN and infinite points are skipped, not propagated; too few finite ones: empty.
  std::vector<v3<S>> holes{v3<S>(S(0), S(0), S(1)), v3<S>(n, n, n), v3<S>(S(1), S(0), S(1)),
                           v3<S>(S(0), std::numeric_limits<S>::infinity(), S(1)),
                           v3<S>(S(0), S(1), S(1))};
  const auto f = doorgeom::fit_plane<S>(holes.begin(), holes.end());
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->count, 3u);
  EXPECT_NEAR(f->model.d, S(1), TestFixture::tol() * 10);
  holes.erase(holes.begin());
  EXPECT_FALSE(doorgeom::fit_plane<S>(holes.begin(), holes.end()).has_value());
}

TYPED_TEST(core_plane, ray_plane_intersection) {
  using S = TypeParam;
  const doorgeom::plane<S> p(v3<S>(S(0), S(0), S(-1)), S(2));  // z = 2
  const v3<S> o = v3<S>::Zero();
  const auto t = doorgeom::ray_plane_parameter(o, v3<S>(S(0), S(0), S(2)), p);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, S(1), TestFixture::tol());  // in units of the (non-unit) direction
  const auto x = doorgeom::intersect_ray(o, v3<S>(S(1), S(1), S(1)), p);
  ASSERT_TRUE(x.has_value());
  EXPECT_LT((*x - v3<S>(S(2), S(2), S(2))).norm(), TestFixture::tol() * 10);
  // Parallel, behind, zero and NaN directions: empty.
  EXPECT_FALSE(doorgeom::ray_plane_parameter(o, v3<S>(v3<S>::UnitX()), p).has_value());
  EXPECT_FALSE(doorgeom::intersect_ray(o, v3<S>(v3<S>::UnitX()), p).has_value());
  EXPECT_FALSE(doorgeom::ray_plane_parameter(o, v3<S>(S(0), S(0), S(-1)), p).has_value());
  EXPECT_FALSE(doorgeom::intersect_ray(o, v3<S>(S(0), S(0), S(-1)), p).has_value());
  EXPECT_FALSE(doorgeom::ray_plane_parameter(o, v3<S>(v3<S>::Zero()), p).has_value());
  EXPECT_FALSE(
      doorgeom::ray_plane_parameter(o, v3<S>(TestFixture::nan(), S(0), S(1)), p).has_value());
  EXPECT_FALSE(
      doorgeom::ray_plane_parameter(v3<S>(TestFixture::nan(), S(0), S(0)), v3<S>(v3<S>::UnitZ()), p)
          .has_value());
  // Origin on the plane: t = 0.
  const auto on =
      doorgeom::ray_plane_parameter(v3<S>(S(5), S(5), S(2)), v3<S>(S(0), S(1), S(1)), p);
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(*on, S(0));
  // From the other side, looking back.
  const auto back = doorgeom::intersect_ray(v3<S>(S(0), S(0), S(5)), v3<S>(S(0), S(0), S(-1)), p);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->z(), S(2), TestFixture::tol() * 10);
}

}  // namespace test_core_plane
