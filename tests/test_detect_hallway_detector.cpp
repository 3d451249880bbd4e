// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <doorgeom/detect/hallway_doorway_detector.hpp>

#include "allocation_counter.hpp"
#include "hallway_sweep_fixture.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_hallway_detector {

namespace {
using namespace doorgeom;
using test::hallway_fixture;

hallway_doorway_params fast_params() {
  hallway_doorway_params p;  // the fixture's frames are half VGA: smaller windows
  p.registration.strip_width_px = 64;
  p.registration.window_search_px = 64;
  p.segmentation.window_px = 15;
  p.colour.min_neighbour_px = 50;
  return p;
}

TEST(DetectHallway, RegistersStitchesAndFindsTheDoor) {
  hallway_fixture f;
  f.build();
  const hallway_doorway_result r = detect_hallway_doorways(f.sweep(), fast_params());
  EXPECT_EQ(r.direction, +1);
  ASSERT_EQ(r.offsets_px.size(), 7u);
  for (double dx : r.offsets_px) EXPECT_NEAR(dx, 100.0, 1.0);
  for (double dy : r.offsets_y_px) EXPECT_NEAR(dy, 0.0, 1.0);
  EXPECT_NEAR(r.width, f.wall_width(), 2);
  EXPECT_EQ(r.height, 240);
  EXPECT_NEAR(r.wall_depth_m, 0.7, 1e-3);
  ASSERT_EQ(r.doorways.size(), 1u);
  const hallway_doorway& d = r.doorways[0];
  EXPECT_NEAR(d.x0_px, f.door_x0, 6);
  EXPECT_NEAR(d.x1_px, f.door_x1, 6);
  EXPECT_NEAR(d.depth_offset_m, 0.1, 5e-3);
  EXPECT_GT(d.delta_e, 20.0);
  const double m_per_px = r.wall_depth_m / f.sweep().colour_camera.fx;
  EXPECT_NEAR(d.x0_m, d.x0_px * m_per_px, 1e-6);
}

TEST(DetectHallway, TravelRightToLeftIsDetectedAndKept) {  // §4.5: direction from the first pair
  hallway_fixture f;
  f.direction = -1;
  f.build();
  const hallway_doorway_result r = detect_hallway_doorways(f.sweep(), fast_params());
  EXPECT_EQ(r.direction, -1);
  for (double dx : r.offsets_px) EXPECT_NEAR(dx, -100.0, 1.0);
  ASSERT_EQ(r.doorways.size(), 1u);
  EXPECT_NEAR(r.doorways[0].x0_px, f.door_x0, 6);  // panorama column 0 = leftmost frame's edge
}

TEST(DetectHallway, ExposureChangesAndNoMarkers) {  // §4.3.1 exposure normalization
  hallway_fixture f;
  f.markers = false;
  f.exposure_step = 0.15;
  f.build();
  hallway_doorway_params p = fast_params();
  const hallway_doorway_result r = detect_hallway_doorways(f.sweep(), p);
  for (double dx : r.offsets_px) EXPECT_NEAR(dx, 100.0, 1.5);
  ASSERT_EQ(r.doorways.size(), 1u);
  // gains undo the exposure: frame 1 (gain 1) vs frame 0 (0.85)
  EXPECT_NEAR(r.gains[1] / r.gains[0], 0.85, 0.03);
}

TEST(DetectHallway, SameColourRecessIsRejectedFlushColourIsIgnored) {  // §6.3.2
  hallway_fixture same;
  for (int c = 0; c < 3; ++c) same.door_rgb[c] = same.wall_rgb[c];
  same.build();
  const hallway_doorway_result a = detect_hallway_doorways(same.sweep(), fast_params());
  EXPECT_TRUE(a.doorways.empty());
  ASSERT_EQ(a.rejected.size(), 1u);
  EXPECT_STREQ(a.rejected[0].reason, "same colour as its neighbours");
  hallway_fixture flush;
  flush.door_m = flush.wall_m;
  flush.build();
  const hallway_doorway_result b = detect_hallway_doorways(flush.sweep(), fast_params());
  EXPECT_TRUE(b.doorways.empty());
  EXPECT_TRUE(b.rejected.empty());
}

TEST(DetectHallway, PaperPresetRuns) {
  hallway_fixture f;
  f.build();
  hallway_doorway_params p = hallway_doorway_params::paper();
  p.registration.strip_width_px = 64;
  p.segmentation.window_px = 15;
  const hallway_doorway_result r = detect_hallway_doorways(f.sweep(), p);
  EXPECT_EQ(r.direction, +1);
  for (std::size_t k = 0; k < r.offsets_px.size(); ++k) {
    EXPECT_EQ(r.offsets_px[k], std::round(r.offsets_px[k]));  // whole pixels
    // a template on the plain leaf has no variance: NCC undefined, offset 0 (the report's case)
    if (std::isfinite(r.scores[k])) {
      EXPECT_NEAR(r.offsets_px[k], 100.0, 1.0) << k;
    }
  }
  // no scaling, no exposure gains, RGB delta-E
  for (double g : r.gains) EXPECT_EQ(g, 1.0);
}

TEST(DetectHallway, DegenerateSweeps) {
  EXPECT_TRUE(detect_hallway_doorways(hallway_sweep{}).doorways.empty());
  hallway_fixture f;
  f.frames = 1;
  f.build();
  const hallway_doorway_result one = detect_hallway_doorways(f.sweep(), fast_params());
  EXPECT_EQ(one.direction, 0);
  EXPECT_TRUE(one.offsets_px.empty());
  EXPECT_EQ(one.width, 320);
  // all-missing depth: no regions, no doorway
  hallway_fixture g;
  g.build();
  for (auto& d : g.depth) d.fill(std::numeric_limits<float>::quiet_NaN());
  const hallway_doorway_result nod = detect_hallway_doorways(g.sweep(), fast_params());
  EXPECT_TRUE(nod.doorways.empty());
  EXPECT_TRUE(nod.segmentation.regions.empty());
  // uniform colour: NCC undefined, offsets 0 with NaN scores, no crash
  hallway_fixture u;
  u.build();
  for (auto& im : u.rgb) std::fill(im.begin(), im.end(), std::uint8_t(128));
  const hallway_doorway_result un = detect_hallway_doorways(u.sweep(), fast_params());
  for (double s : un.scores) EXPECT_TRUE(std::isnan(s));
  for (double dx : un.offsets_px) EXPECT_EQ(dx, 0.0);
}

TEST(DetectHallway, BadInputThrows) {
  hallway_fixture f;
  f.build();
  hallway_sweep s = f.sweep();
  std::vector<std::uint8_t> small(100 * 100 * 3, 0);
  s.frames[2].colour = rgb8_view(small.data(), 100, 100, 3);
  EXPECT_THROW((void)detect_hallway_doorways(s), invalid_argument);
  s = f.sweep();
  image<float> d(10, 10, 0.7f);
  s.frames[1].depth = d.view();
  EXPECT_THROW((void)detect_hallway_doorways(s), invalid_argument);
  hallway_doorway_params p;
  p.preprocess.blur_ksize = 4;
  EXPECT_THROW((void)detect_hallway_doorways(f.sweep(), p), invalid_argument);
  p = {};
  p.colour.edge_trim = 0.5;
  EXPECT_THROW((void)detect_hallway_doorways(f.sweep(), p), invalid_argument);
  p = {};
  p.registration.pyramid_factor = 0;
  EXPECT_THROW((void)detect_hallway_doorways(f.sweep(), p), invalid_argument);
}

TEST(DetectHallway, WarmCallAllocatesNothing) {
#ifdef DOORGEOM_NO_ALLOCATION_COUNTER
  GTEST_SKIP() << "allocation counter disabled under the sanitizer";
#endif
  hallway_fixture f;
  f.build();
  const hallway_sweep s = f.sweep();
  hallway_doorway_workspace ws;
  hallway_doorway_result out;
  const hallway_doorway_params p = fast_params();
  detect_hallway_doorways(s, p, ws, out);
  detect_hallway_doorways(s, p, ws, out);
  test::count_allocations scope;
  detect_hallway_doorways(s, p, ws, out);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(out.doorways.size(), 1u);
}

}  // namespace

namespace {

TEST(DetectHallway,
     MarkerRegionsChooseTheTemplate) {  // §4.5: the marker nearest the edge of travel
  const image<float> g(320, 240, 0.0f), d(320, 240, 0.7f);
  hallway_registration_params p;
  std::vector<pixel_box> markers{{40, 90, 70, 120}, {170, 100, 200, 130}};
  const pixel_box right = hallway::template_window(g, 1, d, 320, 240, +1, markers, p);
  EXPECT_EQ(right.x0, 170 - p.marker_margin_px);
  EXPECT_EQ(right.x1, 200 + p.marker_margin_px);
  EXPECT_EQ(right.y0, 100 - p.marker_margin_px);
  const pixel_box left = hallway::template_window(g, 1, d, 320, 240, -1, markers, p);
  EXPECT_EQ(left.x0, 40 - p.marker_margin_px);
  // without markers: the strip at the edge of travel
  const pixel_box strip = hallway::template_window(g, 1, d, 320, 240, +1, {}, p);
  EXPECT_EQ(strip.x1, 320 - p.margin_px);
  EXPECT_EQ(strip.y0, p.max_dy_px);
  // a registration with marker regions passed still finds the offsets
  hallway_fixture f;
  f.build();
  hallway_sweep s = f.sweep();
  for (int k = 0; k < f.frames; ++k)
    for (int m = 0; m < 10; ++m) {
      const int wx = m * 130 + 40 - k * f.step_px;  // the fixture's markers, in frame k
      if (wx >= 0 && wx + 30 <= f.width)
        s.frames[static_cast<std::size_t>(k)].markers.push_back(
            {wx, 90 + m % 3 * 10, wx + 30, 120 + m % 3 * 10});
    }
  const hallway_doorway_result r = detect_hallway_doorways(s, fast_params());
  for (double dx : r.offsets_px) EXPECT_NEAR(dx, 100.0, 1.0);
}

}  // namespace

}  // namespace test_detect_hallway_detector
