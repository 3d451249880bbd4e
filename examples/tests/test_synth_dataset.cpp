// SPDX-License-Identifier: BSD-3-Clause
// doorgeom-synth's dataset format (examples/synth/dataset.hpp): the truth JSON and PFM depth of a
// shot are the same bytes for the same shot, and the JSON writer escapes and formats values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <doorgeom/synth.hpp>

#include "dataset.hpp"
#include "image_io.hpp"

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

namespace {
void expect_gray16_round_trip(const doorgeom::image<std::uint16_t>& img, const char* what) {
  const std::string path = ::testing::TempDir() + "doorgeom_gray16.png";
  ASSERT_TRUE(doorgeom::tool::write_png_gray16(path, img.view())) << what;
  doorgeom::tool::loaded_image back;
  std::string error;
  ASSERT_TRUE(doorgeom::tool::read_image(path, back, error)) << error;
  std::remove(path.c_str());
  ASSERT_EQ(back.bit_depth, 16) << what;
  ASSERT_EQ(back.channels, 1) << what;
  ASSERT_EQ(back.width, img.width()) << what;
  ASSERT_EQ(back.height, img.height()) << what;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      ASSERT_EQ(back.data16[static_cast<std::size_t>(y) * img.width() + x], img(x, y))
          << what << " " << x << "," << y;
}
}  // namespace

// A 16-bit PNG decodes (stb_image) to the samples written, every filter type is exercised (a
// smooth ramp, steps, noise, the extremes), and the smooth part compresses.
TEST(tool_png, gray16_round_trips_and_compresses) {
  const int w = 97, h = 61;
  doorgeom::image<std::uint16_t> img(w, h, 0);
  std::uint32_t state = 12345;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      state = state * 1664525u + 1013904223u;
      std::uint16_t v = static_cast<std::uint16_t>(1000 + 7 * x + 13 * y);  // smooth
      if (y % 9 == 4) v = static_cast<std::uint16_t>(state >> 16);          // noise rows
      if (x == 0 || y == 0) v = x % 2 ? 65535 : 0;                          // extremes
      img(x, y) = v;
    }
  const std::vector<unsigned char> png = doorgeom::tool::encode_png_gray16(img.view());
  ASSERT_GT(png.size(), 8u);
  EXPECT_LT(png.size(), static_cast<std::size_t>(w) * h * 2 / 2);  // under half of the raw bytes
  expect_gray16_round_trip(img, "pattern");
  // A rendered frame's depth and instance images choose every one of the five row filters.
  const ds::frame f = ds::render(ds::presets::open_doors_rgbd(0, 0));
  expect_gray16_round_trip(doorgeom::synth_tool::depth_to_mm(f.depth), "depth");
  expect_gray16_round_trip(f.instance, "instance");
  EXPECT_TRUE(doorgeom::tool::encode_png_gray16(doorgeom::image<std::uint16_t>().view()).empty());
}
