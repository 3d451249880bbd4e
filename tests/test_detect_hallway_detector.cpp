// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <doorgeom/core/random.hpp>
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
  // gains multiply along the sweep: each registered pair's gain ratio undoes its exposure step
  // (an unregistered pair, its template on the plain leaf, keeps the gain)
  auto exposure = [](std::size_t k) { return 1 + 0.15 * (static_cast<int>(k % 3) - 1); };
  for (std::size_t k = 0; k + 1 < r.gains.size(); ++k)
    EXPECT_NEAR(r.gains[k + 1] / r.gains[k],
                std::isfinite(r.scores[k]) ? exposure(k) / exposure(k + 1) : 1.0, 0.03)
        << k;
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

// Stage tests at each step's bound (hand-made frames, panoramas and line models).
namespace {

// A w x h colour frame of one colour with one white pixel at (px, py).
std::vector<std::uint8_t> impulse_frame(int w, int h, int px, int py) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3, 0);
  for (int c = 0; c < 3; ++c) rgb[(static_cast<std::size_t>(py) * w + px) * 3 + c] = 255;
  return rgb;
}

TEST(DetectHallwayStages, PreprocessBlurs13x13AndMediansTheDepth) {  // §4.2.2
  const int w = 41, h = 21;
  const std::vector<std::uint8_t> rgb = impulse_frame(w, h, 20, 10);
  hallway_frame f;
  f.colour = rgb8_view(rgb.data(), w, h, 3);
  hallway_doorway_workspace ws;
  std::vector<std::uint8_t> out_rgb;
  image<float> grey;
  // the recommended preset blurs the grey image only, with a 13 x 13 kernel: the impulse
  // reaches 6 columns and rows and no farther
  const hallway_doorway_params rec;
  hallway::preprocess_colour(f, rec.preprocess, ws, out_rgb, grey);
  EXPECT_EQ(out_rgb[(10u * w + 21) * 3], 0);  // the RGB copy is not blurred
  EXPECT_GT(grey(26, 10), 0.0f);
  EXPECT_GT(grey(14, 10), 0.0f);
  EXPECT_GT(grey(20, 16), 0.0f);
  EXPECT_EQ(grey(27, 10), 0.0f);
  EXPECT_EQ(grey(13, 10), 0.0f);
  EXPECT_LT(grey(20, 10), 255.0f * 0.1f);
  // paper(): the RGB frame itself is blurred (§4.2.2.1), the grey image comes from it
  const hallway_doorway_params pap = hallway_doorway_params::paper();
  hallway::preprocess_colour(f, pap.preprocess, ws, out_rgb, grey);
  const std::uint8_t mid = out_rgb[(10u * w + 20) * 3], next = out_rgb[(10u * w + 21) * 3];
  EXPECT_GT(mid, 0);
  EXPECT_LT(mid, 255);
  EXPECT_GT(next, 0);
  EXPECT_NEAR(grey(21, 10), next, 1.0f);  // grey of a grey pixel

  // §4.2.2.2: a one-pixel depth spike is removed by the 3 x 3 median
  image<float> depth(21, 21, 1.0f);
  depth(10, 10) = 3.0f;
  f.depth = depth.view();
  pinhole_camerad cam;
  cam.fx = cam.fy = 20;
  cam.cx = cam.cy = 10;
  cam.width = cam.height = 21;
  image<float> reg;
  hallway::preprocess_depth(f, 21, 21, std::nullopt, cam, rec.preprocess, ws, reg);
  EXPECT_EQ(reg(10, 10), 1.0f);
  EXPECT_EQ(reg(3, 3), 1.0f);
}

TEST(DetectHallwayStages, PaperScalesTheDepthByNearestNeighbour) {  // §4.2.1.1
  // a depth step at column 10; the depth camera sits 5 cm to the side of the colour camera
  image<float> depth(21, 21, 1.0f);
  for (int y = 0; y < 21; ++y)
    for (int x = 10; x < 21; ++x) depth(x, y) = 2.0f;
  hallway_frame f;
  f.depth = depth.view();
  pinhole_camerad cam;
  cam.fx = cam.fy = 20;
  cam.cx = cam.cy = 10;
  cam.width = cam.height = 21;
  depth_calibration cal;
  cal.depth_camera = cam;
  cal.T_camera_depth.translation() = Eigen::Vector3d(0.05, 0, 0);
  const std::optional<depth_calibration> c = cal;
  hallway_doorway_workspace ws;
  image<float> a, b;
  hallway_preprocess_params pap = hallway_doorway_params::paper().preprocess;
  pap.median_depth = false;
  hallway::preprocess_depth(f, 21, 21, c, cam, pap, ws, a);  // the calibration is not used
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 21; ++x) EXPECT_EQ(a(x, y), depth(x, y)) << x << " " << y;
  hallway_preprocess_params rec;
  rec.median_depth = false;
  hallway::preprocess_depth(f, 21, 21, c, cam, rec, ws, b);  // the calibration moves the step
  int differ = 0;
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 21; ++x) differ += !(b(x, y) == depth(x, y));
  EXPECT_GT(differ, 0);
}

TEST(DetectHallwayStages, WindowOfOneDepthPreferred) {  // §4.4-4.6: the window from depth evidence
  // texture everywhere alike; a depth step at column 250 lies in the strips nearest the right
  // edge: the nearest strip of one depth is taken instead
  image<float> g(320, 240), d(320, 240, 0.7f);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      g(x, y) = static_cast<float>((x % 2) * 100);
      if (x >= 250) d(x, y) = 0.8f;
    }
  const hallway_registration_params p;
  const pixel_box b = hallway::template_window(g, 1, d, 320, 240, +1, {}, p);
  // strips move inwards in steps of 4 px; the first whose grown box [x0 - 8, x0 + 136), sampled
  // every 4th column from x0 - 8, holds no column of the step starts at 116
  EXPECT_EQ(b.x0, 116);
  EXPECT_EQ(b.x1, 116 + p.strip_width_px);
  // all of one depth: the strip at the edge (184)
  const image<float> flat(320, 240, 0.7f);
  EXPECT_EQ(hallway::template_window(g, 1, flat, 320, 240, +1, {}, p).x0, 184);
  // a strip 4 px farther from the edge with 22 % more texture (columns 180-183 at 8x the
  // contrast) is taken: more than the 5 % margin
  for (int y = 0; y < 240; ++y)
    for (int x = 180; x < 184; ++x) g(x, y) = static_cast<float>((x % 2) * 800);
  EXPECT_EQ(hallway::template_window(g, 1, flat, 320, 240, +1, {}, p).x0, 180);
}

// Workspace of two 64 x 32 frames: depth da / db, colours ca / cb over rows 0-23 and blue below.
void agreement_frames(hallway_doorway_workspace& ws, float da, float db, std::uint8_t ra,
                      std::uint8_t rb) {
  const int w = 64, h = 32;
  ws.grey.assign(2, image<float>(w, h, 0.0f));
  ws.depth.assign(2, image<float>(w, h, da));
  ws.depth[1].fill(db);
  ws.colour.assign(2, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, 0));
  for (int k = 0; k < 2; ++k)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        std::uint8_t* q = ws.colour[static_cast<std::size_t>(k)].data() +
                          (static_cast<std::size_t>(y) * w + x) * 3;
        if (y < 24) {
          q[0] = k == 0 ? ra : rb;
          q[1] = q[2] = 100;
        } else {
          q[2] = 255;
        }
      }
}

TEST(DetectHallwayStages, AgreementBoundsOfDepthAndColour) {  // §4.6, §4.6.1, §5.5
  const hallway_registration_params p;                        // 40 % depth, delta-E 30
  hallway_doorway_workspace ws;
  hallway::pair_registration r;
  r.templ = r.match = {0, 0, 64, 32};
  // depth: |1 - 1.65| = 0.65 <= 0.4 * 1.65 = 0.66 agrees; |1 - 1.7| = 0.7 > 0.68 does not
  agreement_frames(ws, 1.0f, 1.65f, 100, 100);
  EXPECT_TRUE(hallway::match_agrees(0, 1, r, p, ws));
  agreement_frames(ws, 1.0f, 1.7f, 100, 100);
  EXPECT_FALSE(hallway::match_agrees(0, 1, r, p, ws));
  agreement_frames(ws, 1.7f, 1.0f, 100, 100);  // symmetric
  EXPECT_FALSE(hallway::match_agrees(0, 1, r, p, ws));
  // dominant colours (the larger k-means cluster): delta-E 29 agrees, 31 does not
  agreement_frames(ws, 1.0f, 1.0f, 100, 129);
  EXPECT_TRUE(hallway::match_agrees(0, 1, r, p, ws));
  agreement_frames(ws, 1.0f, 1.0f, 100, 131);
  EXPECT_FALSE(hallway::match_agrees(0, 1, r, p, ws));
}

TEST(DetectHallwayStages, DominantColourIsTheLargerOfTwoClusters) {  // §4.7.4: k-means, k = 2
  // sampled columns: 45 % red, 30 % blue, 25 % blue-green. With k = 2 the two blues form the
  // larger cluster; with more clusters the red would be the largest
  hallway_doorway_result out;
  hallway_doorway_workspace ws;
  out.width = 100;
  out.height = 40;
  out.panorama_rgb.assign(100u * 40u * 3u, 0);
  ws.covered.assign(100u * 40u, 1);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 100; ++x) {
      std::uint8_t* q = out.panorama_rgb.data() + (static_cast<std::size_t>(y) * 100 + x) * 3;
      if (x < 46) {
        q[0] = 200;
      } else if (x < 70) {
        q[2] = 200;
      } else {
        q[1] = 40;
        q[2] = 200;
      }
    }
  out.lines.extents = {{0, 100}};
  hallway::region_colours(hallway_colour_params{}, ws, out);
  ASSERT_EQ(out.region_colours.size(), 3u);
  EXPECT_NEAR(out.region_colours[0], 0.0f, 0.5f);
  EXPECT_NEAR(out.region_colours[1], 40.0f * 5.0f / 11.0f, 0.5f);
  EXPECT_NEAR(out.region_colours[2], 200.0f, 0.5f);
}

// Three regions of 100 columns on one line each: levels 0.7, 0.7 + dz, 0.7; the middle one's
// colour red + dr over grey neighbours; `merged`: the middle region in its neighbours' group.
hallway_doorway_result three_regions(double dz, float dr, bool merged) {
  hallway_doorway_result out;
  for (int i = 0; i < 3; ++i) {
    profile_region reg;
    reg.core = reg.extent = {100 * i, 100 * i + 100};
    out.segmentation.regions.push_back(reg);
    line_model l;
    l.intercept = i == 1 ? 0.7 + dz : 0.7;
    l.count = 100;
    out.lines.lines.push_back(l);
    out.lines.extents.push_back(reg.extent);
    out.lines.group.push_back(i == 1 && !merged ? 1 : 0);
    for (int c = 0; c < 3; ++c) out.region_colours.push_back(c == 0 && i == 1 ? 100 + dr : 100);
  }
  out.wall_depth_m = 0.7;
  return out;
}

TEST(DetectHallwayStages, DoorwayRuleAtItsBounds) {  // §4.7.3-4.7.4 with paper()
  const hallway_colour_params p = hallway_doorway_params::paper().colour;  // RGB, 40
  // recessed AND of another colour: delta-E 42 > 40 is a doorway, 38 is rejected
  hallway_doorway_result a = three_regions(0.1, 42, false);
  hallway::classify_regions(p, 500, a);
  ASSERT_EQ(a.doorways.size(), 1u);
  EXPECT_EQ(a.doorways[0].region, 1);
  EXPECT_NEAR(a.doorways[0].delta_e, 42, 1e-4);
  EXPECT_NEAR(a.doorways[0].depth_offset_m, 0.1, 1e-9);
  hallway_doorway_result b = three_regions(0.1, 38, false);
  hallway::classify_regions(p, 500, b);
  EXPECT_TRUE(b.doorways.empty());
  ASSERT_EQ(b.rejected.size(), 1u);
  EXPECT_STREQ(b.rejected[0].reason, "same colour as its neighbours");
  // a region merged into its neighbours' line model (§4.7.3) is no recess, whatever its colour
  hallway_doorway_result c = three_regions(0.01, 80, true);
  hallway::classify_regions(p, 500, c);
  EXPECT_TRUE(c.doorways.empty());
  EXPECT_TRUE(c.rejected.empty());
  // the same 1 cm, not merged: a doorway (paper(): no least offset)
  hallway_doorway_result d = three_regions(0.01, 80, false);
  hallway::classify_regions(p, 500, d);
  EXPECT_EQ(d.doorways.size(), 1u);
  // level with its neighbours (offset exactly 0): no recess, and they are none either
  hallway_doorway_result z = three_regions(0.0, 80, false);
  hallway::classify_regions(p, 500, z);
  EXPECT_TRUE(z.doorways.empty());
  // neighbours at least min_neighbour_px wide: a right neighbour exactly that wide counts (the
  // left one, narrower, is skipped)
  hallway_colour_params q = p;
  q.min_neighbour_px = 100;
  hallway_doorway_result n = three_regions(0.1, 42, false);
  n.lines.extents[0] = {50, 100};
  hallway::classify_regions(q, 500, n);
  ASSERT_EQ(n.doorways.size(), 1u);
  EXPECT_EQ(n.doorways[0].region, 1);
  // in front of its neighbours: no recess (its neighbours, behind it, are the candidates)
  hallway_doorway_result e = three_regions(-0.05, 80, false);
  hallway::classify_regions(p, 500, e);
  ASSERT_EQ(e.doorways.size(), 2u);
  EXPECT_EQ(e.doorways[0].region, 0);
  EXPECT_EQ(e.doorways[1].region, 2);
}

TEST(DetectHallwayStages, FirstPairTakesTheAgreeingDirection) {  // §4.5-4.6
  // frame 1 is frame 0 moved 40 px left (travel to the right: a perfect NCC), except that a
  // noisy copy of frame 0's left strip lies at column 40 (travel to the left: a lower NCC). The
  // right match's depth is twice the template's (no agreement): the agreeing left one wins
  const int w = 320, h = 240;
  random_engine rng(5);
  hallway_doorway_workspace ws;
  ws.grey.assign(2, image<float>(w, h, 0.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) ws.grey[0](x, y) = static_cast<float>(rng.uniform(0.0, 255.0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      ws.grey[1](x, y) =
          x + 40 < w ? ws.grey[0](x + 40, y) : static_cast<float>(rng.uniform(0.0, 255.0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 64; ++x)
      ws.grey[1](40 + x, y) = ws.grey[0](8 + x, y) + static_cast<float>(rng.uniform(-40.0, 40.0));
  ws.depth.assign(2, image<float>(w, h, 1.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 208; x < 272; ++x) ws.depth[1](x, y) = 2.0f;
  ws.colour.assign(2, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, 100));
  for (auto& c : ws.colour)
    for (std::size_t i = static_cast<std::size_t>(180) * w * 3; i < c.size(); i += 3) c[i] = 0;
  hallway_registration_params p;
  p.strip_width_px = 64;
  p.window_search_px = 0;
  p.pyramid_factor = 1;
  p.subpixel = false;
  // each direction alone
  const hallway::pair_registration right = hallway::register_direction(0, 1, +1, {}, p, ws);
  const hallway::pair_registration left = hallway::register_direction(0, 1, -1, {}, p, ws);
  ASSERT_TRUE(right.found && left.found);
  EXPECT_EQ(right.dx, 40.0);
  EXPECT_EQ(left.dx, -32.0);
  EXPECT_GT(right.score, left.score);
  EXPECT_FALSE(hallway::match_agrees(0, 1, right, p, ws));
  EXPECT_TRUE(hallway::match_agrees(0, 1, left, p, ws));
  int dir = 0;
  const hallway::pair_registration r = hallway::register_pair(0, dir, {}, p, ws);
  EXPECT_EQ(dir, -1);
  EXPECT_EQ(r.dx, -32.0);
  // both agree: the higher NCC
  ws.depth[1].fill(1.0f);
  dir = 0;
  EXPECT_EQ(hallway::register_pair(0, dir, {}, p, ws).dx, 40.0);
  EXPECT_EQ(dir, +1);
}

TEST(DetectHallwayStages, StitchingKeepsMeasuredDepthUnderLaterFrames) {  // §4.3.1, §5.5
  // two 10 x 2 frames 5 px apart: the later frame paints over the earlier one, except where its
  // depth is missing
  const int w = 10, h = 2;
  hallway_doorway_workspace ws;
  ws.grey.assign(2, image<float>(w, h, 0.0f));
  ws.depth.assign(2, image<float>(w, h, 1.0f));
  ws.depth[1].fill(2.0f);
  ws.depth[1](0, 0) = std::numeric_limits<float>::quiet_NaN();
  ws.depth[1](2, 1) = std::numeric_limits<float>::quiet_NaN();
  ws.colour.assign(2, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, 10));
  std::fill(ws.colour[1].begin(), ws.colour[1].end(), std::uint8_t(20));
  hallway_doorway_result out;
  out.offsets_px = {5.2};
  out.offsets_y_px = {0.0};
  out.gains = {1.0, 1.0};
  hallway::stitch(w, h, hallway_doorway_params{}, ws, out);
  ASSERT_EQ(out.width, 15);
  EXPECT_EQ(out.frame_x[1], 5);
  EXPECT_EQ(out.panorama_depth(4, 0), 1.0f);
  EXPECT_EQ(out.panorama_depth(5, 0), 1.0f);  // frame 1 has no depth there
  EXPECT_EQ(out.panorama_depth(7, 1), 1.0f);
  EXPECT_EQ(out.panorama_depth(6, 0), 2.0f);
  EXPECT_EQ(out.panorama_depth(14, 1), 2.0f);
  EXPECT_EQ(out.panorama_rgb[5 * 3], 20);  // colour: the later frame wins
  EXPECT_EQ(out.panorama_rgb[4 * 3], 10);
}

}  // namespace

}  // namespace test_detect_hallway_detector
