// SPDX-License-Identifier: BSD-3-Clause
// teaching-doors-drawers-ddd: the DDD-THD pipeline and DDD-SE (§V) after it on hand-built
// ray-cast sequences, and bad input.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "articulation_scene.hpp"
#include "doorgeom/articulation/state.hpp"
#include "doorgeom/articulation/teach.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_articulation_teach {

namespace {

using Eigen::Vector3d;
using namespace doorgeom;

using test::cabinet;
using test::cabinet_drawer;
using test::door_sequence;
using test::ease;
using test::sequence;

TEST(articulation_teach, door_taught_from_a_demonstration) {
  const part_model m = test::wall_door();
  const sequence s = door_sequence(m, 16, 80 * M_PI / 180);
  for (const teach_params& p : {teach_params{}, teach_params::paper()}) {
    const teach_result t = teach_from_demonstration(s.frames(), pinhole_camerad{}, p);
    ASSERT_TRUE(t.found);
    EXPECT_EQ(t.model.type, part_type::door);
    const Vector3d z = t.model.T_camera_joint.linear().col(2);
    EXPECT_GT(z.dot(m.T_camera_joint.linear().col(2)), std::cos(2 * M_PI / 180));
    const Vector3d d = t.model.T_camera_joint.translation() - m.T_camera_joint.translation();
    EXPECT_LT((d - d.dot(z) * z).norm(), 0.05);
    EXPECT_NEAR(t.model.size.y(), 0.8, 0.06);
    EXPECT_NEAR(t.model.size.z(), 2.0, 0.06);
    EXPECT_EQ(t.model.o, -1);
    ASSERT_GE(t.states.size(), 10u);
    for (const auto& st : t.states) EXPECT_NEAR(st.state, s.states[st.frame], 5 * M_PI / 180);
  }
  // DDD-SE on every frame (the recommended parameters); beyond 65 deg the panel is seen nearly
  // edge-on from this camera and the state is the aligned one (§V), which may be off by more
  const teach_result t = teach_from_demonstration(s.frames(), pinhole_camerad{});
  for (std::size_t k = 0; k < s.depth.size(); ++k) {
    depth_frame f;
    f.depth = s.depth[k].view();
    const state_result r = estimate_state(t.model, f, pinhole_camerad{});
    ASSERT_TRUE(r.found);
    if (std::abs(s.states[k]) <= 65 * M_PI / 180) {
      EXPECT_NEAR(r.state, s.states[k], 5 * M_PI / 180) << k;
      EXPECT_FALSE(r.aligned) << k;
    } else {
      EXPECT_NEAR(r.state, s.states[k], 15 * M_PI / 180) << k;
    }
  }
}

TEST(articulation_teach, zero_state_plane_fit_recovers_the_closed_front) {
  // a door hypothesis whose zero state is 3 deg off and whose front is 3 cm off the closed panel
  // (inside the flat range of the first-frame grid search): the least-squares plane fit of the
  // first frame puts x_A on the closed panel's normal
  const part_model m = test::wall_door();
  pinhole_camerad cam;
  const image<float> closed = test::render(cam, test::wall_with_doorway(m, 0.0));
  depth_frame f;
  f.depth = closed.view();
  const double off = 3 * M_PI / 180;
  part_hypothesis H;
  H.model = m;
  H.model.T_camera_joint.rotate(Eigen::AngleAxisd(off, Vector3d::UnitZ()));
  H.model.r.x() += 0.03;
  H.states = {{-off, 0}, {-0.5 - off, 5}};  // as read from the turned x_A
  std::vector<Vector3d> pts;
  const teach_params p;
  ASSERT_TRUE(fit_zero_state_plane(H, f, cam, p, pts));
  EXPECT_GT(H.model.T_camera_joint.linear().col(0).dot(m.T_camera_joint.linear().col(0)),
            std::cos(0.1 * M_PI / 180));
  EXPECT_EQ(H.model.r.x(), m.r.x() + 0.03);  // r stays as integrated
  // the states follow the zero state
  EXPECT_NEAR(H.states[0].state, 0.0, 0.1 * M_PI / 180);
  EXPECT_NEAR(H.states[1].state, -0.5, 0.1 * M_PI / 180);
  EXPECT_EQ(H.model.o, -1);
  // the panel's pose at every measured state is the same as before the fit
  for (const auto& st : {std::pair{0.0, -off}, std::pair{-0.5, -0.5 - off}}) {
    part_model before = m;
    before.T_camera_joint.rotate(Eigen::AngleAxisd(off, Vector3d::UnitZ()));
    before.r.x() += 0.03;
    EXPECT_TRUE(
        T_camera_panel(H.model, st.first).isApprox(T_camera_panel(before, st.second), 1e-3));
  }

  // a drawer whose zero state is 4 cm out: moved back onto the closed front
  part_model d = cabinet_drawer();
  const image<float> shut = test::render(cam, cabinet(d, 0.0));
  f.depth = shut.view();
  part_hypothesis D;
  D.model = d;
  D.model.T_camera_joint.pretranslate(0.04 * d.T_camera_joint.linear().col(0));
  D.states = {{-0.04, 0}, {0.16, 3}};
  ASSERT_TRUE(fit_zero_state_plane(D, f, cam, p, pts));
  EXPECT_NEAR((D.model.T_camera_joint.translation() - d.T_camera_joint.translation()).norm(), 0.0,
              0.002);
  EXPECT_NEAR(D.states[0].state, 0.0, 0.002);
  EXPECT_NEAR(D.states[1].state, 0.2, 0.002);

  // nothing measured in the face: no fit, the hypothesis is unchanged
  const image<float> empty(cam.width, cam.height, std::numeric_limits<float>::quiet_NaN());
  f.depth = empty.view();
  part_hypothesis E = H;
  EXPECT_FALSE(fit_zero_state_plane(E, f, cam, p, pts));
  EXPECT_TRUE(E.model.T_camera_joint.isApprox(H.model.T_camera_joint, 0.0));
  // a masked-out face is not measured either
  f.depth = closed.view();
  const image<std::uint8_t> all(cam.width, cam.height, 255);
  f.mask = all.view();
  EXPECT_FALSE(fit_zero_state_plane(E, f, cam, p, pts));
}

TEST(articulation_teach, drawer_taught_and_pushed_back) {
  const part_model m = cabinet_drawer();
  pinhole_camerad cam;
  sequence s;
  for (std::size_t k = 0; k < 12; ++k) {
    const double e = 0.35 * ease(double(k) / 11.0);
    s.states.push_back(e);
    s.depth.push_back(test::render(cam, cabinet(m, e)));
  }
  const teach_result t = teach_from_demonstration(s.frames(), cam);
  ASSERT_TRUE(t.found);
  EXPECT_EQ(t.model.type, part_type::drawer);
  EXPECT_GT(t.model.T_camera_joint.linear().col(0).dot(m.T_camera_joint.linear().col(0)), 0.999);
  EXPECT_NEAR(t.model.size.y(), 0.7, 0.05);
  EXPECT_NEAR(t.model.size.z(), 0.25, 0.05);
  for (const auto& st : t.states) EXPECT_NEAR(st.state, s.states[st.frame], 0.05);
  depth_frame f;
  f.depth = s.depth[8].view();
  const state_result r = estimate_state(t.model, f, cam);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.state, s.states[8], 0.05);
  // pulled and pushed back: a model or none, never a crash
  sequence back = s;
  for (std::size_t k = 0; k < 12; ++k) back.depth.push_back(s.depth[11 - k]);
  const teach_result t2 = teach_from_demonstration(back.frames(), cam);
  if (t2.found) {
    EXPECT_EQ(t2.model.type, part_type::drawer);
  }
}

TEST(articulation_teach, bad_input_gives_no_model_or_a_clear_error) {
  pinhole_camerad cam;
  const part_model m = test::wall_door();
  const sequence s = door_sequence(m, 6, 1.0);
  std::vector<depth_frame> f = s.frames();
  // fewer than three frames
  EXPECT_FALSE(teach_from_demonstration({f[0], f[1]}, cam).found);
  EXPECT_FALSE(teach_from_demonstration({}, cam).found);
  // no motion at all
  EXPECT_FALSE(teach_from_demonstration({f[0], f[0], f[0], f[0]}, cam).found);
  // frames of NaN
  image<float> nan(cam.width, cam.height, std::numeric_limits<float>::quiet_NaN());
  depth_frame n;
  n.depth = nan.view();
  EXPECT_FALSE(teach_from_demonstration({n, n, n, n}, cam).found);
  std::vector<depth_frame> g = f;
  g[2] = n;
  EXPECT_NO_THROW((void)teach_from_demonstration(g, cam));
  // frames of different sizes, a mask of the wrong size
  image<float> small(320, 240, 2.0f);
  g = f;
  g[1].depth = small.view();
  EXPECT_THROW((void)teach_from_demonstration(g, cam), invalid_argument);
  image<std::uint8_t> mask(10, 10, 0);
  g = f;
  g[0].mask = mask.view();
  EXPECT_THROW((void)teach_from_demonstration(g, cam), invalid_argument);
  // two parts moving: the wall door and a second door beside it opening the other way
  part_model m2 = m;
  m2.T_camera_joint.translation().x() += 1.5;
  m2.r.y() = -0.4;
  m2.o = 1;
  std::vector<image<float>> two;
  for (std::size_t k = 0; k < 8; ++k) {
    auto boxes = test::wall_with_doorway(m, -0.15 * double(k));
    boxes.push_back(test::panel_box(m2, 0.15 * double(k)));
    two.push_back(test::render(cam, boxes));
  }
  std::vector<depth_frame> tf(two.size());
  for (std::size_t k = 0; k < two.size(); ++k) tf[k].depth = two[k].view();
  EXPECT_NO_THROW((void)teach_from_demonstration(tf, cam));
  // parameters name the field
  teach_params p;
  p.moving.window = 0;
  try {
    (void)teach_from_demonstration(f, cam, p);
    FAIL();
  } catch (const invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("moving_part_params.window"), std::string::npos);
  }
  state_params sp;
  sp.roi_depth_m = -1;
  depth_frame one;
  one.depth = s.depth[0].view();
  EXPECT_THROW((void)estimate_state(m, one, cam, sp), invalid_argument);
}

}  // namespace

}  // namespace test_articulation_teach
