// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/core/cloud_view.hpp and traits.hpp: zero-copy point-cloud views over packed and padded
// float buffers, PointCloud2-style byte records with extra fields (unaligned), std::vector of
// Eigen points, Eigen 3xN / Nx3 matrices in both storage orders, maps and blocks; organized
// clouds; the point_traits customization point and DOORGEOM_REGISTER_POINT_3D.
#include <gtest/gtest.h>

#include <doorgeom/core/cloud_view.hpp>
#include <doorgeom/core/traits.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

// --- user point types, adapted at global scope ---------------------------------------------------
namespace user {
struct lidar_point {  // x, y, z consecutive floats plus extra fields: zero-copy
  std::uint32_t stamp;
  float x, y, z;
  std::uint16_t ring;
  float intensity;
};
struct named_point {  // other member names
  float px, py, pz;
};
struct double_point {  // double coordinates: adapted, but must be copied
  double x, y, z;
};
struct split_point {  // floats, but not consecutive
  float x;
  float intensity;
  float y, z;
};
struct manual_point {  // adapted by hand, without layout information
  float v[3];
};
}  // namespace user

DOORGEOM_REGISTER_POINT_3D(user::lidar_point, float, x, y, z)
DOORGEOM_REGISTER_POINT_3D(user::named_point, float, px, py, pz)
DOORGEOM_REGISTER_POINT_3D(user::double_point, double, x, y, z)
DOORGEOM_REGISTER_POINT_3D(user::split_point, float, x, y, z)

namespace doorgeom {
template <>
struct point_traits<user::manual_point> {
  using scalar = float;
  static float x(const user::manual_point& p) noexcept { return p.v[0]; }
  static float y(const user::manual_point& p) noexcept { return p.v[1]; }
  static float z(const user::manual_point& p) noexcept { return p.v[2]; }
};
}  // namespace doorgeom

namespace {
void expect_point(const Eigen::Vector3f& p, float x, float y, float z) {
  EXPECT_EQ(p.x(), x);
  EXPECT_EQ(p.y(), y);
  EXPECT_EQ(p.z(), z);
}
}  // namespace

TEST(core_cloud_view, traits_detection) {
  static_assert(doorgeom::is_point_adapted_v<user::lidar_point>, "");
  static_assert(doorgeom::is_point_layout_compatible_v<user::lidar_point>, "");
  static_assert(doorgeom::is_point_layout_compatible_v<user::named_point>, "");
  static_assert(doorgeom::is_point_adapted_v<user::double_point>, "");
  static_assert(!doorgeom::is_point_layout_compatible_v<user::double_point>, "");
  static_assert(doorgeom::is_point_adapted_v<user::split_point>, "");
  static_assert(!doorgeom::is_point_layout_compatible_v<user::split_point>, "");
  static_assert(doorgeom::is_point_adapted_v<user::manual_point>, "");
  static_assert(!doorgeom::is_point_layout_compatible_v<user::manual_point>, "");
  static_assert(
      doorgeom::point_traits<user::lidar_point>::offset_x == offsetof(user::lidar_point, x), "");
  static_assert(std::is_same<doorgeom::point_traits<user::double_point>::scalar, double>::value,
                "");
  const user::named_point p{1, 2, 3};
  EXPECT_EQ(doorgeom::point_traits<user::named_point>::y(p), 2.0f);
  EXPECT_EQ(doorgeom::point_traits<user::named_point>::z(p), 3.0f);
  SUCCEED();
}

TEST(core_cloud_view, trivially_copyable_and_empty) {
  static_assert(std::is_trivially_copyable<doorgeom::cloud_view>::value, "");
  const doorgeom::cloud_view v;
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.size(), 0u);
  EXPECT_EQ(v.width(), 0u);
  EXPECT_EQ(v.height(), 1u);
  EXPECT_FALSE(v.is_organized());
  EXPECT_THROW((void)v.at(0), doorgeom::invalid_argument);
  EXPECT_NO_THROW((void)doorgeom::cloud_view(nullptr, 0, 12));
  EXPECT_THROW((void)doorgeom::cloud_view(nullptr, 3, 12), doorgeom::invalid_argument);
}

TEST(core_cloud_view, packed_xyz_and_padded_pcl_layout) {
  const float packed[] = {1, 2, 3, 4, 5, 6};
  const auto v = doorgeom::cloud_view::from_xyz(packed, 2);
  EXPECT_EQ(v.size(), 2u);
  EXPECT_EQ(v.point_stride(), 12);
  EXPECT_EQ(v.coord_stride(), 4);
  expect_point(v[1], 4, 5, 6);
  EXPECT_EQ(v.coord(0, 2), 3.0f);
  expect_point(v.at(0), 1, 2, 3);
  EXPECT_THROW((void)v.at(2), doorgeom::invalid_argument);
  // PCL's PointXYZ: x y z and one float of padding (16 bytes).
  struct alignas(16) pcl_like {
    float x, y, z, pad;
  };
  const pcl_like pts[3] = {{1, 2, 3, -9}, {4, 5, 6, -9}, {7, 8, 9, -9}};
  const auto p = doorgeom::cloud_view::from_xyz(&pts[0].x, 3, sizeof(pcl_like));
  EXPECT_EQ(p.point_stride(), 16);
  expect_point(p[2], 7, 8, 9);
  EXPECT_THROW((void)doorgeom::cloud_view::from_xyz(packed, 1, 8), doorgeom::invalid_argument);
  // Organized 3 x 1 is fine; a width/height that does not match the size throws.
  EXPECT_NO_THROW((void)doorgeom::cloud_view::from_xyz(&pts[0].x, 3, 16, 3, 1));
  EXPECT_THROW((void)doorgeom::cloud_view::from_xyz(&pts[0].x, 3, 16, 2, 2),
               doorgeom::invalid_argument);
}

TEST(core_cloud_view, pointcloud2_byte_buffer_with_extra_fields) {
  // A PointCloud2-like record of 29 bytes (odd: every point is misaligned): a double time stamp,
  // then float x, y, z at offset 8, a uint8 ring, a float intensity; 3 x 2 organized.
  constexpr std::size_t step = 29, x_off = 8;
  const std::size_t w = 3, h = 2;
  std::vector<unsigned char> data(step * w * h + 1);
  unsigned char* base = data.data() + 1;  // misaligned start as well
  for (std::size_t i = 0; i < w * h; ++i) {
    unsigned char* rec = base + i * step;
    const double t = 1e9 + double(i);
    const float xyz[3] = {float(i), 10.0f + float(i), 20.0f + float(i)};
    const std::uint8_t ring = std::uint8_t(i);
    const float intensity = 0.5f;
    std::memcpy(rec, &t, 8);
    std::memcpy(rec + x_off, xyz, 12);
    std::memcpy(rec + 20, &ring, 1);
    std::memcpy(rec + 21, &intensity, 4);
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(base + 4 * step + x_off + 4, &nan, 4);  // point 4 has no measurement (y = NaN)
  const auto v = doorgeom::cloud_view::from_bytes(base, w * h, step, x_off, w, h);
  EXPECT_EQ(v.size(), 6u);
  EXPECT_TRUE(v.is_organized());
  EXPECT_EQ(v.width(), 3u);
  EXPECT_EQ(v.height(), 2u);
  EXPECT_EQ(v.point_stride(), 29);
  expect_point(v[5], 5, 15, 25);
  expect_point(v.at(std::size_t(2), std::size_t(1)), 5, 15, 25);  // column 2, row 1
  expect_point(v.at(std::size_t(0), std::size_t(1)), 3, 13, 23);
  EXPECT_TRUE(v.is_valid(3));
  EXPECT_FALSE(v.is_valid(4));
  EXPECT_TRUE(std::isnan(v[4].y()));
  // Unorganized view of the same bytes.
  const auto u = doorgeom::cloud_view::from_bytes(base, w * h, step, x_off);
  EXPECT_FALSE(u.is_organized());
  EXPECT_EQ(u.width(), 6u);
  expect_point(u[1], 1, 11, 21);
  // x must leave room for y and z inside the record.
  EXPECT_THROW((void)doorgeom::cloud_view::from_bytes(base, 6, step, 18),
               doorgeom::invalid_argument);
  EXPECT_NO_THROW((void)doorgeom::cloud_view::from_bytes(base, 6, step, 17));
  EXPECT_TRUE(doorgeom::cloud_view::from_bytes(nullptr, 0, step, x_off).empty());
}

TEST(core_cloud_view, std_vector_of_eigen_points) {
  std::vector<Eigen::Vector3f> pts{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}};
  const auto v = doorgeom::make_cloud_view(pts);
  EXPECT_EQ(v.size(), 4u);
  EXPECT_FALSE(v.is_organized());
  expect_point(v[3], 10, 11, 12);
  pts[3].x() = -1;  // zero-copy: the view sees the change
  EXPECT_EQ(v[3].x(), -1.0f);
  const auto o = doorgeom::make_cloud_view(pts, 2, 2);
  EXPECT_TRUE(o.is_organized());
  expect_point(o.at(std::size_t(0), std::size_t(1)), 7, 8, 9);
  EXPECT_THROW((void)doorgeom::make_cloud_view(pts, 3, 2), doorgeom::invalid_argument);
  EXPECT_TRUE(doorgeom::make_cloud_view(std::vector<Eigen::Vector3f>{}).empty());
  // With Eigen's aligned allocator too.
  std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>> al{{1, 1, 1}, {2, 2, 2}};
  expect_point(doorgeom::make_cloud_view(al)[1], 2, 2, 2);
}

TEST(core_cloud_view, eigen_3xN_column_and_row_major) {
  Eigen::Matrix3Xf cm(3, 4);  // one point per column, column-major: packed xyz
  Eigen::Matrix<float, 3, Eigen::Dynamic, Eigen::RowMajor> rm(3, 4);  // rows are x, y, z arrays
  for (int i = 0; i < 4; ++i) {
    cm.col(i) << float(i), float(10 + i), float(20 + i);
    rm.col(i) << float(i), float(10 + i), float(20 + i);
  }
  for (const auto& v : {doorgeom::make_cloud_view(cm), doorgeom::make_cloud_view(rm)}) {
    EXPECT_EQ(v.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) expect_point(v[i], float(i), float(10 + i), float(20 + i));
  }
  EXPECT_EQ(doorgeom::make_cloud_view(cm).point_stride(), 12);
  EXPECT_EQ(doorgeom::make_cloud_view(rm).point_stride(), 4);
  EXPECT_EQ(doorgeom::make_cloud_view(rm).coord_stride(), 16);
  // Dynamic-size 3 x N.
  Eigen::MatrixXf dyn = cm;
  expect_point(doorgeom::make_cloud_view(dyn)[2], 2, 12, 22);
  cm(0, 1) = 99;  // zero-copy
  EXPECT_EQ(doorgeom::make_cloud_view(cm)[1].x(), 99.0f);
}

TEST(core_cloud_view, eigen_Nx3_column_and_row_major) {
  Eigen::MatrixX3f cm(5, 3);  // one point per row, column-major: x, y, z arrays
  Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> rm(5, 3);  // packed xyz
  for (int i = 0; i < 5; ++i) {
    cm.row(i) << float(i), float(10 + i), float(20 + i);
    rm.row(i) << float(i), float(10 + i), float(20 + i);
  }
  for (const auto& v : {doorgeom::make_cloud_view(cm), doorgeom::make_cloud_view(rm)}) {
    EXPECT_EQ(v.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) expect_point(v[i], float(i), float(10 + i), float(20 + i));
  }
  EXPECT_EQ(doorgeom::make_cloud_view(cm).point_stride(), 4);
  EXPECT_EQ(doorgeom::make_cloud_view(cm).coord_stride(), 20);
  EXPECT_EQ(doorgeom::make_cloud_view(rm).point_stride(), 12);
  // Dynamic N x 3 (N != 3) and the 3 x 3 ambiguity (a 3 x 3 matrix is read as 3 columns).
  Eigen::MatrixXf dyn = cm;
  expect_point(doorgeom::make_cloud_view(dyn)[4], 4, 14, 24);
  Eigen::Matrix3f sq;
  sq << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  expect_point(doorgeom::make_cloud_view(sq)[0], 1, 4, 7);
  Eigen::Matrix<float, Eigen::Dynamic, 3> n3(3, 3);  // compile-time 3 columns: rows are points
  n3 << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  expect_point(doorgeom::make_cloud_view(n3)[0], 1, 2, 3);
  // Neither 3 rows nor 3 columns.
  EXPECT_THROW((void)doorgeom::make_cloud_view(Eigen::MatrixXf(4, 5)), doorgeom::invalid_argument);
  // Empty matrices.
  EXPECT_TRUE(doorgeom::make_cloud_view(Eigen::Matrix3Xf(3, 0)).empty());
  EXPECT_TRUE(doorgeom::make_cloud_view(Eigen::MatrixX3f(0, 3)).empty());
}

TEST(core_cloud_view, eigen_maps_and_blocks) {
  // A map over a padded buffer (x y z pad per point) with an outer stride of 4 floats.
  std::vector<float> buf{1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0};
  Eigen::Map<const Eigen::Matrix3Xf, Eigen::Unaligned, Eigen::OuterStride<>> map(
      buf.data(), 3, 3, Eigen::OuterStride<>(4));
  const auto v = doorgeom::make_cloud_view(map);
  EXPECT_EQ(v.point_stride(), 16);
  expect_point(v[2], 7, 8, 9);
  // A block of columns of a bigger matrix.
  Eigen::Matrix3Xf m(3, 6);
  for (int i = 0; i < 6; ++i) m.col(i) << float(i), float(i), float(i);
  const auto b = doorgeom::make_cloud_view(m.middleCols(2, 3));
  EXPECT_EQ(b.size(), 3u);
  expect_point(b[0], 2, 2, 2);
  // A block of rows of a column-major N x 3 matrix keeps the full column stride.
  Eigen::MatrixX3f n(6, 3);
  for (int i = 0; i < 6; ++i) n.row(i) << float(i), float(10 + i), float(20 + i);
  const auto r = doorgeom::make_cloud_view(n.middleRows(1, 2));
  EXPECT_EQ(r.size(), 2u);
  expect_point(r[1], 2, 12, 22);
}

TEST(core_cloud_view, registered_point_type_is_viewed_without_copy) {
  std::vector<user::lidar_point> pts(4);
  for (std::size_t i = 0; i < 4; ++i)
    pts[i] = {std::uint32_t(i), float(i), float(2 * i), float(3 * i), std::uint16_t(i), 0.25f};
  const auto v = doorgeom::make_cloud_view(pts);
  EXPECT_EQ(v.size(), 4u);
  EXPECT_EQ(v.point_stride(), std::ptrdiff_t(sizeof(user::lidar_point)));
  expect_point(v[3], 3, 6, 9);
  pts[2].z = -5;  // zero-copy
  EXPECT_EQ(v[2].z(), -5.0f);
  const auto o = doorgeom::make_cloud_view(pts, 2, 2);
  expect_point(o.at(std::size_t(1), std::size_t(1)), 3, 6, 9);
  EXPECT_TRUE(doorgeom::make_cloud_view(std::vector<user::lidar_point>{}).empty());
  std::vector<user::named_point> named{{1, 2, 3}, {4, 5, 6}};
  expect_point(doorgeom::make_cloud_view(named)[1], 4, 5, 6);
}

TEST(core_cloud_view, to_points_copies_any_adapted_type) {
  const std::vector<user::double_point> d{{1.5, 2.5, 3.5}, {-1, -2, -3}};
  const auto pd = doorgeom::to_points(d);
  ASSERT_EQ(pd.size(), 2u);
  expect_point(pd[0], 1.5f, 2.5f, 3.5f);
  const std::vector<user::split_point> s{{1, 99, 2, 3}};
  expect_point(doorgeom::to_points(s)[0], 1, 2, 3);
  const std::vector<user::manual_point> m{{{7, 8, 9}}};
  expect_point(doorgeom::to_points(m)[0], 7, 8, 9);
  const std::vector<user::lidar_point> l{{0, 1, 2, 3, 0, 0}};
  const auto pl = doorgeom::to_points(l);
  expect_point(doorgeom::make_cloud_view(pl)[0], 1, 2, 3);
  EXPECT_TRUE(doorgeom::to_points(std::vector<user::double_point>{}).empty());
}

TEST(core_cloud_view, point_cloud_owning) {
  doorgeom::point_cloud c;
  EXPECT_TRUE(c.view().empty());
  c.points = {{1, 2, 3}, {4, 5, 6}};
  // width 0 (never set): viewed as unorganized.
  auto v = c.view();
  EXPECT_EQ(v.size(), 2u);
  EXPECT_FALSE(v.is_organized());
  c.width = 1;
  c.height = 2;
  v = c.view();
  EXPECT_TRUE(v.is_organized());
  expect_point(v.at(std::size_t(0), std::size_t(1)), 4, 5, 6);
  c.width = 3;
  EXPECT_THROW((void)c.view(), doorgeom::invalid_argument);
}
