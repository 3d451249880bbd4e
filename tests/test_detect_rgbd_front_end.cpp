// SPDX-License-Identifier: BSD-3-Clause
// RGB + depth door detector, §4.2 front end (detect/rgbd_door/front_end.hpp) and parameters
// (detect/rgbd_door/params.hpp): depth normalisation, luminance, the colour and depth lines of a
// hand-built doorway, and the parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <doorgeom/detect/rgbd_door/front_end.hpp>
#include <doorgeom/detect/rgbd_door/params.hpp>

#include "rgbd_door_scene.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_rgbd_front_end {

using namespace doorgeom;

namespace {

// The line of `lines` nearest to x = const (vertical) or y = const (horizontal), or null.
const segment2f* near_line(const std::vector<segment2f>& lines, bool vertical, float at,
                           float tol) {
  const segment2f* best = nullptr;
  float bd = tol;
  for (const segment2f& s : lines) {
    const float c = vertical ? 0.5f * (s.a.x() + s.b.x()) : 0.5f * (s.a.y() + s.b.y());
    if (std::abs(c - at) <= bd) bd = std::abs(c - at), best = &s;
  }
  return best;
}

}  // namespace

TEST(detect_rgbd_front_end, normalise_depth_maps_valid_range_to_unit_interval) {
  image<float> d(3, 1);
  d(0, 0) = 2.0f;
  d(1, 0) = std::numeric_limits<float>::quiet_NaN();
  d(2, 0) = 6.0f;
  image<float> n;
  normalise_depth<float>(d.view(), n);
  EXPECT_FLOAT_EQ(n(0, 0), 0.0f);
  EXPECT_TRUE(std::isnan(n(1, 0)));
  EXPECT_FLOAT_EQ(n(2, 0), 1.0f);
  // 0, negative and infinite float depths are missing too
  d(1, 0) = 0.0f;
  normalise_depth<float>(d.view(), n);
  EXPECT_TRUE(std::isnan(n(1, 0)));
  d(1, 0) = std::numeric_limits<float>::infinity();
  normalise_depth<float>(d.view(), n);
  EXPECT_TRUE(std::isnan(n(1, 0)));
  EXPECT_FLOAT_EQ(n(2, 0), 1.0f);
}

TEST(detect_rgbd_front_end, normalise_depth_is_scale_and_offset_free_and_reads_millimetres) {
  image<float> a(4, 1), b(4, 1);
  image<std::uint16_t> mm(4, 1);
  const float v[4] = {1.5f, 2.0f, 4.0f, 3.25f};
  for (int x = 0; x < 4; ++x) {
    a(x, 0) = v[x];
    b(x, 0) = 7.0f * v[x] + 3.0f;  // relative depth of another scale and offset
    mm(x, 0) = static_cast<std::uint16_t>(std::lround(v[x] * 1000));
  }
  mm(3, 0) = 0;  // missing
  image<float> na, nb, nm;
  normalise_depth<float>(a.view(), na);
  normalise_depth<float>(b.view(), nb);
  normalise_depth<std::uint16_t>(mm.view(), nm);
  for (int x = 0; x < 4; ++x) EXPECT_NEAR(na(x, 0), nb(x, 0), 1e-6f);
  EXPECT_FLOAT_EQ(nm(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(nm(2, 0), 1.0f);
  EXPECT_NEAR(nm(1, 0), 0.2f, 1e-6f);
  EXPECT_TRUE(std::isnan(nm(3, 0)));
}

TEST(detect_rgbd_front_end, constant_and_missing_depth_normalise_without_edges) {
  image<float> c(5, 5, 2.5f);
  image<float> n;
  normalise_depth<float>(c.view(), n);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(n(x, y), 0.0f);
  image<float> m(5, 5, std::numeric_limits<float>::quiet_NaN());
  normalise_depth<float>(m.view(), n);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_TRUE(std::isnan(n(x, y)));
}

TEST(detect_rgbd_front_end, luminance_uses_bt601_weights) {
  const std::uint8_t px[9] = {255, 0, 0, 0, 0, 255, 0, 255, 0};
  image<std::uint8_t> g;
  luminance(interleaved_view<const std::uint8_t>(px, 3, 1, 3), g);
  EXPECT_EQ(g(0, 0), 76);   // 0.299 * 255
  EXPECT_EQ(g(1, 0), 29);   // 0.114 * 255
  EXPECT_EQ(g(2, 0), 150);  // 0.587 * 255 = 149.7
  EXPECT_THROW((void)luminance(interleaved_view<const std::uint8_t>(px, 3, 1, 2), g),
               doorgeom::invalid_argument);
}

TEST(detect_rgbd_front_end, doorway_gives_its_four_sides_as_colour_and_depth_lines) {
  test::rgbd_scene s;
  s.doorways.push_back({250, 350, 80, 0});
  s.render();
  rgbd_frontend_workspace ws;
  rgbd_lines colour, depth;
  rgbd_front_end<float>(s.colour(), s.depth.view(), rgbd_frontend_params{}, 1.0, ws, colour, depth);
  for (const rgbd_lines* l : {&colour, &depth}) {
    const segment2f* left = near_line(l->vertical, true, 249.5f, 3);
    const segment2f* right = near_line(l->vertical, true, 350.5f, 3);
    const segment2f* top = near_line(l->horizontal, false, 79.5f, 3);
    ASSERT_TRUE(left && right && top);
    // Vertical lines run top to bottom, horizontal ones left to right (types.hpp).
    EXPECT_LT(left->a.y(), left->b.y());
    EXPECT_LT(top->a.x(), top->b.x());
    EXPECT_NEAR(left->a.y(), 80, 8);
    EXPECT_GT(left->b.y(), 300);
    EXPECT_NEAR(top->a.x(), 250, 8);
    EXPECT_NEAR(top->b.x(), 350, 8);
  }
  // The colour image sees the floor line; the depth image has no step there outside the doorway.
  EXPECT_TRUE(near_line(colour.horizontal, false, 329.5f, 3));
}

TEST(detect_rgbd_front_end, length_filter_removes_short_prototypes) {
  test::rgbd_scene s;
  s.windows.push_back({250, 280, 100, 125});  // a 31 x 26 px opening: short sides
  s.render();
  rgbd_frontend_workspace ws;
  rgbd_lines colour, depth;
  rgbd_frontend_params p;
  rgbd_front_end<float>(s.colour(), s.depth.view(), p, 1.0, ws, colour, depth);
  EXPECT_TRUE(near_line(depth.horizontal, false, 99.5f, 3));
  p.min_length_px = 40;  // longer than the 31 px top and the 26 px sides
  rgbd_front_end<float>(s.colour(), s.depth.view(), p, 1.0, ws, colour, depth);
  for (const segment2f& l : depth.vertical) EXPECT_GE(length(l), 40.0f);
  for (const segment2f& l : depth.horizontal) EXPECT_GE(length(l), 40.0f);
  EXPECT_FALSE(near_line(depth.horizontal, false, 99.5f, 3));
}

TEST(detect_rgbd_front_end, angle_filter_sends_a_slanted_edge_to_neither_group) {
  // A 45 degree depth step: neither vertical (80-90) nor horizontal (0-30), §4.1.
  image<float> d(200, 200);
  image<std::uint8_t> rgb(600, 200, 128);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) d(x, y) = x > y ? 5.0f : 2.0f;
  rgbd_frontend_workspace ws;
  rgbd_lines colour, depth;
  rgbd_front_end<float>(interleaved_view<const std::uint8_t>(rgb.data(), 200, 200, 3), d.view(),
                        rgbd_frontend_params{}, 1.0, ws, colour, depth);
  EXPECT_TRUE(depth.vertical.empty());
  EXPECT_TRUE(depth.horizontal.empty());
  EXPECT_TRUE(colour.vertical.empty() && colour.horizontal.empty());  // constant colour
}

TEST(detect_rgbd_front_end, depth_is_low_passed_by_default_and_not_in_the_paper_preset) {
  image<float> d(40, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) d(x, y) = x < 20 ? 2.0f : 6.0f;
  rgbd_frontend_workspace ws;
  smoothed_depth<float>(d.view(), rgbd_frontend_params{}, ws);
  EXPECT_GT(ws.depth(20, 20), 0.05f);  // the 7 px Gaussian spreads the step
  EXPECT_LT(ws.depth(20, 20), 0.95f);
  EXPECT_GT(ws.depth(18, 20), 0.0f);
  smoothed_depth<float>(d.view(), rgbd_door_params::paper().frontend, ws);
  EXPECT_EQ(ws.depth(20, 20), 1.0f);
  EXPECT_EQ(ws.depth(19, 20), 0.0f);
}

TEST(detect_rgbd_front_end, depth_gradient_image_uses_the_lower_depth_thresholds) {
  // A weak depth step (2.0 -> 2.4 m, with a far strip at 12 m setting the range): 0.04 of the
  // range, 10 grey levels, Sobel 40: an edge under the depth thresholds (10 / 30), none under the
  // colour image's (50 / 150), not even joined to the strip's strong edge by the hysteresis.
  image<float> d(100, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) d(x, y) = y >= 90 ? 12.0f : (x < 50 ? 2.0f : 2.4f);
  image<std::uint8_t> rgb(300, 100, 128);
  const interleaved_view<const std::uint8_t> colour(rgb.data(), 100, 100, 3);
  rgbd_frontend_params p = rgbd_door_params::paper().frontend;
  rgbd_frontend_workspace ws;
  rgbd_lines cl, dl;
  rgbd_front_end<float>(colour, d.view(), p, 1.0, ws, cl, dl);
  EXPECT_TRUE(near_line(dl.vertical, true, 49.5f, 3));
  p.depth_canny = p.colour_canny;
  rgbd_front_end<float>(colour, d.view(), p, 1.0, ws, cl, dl);
  EXPECT_FALSE(near_line(dl.vertical, true, 49.5f, 3));
}

TEST(detect_rgbd_front_end, angle_filter_bounds_of_the_params_are_used) {
  // A depth step at 70 degrees to the horizontal: an outlier under the thesis' 80-90 degrees,
  // vertical when the vertical range starts at 60.
  image<float> d(200, 200);
  image<std::uint8_t> rgb(600, 200, 128);
  const double run = std::tan(20.0 * 3.14159265358979 / 180);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) d(x, y) = x > 60 + run * y ? 5.0f : 2.0f;
  const interleaved_view<const std::uint8_t> colour(rgb.data(), 200, 200, 3);
  rgbd_frontend_params p;
  rgbd_frontend_workspace ws;
  rgbd_lines cl, dl;
  rgbd_front_end<float>(colour, d.view(), p, 1.0, ws, cl, dl);
  EXPECT_TRUE(dl.vertical.empty());
  p.angles.vertical_min_deg = 60;
  rgbd_front_end<float>(colour, d.view(), p, 1.0, ws, cl, dl);
  EXPECT_FALSE(dl.vertical.empty());
}

TEST(detect_rgbd_front_end, clustering_and_prototypes_scale_with_the_image) {
  // Hand-made vertical segments into the §4.2.4-4.2.5 stage of one angle group.
  rgbd_frontend_params p;  // eps 6, min length 15, RANSAC 1.5 px
  rgbd_frontend_workspace ws;
  std::vector<segment2f> out;
  auto run = [&](std::vector<segment2f> group, double scale) {
    ws.group = std::move(group);
    out.clear();
    detail::cluster_and_prototype(p, scale, true, ws, out);
    return out.size();
  };
  // Collinear fragments 10 px apart: two lines at scale 1 (eps 6), one at scale 2 (eps 12).
  const std::vector<segment2f> gap = {segment2f(100, 50, 100, 150), segment2f(100, 160, 100, 300)};
  EXPECT_EQ(run(gap, 1.0), 2u);
  ASSERT_EQ(run(gap, 2.0), 1u);
  EXPECT_NEAR(out[0].a.y(), 50, 1);
  EXPECT_NEAR(out[0].b.y(), 300, 1);
  // A 40 px segment passes the length filter at scale 2 (30 px), not at scale 3 (45 px).
  EXPECT_EQ(run({segment2f(100, 50, 100, 90)}, 2.0), 1u);
  EXPECT_EQ(run({segment2f(100, 50, 100, 90)}, 3.0), 0u);
  // Joined end to end at 15 degrees: the 10 degree gate keeps them apart (two lines).
  const float s15 = float(std::sin(15.0 * 3.14159265358979 / 180));
  const float c15 = float(std::cos(15.0 * 3.14159265358979 / 180));
  EXPECT_EQ(
      run({segment2f(100, 50, 100, 200), segment2f(100, 203, 100 + 150 * s15, 203 + 150 * c15)},
          1.0),
      2u);
  // A short segment 4 px beside a long one joins its cluster; beyond the 1.5 px RANSAC threshold
  // its points are outliers, so the prototype lies on the long one (at 4.5 px they would pull it).
  ASSERT_EQ(run({segment2f(100, 50, 100, 300), segment2f(104, 100, 104, 140)}, 1.0), 1u);
  EXPECT_NEAR(out[0].a.x(), 100, 0.05);
  EXPECT_NEAR(out[0].b.x(), 100, 0.05);
}

TEST(detect_rgbd_front_end, paper_preset_differs_only_in_the_extensions) {
  const rgbd_door_params d{}, p = rgbd_door_params::paper();
  EXPECT_EQ(p.frontend.depth_smoothing.ksize, 1);
  EXPECT_FALSE(p.frontend.lsd.half_maximum_ends);
  EXPECT_FALSE(p.model.extend_sides_with_colour);
  EXPECT_FALSE(p.model.doorway_from_colour_top);
  EXPECT_FALSE(p.validation.floor_below_check);
  EXPECT_LT(p.validation.border_bottom_px, 0);
  // The thesis' printed constants are in both.
  for (const rgbd_door_params* q : {&d, &p}) {
    EXPECT_EQ(q->frontend.angles.vertical_min_deg, 80);
    EXPECT_EQ(q->frontend.angles.horizontal_max_deg, 30);
    EXPECT_EQ(q->frontend.dbscan_max_angle_deg, 10);
    EXPECT_EQ(q->validation.overlap, 0.9);
    EXPECT_NO_THROW((void)q->validate());
  }
}

TEST(detect_rgbd_front_end, validate_names_the_field) {
  auto expect_message = [](rgbd_door_params p, const std::string& field) {
    try {
      p.validate();
      ADD_FAILURE() << "no throw for " << field;
    } catch (const doorgeom::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  rgbd_door_params p;
  p.frontend.dbscan_eps_px = 0;
  expect_message(p, "rgbd_frontend_params.dbscan_eps_px");
  p = {};
  p.frontend.min_length_px = std::nan("");
  expect_message(p, "rgbd_frontend_params.min_length_px");
  p = {};
  p.frontend.angles.vertical_min_deg = 20;   // overlaps the horizontal range
  expect_message(p, "angle_filter_params");  // nested params keep their own messages
  p = {};
  p.frontend.depth_smoothing.ksize = 4;
  expect_message(p, "rgbd_frontend_params.depth_smoothing.ksize");
  p = {};
  p.frontend.ransac_max_iterations = 0;
  expect_message(p, "rgbd_frontend_params.ransac_max_iterations");
  p = {};
  p.edges.spacing_px = 0;
  expect_message(p, "rgbd_edge_test_params.spacing_px");
  p = {};
  p.edges.majority = 1.5;
  expect_message(p, "rgbd_edge_test_params.majority");
  p = {};
  p.model.beta_px = p.model.alpha_px;
  expect_message(p, "rgbd_model_params.beta_px");
  p = {};
  p.validation.overlap = -0.1;
  expect_message(p, "rgbd_validation_params.overlap");
  p = {};
  p.validation.min_height_px = std::numeric_limits<double>::infinity();
  expect_message(p, "rgbd_validation_params.min_height_px");
  p = {};
  p.max_models = 0;
  expect_message(p, "rgbd_door_params.max_models");
}

}  // namespace test_detect_rgbd_front_end
