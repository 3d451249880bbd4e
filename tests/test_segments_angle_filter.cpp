// SPDX-License-Identifier: BSD-3-Clause
// Pre-clustering angle filter (thesis §4.2.4 with the angles of §4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <doorgeom/segments/angle_filter.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_segments_angle_filter {

namespace {
using doorgeom::segment2d;
using doorgeom::segment_orientation;

segment2d at_angle(double deg, double len = 50) {
  const double r = deg * 3.14159265358979323846 / 180;
  return segment2d(10, 10, 10 + len * std::cos(r), 10 + len * std::sin(r));
}

TEST(segments_angle_filter, thesis_bounds) {
  const doorgeom::angle_filter_params p;
  for (double deg : {0.0, 10.0, 29.5, 150.5, 180.0, -20.0})
    EXPECT_EQ(doorgeom::classify_orientation(at_angle(deg), p), segment_orientation::horizontal)
        << deg;
  for (double deg : {80.5, 90.0, 95.0, 99.5, 270.0, -85.0})
    EXPECT_EQ(doorgeom::classify_orientation(at_angle(deg), p), segment_orientation::vertical)
        << deg;
  for (double deg : {30.5, 45.0, 79.5, 100.5, 135.0})
    EXPECT_EQ(doorgeom::classify_orientation(at_angle(deg), p), segment_orientation::outlier)
        << deg;
  // Orientation-free: reversing a segment does not change its group.
  const segment2d s = at_angle(85);
  EXPECT_EQ(doorgeom::classify_orientation(segment2d(s.b, s.a)), segment_orientation::vertical);
}

TEST(segments_angle_filter, exactly_axis_aligned_segments_float_and_double) {
  // pi/2 rad converts to slightly more than 90 degrees; the bound 90 must still include it.
  EXPECT_EQ(doorgeom::classify_orientation(segment2d(5, 5, 5, 40)), segment_orientation::vertical);
  EXPECT_EQ(doorgeom::classify_orientation(doorgeom::segment2f(5, 5, 5, 40)),
            segment_orientation::vertical);
  EXPECT_EQ(doorgeom::classify_orientation(segment2d(5, 40, 5, 5)), segment_orientation::vertical);
  EXPECT_EQ(doorgeom::classify_orientation(segment2d(0, 3, 7, 3)), segment_orientation::horizontal);
  EXPECT_EQ(doorgeom::classify_orientation(doorgeom::segment2f(7, 3, 0, 3)),
            segment_orientation::horizontal);
}

TEST(segments_angle_filter, groups_in_input_order_and_degenerate_are_outliers) {
  const double nan = std::nan("");
  const std::vector<segment2d> segs{
      at_angle(88), at_angle(5), at_angle(45), segment2d(1, 1, 1, 1), segment2d(nan, 0, 1, 1),
      at_angle(-3), at_angle(91)};
  const auto r = doorgeom::filter_by_angle(segs);
  EXPECT_EQ(r.vertical, (std::vector<std::size_t>{0, 6}));
  EXPECT_EQ(r.horizontal, (std::vector<std::size_t>{1, 5}));
  EXPECT_EQ(r.outliers, (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_EQ(doorgeom::select(segs, r.vertical).size(), 2u);
  const auto e = doorgeom::filter_by_angle(std::vector<segment2d>{});
  EXPECT_TRUE(e.vertical.empty() && e.horizontal.empty() && e.outliers.empty());
}

TEST(segments_angle_filter, custom_bounds) {
  doorgeom::angle_filter_params p;
  p.vertical_min_deg = 60;
  p.horizontal_max_deg = 10;
  EXPECT_EQ(doorgeom::classify_orientation(at_angle(65), p), segment_orientation::vertical);
  EXPECT_EQ(doorgeom::classify_orientation(at_angle(20), p), segment_orientation::outlier);
  (void)doorgeom::filter_by_angle(std::vector<segment2d>{at_angle(1)}, p);
  // Both bounds inclusive: an exactly vertical segment (90 after the clamp) with the range [90, 90]
  p.vertical_min_deg = 90;
  EXPECT_EQ(doorgeom::classify_orientation(segment2d(5, 5, 5, 40), p),
            segment_orientation::vertical);
}

TEST(segments_angle_filter, bad_bounds_throw_naming_the_parameter) {
  const std::vector<segment2d> segs{at_angle(1)};
  auto message = [&](doorgeom::angle_filter_params p) -> std::string {
    try {
      (void)doorgeom::filter_by_angle(segs, p);
    } catch (const doorgeom::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  doorgeom::angle_filter_params p;
  p.vertical_min_deg = -1;
  EXPECT_NE(message(p).find("vertical_min_deg"), std::string::npos);
  p = {};
  p.vertical_max_deg = 91;
  EXPECT_NE(message(p).find("vertical_max_deg"), std::string::npos);
  p = {};
  p.horizontal_min_deg = -0.5;
  EXPECT_NE(message(p).find("horizontal_min_deg"), std::string::npos);
  p = {};
  p.horizontal_max_deg = 100;
  EXPECT_NE(message(p).find("horizontal_max_deg"), std::string::npos);
  p = {};
  p.horizontal_max_deg = std::nan("");
  EXPECT_NE(message(p).find("horizontal_max_deg"), std::string::npos);
  p = {};
  p.vertical_min_deg = 89;
  p.vertical_max_deg = 85;
  EXPECT_NE(message(p).find("vertical_min_deg must be <="), std::string::npos);
  p = {};
  p.horizontal_max_deg = 85;
  EXPECT_NE(message(p).find("overlap"), std::string::npos);
}
}  // namespace

}  // namespace test_segments_angle_filter
