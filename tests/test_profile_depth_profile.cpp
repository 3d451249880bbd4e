// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <doorgeom/profile/depth_profile.hpp>
#include <doorgeom/profile/line_models.hpp>

#include "allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_profile_depth_profile {

namespace {
using namespace doorgeom;
const float nan = std::numeric_limits<float>::quiet_NaN();

// wall at 0.68 m, a recess of 0.1 m over [100, 200), 300 columns
std::vector<float> door_profile() {
  std::vector<float> p(300, 0.68f);
  for (int x = 100; x < 200; ++x) p[static_cast<std::size_t>(x)] = 0.78f;
  return p;
}

TEST(ProfileDepth, ColumnMeansOverValidPixels) {  // §4.7.2
  image<float> d(3, 4, 1.0f);
  d(0, 0) = nan;
  d(0, 1) = 0.0f;
  d(0, 2) = 3.0f;  // column 0: valid 1 and 3
  for (int y = 0; y < 4; ++y) d(2, y) = nan;
  const depth_profile p = column_profile(d.view());
  ASSERT_EQ(p.size(), 3u);
  EXPECT_FLOAT_EQ(p.mean_m[0], 2.0f);
  EXPECT_EQ(p.valid[0], 2u);
  EXPECT_FLOAT_EQ(p.mean_m[1], 1.0f);
  EXPECT_TRUE(std::isnan(p.mean_m[2]));
  EXPECT_EQ(column_profile(image<float>().view()).size(), 0u);
}

TEST(ProfileDepth, SlidingStddevAtTheWindowMiddle) {  // §4.6
  std::vector<float> p{0, 0, 0, 1, 1, 1, 1};
  std::vector<float> s;
  sliding_stddev(p, 3, s);
  ASSERT_EQ(s.size(), 7u);
  EXPECT_TRUE(std::isnan(s[0]));
  EXPECT_TRUE(std::isnan(s[6]));
  EXPECT_FLOAT_EQ(s[1], 0.0f);
  EXPECT_NEAR(s[2], std::sqrt(2.0 / 9.0), 1e-6);  // {0, 0, 1}
  EXPECT_NEAR(s[3], std::sqrt(2.0 / 9.0), 1e-6);  // {0, 1, 1}
  EXPECT_FLOAT_EQ(s[4], 0.0f);
  p[4] = nan;  // {1, nan, 1}: two valid
  sliding_stddev(p, 3, s);
  EXPECT_FLOAT_EQ(s[4], 0.0f);
  EXPECT_THROW((void)sliding_stddev(p, 4, s), invalid_argument);
}

TEST(ProfileDepth, SegmentsAHandMadeRecess) {  // §4.6, §4.7.2, §5.6
  const std::vector<float> p = door_profile();
  profile_segmentation_params sp;
  sp.window_px = 11;
  sp.threshold_m = 0.01;
  sp.min_region_px = 10;
  const profile_segmentation s = segment_profile(p, sp);
  ASSERT_EQ(s.deviations.size(), 2u);
  // columns 95 ... 104 see the step (windows [c-5, c+5] straddle 100)
  EXPECT_EQ(s.deviations[0].x0, 95 - 5);
  EXPECT_EQ(s.deviations[0].x1, 104 + 6);
  ASSERT_EQ(s.regions.size(), 3u);
  EXPECT_EQ(s.regions[0].core.x0, 0);
  EXPECT_EQ(s.regions[0].core.x1, 90);
  EXPECT_EQ(s.regions[1].core.x0, 110);
  EXPECT_EQ(s.regions[1].core.x1, 190);
  EXPECT_EQ(s.regions[0].extent.x1, 100);  // split at the middle of the deviation window
  EXPECT_EQ(s.regions[1].extent.x0, 100);
  EXPECT_EQ(s.regions[1].extent.x1, 200);
  EXPECT_EQ(s.regions[2].extent.x1, 300);
  // a higher threshold than the step's deviation: one region
  sp.threshold_m = 0.06;
  EXPECT_EQ(segment_profile(p, sp).regions.size(), 1u);
  // min_region_px drops short stretches
  sp.threshold_m = 0.01;
  sp.min_region_px = 85;
  EXPECT_EQ(segment_profile(p, sp).regions.size(), 2u);
}

TEST(ProfileDepth, ThresholdAndShortestRegionAtTheirBounds) {  // §4.6, §4.7.2
  // a 3 cm step, window 3: the windows across it have standard deviation 0.03 sqrt(2) / 3 =
  // 0.014142 m. A threshold 2.5 % below deviates, one 2.5 % above does not
  std::vector<float> step(40, 0.7f);
  for (std::size_t x = 20; x < step.size(); ++x) step[x] = 0.73f;
  profile_segmentation_params p;
  p.window_px = 3;
  p.min_region_px = 5;
  p.threshold_m = 0.014142 / 1.025;
  profile_segmentation s = segment_profile(step, p);
  ASSERT_EQ(s.deviations.size(), 1u);
  EXPECT_EQ(s.deviations[0].x0, 18);  // windows around columns 19 and 20
  EXPECT_EQ(s.deviations[0].x1, 22);
  EXPECT_EQ(s.regions.size(), 2u);
  p.threshold_m = 0.014142 * 1.025;
  s = segment_profile(step, p);
  EXPECT_TRUE(s.deviations.empty());
  EXPECT_EQ(s.regions.size(), 1u);
  // a stretch of exactly min_region_px columns is a region, one column less is none
  profile_segmentation_params q;
  q.min_region_px = 24;
  EXPECT_EQ(segment_profile(std::vector<float>(24, 0.7f), q).regions.size(), 1u);
  EXPECT_TRUE(segment_profile(std::vector<float>(23, 0.7f), q).regions.empty());
  // a region with no region beyond its deviation window: its extent ends at the window's middle
  std::vector<float> tail(120, 0.7f);
  for (std::size_t x = 100; x < tail.size(); ++x) tail[x] = 0.8f;
  profile_segmentation_params t;
  t.window_px = 11;
  t.threshold_m = 0.01;
  t.min_region_px = 15;  // the 10 columns beyond the window are no region
  s = segment_profile(tail, t);
  ASSERT_EQ(s.deviations.size(), 1u);
  EXPECT_EQ(s.deviations[0].x0, 90);
  EXPECT_EQ(s.deviations[0].x1, 110);
  ASSERT_EQ(s.regions.size(), 1u);
  EXPECT_EQ(s.regions[0].core.x1, 90);
  EXPECT_EQ(s.regions[0].extent.x1, 100);
}

TEST(ProfileDepth, DegenerateProfiles) {
  EXPECT_TRUE(segment_profile({}).regions.empty());
  EXPECT_TRUE(segment_profile(std::vector<float>(100, nan)).regions.empty());
  const profile_segmentation flat = segment_profile(std::vector<float>(100, 0.7f));
  ASSERT_EQ(flat.regions.size(), 1u);
  EXPECT_EQ(flat.regions[0].extent.x0, 0);
  EXPECT_EQ(flat.regions[0].extent.x1, 100);
  EXPECT_EQ(segment_profile(std::vector<float>(5, 0.7f)).regions.size(), 0u);  // < min_region_px
  profile_segmentation_params bad;
  bad.threshold_m = 0;
  EXPECT_THROW((void)segment_profile({}, bad), invalid_argument);
}

TEST(ProfileLineModels, LeastSquaresLine) {  // §3.3.1
  std::vector<float> p(50);
  for (int x = 0; x < 50; ++x) p[static_cast<std::size_t>(x)] = static_cast<float>(0.5 + 0.002 * x);
  p[10] = nan;
  const line_model m = fit_line(p, 5, 45);
  EXPECT_NEAR(m.slope, 0.002, 1e-7);
  EXPECT_NEAR(m.intercept, 0.5, 1e-6);
  EXPECT_EQ(m.count, 39u);
  EXPECT_NEAR(m.rms_m, 0.0, 1e-6);
  EXPECT_EQ(fit_line(p, 10, 11).count, 0u);
}

TEST(ProfileLineModels, MergesSimilarLevelsKeepingTheFlatter) {  // §4.7.3
  std::vector<float> p = door_profile();
  for (int x = 200; x < 300; ++x)
    p[static_cast<std::size_t>(x)] = static_cast<float>(0.69 + 0.0001 * (x - 250));
  profile_segmentation_params sp;
  sp.window_px = 11;
  sp.threshold_m = 0.01;
  sp.min_region_px = 10;
  const profile_segmentation s = segment_profile(p, sp);
  ASSERT_EQ(s.regions.size(), 3u);
  line_model_params lp;
  lp.merge_tolerance_m = 0.02;
  const line_model_result r = line_models(p, s, lp);
  ASSERT_EQ(r.lines.size(), 3u);
  EXPECT_EQ(r.group[0], r.group[2]);  // the two wall pieces merge
  EXPECT_NE(r.group[0], r.group[1]);
  EXPECT_EQ(r.merged.size(), 2u);
  EXPECT_NEAR(r.merged[static_cast<std::size_t>(r.group[0])].slope, 0.0, 1e-9);  // the flatter one
  lp.merge_tolerance_m = 0.005;
  EXPECT_EQ(line_models(p, s, lp).merged.size(), 3u);
}

TEST(ProfileLineModels, MergeToleranceAtItsBound) {  // §4.7.3: "similar" keys
  // two flat regions whose levels differ by 2.05 cm (2.5 % over the 2 cm tolerance) stay apart;
  // 1.95 cm apart they merge
  for (const double dz : {0.0205, 0.0195}) {
    std::vector<float> p(110, 0.7f);
    for (std::size_t x = 60; x < p.size(); ++x) p[x] = static_cast<float>(0.7 + dz);
    profile_segmentation seg;
    profile_region a, b;
    a.core = a.extent = {0, 50};
    b.core = b.extent = {60, 110};
    seg.regions = {a, b};
    const line_model_result r = line_models(p, seg, line_model_params{});
    ASSERT_EQ(r.group.size(), 2u);
    if (dz > 0.02) {
      EXPECT_NE(r.group[0], r.group[1]);
      EXPECT_EQ(r.merged.size(), 2u);
    } else {
      EXPECT_EQ(r.group[0], r.group[1]);
      EXPECT_EQ(r.merged.size(), 1u);
    }
  }
}

TEST(ProfileLineModels, InterceptKeyIsThePapersAndSwingsWithSlope) {  // §4.7.3
  // two pieces of the same level 0.7 at their middles but slopes of opposite sign
  std::vector<float> p(400, nan);
  for (int x = 0; x < 150; ++x)
    p[static_cast<std::size_t>(x)] = static_cast<float>(0.7 + 0.0002 * (x - 75));
  for (int x = 250; x < 400; ++x)
    p[static_cast<std::size_t>(x)] = static_cast<float>(0.7 - 0.0002 * (x - 325));
  profile_segmentation s;
  s.regions.push_back({{0, 150}, {0, 200}});
  s.regions.push_back({{250, 400}, {200, 400}});
  line_model_params lp;
  EXPECT_EQ(line_models(p, s, lp).merged.size(), 1u);                          // level: same
  EXPECT_EQ(line_models(p, s, line_model_params::paper()).merged.size(), 2u);  // intercepts differ
}

TEST(ProfileLineModels, PiecewiseBreakpointFindsTheStep) {  // §4.7.3 last paragraph
  std::vector<float> p = door_profile();
  profile_segmentation s;
  s.regions.push_back({{0, 80}, {0, 90}});  // extents deliberately split off the step
  s.regions.push_back({{120, 180}, {90, 300}});
  line_model_params lp;
  const line_model_result r = line_models(p, s, lp);
  EXPECT_EQ(r.extents[0].x1, 100);
  EXPECT_EQ(r.extents[1].x0, 100);
  lp.piecewise = false;
  EXPECT_EQ(line_models(p, s, lp).extents[0].x1, 90);
}

TEST(ProfileLineModels, WarmCallAllocatesNothing) {
  const std::vector<float> p = door_profile();
  profile_segmentation s;
  segment_profile(p, {}, s);
  line_model_workspace ws;
  line_model_result out;
  line_models(p, s, {}, ws, out);
  test::count_allocations scope;
  segment_profile(p, {}, s);
  line_models(p, s, {}, ws, out);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace

}  // namespace test_profile_depth_profile
