// SPDX-License-Identifier: BSD-3-Clause
// The thesis' Table 4.1 experiment (monocular-depth thesis §4.2.4, Appendix A Figures A.1-A.5),
// reproduced on doorgeom's synthetic data: five tests, each with 20 ground-truth lines broken
// into noisy fragments (tests/support/fragmented_lines.hpp), clustered by DBSCAN with the
// standard and with the modified segment distance (same eps and MinPts), scored by pair-counting
// precision / recall / F1. The modified distance must beat the standard one on F1 in each test.
// The table is printed (and copied into docs/rgbd.md).
#include <gtest/gtest.h>

#include <cstdio>

#include <doorgeom/eval/cluster_metrics.hpp>
#include <doorgeom/segments/dbscan.hpp>

#include "support/fragmented_lines.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_segments_table41 {

namespace {
constexpr std::uint64_t table41_seed = 4100;  // tests use seeds 4100 .. 4104

TEST(segments_table41, modified_beats_standard_in_each_of_five_tests) {
  const doorgeom::segment_dbscan_params params;  // eps = 6 px, min_pts = 2
  double sum[2][3] = {{0, 0, 0}, {0, 0, 0}};
  std::printf(
      "| test | segments | std clusters | std P | std R | std F1 | mod clusters | mod P | "
      "mod R | mod F1 |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (int t = 0; t < 5; ++t) {
    const auto sc = doorgeom_test::make_fragment_scene(table41_seed + std::uint64_t(t));
    ASSERT_EQ(sc.lines.size(), 20u);
    const auto a =
        doorgeom::segment_dbscan(sc.segments, params, doorgeom::standard_segment_distance{});
    const auto b =
        doorgeom::segment_dbscan(sc.segments, params, doorgeom::modified_segment_distance{});
    // The index is exact here too.
    ASSERT_EQ(a.labels, doorgeom::segment_dbscan_brute_force(sc.segments, params,
                                                             doorgeom::standard_segment_distance{})
                            .labels);
    ASSERT_EQ(b.labels, doorgeom::segment_dbscan_brute_force(sc.segments, params,
                                                             doorgeom::modified_segment_distance{})
                            .labels);
    const auto sa = doorgeom::pair_scores(a.labels, sc.truth);
    const auto sb = doorgeom::pair_scores(b.labels, sc.truth);
    std::printf("| %d | %zu | %zu | %.1f%% | %.1f%% | %.1f%% | %zu | %.1f%% | %.1f%% | %.1f%% |\n",
                t + 1, sc.segments.size(), a.cluster_count, 100 * sa.precision, 100 * sa.recall,
                100 * sa.f1, b.cluster_count, 100 * sb.precision, 100 * sb.recall, 100 * sb.f1);
    EXPECT_GT(sb.f1, sa.f1) << "test " << t + 1 << " (seed " << table41_seed + std::uint64_t(t)
                            << ")";
    const double v[2][3] = {{sa.precision, sa.recall, sa.f1}, {sb.precision, sb.recall, sb.f1}};
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 3; ++k) sum[i][k] += v[i][k] / 5;
  }
  std::printf("| mean | | | %.1f%% | %.1f%% | %.1f%% | | %.1f%% | %.1f%% | %.1f%% |\n",
              100 * sum[0][0], 100 * sum[0][1], 100 * sum[0][2], 100 * sum[1][0], 100 * sum[1][1],
              100 * sum[1][2]);
  EXPECT_GT(sum[1][2], sum[0][2]);
}
}  // namespace

}  // namespace test_segments_table41
