// SPDX-License-Identifier: BSD-3-Clause
// §III-D handle candidates (detect/door_leaf/handle.hpp): clusters of inner border points rated
// by kwidth, kheight, dfloor and dframe; outside the frame lines or below min_handle_cells: none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <doorgeom/detect/door_leaf/handle.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_handle {

namespace dg = doorgeom;
namespace st = doorgeom::door_leaf_stages;

namespace {
// A box of inner border points 0.11 x 0.08 m at s0, t0 (1 cm grid).
void box(dg::door_leaf_workspace& ws, dg::boundary_result& br, float s0, float t0) {
  for (int i = 0; i <= 11; ++i)
    for (int j = 0; j <= 8; ++j) {
      br.inner.push_back(static_cast<std::uint32_t>(ws.leaf_2d.size()));
      ws.leaf_2d.emplace_back(s0 + 0.01f * i, t0 + 0.01f * j);
    }
}
}  // namespace

TEST(detect_door_leaf_handle, the_table_1_handle_is_found_and_measured) {
  const auto p = dg::door_leaf_params::paper();
  dg::door_leaf_workspace ws;
  dg::boundary_result br;
  box(ws, br, 0.8f, 1.01f);  // centre 1.05 above the floor, 0.09 from the right frame line
  box(ws, br, 1.2f, 1.01f);  // outside the right frame line: not a handle
  dg::vertical_line L, R;
  L.a = 0;
  R.a = 1;
  L.t_max = R.t_max = 2;
  dg::door_leaf d;
  d.floor_t = 0;
  st::find_handle(br, L, R, 0.01f, p, ws, d);
  ASSERT_TRUE(d.has_handle);
  EXPECT_NEAR(d.handle_width, 0.11, 1e-5);
  EXPECT_NEAR(d.handle_height, 0.08, 1e-5);
  EXPECT_NEAR(d.handle_floor, 1.05, 1e-5);
  EXPECT_NEAR(d.handle_frame, 0.09, 1e-5);
  EXPECT_NEAR(d.handle_corners[0].x(), 0.8f, 1e-6f);
  // min_handle_cells: 12 cells of 1 cm exceed the 11 cm box.
  auto q = p;
  q.min_handle_cells = 12;
  dg::door_leaf e;
  st::find_handle(br, L, R, 0.01f, q, ws, e);
  EXPECT_FALSE(e.has_handle);
}

TEST(detect_door_leaf_handle, a_handle_joined_to_a_glass_hole_is_split_off) {
  dg::door_leaf_workspace ws;
  dg::boundary_result br;
  // A hole 0.4 m wide and 0.6 m tall (a glass inlay's border: its rows of points) with the
  // handle's box joined to its right edge at 1.0 m.
  for (int j = 0; j <= 60; ++j)
    for (const float s : {0.2f, 0.6f}) {
      br.inner.push_back(static_cast<std::uint32_t>(ws.leaf_2d.size()));
      ws.leaf_2d.emplace_back(s, 0.7f + 0.01f * j);
    }
  for (int i = 0; i <= 40; ++i)
    for (const float t : {0.7f, 1.3f}) {
      br.inner.push_back(static_cast<std::uint32_t>(ws.leaf_2d.size()));
      ws.leaf_2d.emplace_back(0.2f + 0.01f * i, t);
    }
  box(ws, br, 0.61f, 1.01f);
  dg::vertical_line L, R;
  L.a = 0;
  R.a = 1;
  L.t_max = R.t_max = 2;
  auto p = dg::door_leaf_params::paper();
  dg::door_leaf d;
  st::find_handle(br, L, R, 0.01f, p, ws, d);
  ASSERT_TRUE(d.has_handle);  // the whole hole, rated badly
  EXPECT_GT(d.handle_width, 0.4);
  p.handle_split_deviations = 2.0f;
  dg::door_leaf e;
  st::find_handle(br, L, R, 0.01f, p, ws, e);
  ASSERT_TRUE(e.has_handle);
  EXPECT_LT(e.handle_width, 0.2);  // the handle's columns only
}

// dfloor is measured from the floor (d.floor_t), dframe to the *nearer* frame line, and of two
// holes inside the frame lines the better rated one is the handle (§III-D, Table I).
TEST(detect_door_leaf_handle, dfloor_from_the_floor_dframe_to_the_nearer_line_best_hole_wins) {
  const auto p = dg::door_leaf_params::paper();
  dg::door_leaf_workspace ws;
  dg::boundary_result br;
  box(ws, br, 0.3f, 0.40f);  // a hole low on the leaf (dfloor 0.64 above a floor at -0.2)
  box(ws, br, 0.1f, 0.81f);  // the handle: 1.05 above the floor, 0.1 from the left line
  dg::vertical_line L, R;
  L.a = 0;
  R.a = 1;
  L.t_max = R.t_max = 2;
  dg::door_leaf d;
  d.floor_t = -0.2;
  st::find_handle(br, L, R, 0.01f, p, ws, d);
  ASSERT_TRUE(d.has_handle);
  EXPECT_NEAR(d.handle_floor, 1.05, 1e-5);
  EXPECT_NEAR(d.handle_frame, 0.1, 1e-5);  // 0.79 to the right line
  EXPECT_NEAR(d.handle_corners[0].y(), 0.81f, 1e-6f);
}

}  // namespace test_detect_door_leaf_handle
