// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <vector>

#include <doorgeom/eval/segment_metrics.hpp>

using namespace doorgeom;

TEST(eval_segment_metrics, coverage_counts_close_parallel_segments) {
  const std::vector<segment2d> truth = {{0, 0, 100, 0}};
  EXPECT_NEAR(segment_coverage(truth, std::vector<segment2d>{{0, 1.5, 50, 1.5}}).ratio(), 0.5, 0.02);
  EXPECT_NEAR(segment_coverage(truth, std::vector<segment2d>{{0, 2.5, 100, 2.5}}).ratio(), 0.0, 1e-12);
  // 10 degrees off: not counted although close.
  EXPECT_NEAR(segment_coverage(truth, std::vector<segment2d>{{0, 0, 100, 17.6}}).ratio(), 0.0, 1e-12);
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
