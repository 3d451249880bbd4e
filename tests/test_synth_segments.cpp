// SPDX-License-Identifier: BSD-3-Clause
// Ground-truth line segments: they lie on the rendered intensity edges (gradient peak within
// 1 px across the segment), they respect occlusion, and a displaced segment fails the check.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <doorgeom/synth.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_synth_segments {

namespace ds = doorgeom::synth;
using ds::vec2d;
using ds::vec3d;

namespace {

double sample(const doorgeom::image<std::uint8_t>& g, double x, double y) {
  const int w = g.width(), h = g.height();
  x = std::clamp(x, 0.0, double(w - 1) - 1e-9);
  y = std::clamp(y, 0.0, double(h - 1) - 1e-9);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  return (1 - fy) * ((1 - fx) * g(x0, y0) + fx * g(x0 + 1, y0)) +
         fy * ((1 - fx) * g(x0, y0 + 1) + fx * g(x0 + 1, y0 + 1));
}

struct edge_check {
  std::size_t samples = 0;
  std::size_t within = 0;
};

/// For samples along the segment's inner 80 %, the offset across it (in [-3, 3] px) where the
/// intensity step |I(o + 0.5) - I(o - 0.5)| peaks; counts peaks within 1 px of the segment.
/// Samples closer than 3.5 px to another ground-truth segment are skipped: two real edges that
/// close together (a casing's front and back lines, a skirting's bottom and the floor) make the
/// peak ambiguous.
edge_check check_segment(const doorgeom::image<std::uint8_t>& g, const doorgeom::segment<double>& s,
                         double shift, const std::vector<ds::segment_truth>& all,
                         std::size_t self) {
  edge_check c;
  const vec2d d = (s.b - s.a).normalized();
  const vec2d n(-d.y(), d.x());
  const double len = (s.b - s.a).norm();
  for (double t = 0.1 * len; t <= 0.9 * len; t += 2.0) {
    const vec2d p = s.a + t * d + shift * n;
    if (p.x() < 4 || p.y() < 4 || p.x() > g.width() - 5 || p.y() > g.height() - 5) continue;
    const vec2d on = s.a + t * d;
    bool crowded = false;
    for (std::size_t k = 0; k < all.size() && !crowded; ++k)
      crowded = k != self && doorgeom::distance_to_segment(on, all[k].seg) < 3.5;
    if (crowded) continue;
    double best = -1, best_o = 0;
    for (double o = -3.0; o <= 3.0 + 1e-9; o += 0.25) {
      const vec2d q1 = p + (o + 0.5) * n, q0 = p + (o - 0.5) * n;
      const double step = std::abs(sample(g, q1.x(), q1.y()) - sample(g, q0.x(), q0.y()));
      if (step > best + 1e-9) {
        best = step;
        best_o = o;
      }
    }
    ++c.samples;
    if (std::abs(best_o) <= 1.0) ++c.within;
  }
  return c;
}

}  // namespace

TEST(synth_segments, ground_truth_segments_lie_on_intensity_edges) {
  ds::render_options opt;
  opt.noise_free = true;
  std::size_t total = 0, within = 0, segments = 0, good_segments = 0;
  std::size_t shifted_total = 0, shifted_within = 0;
  // half-size frames keep the test fast; unoptimised (sanitizer) builds check fewer frames
#ifdef NDEBUG
  const std::vector<std::string> names{"corridor_lines", "door_leaf_3d", "approach"};
  const std::vector<std::size_t> indices{0, 2};
#else
  const std::vector<std::string> names{"corridor_lines", "door_leaf_3d"};
  const std::vector<std::size_t> indices{0};
#endif
  for (const std::string& name : names) {
    for (std::size_t index : indices) {
      const ds::frame f = ds::render(ds::scaled(ds::presets::make(name, 7, index), 0.5), opt);
      for (std::size_t i = 0; i < f.truth.segments.size(); ++i) {
        const ds::segment_truth& s = f.truth.segments[i];
        if (s.contrast < 15.0 || doorgeom::length(s.seg) < 15.0) continue;
        const edge_check c = check_segment(f.gray, s.seg, 0.0, f.truth.segments, i);
        if (c.samples < 5) continue;
        ++segments;
        total += c.samples;
        within += c.within;
        if (c.within >= 0.8 * double(c.samples)) ++good_segments;
        const edge_check sc = check_segment(f.gray, s.seg, 3.0, f.truth.segments, i);
        shifted_total += sc.samples;
        shifted_within += sc.within;
      }
    }
  }
  ASSERT_GT(segments, 10u);
  const double rate = double(within) / double(total);
  const double seg_rate = double(good_segments) / double(segments);
  EXPECT_GT(rate, 0.95) << within << " of " << total << " samples";
  EXPECT_GT(seg_rate, 0.9) << good_segments << " of " << segments << " segments";
  // the check can fail: the same segments moved 3 px sideways are mostly off the edge
  EXPECT_LT(double(shifted_within) / double(shifted_total), 0.5);
}

TEST(synth_segments, occluded_edges_are_removed) {
  // a wall with a door; a box in front hides the middle of the door's left jamb edges
  ds::shot sh;
  ds::scene& s = sh.world;
  const int wall = s.add_material({{0.85, 0.85, 0.85}, ds::finish::matte, 0.0, 0.05});
  const int floor = s.add_material({{0.35, 0.35, 0.35}, ds::finish::matte, 0.0, 0.05});
  const int red = s.add_material({{0.8, 0.1, 0.1}, ds::finish::matte, 0.0, 0.05});
  ds::add_floor_and_ceiling(s, -5, 5, -5, 8, 0, floor, floor);
  const ds::wall_frame w =
      ds::make_wall(vec3d(-5, 3, 0), vec3d(5, 3, 0), vec3d(0, 0, 0), 2.6, 0.15);
  ds::door_spec d;
  d.leaf_material.albedo = {0.3, 0.2, 0.1};
  d.frame_material.albedo = {0.2, 0.2, 0.25};
  const double cu = 5.0;  // the wall runs from x = 5 to x = -5 (front towards -y): u = 5 is x = 0
  ds::build_wall(s, w, {ds::door_opening(d, cu)}, wall);
  ds::add_door(s, w, d, cu);
  s.lights.push_back(ds::light{vec3d(0, 1, 2.5), 1.0, 3.0});
  sh.camera = doorgeom::pinhole_camerad::from_hfov(200, 150, doorgeom::deg2rad(70.0));
  sh.T_world_camera = ds::camera_pose(vec3d(0, -0.5, 1.2), doorgeom::deg2rad(90.0), 0.0);
  const ds::frame open_view = ds::render(sh);
  std::size_t frame_edges = 0;
  double longest = 0;
  for (const auto& t : open_view.truth.segments)
    if (t.kind == ds::edge_kind::door_frame_outer) {
      ++frame_edges;
      longest = std::max(longest, doorgeom::length(t.seg));
    }
  EXPECT_GE(frame_edges, 3u);  // left, top, right (front casing)
  // a floating block between camera and door, in front of the middle of the door's left side
  s.boxes.push_back(ds::detail::make_box(ds::mat3d::Identity(), vec3d(-0.45, 1.5, 1.0),
                                         vec3d(0.15, 0.15, 0.3), red, ds::surface_class::distractor,
                                         s.new_instance()));
  const ds::frame hidden = ds::render(sh);
  // every ground-truth segment sample must not be covered by the pillar
  for (const auto& t : hidden.truth.segments) {
    if (t.instance == s.next_instance - 1) continue;
    for (double f = 0.05; f <= 0.95; f += 0.1) {
      const vec2d p = t.seg.a + f * (t.seg.b - t.seg.a);
      const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
      // the pillar's own pixels may neighbour a visible edge; test one pixel further in
      bool deep_inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int uu = std::clamp(u + dx, 0, 199), vv = std::clamp(v + dy, 0, 149);
          deep_inside = deep_inside && hidden.label(uu, vv) ==
                                           static_cast<std::uint8_t>(ds::surface_class::distractor);
        }
      EXPECT_FALSE(deep_inside) << "segment through the occluder at " << p.transpose();
    }
  }
  // the occluder splits the door's left edges: more pieces than before, none longer
  std::size_t pieces = 0;
  double longest_hidden = 0;
  for (const auto& t : hidden.truth.segments)
    if (t.kind == ds::edge_kind::door_frame_outer) {
      ++pieces;
      longest_hidden = std::max(longest_hidden, doorgeom::length(t.seg));
    }
  EXPECT_GT(pieces, frame_edges);
  EXPECT_LE(longest_hidden, longest + 1e-9);
}

TEST(synth_segments, segments_are_finite_and_inside_the_image) {
  for (const std::string& name : ds::presets::names()) {
    ds::render_options opt;
    opt.images = true;
#ifdef NDEBUG
    const ds::frame f = ds::render(ds::scaled(ds::presets::make(name, 2, 1), 0.25), opt);
#else
    const ds::frame f = ds::render(ds::scaled(ds::presets::make(name, 2, 1), 0.125), opt);
#endif
    for (const auto& s : f.truth.segments) {
      ASSERT_TRUE(doorgeom::all_finite(s.seg.a) && doorgeom::all_finite(s.seg.b)) << name;
      for (const vec2d& p : {s.seg.a, s.seg.b}) {
        EXPECT_GE(p.x(), -1e-9) << name;
        EXPECT_GE(p.y(), -1e-9) << name;
        EXPECT_LE(p.x(), f.camera.width - 1 + 1e-9) << name;
        EXPECT_LE(p.y(), f.camera.height - 1 + 1e-9) << name;
      }
      EXPECT_GE(doorgeom::length(s.seg), opt.min_segment_length - 1e-9) << name;
      EXPECT_GT(s.depth_a, 0) << name;
      EXPECT_GT(s.depth_b, 0) << name;
    }
  }
}

}  // namespace test_synth_segments
