// SPDX-License-Identifier: BSD-3-Clause
// teaching-doors-drawers-ddd §IV-A: planar patches and moving part hypotheses on hand-built
// ray-cast frames.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "articulation_scene.hpp"
#include "doorgeom/articulation/moving_part.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_articulation_moving_part {

namespace {

using Eigen::Vector3d;
using namespace doorgeom;

using test::door_sequence;
using test::sequence;

TEST(articulation_moving_part, one_mph_per_moving_frame_on_the_door) {
  const part_model m = test::wall_door();
  const sequence s = door_sequence(m, 8, 1.2);
  const moving_parts_result r = extract_moving_parts(s.frames(), pinhole_camerad{});
  ASSERT_GE(r.hypotheses.size(), 5u);
  for (const auto& h : r.hypotheses) {
    // the MPH's x-axis is the panel normal of its frame
    const Vector3d x = T_camera_panel(m, s.states[h.frame]).linear().col(0);
    EXPECT_GT(h.T_camera_panel.linear().col(0).dot(x), std::cos(3 * M_PI / 180)) << h.frame;
    EXPECT_NEAR(h.size.z(), 2.0, 0.3) << h.frame;  // the height (the width may be partial)
  }
}

TEST(articulation_moving_part, planar_patches_of_a_wall_and_mask) {
  pinhole_camerad cam;
  const image<float> d = test::render(cam, {test::aabb({-3, -2, 2.5}, {3, 2, 2.6})});
  planar_patches_workspace ws;
  planar_patches_result r;
  depth_frame f;
  f.depth = d.view();
  planar_patches(f, cam, planar_patch_params{}, ws, r);
  ASSERT_EQ(r.patches(), 1u);
  EXPECT_EQ(r.offsets[1], 160u * 120u);  // the whole subsampled image
  image<std::uint8_t> mask(cam.width, cam.height, 0);
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width / 2; ++x) mask(x, y) = 1;
  f.mask = mask.view();
  planar_patches(f, cam, planar_patch_params{}, ws, r);
  ASSERT_EQ(r.patches(), 1u);
  EXPECT_EQ(r.offsets[1], 80u * 120u);
  image<std::uint8_t> small(10, 10, 0);
  f.mask = small.view();
  EXPECT_THROW((void)planar_patches(f, cam, planar_patch_params{}, ws, r), invalid_argument);
}

}  // namespace

}  // namespace test_articulation_moving_part
