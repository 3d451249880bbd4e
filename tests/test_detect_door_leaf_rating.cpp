// SPDX-License-Identifier: BSD-3-Clause
// §III-E (detect/door_leaf/rating.hpp): Table I's eight ratings, their uniform combination, the
// ranking by confidence, one candidate per leaf, and the threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <doorgeom/detect/door_leaf/rating.hpp>

namespace dg = doorgeom;
namespace st = doorgeom::door_leaf_stages;
using V = Eigen::Vector3f;

namespace {
dg::door_leaf table1_leaf() {
  dg::door_leaf d;
  d.width = d.width_bottom = d.width_top = 0.86;
  d.height = d.height_left = d.height_right = 1.9;
  d.has_handle = true;
  d.handle_width = 0.11;
  d.handle_height = 0.08;
  d.handle_floor = 1.05;
  d.handle_frame = 0.02;
  d.visible_height = 0.0;
  return d;
}
dg::door_leaf at(float x, double confidence) {
  dg::door_leaf d;
  d.corners = {V(x, 0, 0), V(x + 1, 0, 0), V(x + 1, 2, 0), V(x, 2, 0)};
  d.confidence = confidence;
  return d;
}
}  // namespace

TEST(detect_door_leaf_rating, table_1_ideals_rate_one_and_deviations_lower_it) {
  const auto m = dg::door_leaf_params::paper().measures;
  auto d = table1_leaf();
  st::rate_leaf(d, m);
  for (double r : d.ratings) EXPECT_NEAR(r, 1.0, 1e-12);
  EXPECT_NEAR(d.confidence, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(d.measured[0], 0.86);
  d = table1_leaf();
  d.width = 0.92;  // one deviation (0.06) from the nearest ideal 0.86
  st::rate_leaf(d, m);
  EXPECT_NEAR(d.ratings[0], std::exp(-0.5), 1e-9);
  EXPECT_NEAR(d.confidence, (7 + std::exp(-0.5)) / 8, 1e-9);
  d = table1_leaf();
  d.has_handle = false;  // kwidth, kheight, dfloor, dframe rate 0
  st::rate_leaf(d, m);
  EXPECT_TRUE(std::isnan(d.measured[2]));
  EXPECT_NEAR(d.confidence, 0.5, 1e-12);
  d = table1_leaf();
  d.height = 1.5;  // off the 1.9 ideal, but the visible height is the second ideal
  d.visible_height = 1.5;
  st::rate_leaf(d, m);
  EXPECT_NEAR(d.ratings[1], 1.0, 1e-12);
}

TEST(detect_door_leaf_rating, ranking_one_per_leaf_and_the_threshold) {
  const auto p = dg::door_leaf_params::paper();  // threshold 0.8
  dg::door_leaf_workspace ws;
  dg::door_leaf_result res;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  res.candidates = {at(0, 0.5), at(10, 0.9), at(20, nan), at(30, 0.85), at(10.1f, 0.7)};
  st::rank_candidates(p, ws, res);
  // 10.1 is the same leaf as 10 (its centre on that leaf): dropped.
  ASSERT_EQ(res.candidates.size(), 4u);
  EXPECT_DOUBLE_EQ(res.candidates[0].confidence, 0.9);
  EXPECT_DOUBLE_EQ(res.candidates[1].confidence, 0.85);
  EXPECT_DOUBLE_EQ(res.candidates[2].confidence, 0.5);
  EXPECT_TRUE(std::isnan(res.candidates[3].confidence));  // NaN ranks last
  ASSERT_EQ(res.doors.size(), 2u);
  EXPECT_FLOAT_EQ(res.doors[1].corners[0].x(), 30.0f);
  // A leaf 0.2 m in front of the better one is another leaf.
  res = dg::door_leaf_result{};
  res.candidates = {at(0, 0.9), at(0.1f, 0.8)};
  for (auto& c : res.candidates[1].corners) c.z() = 0.2f;
  st::rank_candidates(p, ws, res);
  EXPECT_EQ(res.candidates.size(), 2u);
}
