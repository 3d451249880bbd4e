// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <limits>

#include <doorgeom/core/image_view.hpp>
#include <doorgeom/segments/fill_ratio.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_segments_fill_ratio {

namespace dg = doorgeom;
using seg = dg::segment<double>;

namespace {
dg::image<std::uint8_t> edge_row(int w, int h, int y, int x0, int x1) {
  dg::image<std::uint8_t> img(w, h, 0);
  for (int x = x0; x <= x1; ++x) img(x, y) = 255;
  return img;
}
}  // namespace

TEST(segments_fill_ratio, full_head_line_fills_completely) {
  const auto edges = edge_row(300, 200, 40, 100, 200);
  // A short piece of the head line, extended to the verticals at x = 100 and x = 200.
  const auto r =
      dg::fill_ratio(seg(140, 40, 160, 40), seg(100, 40, 100, 190), seg(200, 40, 200, 190),
                     dg::image_view<const std::uint8_t>(edges.view()));
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.extended.a.x(), 100, 1e-9);
  EXPECT_NEAR(r.extended.b.x(), 200, 1e-9);
  EXPECT_EQ(r.length, 101u);
  EXPECT_DOUBLE_EQ(r.ratio, 1.0);
}

TEST(segments_fill_ratio, half_filled_and_vertical_reach) {
  const auto edges = edge_row(300, 200, 41, 100, 150);  // edge one row below the walk
  const dg::image_view<const std::uint8_t> v(edges.view());
  const seg head(120, 40, 130, 40), lv(100, 40, 100, 190), rv(200, 40, 200, 190);
  const auto reach1 = dg::fill_ratio(head, lv, rv, v, dg::fill_ratio_params{1});
  EXPECT_NEAR(reach1.ratio, 51.0 / 101.0, 1e-12);
  const auto reach0 = dg::fill_ratio(head, lv, rv, v, dg::fill_ratio_params{0});
  EXPECT_DOUBLE_EQ(reach0.ratio, 0.0);
}

TEST(segments_fill_ratio, tilted_head_line_meets_tilted_verticals) {
  dg::image<std::uint8_t> edges(300, 200, 0);
  for (int x = 0; x < 300; ++x) edges(x, 50 + x / 10) = 1;  // y = 50 + x/10, drawn with floor
  const auto r = dg::fill_ratio(seg(120, 62, 160, 66), seg(95, 40, 90, 190), seg(210, 40, 215, 190),
                                dg::image_view<const std::uint8_t>(edges.view()));
  ASSERT_TRUE(r.valid);
  EXPECT_GT(r.ratio, 0.95);
}

TEST(segments_fill_ratio, degenerate_cases_are_invalid_not_crashes) {
  const dg::image<std::uint8_t> edges(10, 10, 1);
  const dg::image_view<const std::uint8_t> v(edges.view());
  EXPECT_FALSE(dg::fill_ratio(seg(1, 1, 1, 1), seg(0, 0, 0, 9), seg(9, 0, 9, 9), v).valid);
  EXPECT_FALSE(
      dg::fill_ratio(seg(0, 5, 0, 6), seg(0, 0, 0, 9), seg(9, 0, 9, 9), v).valid);  // parallel
  const dg::image<std::uint8_t> empty;
  const auto r = dg::fill_ratio(seg(0, 5, 9, 5), seg(0, 0, 0, 9), seg(9, 0, 9, 9),
                                dg::image_view<const std::uint8_t>(empty.view()));
  EXPECT_TRUE(r.valid);
  EXPECT_DOUBLE_EQ(r.ratio, 0.0);  // outside the (empty) image nothing is filled
  EXPECT_THROW((void)dg::fill_ratio(seg(0, 5, 9, 5), seg(0, 0, 0, 9), seg(9, 0, 9, 9), v,
                                    dg::fill_ratio_params{-1}),
               dg::invalid_argument);
}

// vertical_reach sets the work per walked pixel: it is bounded, and the walk never looks outside
// the image, so a reach far beyond the image height costs no more than the height itself.
TEST(segments_fill_ratio, vertical_reach_is_bounded_and_clipped_to_the_image) {
  const auto edges = edge_row(300, 200, 10, 100, 150);
  const dg::image_view<const std::uint8_t> view(edges.view());
  dg::fill_ratio_params huge;
  huge.vertical_reach = 200000;
  EXPECT_THROW((void)dg::fill_ratio_of<double>({100, 150}, {200, 150}, view, huge),
               dg::invalid_argument);
  huge.vertical_reach = std::numeric_limits<int>::max();
  EXPECT_THROW((void)dg::fill_ratio_of<double>({100, 150}, {200, 150}, view, huge),
               dg::invalid_argument);
  dg::fill_ratio_params tall, height;
  tall.vertical_reach = 100000;
  height.vertical_reach = 200;
  const auto a = dg::fill_ratio_of<double>({100, 150}, {200, 150}, view, tall);
  const auto b = dg::fill_ratio_of<double>({100, 150}, {200, 150}, view, height);
  EXPECT_EQ(a.filled, 51u);
  EXPECT_EQ(a.filled, b.filled);
  EXPECT_EQ(a.length, b.length);
}

}  // namespace test_segments_fill_ratio
