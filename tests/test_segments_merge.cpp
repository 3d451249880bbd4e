// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <doorgeom/core/random.hpp>
#include <doorgeom/segments/merge.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_segments_merge {

namespace dg = doorgeom;
using seg = dg::segment<double>;

TEST(segments_merge, two_pieces_of_a_vertical_become_one) {
  const std::vector<seg> in{seg(100, 50, 100.5, 200), seg(100.6, 208, 101, 400)};
  const auto out = dg::merge_collinear(in);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].a.y(), 50, 0.5);  // oriented top to bottom
  EXPECT_NEAR(out[0].b.y(), 400, 0.5);
  EXPECT_NEAR(out[0].a.x(), 100, 1.0);
}

TEST(segments_merge, gap_offset_and_angle_limits_hold) {
  dg::merge_params p;
  p.max_gap = 10;
  p.max_line_distance = 2;
  p.max_angle_deg = 3;
  EXPECT_EQ(dg::merge_collinear(std::vector<seg>{seg(0, 0, 0, 100), seg(0, 111, 0, 200)}, p).size(),
            2u);
  EXPECT_EQ(dg::merge_collinear(std::vector<seg>{seg(0, 0, 0, 100), seg(0, 109, 0, 200)}, p).size(),
            1u);
  EXPECT_EQ(dg::merge_collinear(std::vector<seg>{seg(0, 0, 0, 100), seg(3, 105, 3, 200)}, p).size(),
            2u);
  // 5 degrees apart: not merged even though touching.
  const double t = 5 * 3.141592653589793 / 180;
  EXPECT_EQ(dg::merge_collinear(std::vector<seg>{seg(0, 0, 0, 100), seg(0, 100, 100 * std::sin(t),
                                                                        100 + 100 * std::cos(t))},
                                p)
                .size(),
            2u);
  // Overlapping collinear pieces merge.
  EXPECT_EQ(
      dg::merge_collinear(std::vector<seg>{seg(0, 0, 0, 100), seg(0.5, 50, 0.5, 150)}, p).size(),
      1u);
}

TEST(segments_merge, selection_predicate_leaves_the_rest_untouched) {
  const std::vector<seg> in{seg(0, 10, 40, 10), seg(45, 10, 90, 10), seg(200, 0, 200, 100),
                            seg(200, 105, 200, 300)};
  const auto out = dg::merge_collinear(in, dg::merge_params{}, dg::is_near_vertical{10});
  ASSERT_EQ(out.size(), 3u);  // horizontals pass through, verticals merge
  EXPECT_EQ(out[0].a, in[0].a);
  EXPECT_EQ(out[1].b, in[1].b);
  EXPECT_NEAR(dg::length(out[2]), 300, 1e-9);
  EXPECT_EQ(dg::merge_collinear(in).size(), 2u);  // select_all merges the horizontals too
}

TEST(segments_merge, degenerate_and_empty_inputs) {
  EXPECT_TRUE(dg::merge_collinear(std::vector<seg>{}).empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<seg> in{seg(5, 5, 5, 5), seg(nan, 0, 0, 10), seg(5, 5, 5, 50)};
  const auto out = dg::merge_collinear(in);
  ASSERT_EQ(out.size(), 3u);  // degenerate ones pass through, nothing merges with them
  EXPECT_EQ(out[0].a, in[0].a);
}

TEST(segments_merge, invalid_parameters_throw_naming_them) {
  dg::merge_params p;
  p.max_gap = -1;
  try {
    (void)dg::merge_collinear(std::vector<seg>{seg(0, 0, 0, 1)}, p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_gap"), std::string::npos);
  }
  p = {};
  p.max_angle_deg = 91;
  EXPECT_THROW((void)dg::merge_collinear(std::vector<seg>{}, p), dg::invalid_argument);
}

// Randomized: the swept index gives exactly the brute-force grouping.
TEST(segments_merge, equals_brute_force_on_random_broken_lines) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    dg::random_engine rng(seed);
    std::vector<seg> in;
    for (int line = 0; line < 25; ++line) {
      const double x = rng.uniform(0.0, 640.0), y = rng.uniform(0.0, 480.0);
      const double ang = rng.uniform(0.0, 3.141592653589793);
      const double dx = std::cos(ang), dy = std::sin(ang);
      double t = 0;
      const int pieces = 1 + static_cast<int>(rng.uniform_index(5));
      for (int k = 0; k < pieces; ++k) {
        const double len = rng.uniform(5.0, 80.0);
        const double off = rng.normal(0.0, 1.0);
        in.emplace_back(x + t * dx - off * dy, y + t * dy + off * dx, x + (t + len) * dx - off * dy,
                        y + (t + len) * dy + off * dx);
        t += len + rng.uniform(-5.0, 20.0);
      }
    }
    rng.shuffle(in.begin(), in.end());
    const auto fast = dg::merge_collinear(in);
    const auto slow = dg::merge_collinear_brute_force(in);
    ASSERT_EQ(fast.size(), slow.size()) << "seed " << seed;
    for (std::size_t i = 0; i < fast.size(); ++i) {
      EXPECT_EQ(fast[i].a, slow[i].a) << "seed " << seed;
      EXPECT_EQ(fast[i].b, slow[i].b) << "seed " << seed;
    }
    EXPECT_LT(fast.size(), in.size()) << "seed " << seed;  // something merged
  }
}

TEST(segments_merge, workspace_reuse_gives_identical_results) {
  dg::merge_workspace ws;
  std::vector<seg> out1, out2;
  const std::vector<seg> in{seg(0, 0, 0, 100), seg(0, 105, 0, 200), seg(50, 0, 50, 10)};
  dg::merge_collinear(in, dg::merge_params{}, ws, out1);
  dg::merge_collinear(in, dg::merge_params{}, ws, out2);
  ASSERT_EQ(out1.size(), out2.size());
  EXPECT_EQ(out1[0].b, out2[0].b);
}

// chain_collinear (doorgeom): the junction is tested, not the far ends.
TEST(segments_chain, bent_edge_that_merge_refuses_is_chained) {
  // B leans 2.3 degrees off A and its far end lies 5 px off A's line: not mergeable, but the two
  // facing ends meet within 1 px (a lens-bent door edge).
  const std::vector<seg> in{seg(100, 0, 100, 100), seg(101, 102, 105, 202)};
  EXPECT_FALSE(dg::mergeable(in[0], in[1], dg::merge_params{}));
  EXPECT_EQ(dg::merge_collinear(in).size(), 2u);
  dg::chain_workspace ws;
  std::vector<seg> out;
  dg::chain_collinear(in, dg::chain_params{}, ws, out);
  ASSERT_EQ(out.size(), 1u);
  const auto& c = out[0];
  EXPECT_NEAR(std::min(c.a.y(), c.b.y()), 0, 1.0);
  EXPECT_NEAR(std::max(c.a.y(), c.b.y()), 202, 1.0);
  // Orientation of the input pieces does not matter.
  const std::vector<seg> flipped{seg(100, 100, 100, 0), seg(105, 202, 101, 102)};
  std::vector<seg> out2;
  dg::chain_collinear(flipped, dg::chain_params{}, ws, out2);
  ASSERT_EQ(out2.size(), 1u);
  EXPECT_NEAR(std::max(out2[0].a.y(), out2[0].b.y()), 202, 1.0);
  // Nor a mix: the pieces pointing at each other (vertical) or away from each other (horizontal).
  for (const auto& mixed : {std::vector<seg>{seg(100, 0, 100, 100), seg(105, 202, 101, 102)},
                            std::vector<seg>{seg(100, 0, 0, 0), seg(102, 1, 202, 3)}}) {
    std::vector<seg> out3;
    dg::chain_collinear(mixed, dg::chain_params{}, ws, out3);
    ASSERT_EQ(out3.size(), 1u);
    EXPECT_NEAR(dg::length(out3[0]), 202.0, 2.0);  // both pieces and the gap
  }
}

TEST(segments_chain, a_hinge_gap_is_bridged_up_to_max_gap_only) {
  const std::vector<seg> in{seg(200, 0, 200, 150), seg(200, 185, 200, 400)};  // 35 px gap
  dg::chain_workspace ws;
  std::vector<seg> out;
  dg::chain_params p;
  p.max_gap = 40;
  dg::chain_collinear(in, p, ws, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].b.y() - out[0].a.y(), 400, 1e-6);
  p.max_gap = 30;
  dg::chain_collinear(in, p, ws, out);
  EXPECT_TRUE(out.empty());
}

// gap_per_length (doorgeom): two long fragments bridge a gap over max_gap, two short ones do not.
TEST(segments_chain, long_fragments_bridge_a_longer_gap_with_gap_per_length) {
  dg::chain_workspace ws;
  std::vector<seg> out;
  dg::chain_params p;
  p.max_gap = 24;
  const std::vector<seg> lng{seg(200, 60, 200, 230), seg(200, 265, 200, 420)};  // 35 px gap
  dg::chain_collinear(lng, p, ws, out);
  EXPECT_TRUE(out.empty());  // off (0): max_gap only
  p.gap_per_length = 0.25;   // 0.25 * 155 = 38.75 px >= 35
  dg::chain_collinear(lng, p, ws, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].b.y() - out[0].a.y(), 360, 1e-6);
  // The shorter fragment sets the limit: 0.25 * 100 = 25 px < 35.
  dg::chain_collinear(std::vector<seg>{seg(200, 130, 200, 230), seg(200, 265, 200, 420)}, p, ws,
                      out);
  EXPECT_TRUE(out.empty());
  p.gap_per_length = -1;
  EXPECT_THROW((void)dg::chain_collinear(lng, p, ws, out), dg::invalid_argument);
}

TEST(segments_chain, parallel_neighbour_short_pieces_and_degenerate_input_are_not_chained) {
  dg::chain_workspace ws;
  std::vector<seg> out;
  // 6 px beside: a second edge (door leaf and frame), not a continuation.
  dg::chain_collinear(std::vector<seg>{seg(100, 0, 100, 100), seg(106, 105, 106, 200)},
                      dg::chain_params{}, ws, out);
  EXPECT_TRUE(out.empty());
  // Angle above the limit.
  dg::chain_collinear(std::vector<seg>{seg(100, 0, 100, 100), seg(100, 102, 110, 200)},
                      dg::chain_params{}, ws, out);
  EXPECT_TRUE(out.empty());
  // min_length keeps short pieces out.
  dg::chain_params p;
  p.min_length = 50;
  dg::chain_collinear(std::vector<seg>{seg(100, 0, 100, 100), seg(100, 105, 100, 130)}, p, ws, out);
  EXPECT_TRUE(out.empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  dg::chain_collinear(std::vector<seg>{seg(1, 1, 1, 1), seg(nan, 0, 0, 5)}, dg::chain_params{}, ws,
                      out);
  EXPECT_TRUE(out.empty());
  dg::chain_collinear(std::vector<seg>{}, dg::chain_params{}, ws, out);
  EXPECT_TRUE(out.empty());
  p.max_gap = -1;
  EXPECT_THROW((void)dg::chain_collinear(std::vector<seg>{}, p, ws, out), std::invalid_argument);
}

TEST(segments_chain, three_pieces_make_one_chain) {
  const std::vector<seg> in{seg(50, 200, 50, 300), seg(50, 0, 50, 90), seg(50, 95, 50, 190)};
  dg::chain_workspace ws;
  std::vector<seg> out;
  dg::chain_collinear(in, dg::chain_params{}, ws, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(std::min(out[0].a.y(), out[0].b.y()), 0, 1e-6);
  EXPECT_NEAR(std::max(out[0].a.y(), out[0].b.y()), 300, 1e-6);
}

}  // namespace test_segments_merge
