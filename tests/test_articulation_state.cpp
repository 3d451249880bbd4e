// SPDX-License-Identifier: BSD-3-Clause
// teaching-doors-drawers-ddd DDD-SE (§V): the RoI, a drawer far out, the aligned door, an empty
// frame and the allocation-free hot path, on hand-built ray-cast frames.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "articulation_scene.hpp"
#include "doorgeom/articulation/state.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_articulation_state {

namespace {

using Eigen::Vector3d;
using namespace doorgeom;

using test::cabinet;
using test::cabinet_drawer;

TEST(articulation_state, aligned_door_and_empty_frame) {
  pinhole_camerad cam;
  const part_model m = test::wall_door();
  image<float> nan(cam.width, cam.height, std::numeric_limits<float>::quiet_NaN());
  depth_frame f;
  f.depth = nan.view();
  const state_result r = estimate_state(m, f, cam);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.aligned);
  // at the aligned state the panel's plane contains the camera centre
  const Eigen::Isometry3d T = T_camera_panel(m, r.state);
  EXPECT_NEAR(T.linear().col(0).dot(-T.translation()), 0, std::abs(m.r.x()) + 1e-9);
  EXPECT_GE(m.o * r.state, 0);
  part_model d = m;
  d.type = part_type::drawer;
  d.r.setZero();
  d.o = 1;
  EXPECT_FALSE(estimate_state(d, f, cam).found);
}

TEST(articulation_state, roi_of_section_v) {  // §V: s_y, s_z + 10 %, 1.1 m in x
  const part_model d = cabinet_drawer();      // 0.7 x 0.25 m front
  Eigen::Vector3d lo, hi;
  const state_params p;
  detail::roi_box(d, p, lo, hi);
  EXPECT_NEAR(lo.x(), -0.05, 1e-12);
  EXPECT_NEAR(hi.x(), 1.05, 1e-12);
  EXPECT_NEAR(hi.y() - lo.y(), 0.77, 1e-12);
  EXPECT_NEAR(hi.z() - lo.z(), 0.275, 1e-12);
  EXPECT_NEAR(lo.z(), -0.1375, 1e-12);
  // a door: centred on r_y, towards the side its free edge swings to (-o sign(r_y))
  const part_model m = test::wall_door();  // o = -1, r_y = 0.4
  detail::roi_box(m, p, lo, hi);
  EXPECT_NEAR(lo.x(), -0.05, 1e-12);
  EXPECT_NEAR(hi.x(), 1.05, 1e-12);
  EXPECT_NEAR(0.5 * (lo.y() + hi.y()), 0.4, 1e-12);
  EXPECT_NEAR(hi.y() - lo.y(), 0.88, 1e-12);
  EXPECT_NEAR(hi.z() - lo.z(), 2.2, 1e-12);
  // a drawer pulled out 1 m still lies in the RoI
  pinhole_camerad cam;
  const image<float> out = test::render(cam, cabinet(d, 1.0));
  depth_frame f;
  f.depth = out.view();
  const state_result r = estimate_state(d, f, cam);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.state, 1.0, 0.01);
  // §V's patches of at least 1000 points: the value, and that the bound is applied (no patch of
  // the frame holds ten million points)
  EXPECT_EQ(state_params{}.min_patch_points, 1000u);
  EXPECT_EQ(state_params::paper().min_patch_points, 1000u);
  state_params huge;
  huge.min_patch_points = 10000000;
  EXPECT_FALSE(estimate_state(d, f, cam, huge).found);
}

TEST(articulation_state, no_allocation_once_warm) {
#ifdef DOORGEOM_NO_ALLOCATION_COUNTER
  GTEST_SKIP() << "allocation counter not linked (sanitizer build)";
#endif
  pinhole_camerad cam;
  const part_model m = test::wall_door();
  const image<float> a = test::render(cam, test::wall_with_doorway(m, -0.5));
  const image<float> b = test::render(cam, test::wall_with_doorway(m, -0.9));
  depth_frame fa, fb;
  fa.depth = a.view();
  fb.depth = b.view();
  state_workspace ws;
  state_result r;
  const state_params p;
  estimate_state(m, fa, cam, p, ws, r);
  estimate_state(m, fb, cam, p, ws, r);
  std::size_t n;
  {
    test::count_allocations scope;
    estimate_state(m, fa, cam, p, ws, r);
    n = scope.count();
  }
  EXPECT_EQ(n, 0u);
  EXPECT_NEAR(r.state, -0.5, 5 * M_PI / 180);
}

}  // namespace

}  // namespace test_articulation_state
