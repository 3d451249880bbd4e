// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <doorgeom/eval/segment_metrics.hpp>
#include <doorgeom/image/gaussian.hpp>
#include <doorgeom/image/lsd.hpp>

#include "image_scenes.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd {

using namespace doorgeom;

namespace {
std::vector<segment2f> just_segments(const std::vector<lsd_segment>& v) {
  std::vector<segment2f> out;
  for (const auto& s : v) out.push_back(s.segment);
  return out;
}
}  // namespace

TEST(image_lsd, step_edge_gives_one_segment_along_it) {
  const auto img = test_scenes::step_edge(100, 80, 50);
  const auto segs = detect_line_segments<std::uint8_t>(img.view());
  ASSERT_EQ(segs.size(), 1u);
  const auto& s = segs[0];
  // The edge lies between columns 49 and 50.
  EXPECT_NEAR(s.segment.a.x(), 49.5f, 0.6f);
  EXPECT_NEAR(s.segment.b.x(), 49.5f, 0.6f);
  EXPECT_GT(length(s.segment), 0.85f * 80);
  EXPECT_GT(s.log_nfa, 0.0f);
  EXPECT_GE(s.width, 1.0f);
  // Orientation convention: on screen (y down) the brighter side is on the left of a -> b, so a
  // dark-left / bright-right vertical edge runs downwards.
  EXPECT_LT(s.segment.a.y(), s.segment.b.y());
}

TEST(image_lsd, step_edge_without_subsampling) {
  lsd_params p;
  p.scale = 1.0;
  const auto img = test_scenes::step_edge(90, 60, 30);
  const auto segs = detect_line_segments<std::uint8_t>(img.view(), p);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_NEAR(segs[0].segment.a.x(), 29.5f, 0.3f);
  EXPECT_NEAR(segs[0].segment.b.x(), 29.5f, 0.3f);
}

TEST(image_lsd, degenerate_images_give_nothing) {
  for (int w : {0, 1, 2, 7})
    for (int h : {0, 1, 2, 5}) {
      std::vector<std::uint8_t> px(static_cast<std::size_t>(w * h), 77);
      const image_view<const std::uint8_t> v(px.data(), w, h);
      EXPECT_TRUE(detect_line_segments<std::uint8_t>(v).empty()) << w << "x" << h;
    }
  const image<std::uint8_t> constant(320, 240, 128);
  EXPECT_TRUE(detect_line_segments<std::uint8_t>(constant.view()).empty());
  const image<float> nan_img(64, 48, std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(detect_line_segments<float>(nan_img.view()).empty());
}

TEST(image_lsd, pixel_types_agree) {
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  sp.seed = 7;
  const auto sc = test_scenes::quads(sp);
  image<std::uint16_t> u16(sc.img.width(), sc.img.height());
  image<float> f32(sc.img.width(), sc.img.height());
  for (int y = 0; y < sc.img.height(); ++y)
    for (int x = 0; x < sc.img.width(); ++x) u16(x, y) = f32(x, y) = sc.img(x, y);
  const auto a = detect_line_segments<std::uint8_t>(sc.img.view());
  const auto b = detect_line_segments<std::uint16_t>(u16.view());
  const auto c = detect_line_segments<float>(f32.view());
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].segment.a, b[i].segment.a);
    EXPECT_EQ(a[i].segment.b, c[i].segment.b);
    EXPECT_EQ(a[i].log_nfa, c[i].log_nfa);
  }
}

TEST(image_lsd, nan_is_no_data) {
  image<float> img(100, 120, 50.0f);
  for (int y = 0; y < 120; ++y)
    for (int x = 50; x < 100; ++x) img(x, y) = 200.0f;
  for (int y = 60; y < 120; ++y)
    for (int x = 0; x < 100; ++x) img(x, y) = std::numeric_limits<float>::quiet_NaN();
  const auto segs = detect_line_segments<float>(img.view());
  ASSERT_EQ(segs.size(), 1u);
  for (const auto& pt : {segs[0].segment.a, segs[0].segment.b}) {
    EXPECT_NEAR(pt.x(), 49.5f, 0.6f);
    EXPECT_LT(pt.y(), 60.0f);  // nothing detected in the no-data half
  }
  EXPECT_GT(length(segs[0].segment), 40.0f);
}

TEST(image_lsd, finds_the_edges_of_a_clean_scene) {
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  sp.seed = 11;
  const auto sc = test_scenes::quads(sp);
  const auto segs = just_segments(detect_line_segments<std::uint8_t>(sc.img.view()));
  const double recall = segment_coverage(sc.truth, segs).ratio();
  const double precision = segment_coverage(segs, sc.truth).ratio();
  EXPECT_GT(recall, 0.9);
  EXPECT_GT(precision, 0.9);
  for (const auto& s : detect_line_segments<std::uint8_t>(sc.img.view())) {
    EXPECT_GT(s.log_nfa, 0.0f);
    EXPECT_GT(s.precision, 0.0f);
    EXPECT_LE(s.precision, 0.125f + 1e-6f);
  }
}

TEST(image_lsd, refinement_off_and_stricter_epsilon) {
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  sp.seed = 3;
  sp.noise_sigma = 6;
  sp.texture = 25;
  const auto sc = test_scenes::quads(sp);
  lsd_params plain;
  lsd_params no_refine;
  no_refine.refine = false;
  lsd_params strict;
  strict.log_eps = 20;
  const auto a = detect_line_segments<std::uint8_t>(sc.img.view(), plain);
  const auto b = detect_line_segments<std::uint8_t>(sc.img.view(), no_refine);
  const auto c = detect_line_segments<std::uint8_t>(sc.img.view(), strict);
  EXPECT_FALSE(b.empty());
  EXPECT_LT(c.size(), a.size());
  for (const auto& s : c) EXPECT_GT(s.log_nfa, 20.0f);
}

TEST(image_lsd, workspace_reuse_is_deterministic) {
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  sp.seed = 5;
  sp.texture = 20;
  sp.noise_sigma = 3;
  const auto sc = test_scenes::quads(sp);
  const auto fresh = detect_line_segments<std::uint8_t>(sc.img.view());
  lsd_workspace ws;
  std::vector<lsd_segment> again{lsd_segment{}, lsd_segment{}};  // stale content: cleared
  const auto small = test_scenes::step_edge(50, 40, 20);
  for (int round = 0; round < 3; ++round) {
    detect_line_segments<std::uint8_t>(sc.img.view(), lsd_params{}, ws, again);
    ASSERT_EQ(again.size(), fresh.size());
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      EXPECT_EQ(again[i].segment.a, fresh[i].segment.a);
      EXPECT_EQ(again[i].segment.b, fresh[i].segment.b);
    }
    // A different size in between must not leave stale state behind.
    detect_line_segments<std::uint8_t>(small.view(), lsd_params{}, ws, again);
    EXPECT_EQ(again.size(), 1u);
  }
}

TEST(image_lsd, rejects_bad_parameters) {
  const image<std::uint8_t> img(10, 10, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Each bad value throws before any work, with a message naming the field.
  auto bad = [&](const char* field, auto mutate) {
    lsd_params p;
    mutate(p);
    try {
      (void)detect_line_segments<std::uint8_t>(img.view(), p);
      ADD_FAILURE() << field << ": no exception";
    } catch (const doorgeom::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("lsd_params.") + field), std::string::npos)
          << e.what();
    }
  };
  bad("scale", [](lsd_params& p) { p.scale = 0; });
  bad("scale", [](lsd_params& p) { p.scale = 1.5; });
  bad("scale", [&](lsd_params& p) { p.scale = nan; });
  bad("scale", [](lsd_params& p) { p.scale = 1e-300; });  // kernel size would overflow
  bad("sigma_scale", [](lsd_params& p) { p.sigma_scale = 0; });
  bad("sigma_scale", [&](lsd_params& p) { p.sigma_scale = nan; });
  bad("sigma_scale", [](lsd_params& p) { p.sigma_scale = 1e4; });  // unbounded kernel
  bad("quant", [](lsd_params& p) { p.quant = -1; });
  bad("quant", [&](lsd_params& p) { p.quant = nan; });
  bad("quant", [&](lsd_params& p) { p.quant = inf; });
  bad("angle_tolerance_deg", [](lsd_params& p) { p.angle_tolerance_deg = 0; });
  bad("angle_tolerance_deg", [](lsd_params& p) { p.angle_tolerance_deg = 180; });
  bad("angle_tolerance_deg", [&](lsd_params& p) { p.angle_tolerance_deg = nan; });
  bad("density_threshold", [](lsd_params& p) { p.density_threshold = 1.5; });
  bad("density_threshold", [&](lsd_params& p) { p.density_threshold = nan; });
  bad("n_bins", [](lsd_params& p) { p.n_bins = 0; });
  bad("n_bins", [](lsd_params& p) { p.n_bins = std::numeric_limits<int>::max(); });
  bad("log_eps", [&](lsd_params& p) { p.log_eps = inf; });
  bad("log_eps", [&](lsd_params& p) { p.log_eps = nan; });
  bad("endpoint_extension", [](lsd_params& p) { p.endpoint_extension = -1; });
  bad("endpoint_extension", [&](lsd_params& p) { p.endpoint_extension = nan; });
  // The bounds themselves are valid.
  lsd_params edge;
  edge.scale = 0.05;
  edge.sigma_scale = 5;
  edge.n_bins = 1 << 20;
  EXPECT_NO_THROW((void)edge.validate());
  EXPECT_NO_THROW((void)lsd_params{}.validate());
  EXPECT_NO_THROW((void)lsd_params::paper().validate());
}

TEST(image_lsd, spiral_does_not_overflow) {
  const auto img = test_scenes::spiral(1200, 1000, 25);
  const auto segs = detect_line_segments<std::uint8_t>(img.view());
  EXPECT_GT(segs.size(), 100u);
  for (const auto& s : segs) {
    for (const auto& pt : {s.segment.a, s.segment.b}) {
      EXPECT_TRUE(std::isfinite(pt.x()) && std::isfinite(pt.y()));
      EXPECT_GE(pt.x(), -1.0f);
      EXPECT_LE(pt.x(), 1200.0f);
      EXPECT_GE(pt.y(), -1.0f);
      EXPECT_LE(pt.y(), 1000.0f);
    }
    EXPECT_TRUE(std::isfinite(s.log_nfa));
    EXPECT_GT(s.width, 0.0f);
  }
}

TEST(image_lsd, large_8000x8000_image) {
  // A dark square on a bright background, far larger than any camera frame.
  const int n = 8000;
  image<std::uint8_t> img(n, n, 190);
  for (int y = 2000; y < 6000; ++y)
    for (int x = 1500; x < 6500; ++x) img(x, y) = 60;
  const std::vector<segment2f> truth = {{1499.5f, 1999.5f, 6499.5f, 1999.5f},
                                        {6499.5f, 1999.5f, 6499.5f, 5999.5f},
                                        {6499.5f, 5999.5f, 1499.5f, 5999.5f},
                                        {1499.5f, 5999.5f, 1499.5f, 1999.5f}};
  const auto segs = just_segments(detect_line_segments<std::uint8_t>(img.view()));
  EXPECT_GE(segs.size(), 4u);
  EXPECT_GT(segment_coverage(truth, segs).ratio(), 0.97);
  EXPECT_GT(segment_coverage(segs, truth).ratio(), 0.97);
}

TEST(image_lsd, paper_preset_ends_segments_at_pixel_centres) {
  // An edge across the whole image: its extreme pixels are still at full strength, so the
  // default's half-maximum rule ends it at their outer edges, the paper at their centres.
  const auto img = test_scenes::step_edge(100, 80, 50);
  const auto ours = detect_line_segments<std::uint8_t>(img.view());
  const auto paper = detect_line_segments<std::uint8_t>(img.view(), lsd_params::paper());
  ASSERT_EQ(ours.size(), 1u);
  ASSERT_EQ(paper.size(), 1u);
  // 0.5 sub-sampled pixel = 0.625 input pixel at each end.
  EXPECT_NEAR(length(ours[0].segment) - length(paper[0].segment), 2 * 0.5f / 0.8f, 1e-3f);
  EXPECT_EQ(ours[0].log_nfa, paper[0].log_nfa);
  // The preset switches off both doorgeom choices.
  EXPECT_FALSE(lsd_params::paper().half_maximum_ends);
  EXPECT_FALSE(lsd_params::paper().squared_magnitude_moments);
  EXPECT_TRUE(lsd_params{}.half_maximum_ends);
  EXPECT_TRUE(lsd_params{}.squared_magnitude_moments);
}

TEST(image_lsd, half_maximum_end_of_a_blurred_high_contrast_edge) {
  // A horizontal step of 150 levels along y = 59.5 that ends at x = 99.5, where the dark side
  // turns bright (a T: the edge stops, a vertical edge continues below). Gaussian blur sigma 2:
  // the gradient's tail past the end still exceeds ρ, so the region runs past the true end.
  image<std::uint8_t> img(200, 120, 200);
  for (int y = 60; y < 120; ++y)
    for (int x = 0; x < 100; ++x) img(x, y) = 50;
  const image<std::uint8_t> out = gaussian_blur<std::uint8_t>(img.view(), {9, 2.0});
  auto end_x = [&](const lsd_params& p) {
    float best = std::numeric_limits<float>::quiet_NaN();
    for (const auto& s : detect_line_segments<std::uint8_t>(out.view(), p))
      if (std::abs(s.segment.a.y() - 59.5f) < 1.5f && std::abs(s.segment.b.y() - 59.5f) < 1.5f)
        best = std::max(s.segment.a.x(), s.segment.b.x());
    return best;
  };
  lsd_params fixed_extension = lsd_params{};
  fixed_extension.half_maximum_ends = false;
  fixed_extension.endpoint_extension = 0.5;  // the former rule: the extreme pixel's outer edge
  const float hm = end_x(lsd_params{}), fx = end_x(fixed_extension);
  ASSERT_FALSE(std::isnan(hm));
  ASSERT_FALSE(std::isnan(fx));
  EXPECT_LT(std::abs(hm - 99.5f), 0.4f) << hm;
  EXPECT_LT(std::abs(hm - 99.5f), std::abs(fx - 99.5f)) << hm << " vs " << fx;
}

}  // namespace test_image_lsd
