// SPDX-License-Identifier: BSD-3-Clause
// doorgeom's second segment source for the door edges (line_door_frontend_params::edge_quant,
// detect_line_doors' edge_verticals).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <doorgeom/detect/line_door_detector.hpp>

#include "allocation_counter.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_frontend {

namespace dg = doorgeom;
using seg = dg::segment<double>;

namespace {
constexpr int W = 640, H = 480;

void draw(dg::image<std::uint8_t>& e, const seg& s) {
  const int n = static_cast<int>(std::ceil(dg::length(s))) + 1;
  for (int k = 0; k <= n; ++k) {
    const auto p = s.a + (s.b - s.a) * (double(k) / n);
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    if (x >= 0 && y >= 0 && x < W && y < H) e(x, y) = 255;
  }
}

// A gray frame: background 120, a step of `low` grey levels right of x = 200 (a frame edge of
// little contrast) and one of 80 levels right of x = 420 (a strong edge), both from y 40 to 440.
dg::image<std::uint8_t> two_edges(int low) {
  dg::image<std::uint8_t> g(W, H, 120);
  for (int y = 40; y < 440; ++y) {
    for (int x = 200; x < 420; ++x) g(x, y) = static_cast<std::uint8_t>(120 + low);
    for (int x = 420; x < W; ++x) g(x, y) = 200;
  }
  return g;
}

bool has_vertical_near(const std::vector<dg::segment2f>& s, float x, float min_len) {
  for (const auto& v : s)
    if (std::abs(v.a.x() - x) < 2 && std::abs(v.b.x() - x) < 2 && dg::length(v) > min_len)
      return true;
  return false;
}
}  // namespace

TEST(detect_line_door_edge_pass, edge_verticals_join_the_pair_search_only) {
  // LV is missing from the segments (the first LSD pass lost it); the second source has it.
  std::vector<seg> segs = {seg(350, 60, 350, 420), seg(250, 60, 350, 60), seg(100, 420, 248, 420),
                           seg(352, 420, 500, 420)};
  dg::image<std::uint8_t> edges(W, H, 0);
  for (const auto& s : segs) draw(edges, s);
  draw(edges, seg(250, 60, 250, 420));
  const std::vector<seg> extra = {seg(250, 420, 250, 60)};  // bottom to top: oriented inside
  const auto p = dg::line_door_params{};
  dg::line_door_workspace<double> ws;
  dg::line_door_result<double> r;
  const dg::image_view<const std::uint8_t> e(edges.view());
  dg::detect_line_doors(segs, e, W, H, p, ws, r);
  EXPECT_TRUE(r.doors.empty());  // without the second source: no left edge, no door
  dg::detect_line_doors(segs, e, W, H, p, ws, r, {}, &extra);
  ASSERT_EQ(r.doors.size(), 1u);
  EXPECT_NEAR(r.doors[0].corners[0].x(), 250, 1e-9);
  EXPECT_NEAR(r.doors[0].corners[0].y(), 60, 1e-9);
  EXPECT_NEAR(r.doors[0].corners[3].y(), 420, 1e-9);
  // Its non-verticals are ignored: a head line given only there does not make a door.
  std::vector<seg> no_head = {seg(250, 60, 250, 420), seg(350, 60, 350, 420),
                              seg(100, 420, 248, 420), seg(352, 420, 500, 420)};
  const std::vector<seg> head_only = {seg(250, 60, 350, 60)};
  dg::detect_line_doors(no_head, e, W, H, p, ws, r, {}, &head_only);
  EXPECT_TRUE(r.doors.empty());
  // An empty or absent second source changes nothing.
  const std::vector<seg> none;
  dg::detect_line_doors(segs, e, W, H, p, ws, r, {}, &none);
  EXPECT_TRUE(r.doors.empty());
}

TEST(detect_line_door_edge_pass, second_pass_supplies_a_low_contrast_edge_once) {
  // 13 grey levels after the 5x5 Gaussian: |g| about 4.5, between rho = 1.5 / sin 22.5 = 3.9
  // and rho = 2 / sin 22.5 = 5.2 (the frame edges of the diagnosis).
  const auto g = two_edges(13);
  const dg::image_view<const std::uint8_t> v(g.view());
  dg::line_door_detector_workspace ws;
  dg::line_door_frontend_params fp;  // doorgeom's front end: second pass on
  ASSERT_GT(fp.edge_quant, 0);
  dg::line_door_frontend(v, fp, ws);
  EXPECT_FALSE(has_vertical_near(ws.segments, 199.5f, 100));       // q = 2 misses the weak edge
  EXPECT_TRUE(has_vertical_near(ws.segments, 419.5f, 300));        // and finds the strong one
  EXPECT_TRUE(has_vertical_near(ws.edge_verticals, 199.5f, 300));  // the second pass has it
  EXPECT_FALSE(has_vertical_near(ws.edge_verticals, 419.5f, 1));   // not the strong one again
  for (const auto& s : ws.edge_verticals)
    EXPECT_TRUE(dg::is_near_vertical{fp.edge_vertical_tolerance_deg}(s));

  // The paper's front end (and edge_quant = 0) has no second pass.
  dg::line_door_frontend(v, dg::line_door_frontend_params::paper(), ws);
  EXPECT_TRUE(ws.edge_verticals.empty());
  fp.edge_quant = 0;
  dg::line_door_frontend(v, fp, ws);
  EXPECT_TRUE(ws.edge_verticals.empty());
  EXPECT_EQ(dg::line_door_frontend_params::paper().edge_quant, 0.0);

  // Bad parameters name themselves; an empty frame gives nothing.
  fp.edge_quant = -1;
  EXPECT_THROW((void)dg::line_door_frontend(v, fp, ws), dg::invalid_argument);
  fp.edge_quant = 1.5;
  fp.edge_dedup_px = std::nan("");
  EXPECT_THROW((void)dg::line_door_frontend(v, fp, ws), dg::invalid_argument);
  fp.edge_dedup_px = 1.5;
  dg::image<std::uint8_t> empty;
  dg::line_door_frontend(dg::image_view<const std::uint8_t>(empty.view()), fp, ws);
  EXPECT_TRUE(ws.segments.empty() && ws.edge_verticals.empty());
}

TEST(detect_line_door_edge_pass, whole_pipeline_allocates_nothing_after_the_first_frame) {
#ifdef DOORGEOM_NO_ALLOCATION_COUNTER
  GTEST_SKIP() << "allocation counter disabled in sanitizer builds";
#endif
  const auto g = two_edges(13);
  const dg::image_view<const std::uint8_t> v(g.view());
  dg::line_door_detector_workspace ws;
  dg::line_door_result<float> r;
  const auto p = dg::line_door_params{};
  dg::detect_line_doors(v, p, dg::line_door_frontend_params{}, ws, r);
  ASSERT_FALSE(ws.edge_verticals.empty());
  {
    doorgeom::test::count_allocations scope;
    dg::detect_line_doors(v, p, dg::line_door_frontend_params{}, ws, r);
    EXPECT_EQ(scope.count(), 0u);
  }
}

}  // namespace test_detect_line_door_frontend
