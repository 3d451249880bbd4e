// SPDX-License-Identifier: BSD-3-Clause
// The synthetic renderer: exact depth against analytic planes, organized clouds that reproject
// onto their pixels, byte-for-byte determinism, degenerate inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include <doorgeom/io/pcd_write.hpp>
#include <doorgeom/synth.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_synth_render {

namespace ds = doorgeom::synth;
using ds::vec3d;

namespace {

/// A room: floor, one wall in front of the camera (front face y = 3), nothing else.
ds::shot wall_shot(double yaw_deg, double pitch_deg, double roll_deg) {
  ds::shot sh;
  ds::scene& s = sh.world;
  const int wall = s.add_material({{0.8, 0.8, 0.8}, ds::finish::matte, 0.0, 0.05});
  const int floor = s.add_material({{0.4, 0.4, 0.4}, ds::finish::matte, 0.0, 0.05});
  ds::add_floor_and_ceiling(s, -10, 10, -10, 10, 0, floor, floor);
  const ds::wall_frame w =
      ds::make_wall(vec3d(-10, 3, 0), vec3d(10, 3, 0), vec3d(0, 0, 0), 2.6, 0.2);
  ds::build_wall(s, w, {}, wall);
  s.lights.push_back(ds::light{vec3d(0, 1, 2.5), 1.0, 2.0});
  sh.camera = doorgeom::pinhole_camerad::from_hfov(96, 72, doorgeom::deg2rad(70.0));
  sh.T_world_camera = ds::camera_pose(vec3d(0.3, -0.5, 1.1), doorgeom::deg2rad(90.0 + yaw_deg),
                                      doorgeom::deg2rad(pitch_deg), doorgeom::deg2rad(roll_deg));
  return sh;
}

/// z of the hit of pixel (u, v)'s ray with the world plane n.x + d = 0, camera frame.
double analytic_z(const ds::shot& sh, const vec3d& n_world, double d_world, int u, int v) {
  const doorgeom::plane<double> pw(n_world, d_world);
  const doorgeom::plane<double> pc =
      doorgeom::transform(pw, ds::isometry3d(sh.T_world_camera.inverse()));
  const vec3d r((u - sh.camera.cx) / sh.camera.fx, (v - sh.camera.cy) / sh.camera.fy, 1.0);
  return -pc.d / pc.normal.dot(r);
}

}  // namespace

TEST(synth_render, depth_equals_analytic_plane_distance) {
  for (const auto& pose : {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{17, -12, 4},
                           std::array<double, 3>{-25, 8, -7}}) {
    const ds::shot sh = wall_shot(pose[0], pose[1], pose[2]);
    const ds::frame f = ds::render(sh);
    std::size_t wall_px = 0, floor_px = 0;
    for (int v = 0; v < f.camera.height; ++v)
      for (int u = 0; u < f.camera.width; ++u) {
        const auto cls = static_cast<ds::surface_class>(f.label(u, v));
        double expected;
        if (cls == ds::surface_class::wall) {
          expected = analytic_z(sh, vec3d(0, -1, 0), 3.0, u, v);  // -y + 3 = 0
          ++wall_px;
        } else if (cls == ds::surface_class::floor) {
          expected = analytic_z(sh, vec3d(0, 0, 1), 0.0, u, v);
          ++floor_px;
        } else {
          continue;
        }
        ASSERT_NEAR(f.depth(u, v), expected, 1e-6 * expected + 1e-7) << "pixel " << u << "," << v;
      }
    EXPECT_GT(wall_px, 400u);
    EXPECT_GT(floor_px, 40u);
  }
}

TEST(synth_render, corridor_floor_depth_equals_floor_plane) {
  ds::shot sh = ds::presets::corridor_lines(3, 0);
  sh.camera = doorgeom::pinhole_camerad::from_hfov(120, 90, doorgeom::deg2rad(60.0));
  ds::render_options opt;
  opt.images = false;
  const ds::frame f = ds::render(sh, opt);
  std::size_t n = 0;
  for (int v = 0; v < f.camera.height; ++v)
    for (int u = 0; u < f.camera.width; ++u)
      if (f.label(u, v) == static_cast<std::uint8_t>(ds::surface_class::floor)) {
        const double z = analytic_z(sh, vec3d(0, 0, 1), 0.0, u, v);
        ASSERT_NEAR(f.depth(u, v), z, 1e-6 * z);
        ++n;
      }
  EXPECT_GT(n, 200u);
}

TEST(synth_render, organized_cloud_reprojects_onto_its_pixels) {
  for (const std::string name : {"door_leaf_3d", "hallway_sweep", "corridor_lines"}) {
    const ds::frame f = ds::render(ds::scaled(ds::presets::make(name, 5, 2), 0.125));
    const auto& cam = f.depth_camera;
    ASSERT_EQ(f.cloud.width, static_cast<std::size_t>(cam.width)) << name;
    ASSERT_EQ(f.cloud.height, static_cast<std::size_t>(cam.height)) << name;
    std::size_t valid = 0;
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const Eigen::Vector3f p =
            f.cloud.points[static_cast<std::size_t>(v) * cam.width + static_cast<std::size_t>(u)];
        const float z = f.depth(u, v);
        if (!std::isfinite(z)) {
          EXPECT_FALSE(std::isfinite(p.z()));
          continue;
        }
        ++valid;
        const auto px = cam.project(p.cast<double>());
        ASSERT_TRUE(px.has_value());
        ASSERT_NEAR(px->x(), u, 1e-3) << name;
        ASSERT_NEAR(px->y(), v, 1e-3) << name;
        ASSERT_FLOAT_EQ(p.z(), z);
      }
    EXPECT_GT(valid, static_cast<std::size_t>(cam.width * cam.height / 4)) << name;
  }
}

TEST(synth_render, ideal_cloud_points_lie_on_the_scene_planes) {
  // the wall points of the ideal cloud, moved into the world, satisfy y = 3
  const ds::shot sh = wall_shot(10, -5, 2);
  const ds::frame f = ds::render(sh);
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.cloud.points.size(); ++i) {
    if (f.label.data()[i] != static_cast<std::uint8_t>(ds::surface_class::wall)) continue;
    const vec3d pw = sh.T_world_camera * f.cloud.points[i].cast<double>();
    ASSERT_NEAR(pw.y(), 3.0, 2e-5);
    ++n;
  }
  EXPECT_GT(n, 400u);
}

TEST(synth_render, same_shot_gives_identical_bytes) {
  for (const std::string& name : ds::presets::names()) {
    const ds::frame a = ds::render(ds::scaled(ds::presets::make(name, 11, 3), 0.125));
    const ds::frame b = ds::render(ds::scaled(ds::presets::make(name, 11, 3), 0.125));
    ASSERT_EQ(a.rgb.pixels().size(), b.rgb.pixels().size());
    EXPECT_EQ(0, std::memcmp(a.rgb.data(), b.rgb.data(), 3 * a.rgb.pixels().size())) << name;
    EXPECT_EQ(a.gray.pixels(), b.gray.pixels()) << name;
    EXPECT_EQ(0, std::memcmp(a.depth.data(), b.depth.data(), 4 * a.depth.pixels().size())) << name;
    EXPECT_EQ(a.label.pixels(), b.label.pixels()) << name;
    EXPECT_EQ(a.instance.pixels(), b.instance.pixels()) << name;
    EXPECT_EQ(doorgeom::pcd_string(a.cloud.view(), doorgeom::pcd_format::binary),
              doorgeom::pcd_string(b.cloud.view(), doorgeom::pcd_format::binary))
        << name;
    EXPECT_EQ(doorgeom::pcd_string(a.cloud.view(), doorgeom::pcd_format::ascii),
              doorgeom::pcd_string(b.cloud.view(), doorgeom::pcd_format::ascii))
        << name;
  }
}

TEST(synth_render, different_seeds_give_different_frames) {
  const ds::frame a = ds::render(ds::scaled(ds::presets::corridor_lines(1, 0), 0.125));
  const ds::frame b = ds::render(ds::scaled(ds::presets::corridor_lines(2, 0), 0.125));
  EXPECT_NE(a.gray.pixels(), b.gray.pixels());
  // the noise seed alone changes the image but not the scene's labels
  ds::shot s1 = ds::scaled(ds::presets::door_leaf_3d(1, 0), 0.125), s2 = s1;
  s2.noise_seed += 1;
  const ds::frame c = ds::render(s1), d = ds::render(s2);
  EXPECT_NE(c.gray.pixels(), d.gray.pixels());
  EXPECT_EQ(c.label.pixels(), d.label.pixels());
}

TEST(synth_render, noise_free_images_have_no_noise) {
  ds::render_options opt;
  opt.noise_free = true;
  ds::shot s1 = ds::scaled(ds::presets::door_leaf_3d(1, 4), 0.125), s2 = s1;
  s2.noise_seed = 12345;
  const ds::frame a = ds::render(s1, opt), b = ds::render(s2, opt);
  EXPECT_EQ(a.gray.pixels(), b.gray.pixels());
  EXPECT_EQ(0, std::memcmp(a.depth.data(), b.depth.data(), 4 * a.depth.pixels().size()));
}

TEST(synth_render, empty_and_invalid_input) {
  ds::shot sh;
  sh.camera = doorgeom::pinhole_camerad::from_hfov(32, 24, 1.0);
  const ds::frame f = ds::render(sh);  // empty scene: nothing hit
  EXPECT_EQ(f.rgb.width(), 32);
  for (float z : f.depth.pixels()) EXPECT_TRUE(std::isnan(z));
  for (auto l : f.label.pixels()) EXPECT_EQ(l, 0);
  EXPECT_TRUE(f.truth.segments.empty());
  EXPECT_EQ(f.cloud.points.size(), 32u * 24u);

  ds::shot zero = sh;
  zero.camera.width = 0;
  EXPECT_THROW((void)ds::render(zero), doorgeom::invalid_argument);
  ds::shot bad = wall_shot(0, 0, 0);
  bad.world.boxes[0].material = 99;
  EXPECT_THROW((void)ds::render(bad), doorgeom::invalid_argument);
  EXPECT_THROW((void)ds::presets::make("no_such_preset", 0, 0), doorgeom::invalid_argument);
  EXPECT_THROW((void)ds::make_wall(vec3d(1, 1, 0), vec3d(1, 1, 0), vec3d(0, 0, 0), 2, 0.1),
               doorgeom::invalid_argument);
  ds::scene s;
  const ds::wall_frame w = ds::make_wall(vec3d(0, 0, 0), vec3d(4, 0, 0), vec3d(0, -1, 0), 2.5, 0.1);
  ds::door_spec d;
  d.recess = 0.12;  // deeper than the wall allows
  EXPECT_THROW((void)ds::add_door(s, w, d, 2.0), doorgeom::invalid_argument);
  ds::wall_opening o1{0.5, 1.5, 0, 2}, o2{1.0, 2.0, 0, 2};
  EXPECT_THROW((void)ds::build_wall(s, w, {o1, o2}, 0), doorgeom::invalid_argument);
}

TEST(synth_render, pcd_writer_layout) {
  doorgeom::point_cloud c;
  c.points = {Eigen::Vector3f(1, 2, 3),
              Eigen::Vector3f(std::nanf(""), std::nanf(""), std::nanf("")),
              Eigen::Vector3f(-0.5f, 0.25f, 1e-3f), Eigen::Vector3f(4, 5, 6)};
  c.width = 2;
  c.height = 2;
  const std::string ascii = doorgeom::pcd_string(c.view(), doorgeom::pcd_format::ascii);
  EXPECT_NE(ascii.find("WIDTH 2\nHEIGHT 2\n"), std::string::npos);
  EXPECT_NE(ascii.find("POINTS 4\nDATA ascii\n1 2 3\nnan nan nan\n-0.5 0.25 0.001\n4 5 6\n"),
            std::string::npos);
  const std::uint8_t rgb[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 1, 2, 3};
  const std::string bin = doorgeom::pcd_string(c.view(), doorgeom::pcd_format::binary, rgb);
  const std::size_t header = bin.find("DATA binary\n") + 12;
  ASSERT_EQ(bin.size(), header + 4 * 16);
  float x;
  std::memcpy(&x, bin.data() + header + 16 * 3, 4);
  EXPECT_EQ(x, 4.0f);
  std::uint32_t packed;
  std::memcpy(&packed, bin.data() + header + 12, 4);
  EXPECT_EQ(packed, 0xFF0000u);
  // an empty cloud is a valid file with no points
  const std::string empty = doorgeom::pcd_string(doorgeom::point_cloud{}.view());
  EXPECT_NE(empty.find("POINTS 0\n"), std::string::npos);
}

}  // namespace test_synth_render
