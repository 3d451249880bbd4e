// SPDX-License-Identifier: BSD-3-Clause
// The overlay drawing of the tools (examples/common/draw.hpp): the bitmap font's glyphs, labels
// kept inside the picture, the legend.
#include <gtest/gtest.h>

#include <bitset>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "draw.hpp"

namespace {
using doorgeom::tool::canvas;
using doorgeom::tool::glyph_font;

std::size_t lit(const canvas& c, doorgeom::tool::rgb col) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < c.pixels.size(); i += 3)
    n += c.pixels[i] == col.r && c.pixels[i + 1] == col.g && c.pixels[i + 2] == col.b;
  return n;
}
}  // namespace

TEST(tool_draw, every_glyph_is_distinct_and_lower_case_draws_as_capitals) {
  std::set<std::vector<std::uint8_t>> seen;
  for (const char* p = glyph_font::chars; *p; ++p) {
    const std::uint8_t* g = glyph_font::rows(*p);
    EXPECT_TRUE(seen.insert(std::vector<std::uint8_t>(g, g + glyph_font::height)).second) << *p;
    for (int r = 0; r < glyph_font::height; ++r) EXPECT_LT(g[r], 32) << *p;
  }
  EXPECT_EQ(glyph_font::rows('d'), glyph_font::rows('D'));
  EXPECT_EQ(glyph_font::rows('~'), glyph_font::rows('?'));   // not in the font
  EXPECT_EQ(glyph_font::rows('\0'), glyph_font::rows('?'));  // never the terminator's row
}

TEST(tool_draw, text_lights_the_glyph_pixels_at_each_scale) {
  for (int scale : {1, 3}) {
    canvas c(80, 40);
    c.text(2, 2, "0.98", {255, 255, 255}, scale);
    std::size_t bits = 0;
    for (const char ch : std::string("0.98"))
      for (int r = 0; r < glyph_font::height; ++r)
        bits += std::bitset<8>(glyph_font::rows(ch)[r]).count();
    EXPECT_EQ(lit(c, {255, 255, 255}), bits * scale * scale) << scale;
  }
  EXPECT_EQ(doorgeom::tool::text_width("ab", 2), 22);
  EXPECT_EQ(doorgeom::tool::text_width("", 2), 0);
}

TEST(tool_draw, labels_stay_inside_the_picture) {
  canvas c(40, 20, {200, 200, 200});
  c.label(35, 15, "12", {0, 255, 0}, 1);  // would leave the picture at the bottom right
  std::size_t inside = lit(c, {0, 255, 0});
  std::size_t bits = 0;
  for (const char ch : std::string("12"))
    for (int r = 0; r < glyph_font::height; ++r)
      bits += std::bitset<8>(glyph_font::rows(ch)[r]).count();
  EXPECT_EQ(inside, bits);                    // every glyph pixel drawn, none clipped
  c.label(-100, -100, "1", {0, 255, 0}, 50);  // a label larger than the picture: no crash
}

TEST(tool_draw, legend_draws_a_swatch_per_entry) {
  canvas c(200, 100, {128, 128, 128});
  c.legend({{{255, 0, 0}, "a"}, {{0, 0, 255}, "b"}}, 1);
  EXPECT_GT(lit(c, {255, 0, 0}), 10u);
  EXPECT_GT(lit(c, {0, 0, 255}), 10u);
  EXPECT_GT(lit(c, {255, 255, 255}), 10u);  // the texts
  canvas empty(10, 10, {1, 2, 3});
  empty.legend({}, 1);
  EXPECT_EQ(lit(empty, {1, 2, 3}), 100u);
  EXPECT_EQ(doorgeom::tool::text_scale(480), 2);
  EXPECT_EQ(doorgeom::tool::text_scale(120), 1);
}
