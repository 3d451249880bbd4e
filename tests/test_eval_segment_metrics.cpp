// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <vector>

#include <doorgeom/eval/segment_metrics.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_eval_segment_metrics {

using namespace doorgeom;

TEST(eval_segment_metrics, coverage_counts_close_parallel_segments) {
  const std::vector<segment2d> truth = {{0, 0, 100, 0}};
  EXPECT_NEAR(segment_coverage(truth, std::vector<segment2d>{{0, 1.5, 50, 1.5}}).ratio(), 0.5,
              0.02);
  EXPECT_NEAR(segment_coverage(truth, std::vector<segment2d>{{0, 2.5, 100, 2.5}}).ratio(), 0.0,
              1e-12);
  // 10 degrees off: not counted although close.
  EXPECT_NEAR(segment_coverage(truth, std::vector<segment2d>{{0, 0, 100, 17.6}}).ratio(), 0.0,
              1e-12);
  // Direction does not matter; two halves add up.
  const std::vector<segment2d> halves = {{50, 0, 0, 0}, {100, 0.5, 50, 0.5}};
  EXPECT_NEAR(segment_coverage(truth, halves).ratio(), 1.0, 1e-12);
  EXPECT_NEAR(segment_coverage(truth, halves).total_length, 100.0, 1e-12);
}

TEST(eval_segment_metrics, empty_and_degenerate) {
  const std::vector<segment2d> none;
  const std::vector<segment2d> dot = {{3, 3, 3, 3}};
  EXPECT_EQ(segment_coverage(none, dot).ratio(), 1.0);
  EXPECT_EQ(segment_coverage(dot, none).total_length, 0.0);
  EXPECT_EQ(segment_coverage(std::vector<segment2d>{{0, 0, 10, 0}}, none).ratio(), 0.0);
  segment_coverage_params bad;
  bad.step = 0;
  EXPECT_THROW((void)segment_coverage(dot, dot, bad), doorgeom::invalid_argument);
}

TEST(eval_segment_metrics, match_segments_endpoints_and_angle) {
  const std::vector<segment2d> truth = {{0, 0, 100, 0}, {0, 50, 0, 150}};
  const std::vector<segment2d> det = {{1, 1, 60, 1.5},      // matches the first, covers [1, 60]
                                      {55, -1, 99, -1},     // matches the first, covers [55, 99]
                                      {0, 3, 100, 3},       // 3 px off: no
                                      {0, 0, 100, 6},       // 3.4 degrees: no
                                      {0.5, 40, 0.5, 160},  // beyond the second's ends by 10 px: no
                                      {1, 60, 1, 140}};     // matches the second, covers 80 of 100
  const auto r = match_segments(truth, det);
  EXPECT_EQ(r.detections, 6u);
  EXPECT_EQ(r.matched_detections, 3u);
  EXPECT_NEAR(r.truth_length, 200.0, 1e-9);
  EXPECT_NEAR(r.covered_truth_length, 98.0 + 80.0, 1e-6);
  EXPECT_NEAR(r.precision(), 0.5, 1e-12);
  const auto none = match_segments(std::vector<segment2d>{}, std::vector<segment2d>{});
  EXPECT_EQ(none.precision(), 1.0);
  EXPECT_EQ(none.recall(), 1.0);
}

}  // namespace test_eval_segment_metrics
