// SPDX-License-Identifier: BSD-3-Clause
// Segment DBSCAN (thesis §4.2.4): the two distances as defined in segments/dbscan.hpp, the exact
// bounding-box index against the O(n^2) brute force on random inputs, degenerate input and bad
// parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <doorgeom/segments/dbscan.hpp>

#include "support/allocation_counter.hpp"
#include "support/fragmented_lines.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_segments_dbscan {

namespace {
using doorgeom::dbscan_noise;
using doorgeom::modified_segment_distance;
using doorgeom::segment2d;
using doorgeom::standard_segment_distance;
using doorgeom::vec2;
constexpr double inf = std::numeric_limits<double>::infinity();

segment2d rotated(const segment2d& s, double deg) {
  const double r = deg * 3.14159265358979323846 / 180, c = std::cos(r), n = std::sin(r);
  auto rot = [&](const vec2<double>& p) {
    return vec2<double>(c * p.x() - n * p.y(), n * p.x() + c * p.y());
  };
  return {rot(s.a), rot(s.b)};
}

TEST(segments_dbscan, standard_distance_by_hand) {
  const standard_segment_distance d;
  // Overlapping, parallel, 1 px apart: t.a lies beside s.
  EXPECT_DOUBLE_EQ(d(segment2d(0, 0, 50, 0), segment2d(40, 1, 90, 1)), 1.0);
  // Collinear with a gap: no endpoint has its perpendicular on the other segment.
  EXPECT_EQ(d(segment2d(0, 0, 50, 0), segment2d(52, 0, 90, 0)), inf);
  // A short fragment beside a long one, either order.
  EXPECT_DOUBLE_EQ(d(segment2d(0, 0, 100, 0), segment2d(30, 2, 40, 3)), 2.0);
  EXPECT_DOUBLE_EQ(d(segment2d(30, 2, 40, 3), segment2d(0, 0, 100, 0)), 2.0);
  // A T junction touches: distance 0 (the false merge the angle gate removes).
  EXPECT_DOUBLE_EQ(d(segment2d(0, 0, 100, 0), segment2d(50, 0, 50, 40)), 0.0);
  // The foot exactly at an endpoint counts (tau in [0, 1] inclusive).
  EXPECT_DOUBLE_EQ(d(segment2d(0, 0, 10, 0), segment2d(10, 3, 20, 3)), 3.0);
}

TEST(segments_dbscan, modified_distance_by_hand) {
  const modified_segment_distance d;
  // Collinear gap of 5 px, 1 px offset: Manhattan in the line's axes = 5 + 1.
  const segment2d s(0, 0, 50, 0), t(55, 1, 90, 1);
  EXPECT_NEAR(d(s, t), 6.0, 1e-12);
  // Rotation-invariant (the line's own axes, not the image's).
  EXPECT_NEAR(d(rotated(s, 33), rotated(t, 33)), 6.0, 1e-9);
  // The image-axis Manhattan of the rotated pair would differ.
  const auto rs = rotated(s, 33), rt = rotated(t, 33);
  EXPECT_GT(std::abs(rt.a.x() - rs.b.x()) + std::abs(rt.a.y() - rs.b.y()), 6.1);
  // The angle gate: 10 degrees clusters, 10.5 does not; a T junction is gated out.
  const segment2d base(0, 0, 100, 0);
  const segment2d t9 = rotated(segment2d(100, 0, 130, 0), 0);
  EXPECT_LT(d(base, segment2d(t9.a, t9.a + (t9.b - t9.a).norm() *
                                               vec2<double>(std::cos(0.1745), std::sin(0.1745)))),
            inf);
  EXPECT_EQ(d(base, segment2d(vec2<double>(100, 0),
                              vec2<double>(100, 0) +
                                  30 * vec2<double>(std::cos(0.1833), std::sin(0.1833)))),
            inf);
  EXPECT_EQ(d(segment2d(0, 0, 100, 0), segment2d(50, 0, 50, 40)), inf);
  // min(D_perp, M): overlapping parallel segments keep their perpendicular offset.
  EXPECT_DOUBLE_EQ(d(segment2d(0, 0, 50, 0), segment2d(40, 1, 90, 1)), 1.0);
  // Parameter range.
  EXPECT_THROW((void)modified_segment_distance{-1}.validate(), std::invalid_argument);
  EXPECT_THROW((void)modified_segment_distance{90.5}.validate(), std::invalid_argument);
}

TEST(segments_dbscan, distances_are_symmetric_and_bounded_by_the_euclidean_gap) {
  const auto segs = doorgeom_test::random_segments(300, 11, 100, 30);
  const standard_segment_distance ds;
  const modified_segment_distance dm;
  for (std::size_t i = 0; i + 1 < segs.size(); i += 2) {
    const auto &s = segs[i], &t = segs[i + 1];
    ASSERT_EQ(ds(s, t), ds(t, s));
    ASSERT_EQ(dm(s, t), dm(t, s));
    const double gap = doorgeom_test::segment_gap(s, t);
    ASSERT_GE(ds(s, t), gap - 1e-9);
    ASSERT_GE(dm(s, t), gap - 1e-9);
    ASSERT_GE(ds(s, s), 0.0);
    ASSERT_EQ(ds(s, s), 0.0);
    ASSERT_EQ(dm(s, s), 0.0);
  }
}

template <class Scalar, class Distance>
void index_equals_brute_force(const std::vector<doorgeom::segment<Scalar>>& segs, double eps,
                              std::size_t min_pts, const char* what) {
  const doorgeom::segment_dbscan_params p{eps, min_pts};
  const auto a = doorgeom::segment_dbscan(segs, p, Distance{});
  const auto b = doorgeom::segment_dbscan_brute_force(segs, p, Distance{});
  ASSERT_EQ(a.labels, b.labels) << what << " eps " << eps << " min_pts " << min_pts;
  ASSERT_EQ(a.is_core, b.is_core) << what;
}

template <class Scalar>
std::vector<doorgeom::segment<Scalar>> cast_all(const std::vector<segment2d>& in) {
  std::vector<doorgeom::segment<Scalar>> out;
  for (const auto& s : in) out.push_back(s.cast<Scalar>());
  return out;
}

TEST(segments_dbscan, index_equals_brute_force_randomized) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    auto segs = doorgeom_test::random_segments(200, seed, 160, seed % 3 == 0 ? 120 : 25);
    // Mix in duplicates, degenerate and non-finite segments, and a few very long ones.
    segs.push_back(segs[5]);
    segs.push_back(segs[5]);
    segs.emplace_back(3, 3, 3, 3);
    segs.emplace_back(std::nan(""), 1, 2, 3);
    segs.emplace_back(0, 0, 160, 160);
    segs.emplace_back(0, 160, 160, 0.5);
    const std::string what = "seed " + std::to_string(seed);
    for (const double eps : {1.5, 8.0})
      for (const std::size_t min_pts : {1u, 3u}) {
        index_equals_brute_force<double, standard_segment_distance>(segs, eps, min_pts,
                                                                    what.c_str());
        index_equals_brute_force<double, modified_segment_distance>(segs, eps, min_pts,
                                                                    what.c_str());
      }
    {  // A far-away segment makes the dense cell array too large: the sparse path.
      auto sparse = segs;
      sparse.emplace_back(1e7, 1e7, 1e7 + 20, 1e7);
      sparse.emplace_back(1e7 + 3, 1e7 + 1, 1e7 + 30, 1e7 + 2);
      doorgeom::segment_index_query<double, modified_segment_distance> q;
      q.build(sparse.data(), sparse.size(), 3.0, modified_segment_distance{});
      ASSERT_FALSE(q.dense());
      if (seed % 3 != 0) {
        ASSERT_GT(q.large_count(), 0u) << what;  // the 160 px diagonals
      }
      index_equals_brute_force<double, modified_segment_distance>(sparse, 3.0, 2, what.c_str());
      index_equals_brute_force<double, standard_segment_distance>(sparse, 3.0, 1, what.c_str());
    }
    const auto f = cast_all<float>(segs);
    index_equals_brute_force<float, modified_segment_distance>(f, 4.0, 2, what.c_str());
    index_equals_brute_force<float, standard_segment_distance>(f, 4.0, 2, what.c_str());
  }
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const auto sc = doorgeom_test::make_fragment_scene(seed);
    index_equals_brute_force<double, modified_segment_distance>(sc.segments, 6, 2, "scene");
    index_equals_brute_force<double, standard_segment_distance>(sc.segments, 6, 2, "scene");
  }
}

// A distance that counts its calls: the index must evaluate far fewer than n^2 pairs.
struct counting_distance {
  std::size_t* calls = nullptr;
  template <class Scalar>
  Scalar operator()(const doorgeom::segment<Scalar>& s, const doorgeom::segment<Scalar>& t) const {
    ++*calls;
    return modified_segment_distance{}(s, t);
  }
};

TEST(segments_dbscan, prepared_gate_equals_the_angle_definition) {
  // Away from the boundary (0.01 deg), tan-gate and atan2 angle agree.
  const auto segs = doorgeom_test::random_segments(600, 5, 100, 30);
  const modified_segment_distance d;
  for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
    const double theta = doorgeom::rad2deg(doorgeom::angle_between(segs[i], segs[i + 1]));
    if (std::abs(theta - 10) < 0.01) continue;
    ASSERT_EQ(d(segs[i], segs[i + 1]) < inf, theta <= 10) << theta;
  }
  EXPECT_LT((modified_segment_distance{90}(segment2d(0, 0, 10, 0), segment2d(0, 1, 0, 10))), inf);
  EXPECT_EQ((modified_segment_distance{0}(segment2d(0, 0, 10, 0), segment2d(0, 1, 10, 1.01))), inf);
  EXPECT_LT((modified_segment_distance{0}(segment2d(0, 0, 10, 0), segment2d(0, 1, 10, 1))), inf);
}

TEST(segments_dbscan, index_is_sub_quadratic) {
  const auto segs = doorgeom_test::tiled_fragment_scenes(800, 7);
  std::size_t indexed = 0, brute = 0;
  const auto a = doorgeom::segment_dbscan(segs, {6, 2}, counting_distance{&indexed});
  const auto b = doorgeom::segment_dbscan_brute_force(segs, {6, 2}, counting_distance{&brute});
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_GT(brute, 800u * 800u);
  EXPECT_LT(indexed * 20, brute) << indexed << " vs " << brute;
}

TEST(segments_dbscan, degenerate_input) {
  const doorgeom::segment_dbscan_params p{6, 2};
  EXPECT_EQ(doorgeom::segment_dbscan(std::vector<segment2d>{}, p).cluster_count, 0u);
  const std::vector<segment2d> one{segment2d(0, 0, 10, 0)};
  EXPECT_EQ(doorgeom::segment_dbscan(one, p).labels, std::vector<int>{dbscan_noise});
  EXPECT_EQ(doorgeom::segment_dbscan(one, {6, 1}).labels, std::vector<int>{0});
  const std::vector<segment2d> same(5, segment2d(1, 2, 30, 4));
  EXPECT_EQ(doorgeom::segment_dbscan(same, p).labels, std::vector<int>(5, 0));
  EXPECT_EQ(doorgeom::segment_dbscan(same, p, standard_segment_distance{}).labels,
            std::vector<int>(5, 0));
  // Zero-length and NaN segments are noise even at min_pts = 1 and next to a twin.
  const double nan = std::nan("");
  const std::vector<segment2d> bad{segment2d(5, 5, 5, 5), segment2d(5, 5, 5, 5),
                                   segment2d(nan, 0, 10, 0), segment2d(0, 0, 10, 0)};
  EXPECT_EQ(doorgeom::segment_dbscan(bad, {6, 1}).labels,
            (std::vector<int>{dbscan_noise, dbscan_noise, dbscan_noise, 0}));
  EXPECT_EQ(doorgeom::segment_dbscan_brute_force(bad, {6, 1}).labels,
            (std::vector<int>{dbscan_noise, dbscan_noise, dbscan_noise, 0}));
}

TEST(segments_dbscan, bad_parameters_throw_naming_them) {
  const std::vector<segment2d> segs{segment2d(0, 0, 10, 0)};
  auto message = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const doorgeom::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message([&] {
              (void)doorgeom::segment_dbscan(segs, {0, 2});
            }).find("eps"),
            std::string::npos);
  EXPECT_NE(message([&] {
              (void)doorgeom::segment_dbscan(segs, {-3, 2});
            }).find("eps"),
            std::string::npos);
  EXPECT_NE(message([&] {
              (void)doorgeom::segment_dbscan(segs, {6, 0});
            }).find("min_pts"),
            std::string::npos);
  EXPECT_NE(message([&] {
              (void)doorgeom::segment_dbscan_brute_force(segs, {6, 0});
            }).find("min_pts"),
            std::string::npos);
  EXPECT_NE(message([&] {
              (void)doorgeom::segment_dbscan(segs, {6, 2}, modified_segment_distance{120});
            }).find("max_angle_deg"),
            std::string::npos);
  EXPECT_NE(
      message([&] {
        (void)doorgeom::segment_dbscan_brute_force(segs, {6, 2}, modified_segment_distance{-5});
      }).find("max_angle_deg"),
      std::string::npos);
}

TEST(segments_dbscan, workspace_reuse) {
  const auto sc = doorgeom_test::make_fragment_scene(3);
  doorgeom::segment_dbscan_workspace<double, modified_segment_distance> ws;
  doorgeom::dbscan_result a, b;
  doorgeom::segment_dbscan(sc.segments, {6, 2}, modified_segment_distance{}, ws, a);
  doorgeom::segment_dbscan(sc.segments, {6, 2}, modified_segment_distance{}, ws, b);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_GT(a.cluster_count, 10u);
}
}  // namespace

// A reused workspace (index, neighbour lists, stack) and result: the second call on the same
// segments allocates nothing, for both distances, and gives the same labels.
TEST(segments_dbscan, workspace_reuse_allocates_nothing) {
#ifdef DOORGEOM_NO_ALLOCATION_COUNTER
  GTEST_SKIP() << "allocation counter disabled in sanitizer builds";
#else
  const auto segs = doorgeom_test::tiled_fragment_scenes(1000, 3);
  doorgeom::segment_dbscan_workspace<double, doorgeom::modified_segment_distance> wm;
  doorgeom::segment_dbscan_workspace<double, doorgeom::standard_segment_distance> wst;
  doorgeom::dbscan_result rm, rs;
  doorgeom::segment_dbscan(segs, {}, doorgeom::modified_segment_distance{}, wm, rm);
  doorgeom::segment_dbscan(segs, {}, doorgeom::standard_segment_distance{}, wst, rs);
  const auto labels_m = rm.labels, labels_s = rs.labels;
  std::size_t allocations = 0;
  {
    doorgeom::test::count_allocations scope;
    doorgeom::segment_dbscan(segs, {}, doorgeom::modified_segment_distance{}, wm, rm);
    doorgeom::segment_dbscan(segs, {}, doorgeom::standard_segment_distance{}, wst, rs);
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(rm.labels, labels_m);
  EXPECT_EQ(rs.labels, labels_s);
  EXPECT_GT(rm.cluster_count, 0u);
#endif
}

}  // namespace test_segments_dbscan
