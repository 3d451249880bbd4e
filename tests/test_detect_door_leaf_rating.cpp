// SPDX-License-Identifier: BSD-3-Clause
// §III-E (detect/door_leaf/rating.hpp): Table I's eight ratings, their uniform combination, the
// ranking by confidence, one candidate per leaf, and the threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <doorgeom/detect/door_leaf/rating.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_door_leaf_rating {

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
  d.height = 1.5;  // off the 1.9 ideal, but the view cuts it: the visible height is an ideal
  d.visible_height = 1.5;
  d.height_cut = true;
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

// Table I's deviations, one measure at a time: a measured value one deviation off its ideal rates
// exp(-1/2) (Table I's "Var." column used as the deviation the formula divides by).
TEST(detect_door_leaf_rating, table_1_deviations_one_measure_at_a_time) {
  const auto m = dg::door_leaf_params::paper().measures;
  const double dev[8] = {0.06, 0.10, 0.08, 0.06, 0.01, 0.04, 0.04, 0.03};
  for (int k = 0; k < 8; ++k) {
    auto d = table1_leaf();
    switch (k) {
      case 0:
        d.width = 0.86 + dev[0];
        break;
      case 1:
        d.height = 1.9 - dev[1];
        break;
      case 2:
        d.handle_width = 0.11 + dev[2];
        break;
      case 3:
        d.handle_height = 0.08 + dev[3];
        break;
      case 4:
        d.handle_floor = 1.05 - dev[4];
        break;
      case 5:
        d.handle_frame = 0.02 + dev[5];
        break;
      case 6:
        d.height_discrepancy = dev[6];
        break;
      default:
        d.width_bottom = d.width_top + dev[7];
        break;
    }
    st::rate_leaf(d, m);
    for (int j = 0; j < 8; ++j)
      EXPECT_NEAR(d.ratings[static_cast<std::size_t>(j)], j == k ? std::exp(-0.5) : 1.0, 1e-9)
          << dg::door_leaf_measure_names[static_cast<std::size_t>(k)] << " off, rating " << j;
  }
}

// heightDis and widthDis each decide a leaf alone: with dwidth at 0 (a 1.3 m wide leaf) and five
// measures at 1 the confidence is (5 + C_heightDis + C_widthDis) / 8; a left / right height
// discrepancy of two deviations (0.08 m, C 0.135) or a bottom / top width discrepancy of two
// (0.06 m) drops the leaf below 0.8, half a deviation each (C 0.88) keeps it.
TEST(detect_door_leaf_rating, height_and_width_discrepancy_alone_decide_the_leaf) {
  const auto p = dg::door_leaf_params::paper();
  dg::door_leaf_workspace ws;
  const auto detected = [&](double height_dis, double width_dis) {
    auto d = at(0, 0);
    const auto ideal = table1_leaf();
    d.width = 1.3;
    d.height = ideal.height;
    d.has_handle = true;
    d.handle_width = ideal.handle_width;
    d.handle_height = ideal.handle_height;
    d.handle_floor = ideal.handle_floor;
    d.handle_frame = ideal.handle_frame;
    d.height_left = 1.9;
    d.height_right = 1.9 + height_dis;
    d.height_discrepancy = height_dis;
    d.width_top = 1.3;
    d.width_bottom = 1.3 + width_dis;
    st::rate_leaf(d, p.measures);
    EXPECT_NEAR(d.measured[6], height_dis, 1e-12);
    EXPECT_NEAR(d.measured[7], width_dis, 1e-12);
    dg::door_leaf_result res;
    res.candidates = {d};
    st::rank_candidates(p, ws, res);
    return !res.doors.empty();
  };
  EXPECT_TRUE(detected(0.0, 0.0));  // (5 + 1 + 1) / 8 = 0.875
  EXPECT_FALSE(detected(0.08, 0.0));
  EXPECT_FALSE(detected(0.0, 0.06));
  EXPECT_TRUE(detected(0.02, 0.015));  // half a deviation each: 0.846
}

// Table I's "cloud-height" ideal of dheight applies only when the view cuts the leaf (§III-E: "if
// the camera cannot see the whole height of the door"): a 1.33 m box wholly in view is rated
// against 1.9 m alone (about 1e-7), the same box cut by the view rates 1.
TEST(detect_door_leaf_rating, cloud_height_ideal_only_when_the_view_cuts_the_leaf) {
  const auto m = dg::door_leaf_params::paper().measures;
  auto d = table1_leaf();
  d.height = d.visible_height = 1.33;
  d.height_cut = false;
  st::rate_leaf(d, m);
  EXPECT_NEAR(d.ratings[1], std::exp(-0.5 * (0.57 / 0.1) * (0.57 / 0.1)), 1e-12);
  EXPECT_LT(d.ratings[1], 1e-6);
  d.height_cut = true;
  st::rate_leaf(d, m);
  EXPECT_NEAR(d.ratings[1], 1.0, 1e-12);
  auto off = m;
  off.visible_height_ideal = false;  // the ideal can be switched off altogether
  st::rate_leaf(d, off);
  EXPECT_LT(d.ratings[1], 1e-6);
}

}  // namespace test_detect_door_leaf_rating
