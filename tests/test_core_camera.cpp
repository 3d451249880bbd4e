// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/camera.hpp over float and double: validation, field-of-view construction, K,
// project / unproject / ray round trips, image bounds, and depth_to_cloud (float metres, uint16
// millimetres, strided views, invalid depths, 0x0 images, reuse of the output allocation).
#include <gtest/gtest.h>

#include <doorgeom/core/camera.hpp>
#include <doorgeom/core/constants.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_core_camera {

template <class Scalar>
class core_camera : public ::testing::Test {
 protected:
  static Scalar tol() { return Scalar(200) * std::numeric_limits<Scalar>::epsilon(); }
};
using scalar_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(core_camera, scalar_types);

template <class S>
using v2 = doorgeom::vec2<S>;
template <class S>
using v3 = doorgeom::vec3<S>;

template <class F>
std::string thrown_message(F&& f) {
  try {
    f();
  } catch (const doorgeom::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TYPED_TEST(core_camera, defaults_and_validate) {
  using S = TypeParam;
  doorgeom::pinhole_camera<S> c;
  EXPECT_EQ(c.fx, S(525));
  EXPECT_EQ(c.fy, S(525));
  EXPECT_EQ(c.cx, S(319.5));
  EXPECT_EQ(c.cy, S(239.5));
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_NO_THROW((void)c.validate());
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  for (const S bad : {S(0), S(-1), nan, inf}) {
    auto a = c;
    a.fx = bad;
    EXPECT_NE(thrown_message([&] { a.validate(); }).find("fx"), std::string::npos);
    auto b = c;
    b.fy = bad;
    EXPECT_NE(thrown_message([&] { b.validate(); }).find("fy"), std::string::npos);
  }
  auto d = c;
  d.cx = nan;
  EXPECT_NE(thrown_message([&] { d.validate(); }).find("cx"), std::string::npos);
  d = c;
  d.cy = std::numeric_limits<S>::infinity();
  EXPECT_THROW((void)d.validate(), doorgeom::invalid_argument);
  d = c;
  d.width = -1;
  EXPECT_NE(thrown_message([&] { d.validate(); }).find("width"), std::string::npos);
  d = c;
  d.height = -5;
  EXPECT_THROW((void)d.validate(), doorgeom::invalid_argument);
  d = c;
  d.width = d.height = 0;  // a 0x0 camera is valid (empty image)
  EXPECT_NO_THROW((void)d.validate());
}

TYPED_TEST(core_camera, from_hfov_and_K) {
  using S = TypeParam;
  const S pi = doorgeom::constants<S>::pi();
  const auto c = doorgeom::pinhole_camera<S>::from_hfov(640, 480, pi / 2);  // 90 degrees
  EXPECT_NEAR(c.fx, S(320), S(320) * TestFixture::tol());
  EXPECT_EQ(c.fx, c.fy);
  EXPECT_EQ(c.cx, S(319.5));
  EXPECT_EQ(c.cy, S(239.5));
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  // The image border lies at the half field of view.
  const v3<S> edge = c.ray(v2<S>(S(-0.5), c.cy));
  EXPECT_NEAR(std::atan2(-edge.x(), edge.z()), pi / 4, S(10) * TestFixture::tol());
  const auto K = c.K();
  EXPECT_EQ(K(0, 0), c.fx);
  EXPECT_EQ(K(1, 1), c.fy);
  EXPECT_EQ(K(0, 2), c.cx);
  EXPECT_EQ(K(1, 2), c.cy);
  EXPECT_EQ(K(2, 2), S(1));
  EXPECT_EQ(K(1, 0), S(0));
  EXPECT_EQ(K(2, 0), S(0));
  EXPECT_EQ(K(0, 1), S(0));
  // K times a point equals the homogeneous pixel.
  const v3<S> p(S(0.3), S(-0.2), S(2));
  const v3<S> h = K * p;
  const auto px = c.project(p);
  ASSERT_TRUE(px.has_value());
  EXPECT_NEAR(h.x() / h.z(), px->x(), S(640) * TestFixture::tol());
  EXPECT_NEAR(h.y() / h.z(), px->y(), S(480) * TestFixture::tol());
  // Errors name the parameter.
  EXPECT_NE(thrown_message([] {
              (void)doorgeom::pinhole_camera<S>::from_hfov(640, 480, S(0));
            }).find("hfov"),
            std::string::npos);
  EXPECT_THROW((void)doorgeom::pinhole_camera<S>::from_hfov(640, 480, pi),
               doorgeom::invalid_argument);
  EXPECT_THROW(
      (void)doorgeom::pinhole_camera<S>::from_hfov(640, 480, std::numeric_limits<S>::quiet_NaN()),
      doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::pinhole_camera<S>::from_hfov(0, 480, S(1)),
               doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::pinhole_camera<S>::from_hfov(640, -1, S(1)),
               doorgeom::invalid_argument);
}

TYPED_TEST(core_camera, project_unproject_ray) {
  using S = TypeParam;
  doorgeom::pinhole_camera<S> c;
  c.fx = S(600);
  c.fy = S(550);
  c.cx = S(320);
  c.cy = S(240);
  // The principal point is on the optical axis.
  const auto pp = c.project(v3<S>(S(0), S(0), S(3)));
  ASSERT_TRUE(pp.has_value());
  EXPECT_EQ(*pp, v2<S>(S(320), S(240)));
  // Hand value: (0.5, -0.25, 2) -> (320 + 600 * 0.25, 240 - 550 * 0.125).
  const auto q = c.project(v3<S>(S(0.5), S(-0.25), S(2)));
  ASSERT_TRUE(q.has_value());
  EXPECT_NEAR(q->x(), S(470), S(470) * TestFixture::tol());
  EXPECT_NEAR(q->y(), S(171.25), S(171.25) * TestFixture::tol());
  // Round trips.
  for (const S u : {S(0), S(100.25), S(639)})
    for (const S v : {S(0), S(333), S(479)})
      for (const S z : {S(0.3), S(2), S(40)}) {
        const v3<S> p = c.unproject(v2<S>(u, v), z);
        EXPECT_EQ(p.z(), z);
        const auto back = c.project(p);
        ASSERT_TRUE(back.has_value());
        EXPECT_NEAR(back->x(), u, S(640) * TestFixture::tol());
        EXPECT_NEAR(back->y(), v, S(640) * TestFixture::tol());
        const v3<S> r = c.ray(v2<S>(u, v));
        EXPECT_NEAR(r.norm(), S(1), TestFixture::tol());
        EXPECT_LT((r - p.normalized()).norm(), S(10) * TestFixture::tol());
      }
  // Behind, on the camera plane, non-finite: empty.
  EXPECT_FALSE(c.project(v3<S>(S(0), S(0), S(-1))).has_value());
  EXPECT_FALSE(c.project(v3<S>(S(1), S(0), S(0))).has_value());
  EXPECT_FALSE(c.project(v3<S>(std::numeric_limits<S>::quiet_NaN(), S(0), S(1))).has_value());
  EXPECT_FALSE(c.project(v3<S>(S(0), S(0), std::numeric_limits<S>::quiet_NaN())).has_value());
  EXPECT_FALSE(c.project(v3<S>(S(0), S(0), std::numeric_limits<S>::infinity())).has_value());
  EXPECT_FALSE(c.project(v3<S>(std::numeric_limits<S>::infinity(), S(0), S(1))).has_value());
}

TYPED_TEST(core_camera, in_image_uses_pixel_centres) {
  using S = TypeParam;
  doorgeom::pinhole_camera<S> c;  // 640 x 480
  EXPECT_TRUE(c.in_image(v2<S>(S(0), S(0))));
  EXPECT_TRUE(c.in_image(v2<S>(S(-0.5), S(-0.5))));
  EXPECT_TRUE(c.in_image(v2<S>(S(639.49), S(479.49))));
  EXPECT_FALSE(c.in_image(v2<S>(S(639.5), S(10))));
  EXPECT_FALSE(c.in_image(v2<S>(S(10), S(479.5))));
  EXPECT_FALSE(c.in_image(v2<S>(S(-0.51), S(10))));
  EXPECT_FALSE(c.in_image(v2<S>(S(10), S(-0.51))));
  EXPECT_FALSE(c.in_image(v2<S>(std::numeric_limits<S>::quiet_NaN(), S(10))));
  c.width = c.height = 0;
  EXPECT_FALSE(c.in_image(v2<S>(S(0), S(0))));
}

TYPED_TEST(core_camera, depth_to_cloud_float_metres) {
  using S = TypeParam;
  const int w = 8, h = 6;
  doorgeom::pinhole_camera<S> cam;
  cam.fx = S(10);
  cam.fy = S(12);
  cam.cx = S(3.5);
  cam.cy = S(2.5);
  cam.width = w;
  cam.height = h;
  std::vector<float> depth(std::size_t(w * h));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      depth[std::size_t(v * w + u)] = 1.0f + 0.25f * float(u) + 0.5f * float(v);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  depth[0] = nan;
  depth[1] = 0.0f;
  depth[2] = -1.0f;
  depth[3] = std::numeric_limits<float>::infinity();
  const auto cloud = doorgeom::depth_to_cloud(doorgeom::make_view(depth, w, h), cam);
  ASSERT_EQ(cloud.points.size(), std::size_t(w * h));
  EXPECT_EQ(cloud.width, std::size_t(w));
  EXPECT_EQ(cloud.height, std::size_t(h));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(cloud.points[std::size_t(i)].array().isNaN().all()) << i;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (v == 0 && u < 4) continue;
      const float z = depth[std::size_t(v * w + u)];
      const v3<S> ref = cam.unproject(v2<S>(S(u), S(v)), S(z));
      const Eigen::Vector3f& p = cloud.points[std::size_t(v * w + u)];
      EXPECT_NEAR(double(p.z()), double(z), 0.0);
      EXPECT_NEAR(double(p.x()), double(ref.x()), 1e-5);
      EXPECT_NEAR(double(p.y()), double(ref.y()), 1e-5);
    }
  // The owning cloud's view is organized and reads the same points.
  const auto view = cloud.view();
  EXPECT_TRUE(view.is_organized());
  EXPECT_EQ(view.width(), std::size_t(w));
  EXPECT_EQ(view.at(std::size_t(5), std::size_t(4)), cloud.points[std::size_t(4 * w + 5)]);
  EXPECT_FALSE(view.is_valid(0));
  EXPECT_TRUE(view.is_valid(std::size_t(w)));
}

TYPED_TEST(core_camera, depth_to_cloud_uint16_millimetres_and_strides) {
  using S = TypeParam;
  doorgeom::pinhole_camera<S> cam;
  cam.fx = cam.fy = S(100);
  cam.cx = cam.cy = S(1);
  // A 3x2 window of a 5-wide buffer (stride 5), millimetres.
  std::vector<std::uint16_t> mm{9, 9,    9,     9,    9,  //
                                9, 1000, 2000,  0,    9,  //
                                9, 1500, 65535, 3000, 9};
  const doorgeom::image_view<const std::uint16_t> full(mm.data(), 5, 3);
  const auto window = full.subview(1, 1, 3, 2);
  const auto cloud = doorgeom::depth_to_cloud(window, cam, 0.001);
  ASSERT_EQ(cloud.points.size(), 6u);
  EXPECT_EQ(cloud.width, 3u);
  EXPECT_EQ(cloud.height, 2u);
  EXPECT_FLOAT_EQ(cloud.points[0].z(), 1.0f);
  EXPECT_FLOAT_EQ(cloud.points[0].x(), -0.01f);  // (0 - 1) / 100 * 1
  EXPECT_FLOAT_EQ(cloud.points[1].z(), 2.0f);
  EXPECT_FLOAT_EQ(cloud.points[1].x(), 0.0f);
  EXPECT_TRUE(cloud.points[2].array().isNaN().all());  // 0 mm = no measurement
  EXPECT_FLOAT_EQ(cloud.points[3].z(), 1.5f);
  EXPECT_FLOAT_EQ(cloud.points[3].y(), 0.0f);
  EXPECT_FLOAT_EQ(cloud.points[4].z(), 65.535f);
  EXPECT_FLOAT_EQ(cloud.points[5].x(), 0.03f);  // (2 - 1) / 100 * 3
  // Errors: scale and camera.
  EXPECT_THROW((void)doorgeom::depth_to_cloud(window, cam, 0.0), doorgeom::invalid_argument);
  EXPECT_THROW((void)doorgeom::depth_to_cloud(window, cam, -1.0), doorgeom::invalid_argument);
  EXPECT_THROW(
      (void)doorgeom::depth_to_cloud(window, cam, std::numeric_limits<double>::quiet_NaN()),
      doorgeom::invalid_argument);
  auto bad = cam;
  bad.fx = S(0);
  EXPECT_THROW((void)doorgeom::depth_to_cloud(window, bad), doorgeom::invalid_argument);
}

TYPED_TEST(core_camera, depth_to_cloud_empty_and_reuse) {
  using S = TypeParam;
  const doorgeom::pinhole_camera<S> cam;
  doorgeom::point_cloud out;
  out.points.resize(3);
  out.width = 3;
  doorgeom::depth_to_cloud(doorgeom::image_view<const float>(), cam, 1.0, out);
  EXPECT_TRUE(out.points.empty());
  EXPECT_EQ(out.width, 0u);
  EXPECT_EQ(out.height, 1u);
  EXPECT_TRUE(out.view().empty());
  std::vector<float> none;
  EXPECT_TRUE(doorgeom::depth_to_cloud(doorgeom::make_view(none, 0, 7), cam).points.empty());
  // Same-sized frames reuse the output allocation.
  std::vector<float> depth(640 * 480, 2.0f);
  doorgeom::depth_to_cloud(doorgeom::make_view(depth, 640, 480), cam, 1.0, out);
  const Eigen::Vector3f* data = out.points.data();
  depth[12345] = 3.0f;
  doorgeom::depth_to_cloud(doorgeom::make_view(depth, 640, 480), cam, 1.0, out);
  EXPECT_EQ(out.points.data(), data);
  EXPECT_EQ(out.points[12345].z(), 3.0f);
  EXPECT_EQ(out.points.size(), 640u * 480u);
  // A single-row image is a 1-high organized grid.
  std::vector<float> row(5, 1.0f);
  const auto r = doorgeom::depth_to_cloud(doorgeom::make_view(row, 5, 1), cam);
  EXPECT_EQ(r.width, 5u);
  EXPECT_EQ(r.height, 1u);
  EXPECT_EQ(r.view().size(), 5u);
}

}  // namespace test_core_camera
