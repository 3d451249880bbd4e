// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include <doorgeom/cloud/convex_hull.hpp>
#include <doorgeom/core/random.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_cloud_convex_hull {

namespace {
using V = Eigen::Vector3f;
}

TEST(cloud_convex_hull, plane_frame_axes) {
  const auto pl = doorgeom::plane3f::from_point_normal(V(0, 0, 3), V(0, 0, -1));
  const auto f = doorgeom::plane_frame::make(pl, V(0, -1, 0), V(0.5f, 0.2f, 3));
  EXPECT_NEAR(f.u.x(), 1.0f, 1e-6f);   // right in the image
  EXPECT_NEAR(f.v.y(), -1.0f, 1e-6f);  // up = -y
  const V p(0.3f, -0.4f, 3.0f);
  EXPECT_NEAR((f.to_3d(f.to_2d(p)) - p).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR(f.height(V(0, 0, 2.9f)), 0.1f, 1e-6f);  // towards the sensor is positive
  // up parallel to the normal: still an orthonormal frame
  const auto g = doorgeom::plane_frame::make(pl, V(0, 0, 1), V(0, 0, 3));
  EXPECT_NEAR(g.u.dot(g.v), 0.0f, 1e-6f);
  EXPECT_NEAR(g.u.norm(), 1.0f, 1e-6f);
}

TEST(cloud_convex_hull, hull_of_region_and_refill) {
  // A 1 x 2 m leaf at z = 2 sampled at 5 cm; region = its inner points only.
  std::vector<V> cloud;
  std::vector<std::uint32_t> region;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 40; ++j) {
      const bool inner = i > 1 && i < 19 && j > 1 && j < 39;
      if (inner) region.push_back(static_cast<std::uint32_t>(cloud.size()));
      cloud.push_back(V(0.05f * i, -0.05f * j, 2.0f));
    }
  cloud.push_back(V(0.5f, -1.0f, 2.1f));    // off the plane by 10 cm
  cloud.push_back(V(0.5f, -1.0f, 2.004f));  // within the slab
  cloud.push_back(V(5.0f, -1.0f, 2.0f));    // far outside the hull
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.push_back(V(nan, nan, nan));
  const auto view = doorgeom::make_cloud_view(cloud);
  const auto pl = doorgeom::plane3f::from_point_normal(V(0, 0, 2), V(0, 0, -1));
  const auto f = doorgeom::plane_frame::make(pl, V(0, -1, 0), V(0.5f, -1, 2));
  doorgeom::hull_workspace ws;
  std::vector<Eigen::Vector2f> hull;
  doorgeom::region_hull(view, region.begin(), region.end(), f, ws, hull);
  ASSERT_EQ(hull.size(), 4u);  // a rectangle, collinear points removed
  EXPECT_NEAR(std::abs(doorgeom::detail::signed_area_raw(hull.data(), hull.size())), 0.8f * 1.8f,
              1e-4f);
  std::vector<std::uint32_t> out;
  doorgeom::refill_from_hull(view, f, hull, 0.005f, 0.0f, out);
  EXPECT_EQ(out.size(), region.size() + 1);  // + the point within the slab
  doorgeom::refill_from_hull(view, f, hull, 0.005f, 0.11f, out);
  EXPECT_EQ(out.size(), 21u * 41u + 1);  // the hull grown by 11 cm takes back the whole leaf
  EXPECT_THROW((void)doorgeom::refill_from_hull(view, f, hull, -1.0f, 0.0f, out),
               doorgeom::invalid_argument);
  // Degenerate regions: fewer than three points, collinear points.
  std::vector<std::uint32_t> two = {0, 1};
  doorgeom::region_hull(view, two.begin(), two.end(), f, ws, hull);
  EXPECT_LT(hull.size(), 3u);
  EXPECT_EQ(doorgeom::refill_from_hull(view, f, hull, 0.01f, 0.0f, out), 0u);
  std::vector<std::uint32_t> col = {0, 1, 2, 3};  // i = 0, j = 0..3: one vertical line
  EXPECT_LT(doorgeom::region_hull(view, col.begin(), col.end(), f).size(), 3u);
}

// Dropping the points inside the octagon of extreme points before the monotone chain changes
// nothing: the hull equals the hull of all points, vertex for vertex, on random clouds, a dense
// raster (many collinear points on the boundary), duplicates and a few points.
TEST(cloud_convex_hull, interior_prefilter_keeps_the_hull_exactly) {
  doorgeom::random_engine rng(17);
  for (int t = 0; t < 60; ++t) {
    std::vector<Eigen::Vector2f> pts;
    const int n = t < 5 ? 3 + t * 4 : 200 + 97 * t;
    for (int i = 0; i < n; ++i) {
      if (t % 3 == 0) {  // raster with duplicates
        const float x = 0.01f * static_cast<float>(rng.uniform_int(0, 80));
        pts.emplace_back(x, 0.01f * static_cast<float>(rng.uniform_int(0, 200)));
      } else if (t % 3 == 1) {  // disc around an offset centre
        const float a = rng.uniform<float>(0, 6.2831853f), r = std::sqrt(rng.uniform<float>(0, 1));
        pts.emplace_back(3.0f + r * std::cos(a), -2.0f + 0.5f * r * std::sin(a));
      } else {
        pts.emplace_back(rng.uniform<float>(-1, 1), rng.uniform<float>(-0.2f, 0.2f));
      }
    }
    if (t == 7) pts.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.0f);
    std::vector<Eigen::Vector2f> all = pts, kept = pts, h1(pts.size() + 1), h2(pts.size() + 1);
    h1.resize(doorgeom::detail::convex_hull_raw(all.data(), all.size(), h1.data()));
    doorgeom::detail::drop_hull_interior(kept);
    if (n >= 1000) {
      EXPECT_LT(kept.size(), pts.size() / 2) << t;  // the filter does drop points
    }
    h2.resize(doorgeom::detail::convex_hull_raw(kept.data(), kept.size(), h2.data()));
    EXPECT_EQ(h1, h2) << t;
  }
}

}  // namespace test_cloud_convex_hull
