// SPDX-License-Identifier: BSD-3-Clause
// teaching-doors-drawers-ddd DDD-THD as a whole on a rendered demonstration (doorgeom-synth
// `demonstration`): the default pipeline's zero-state plane fit.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "doorgeom/articulation/teach.hpp"
#include "doorgeom/synth.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_articulation_teach_synth {

namespace {

using Eigen::Vector3d;
using namespace doorgeom;

TEST(articulation_teach, zero_state_plane_fit_in_the_pipeline) {
  // DDD-THD on a rendered demonstration (doorgeom-synth `demonstration`, seed 1, sequence 4: a
  // wardrobe door, structured-light depth). The integrated and grid-refined zero state is about
  // 3.5 deg off the closed door, inside the range over which the first-frame fit is flat; the
  // default pipeline's zero-state plane fit puts x_A on the closed front's normal
  namespace ds = doorgeom::synth;
  ds::render_options o;
  o.images = o.labels = o.segments = false;
  std::vector<ds::frame> shots;
  for (const ds::shot& sh : ds::sequences::demonstration(1, 4)) shots.push_back(ds::render(sh, o));
  std::vector<depth_frame> frames;
  for (const ds::frame& f : shots) frames.push_back({f.depth.view(), {}});
  const pinhole_camerad cam = shots[0].depth_camera;
  // the moving part (the one whose state changes most) and its closed panel's normal
  std::size_t part = 0;
  for (std::size_t i = 0; i < shots[0].truth.parts.size(); ++i)
    if (std::abs(shots.back().truth.parts[i].state - shots[0].truth.parts[i].state) >
        std::abs(shots.back().truth.parts[part].state - shots[0].truth.parts[part].state))
      part = i;
  ASSERT_LT(part, shots[0].truth.parts.size());
  Vector3d n0 = shots[0].truth.parts[part].T_camera_panel.linear().col(0);
  if (n0.z() > 0) n0 = -n0;  // towards the camera, as x_A
  auto zero_error_deg = [&](const teach_result& t) {
    const Vector3d x = t.model.T_camera_joint.linear().col(0),
                   z = t.model.T_camera_joint.linear().col(2);
    const Vector3d n = (n0 - n0.dot(z) * z).normalized();
    return std::atan2(x.cross(n).dot(z), x.dot(n)) * 180 / M_PI;
  };
  const teach_result with = teach_from_demonstration(frames, cam);
  ASSERT_TRUE(with.found);
  EXPECT_EQ(with.model.type, part_type::door);
  EXPECT_LT(std::abs(zero_error_deg(with)), 0.5);
  teach_params off;
  off.fit_zero_plane = false;
  const teach_result without = teach_from_demonstration(frames, cam, off);
  ASSERT_TRUE(without.found);
  EXPECT_GT(std::abs(zero_error_deg(without)), 2.0);  // the scene needs the fit
}

}  // namespace

}  // namespace test_articulation_teach_synth
