// SPDX-License-Identifier: BSD-3-Clause
// line_door_params and line_door_frontend_params: the defaults are the recommended values,
// paper() the paper's, and validate() rejects every field's bad values naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <doorgeom/detect/line_door_detector.hpp>

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_detect_line_door_params {

namespace dg = doorgeom;

namespace {

const double qnan = std::numeric_limits<double>::quiet_NaN();

template <class P>
void expect_rejected(const P& p, const std::string& field) {
  try {
    p.validate();
    ADD_FAILURE() << field << ": accepted";
  } catch (const dg::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field + " must"), std::string::npos)
        << field << ": " << e.what();
  }
}

}  // namespace

TEST(detect_line_door_params, defaults_are_the_recommended_preset_and_paper_turns_it_off) {
  const dg::line_door_params d, p = dg::line_door_params::paper();
  EXPECT_NO_THROW((void)d.validate());
  EXPECT_NO_THROW((void)p.validate());
  // The recommended preset (docs/line_door.md, "Presets") ...
  EXPECT_TRUE(d.merge_others && d.head_by_delta && d.skirting_pair_search && d.bottom_evidence &&
              d.bottom_from_skirting && d.chain_verticals);
  EXPECT_FALSE(d.foot_line_evidence);
  EXPECT_DOUBLE_EQ(d.min_confidence, 0.75);
  EXPECT_DOUBLE_EQ(d.skirting_margin_x, 0.4);
  EXPECT_DOUBLE_EQ(d.skirting_margin_y, 0.1);
  EXPECT_DOUBLE_EQ(d.converging_thres_deg, 10.0);
  EXPECT_DOUBLE_EQ(d.min_aspect, 0.75);
  EXPECT_DOUBLE_EQ(d.max_aspect, 4.0);
  EXPECT_DOUBLE_EQ(d.frameless_max_step, 6.5);
  EXPECT_DOUBLE_EQ(d.bottom_max_aspect, 3.0);
  EXPECT_DOUBLE_EQ(d.bottom_max_head_deg, 20.0);
  EXPECT_DOUBLE_EQ(d.chain_gap_per_length, 0.25);
  // ... and the paper's, every doorgeom rule off.
  EXPECT_FALSE(p.merge_others || p.head_by_delta || p.skirting_pair_search || p.bottom_evidence ||
               p.bottom_from_skirting || p.chain_verticals || p.foot_line_evidence);
  EXPECT_TRUE(p.merge_verticals);
  EXPECT_DOUBLE_EQ(p.min_confidence, 0.0);
  EXPECT_DOUBLE_EQ(p.skirting_margin_x, 0.25);
  EXPECT_DOUBLE_EQ(p.skirting_margin_y, 0.06);
  EXPECT_DOUBLE_EQ(p.converging_thres_deg, 0.0);
  EXPECT_DOUBLE_EQ(p.min_aspect, 0.0);
  EXPECT_DOUBLE_EQ(p.max_aspect, 0.0);
  EXPECT_DOUBLE_EQ(p.frameless_max_step, 0.0);
  EXPECT_DOUBLE_EQ(p.bottom_max_head_deg, 90.0);
  EXPECT_DOUBLE_EQ(p.chain_gap_per_length, 0.0);
  EXPECT_DOUBLE_EQ(p.min_width_ratio, 0.05);
  EXPECT_DOUBLE_EQ(p.max_width_ratio, 0.8);
  EXPECT_DOUBLE_EQ(p.fill_ratio_min, 0.6);
  EXPECT_DOUBLE_EQ(p.height_ratio, 0.6);
}

TEST(detect_line_door_params, every_real_field_rejects_nan_and_out_of_range) {
  using P = dg::line_door_params;
  struct field {
    const char* name;
    double P::*member;
    double too_big;  // a finite value out of range (NaN is tried for every field)
  };
  const std::vector<field> fields = {
      {"vertical_tolerance_deg", &P::vertical_tolerance_deg, 45},
      {"min_width_ratio", &P::min_width_ratio, 2},
      {"max_width_ratio", &P::max_width_ratio, 2},
      {"parallel_thres_deg", &P::parallel_thres_deg, 91},
      {"length_thres_ratio", &P::length_thres_ratio, 2},
      {"length_similarity", &P::length_similarity, 2},
      {"head_margin_x", &P::head_margin_x, 1e9},
      {"head_margin_y", &P::head_margin_y, 1e9},
      {"fill_ratio_min", &P::fill_ratio_min, 2},
      {"skirting_margin_x", &P::skirting_margin_x, 1e9},
      {"skirting_margin_y", &P::skirting_margin_y, 1e9},
      {"skirting_collinear_deg", &P::skirting_collinear_deg, 91},
      {"skirting_collinear_dist", &P::skirting_collinear_dist, 1e9},
      {"basic_score", &P::basic_score, std::numeric_limits<double>::infinity()},
      {"extra_score", &P::extra_score, std::numeric_limits<double>::infinity()},
      {"overlap_iou", &P::overlap_iou, 1},
      {"height_ratio", &P::height_ratio, 2},
      {"min_confidence", &P::min_confidence, 2},
      {"min_delta", &P::min_delta, 2},
      {"converging_thres_deg", &P::converging_thres_deg, 46},
      {"vanishing_min_dist", &P::vanishing_min_dist, 1e9},
      {"vanishing_max_dx", &P::vanishing_max_dx, 1e9},
      {"foot_margin_y", &P::foot_margin_y, 1e9},
      {"foot_coverage", &P::foot_coverage, 2},
      {"border_margin", &P::border_margin, 2},
      {"bottom_min_fill", &P::bottom_min_fill, 2},
      {"bottom_min_delta", &P::bottom_min_delta, 2},
      {"bottom_min_aspect", &P::bottom_min_aspect, 1e10},
      {"bottom_max_aspect", &P::bottom_max_aspect, 1e10},
      {"bottom_max_head_deg", &P::bottom_max_head_deg, 91},
      {"min_aspect", &P::min_aspect, 1e10},
      {"max_aspect", &P::max_aspect, 1e10},
      {"aspect_hfov_deg", &P::aspect_hfov_deg, 180},
      {"frameless_max_step", &P::frameless_max_step, 1e9},
      {"glazing_min_cover", &P::glazing_min_cover, 2},
      {"glazing_max_cover", &P::glazing_max_cover, 2},
      {"casing_offset_min", &P::casing_offset_min, 1e9},
      {"casing_offset_max", &P::casing_offset_max, 1e9},
      {"casing_min_px", &P::casing_min_px, 101},
      {"glazing_offset_min", &P::glazing_offset_min, 1e9},
      {"glazing_offset_max", &P::glazing_offset_max, 1e9},
      {"glazing_max_angle_deg", &P::glazing_max_angle_deg, 90},
      {"chain_max_gap", &P::chain_max_gap, 1e9},
      {"chain_max_offset", &P::chain_max_offset, 1e9},
      {"chain_max_angle_deg", &P::chain_max_angle_deg, 91},
      {"chain_min_length", &P::chain_min_length, 1e9},
      {"chain_gap_per_length", &P::chain_gap_per_length, 1e9},
  };
  for (const auto& f : fields) {
    for (const auto& base : {P{}, P::paper()}) {
      P p = base;
      p.*f.member = qnan;
      expect_rejected(p, std::string("line_door_params.") + f.name);
      p = base;
      p.*f.member = f.too_big;
      expect_rejected(p, std::string("line_door_params.") + f.name);
      p = base;
      p.*f.member = -1;
      expect_rejected(p, std::string("line_door_params.") + f.name);
    }
  }
  P p;
  p.fill.vertical_reach = 1 << 30;  // bounded work: the FR walk's reach (nested: its own message)
  expect_rejected(p, "fill_ratio_params.vertical_reach");
  p = P{};
  p.fill.vertical_reach = 65;  // within fill_ratio_params' bound, beyond the detector's
  expect_rejected(p, "line_door_params.fill.vertical_reach");
  p = P{};
  p.merge.max_gap = std::numeric_limits<double>::infinity();
  expect_rejected(p, "merge_params.max_gap");  // nested params keep their own messages
  p = P{};
  p.min_aspect = 5;  // above max_aspect 4
  expect_rejected(p, "line_door_params.max_aspect");
}

TEST(detect_line_door_params, frontend_defaults_validate_and_bad_fields_name_themselves) {
  using F = dg::line_door_frontend_params;
  EXPECT_NO_THROW((void)F{}.validate());
  EXPECT_NO_THROW((void)F::paper().validate());
  EXPECT_DOUBLE_EQ(F{}.lsd.scale, 1.0);
  EXPECT_DOUBLE_EQ(F{}.canny.low_threshold, 25.0);
  EXPECT_DOUBLE_EQ(F{}.edge_quant, 1.5);
  EXPECT_DOUBLE_EQ(F::paper().edge_quant, 0.0);
  EXPECT_FALSE(F::paper().lsd.half_maximum_ends);
  const std::vector<std::pair<std::string, std::function<void(F&)>>> cases = {
      {"line_door_frontend_params.blur.ksize", [](F& f) { f.blur.ksize = 4; }},
      {"line_door_frontend_params.blur.ksize", [](F& f) { f.blur.ksize = 1 << 30; }},
      {"line_door_frontend_params.blur.sigma", [](F& f) { f.blur.sigma = qnan; }},
      {"line_door_frontend_params.blur.sigma", [](F& f) { f.blur.sigma = 1e300; }},
      {"lsd_params.sigma_scale", [](F& f) { f.lsd.sigma_scale = 1e7; }},
      {"lsd_params.n_bins", [](F& f) { f.lsd.n_bins = std::numeric_limits<int>::max(); }},
      {"line_door_frontend_params.canny.low_threshold", [](F& f) { f.canny.low_threshold = qnan; }},
      {"line_door_frontend_params.canny.high_threshold",
       [](F& f) { f.canny.high_threshold = 1e300; }},
      {"line_door_frontend_params.canny.aperture", [](F& f) { f.canny.aperture = 5; }},
      {"line_door_frontend_params.edge_quant", [](F& f) { f.edge_quant = qnan; }},
      {"line_door_frontend_params.edge_quant", [](F& f) { f.edge_quant = -1; }},
      {"line_door_frontend_params.edge_vertical_tolerance_deg",
       [](F& f) { f.edge_vertical_tolerance_deg = qnan; }},
      {"line_door_frontend_params.edge_dedup_px", [](F& f) { f.edge_dedup_px = qnan; }},
  };
  for (const auto& c : cases) {
    F f;
    c.second(f);
    expect_rejected(f, c.first);
    // The image entry point validates before any work.
    const dg::image<std::uint8_t> img(8, 8, 0);
    EXPECT_THROW((void)dg::detect_line_doors(dg::image_view<const std::uint8_t>(img.view()),
                                             dg::line_door_params{}, f),
                 dg::invalid_argument)
        << c.first;
  }
}

}  // namespace test_detect_line_door_params
