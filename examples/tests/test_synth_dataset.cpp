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

TEST(synth_dataset, json_writer_escapes_and_formats) {
  doorgeom::synth_tool::json_writer j;
  j.begin_object()
      .key("a\"b")
      .value(1.5)
      .key("n")
      .value(std::nan(""))
      .key("l")
      .begin_array()
      .value(1)
      .value(true)
      .end_array()
      .end_object();
  EXPECT_EQ(j.str(), "{\"a\\\"b\":1.5,\"n\":null,\"l\":[1,true]}");
}
