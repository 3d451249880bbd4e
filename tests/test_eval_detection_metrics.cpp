// SPDX-License-Identifier: BSD-3-Clause
// doorgeom/eval/detection_metrics.hpp: prf and its empty-case rules, one-to-one greedy IoU
// matching, micro-averaged counts, and the thesis' area-based metrics (§5.2), including rows of
// its Table 5.1 rebuilt from hand-made geometry (the empty-prediction row 0% / 100% / 0% / 0%).
#include <gtest/gtest.h>

#include <doorgeom/core/random.hpp>
#include <doorgeom/eval/detection_metrics.hpp>

#include <cmath>
#include <limits>
#include <vector>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_eval_detection_metrics {

template <class S = double>
doorgeom::polygon<S> rect(double x0, double y0, double x1, double y1) {
  using v = doorgeom::vec2<S>;
  return {v(S(x0), S(y0)), v(S(x1), S(y0)), v(S(x1), S(y1)), v(S(x0), S(y1))};
}
template <class S = double>
doorgeom::quad<S> rect_quad(double x0, double y0, double x1, double y1) {
  const auto p = rect<S>(x0, y0, x1, y1);
  return {p[0], p[1], p[2], p[3]};
}
// A table entry as printed in the thesis: a percentage with one decimal.
double pct(double v) {
  return std::round(v * 1000.0) / 10.0;
}

template <class Scalar>
class eval_area_metrics : public ::testing::Test {};
using scalar_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(eval_area_metrics, scalar_types);

// --- prf and counts ------------------------------------------------------------------------------

TEST(eval_detection_metrics, prf_from_counts) {
  const auto r = doorgeom::prf::from(8, 2, 4);
  EXPECT_DOUBLE_EQ(r.precision, 0.8);
  EXPECT_DOUBLE_EQ(r.recall, 8.0 / 12.0);
  EXPECT_DOUBLE_EQ(r.f1, 2 * 0.8 * (8.0 / 12.0) / (0.8 + 8.0 / 12.0));
  EXPECT_DOUBLE_EQ(doorgeom::prf::from(8, 2, 4).f1, 16.0 / (16.0 + 2 + 4));  // F1 = 2TP/(2TP+FP+FN)
  const doorgeom::prf def;
  EXPECT_EQ(def.precision, 1.0);
  EXPECT_EQ(def.recall, 1.0);
  EXPECT_EQ(def.f1, 1.0);
}

TEST(eval_detection_metrics, prf_empty_cases_follow_table_5_1) {
  // Nothing predicted, something to find: precision 100%, recall 0%, F1 0% (Table 5.1, 5.2a).
  const auto miss = doorgeom::prf::from(0, 0, 3);
  EXPECT_EQ(miss.precision, 1.0);
  EXPECT_EQ(miss.recall, 0.0);
  EXPECT_EQ(miss.f1, 0.0);
  // Only false positives: precision 0, recall 1 (nothing missed), F1 0.
  const auto fp = doorgeom::prf::from(0, 2, 0);
  EXPECT_EQ(fp.precision, 0.0);
  EXPECT_EQ(fp.recall, 1.0);
  EXPECT_EQ(fp.f1, 0.0);
  // Nothing at all: a perfect (empty) result.
  const auto none = doorgeom::prf::from(0, 0, 0);
  EXPECT_EQ(none.precision, 1.0);
  EXPECT_EQ(none.recall, 1.0);
  EXPECT_EQ(none.f1, 1.0);
  const auto bad = doorgeom::prf::from(0, 1, 1);
  EXPECT_EQ(bad.precision, 0.0);
  EXPECT_EQ(bad.recall, 0.0);
  EXPECT_EQ(bad.f1, 0.0);
}

TEST(eval_detection_metrics, counts_accumulate_micro_average) {
  doorgeom::detection_counts total;
  total += doorgeom::detection_counts{3, 1, 0};
  total += doorgeom::detection_counts{0, 0, 4};
  EXPECT_EQ(total.true_positives, 3u);
  EXPECT_EQ(total.false_positives, 1u);
  EXPECT_EQ(total.false_negatives, 4u);
  const auto s = total.scores();
  EXPECT_DOUBLE_EQ(s.precision, 0.75);
  EXPECT_DOUBLE_EQ(s.recall, 3.0 / 7.0);
  EXPECT_EQ(doorgeom::detection_counts{}.scores().f1, 1.0);
}

// --- match_detections ----------------------------------------------------------------------------

TEST(eval_detection_metrics, match_hand_case) {
  const std::vector<doorgeom::polygon<double>> truth{rect(0, 0, 1, 1), rect(2, 0, 3, 1)};
  const std::vector<doorgeom::polygon<double>> dets{
      rect(0.1, 0, 1.1, 1),  // IoU 0.9 / 1.1 with truth 0
      rect(0, 0, 1, 1),      // identical to truth 0
      rect(5, 5, 6, 6),      // nothing
      rect(2, 0, 3, 0.4)};   // IoU 0.4 with truth 1
  const auto r = doorgeom::match_detections(dets, truth, 0.5);
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_EQ(r.matches[0].detection, 1u);
  EXPECT_EQ(r.matches[0].truth, 0u);
  EXPECT_NEAR(r.matches[0].iou, 1.0, 1e-12);
  EXPECT_EQ(r.counts.true_positives, 1u);
  EXPECT_EQ(r.counts.false_positives, 3u);
  EXPECT_EQ(r.counts.false_negatives, 1u);
  EXPECT_EQ(r.unmatched_detections, (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(r.unmatched_truths, (std::vector<std::size_t>{1}));
  EXPECT_DOUBLE_EQ(r.scores().precision, 0.25);
  EXPECT_DOUBLE_EQ(r.scores().recall, 0.5);
  // A lower threshold admits the 0.4 match.
  const auto low = doorgeom::match_detections(dets, truth, 0.3);
  EXPECT_EQ(low.counts.true_positives, 2u);
  EXPECT_EQ(low.counts.false_positives, 2u);
  EXPECT_EQ(low.counts.false_negatives, 0u);
  ASSERT_EQ(low.matches.size(), 2u);
  EXPECT_EQ(low.matches[1].detection, 3u);
  EXPECT_NEAR(low.matches[1].iou, 0.4, 1e-12);
  // Threshold 1: only the identical pair.
  EXPECT_EQ(doorgeom::match_detections(dets, truth, 1.0).counts.true_positives, 1u);
}

TEST(eval_detection_metrics, match_is_one_to_one_and_greedy_on_iou) {
  // Truths [0,10] and [8,18] (x extent, unit height). Detection 0 = [5,15] overlaps truth 1
  // better (7/13) than truth 0 (5/15 = 1/3); detection 1 equals truth 1. Taking pairs by IoU gives
  // d1-t1 then d0-t0: two matches. Taking detections in order would give d0-t1 and leave d1 out.
  const std::vector<doorgeom::polygon<double>> truth{rect(0, 0, 10, 1), rect(8, 0, 18, 1)};
  const std::vector<doorgeom::polygon<double>> dets{rect(5, 0, 15, 1), rect(8, 0, 18, 1)};
  const auto r = doorgeom::match_detections(dets, truth, 0.3);
  ASSERT_EQ(r.matches.size(), 2u);
  EXPECT_EQ(r.matches[0].detection, 1u);
  EXPECT_EQ(r.matches[0].truth, 1u);
  EXPECT_EQ(r.matches[1].detection, 0u);
  EXPECT_EQ(r.matches[1].truth, 0u);
  EXPECT_NEAR(r.matches[1].iou, 1.0 / 3.0, 1e-12);
  // Two detections of one door: one true positive, one false positive.
  const std::vector<doorgeom::polygon<double>> one{rect(0, 0, 1, 1)};
  const std::vector<doorgeom::polygon<double>> twice{rect(0, 0, 1, 1.1), rect(0, 0, 1, 1)};
  const auto d = doorgeom::match_detections(twice, one);
  EXPECT_EQ(d.counts.true_positives, 1u);
  EXPECT_EQ(d.counts.false_positives, 1u);
  EXPECT_EQ(d.matches[0].detection, 1u);  // the better one
  // Exact ties: the lower detection index wins, then the lower truth index.
  const std::vector<doorgeom::polygon<double>> same{rect(0, 0, 1, 1), rect(0, 0, 1, 1)};
  const auto t = doorgeom::match_detections(same, same);
  ASSERT_EQ(t.matches.size(), 2u);
  EXPECT_EQ(t.matches[0].detection, 0u);
  EXPECT_EQ(t.matches[0].truth, 0u);
  EXPECT_EQ(t.matches[1].detection, 1u);
  EXPECT_EQ(t.matches[1].truth, 1u);
}

TEST(eval_detection_metrics, match_empty_inputs_and_errors) {
  const std::vector<doorgeom::polygon<double>> none, truth{rect(0, 0, 1, 1), rect(3, 0, 4, 1)};
  const auto a = doorgeom::match_detections(none, truth);
  EXPECT_EQ(a.counts.false_negatives, 2u);
  EXPECT_EQ(a.scores().precision, 1.0);  // Table 5.1: no prediction, precision 100%
  EXPECT_EQ(a.scores().recall, 0.0);
  EXPECT_EQ(a.scores().f1, 0.0);
  const auto b = doorgeom::match_detections(truth, none);
  EXPECT_EQ(b.counts.false_positives, 2u);
  EXPECT_EQ(b.scores().precision, 0.0);
  const auto c = doorgeom::match_detections(none, none);
  EXPECT_EQ(c.scores().f1, 1.0);
  EXPECT_TRUE(c.matches.empty());
  for (const double bad : {0.0, -0.5, 1.01, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW((void)doorgeom::match_detections(truth, truth, bad), doorgeom::invalid_argument);
  try {
    (void)doorgeom::match_detections(truth, truth, 2.0);
  } catch (const doorgeom::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("iou_threshold"), std::string::npos);
  }
  // Degenerate polygons never match.
  const std::vector<doorgeom::polygon<double>> flat{{{0, 0}, {1, 0}, {2, 0}}};
  EXPECT_EQ(doorgeom::match_detections(flat, flat).counts.true_positives, 0u);
}

TEST(eval_detection_metrics, match_quads_in_any_corner_order) {
  const std::vector<doorgeom::quad<float>> truth{rect_quad<float>(0, 0, 1, 2)};
  auto q = rect_quad<float>(0.05, 0, 1.05, 2);
  std::swap(q[1], q[2]);  // bow-tie order
  const std::vector<doorgeom::quad<float>> dets{q};
  const auto r = doorgeom::match_detections(dets, truth);
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_NEAR(r.matches[0].iou, 0.95 / 1.05, 1e-6);
}

// --- area_metrics (thesis §5.2) ------------------------------------------------------------------

TYPED_TEST(eval_area_metrics, table_5_1_rows_from_geometry) {
  using S = TypeParam;
  using P = std::vector<doorgeom::polygon<S>>;
  const double tol = std::is_same<S, float>::value ? 1e-6 : 1e-12;
  {  // Rows 5.2a, 5.4b, 5.2b: no door predicted -> 0% / 100% / 0% / 0%.
    const auto s = doorgeom::area_metrics(P{}, P{rect<S>(0, 0, 1, 2)});
    EXPECT_EQ(s.accuracy, 0.0);
    EXPECT_EQ(s.precision, 1.0);
    EXPECT_EQ(s.recall, 0.0);
    EXPECT_EQ(s.f1, 0.0);
    EXPECT_EQ(s.tp_area, 0.0);
    EXPECT_EQ(s.fp_area, 0.0);
    EXPECT_NEAR(s.fn_area, 2.0, tol);
  }
  {  // Row A.13: 72.9% / 72.9% / 100% / 84.3%: the prediction contains the door.
    const auto s = doorgeom::area_metrics(P{rect<S>(0, 0, 1, 1)}, P{rect<S>(0, 0, 1, 0.729)});
    EXPECT_EQ(pct(s.accuracy), 72.9);
    EXPECT_EQ(pct(s.precision), 72.9);
    EXPECT_EQ(pct(s.recall), 100.0);
    EXPECT_EQ(pct(s.f1), 84.3);
    EXPECT_NEAR(s.fn_area, 0.0, tol);
  }
  {  // Row 5.1b: 85.8% / 100% / 85.8% / 92.4%: the prediction lies inside the door.
    const auto s = doorgeom::area_metrics(P{rect<S>(0, 0, 1, 0.858)}, P{rect<S>(0, 0, 1, 1)});
    EXPECT_EQ(pct(s.accuracy), 85.8);
    EXPECT_EQ(pct(s.precision), 100.0);
    EXPECT_EQ(pct(s.recall), 85.8);
    EXPECT_EQ(pct(s.f1), 92.4);
  }
  {  // Row 5.1a: 89.9% / 98.2% / 91.4% / 94.7%: shifted. With TP = 1: FP = 1/0.982 - 1,
     // FN = 1/0.914 - 1.
    const double fp = 1 / 0.982 - 1, fn = 1 / 0.914 - 1;
    const auto s =
        doorgeom::area_metrics(P{rect<S>(fn, 0, 1 + fn + fp, 1)}, P{rect<S>(0, 0, 1 + fn, 1)});
    EXPECT_NEAR(s.tp_area, 1.0, 1e-5);
    EXPECT_NEAR(s.fp_area, fp, 1e-5);
    EXPECT_NEAR(s.fn_area, fn, 1e-5);
    EXPECT_EQ(pct(s.accuracy), 89.9);
    EXPECT_EQ(pct(s.precision), 98.2);
    EXPECT_EQ(pct(s.recall), 91.4);
    EXPECT_EQ(pct(s.f1), 94.7);
  }
}

TYPED_TEST(eval_area_metrics, hand_cases) {
  using S = TypeParam;
  using P = std::vector<doorgeom::polygon<S>>;
  const double tol = std::is_same<S, float>::value ? 1e-6 : 1e-12;
  // Nothing at all: perfect.
  const auto e = doorgeom::area_metrics(P{}, P{});
  EXPECT_EQ(e.accuracy, 1.0);
  EXPECT_EQ(e.precision, 1.0);
  EXPECT_EQ(e.recall, 1.0);
  EXPECT_EQ(e.f1, 1.0);
  // A prediction where there is no door.
  const auto f = doorgeom::area_metrics(P{rect<S>(0, 0, 1, 1)}, P{});
  EXPECT_EQ(f.accuracy, 0.0);
  EXPECT_EQ(f.precision, 0.0);
  EXPECT_EQ(f.recall, 1.0);
  EXPECT_EQ(f.f1, 0.0);
  EXPECT_NEAR(f.fp_area, 1.0, tol);
  // Identical (IoU 1) and disjoint (0).
  const auto i = doorgeom::area_metrics(P{rect<S>(0, 0, 1, 2)}, P{rect<S>(0, 0, 1, 2)});
  EXPECT_NEAR(i.accuracy, 1.0, tol);
  EXPECT_NEAR(i.f1, 1.0, tol);
  EXPECT_NEAR(i.fp_area, 0.0, tol);
  const auto d = doorgeom::area_metrics(P{rect<S>(0, 0, 1, 1)}, P{rect<S>(2, 0, 3, 1)});
  EXPECT_EQ(d.tp_area, 0.0);
  EXPECT_EQ(d.accuracy, 0.0);
  EXPECT_EQ(d.precision, 0.0);
  EXPECT_EQ(d.recall, 0.0);
  EXPECT_EQ(d.f1, 0.0);
  // Overlapping predictions are counted once: together they tile the door exactly.
  const auto o = doorgeom::area_metrics(P{rect<S>(0, 0, 1, 1), rect<S>(0.5, 0, 1.5, 1)},
                                        P{rect<S>(0, 0, 1.5, 1)});
  EXPECT_NEAR(o.tp_area, 1.5, tol);
  EXPECT_NEAR(o.fp_area, 0.0, tol);
  EXPECT_NEAR(o.accuracy, 1.0, tol);
  // One prediction spanning two doors: TP 0.5 + 0.5, FP 1, FN 1.
  const auto s = doorgeom::area_metrics(P{rect<S>(0.5, 0, 2.5, 1)},
                                        P{rect<S>(0, 0, 1, 1), rect<S>(2, 0, 3, 1)});
  EXPECT_NEAR(s.tp_area, 1.0, tol);
  EXPECT_NEAR(s.fp_area, 1.0, tol);
  EXPECT_NEAR(s.fn_area, 1.0, tol);
  EXPECT_NEAR(s.accuracy, 1.0 / 3.0, tol);
  EXPECT_NEAR(s.precision, 0.5, tol);
  EXPECT_NEAR(s.recall, 0.5, tol);
  // Clockwise input is fine.
  auto cw = rect<S>(0.5, 0, 2.5, 1);
  std::reverse(cw.begin(), cw.end());
  EXPECT_NEAR(doorgeom::area_metrics(P{cw}, P{rect<S>(0, 0, 1, 1), rect<S>(2, 0, 3, 1)}).accuracy,
              1.0 / 3.0, tol);
  // Degenerate predictions add nothing.
  const auto g = doorgeom::area_metrics(P{doorgeom::polygon<S>{}, rect<S>(0, 0, 0, 5)},
                                        P{rect<S>(0, 0, 1, 1)});
  EXPECT_EQ(g.precision, 1.0);
  EXPECT_EQ(g.recall, 0.0);
}

TYPED_TEST(eval_area_metrics, quads_in_any_order_and_single_pair_is_iou) {
  using S = TypeParam;
  using Q = std::vector<doorgeom::quad<S>>;
  auto pred = rect_quad<S>(0.5, 0, 2.5, 1);
  std::swap(pred[0], pred[1]);  // bow-tie order
  const auto s =
      doorgeom::area_metrics(Q{pred}, Q{rect_quad<S>(0, 0, 1, 1), rect_quad<S>(2, 0, 3, 1)});
  EXPECT_NEAR(s.accuracy, 1.0 / 3.0, 1e-6);
  // For one prediction and one door, accuracy (eq. 5.4) is their IoU.
  doorgeom::random_engine rng(55);
  for (int i = 0; i < 100; ++i) {
    doorgeom::quad<S> a, b;
    for (auto& c : a) c = doorgeom::vec2<S>{rng.uniform(S(0), S(2)), rng.uniform(S(0), S(2))};
    for (auto& c : b) c = doorgeom::vec2<S>{rng.uniform(S(0), S(2)), rng.uniform(S(0), S(2))};
    const auto m = doorgeom::area_metrics(Q{a}, Q{b});
    const double tol = std::is_same<S, float>::value ? 1e-4 : 1e-10;
    EXPECT_NEAR(m.accuracy, double(doorgeom::iou(a, b)), tol) << "pair " << i;
  }
}

}  // namespace test_eval_detection_metrics
