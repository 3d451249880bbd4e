// SPDX-License-Identifier: BSD-3-Clause
// doorgeom-synth's dataset format (examples/synth/dataset.hpp): the truth JSON and PFM depth of a
// shot are the same bytes for the same shot, and the JSON writer escapes and formats values.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <doorgeom/synth.hpp>

#include "dataset.hpp"

namespace ds = doorgeom::synth;

TEST(synth_dataset, same_shot_gives_identical_truth_and_depth_files) {
  for (const std::string& name : ds::presets::names()) {
    const ds::frame a = ds::render(ds::scaled(ds::presets::make(name, 11, 3), 0.125));
    const ds::frame b = ds::render(ds::scaled(ds::presets::make(name, 11, 3), 0.125));
    EXPECT_EQ(doorgeom::synth_tool::truth_json(a.truth), doorgeom::synth_tool::truth_json(b.truth))
        << name;
    EXPECT_EQ(doorgeom::synth_tool::pfm_string(a.depth), doorgeom::synth_tool::pfm_string(b.depth))
        << name;
  }
}

TEST(synth_dataset, truth_json_escapes_strings_and_writes_non_finite_numbers_as_null) {
  ds::frame_truth t;
  t.preset = "we\"ird\\name";
  ds::door_truth d;
  d.angle = std::nan("");
  d.leaf_width = 0.9f;
  d.signed_angle = -0.0;
  d.has_leaf = false;
  t.doors.push_back(d);
  const std::string text = doorgeom::synth_tool::truth_json(t);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto doc = nlohmann::json::parse(text);  // throws on invalid JSON
  EXPECT_EQ(doc["preset"], "we\"ird\\name");
  EXPECT_TRUE(doc["doors"][0]["angle"].is_null());
  EXPECT_EQ(doc["doors"][0]["signed_angle"].dump(), "0");          // no "-0"
  EXPECT_EQ(doc["doors"][0]["leaf_width"].dump(), "0.899999976");  // a float to 9 digits
  EXPECT_TRUE(doc["doors"][0]["leaf_box"].is_null());              // no leaf: no box
}
