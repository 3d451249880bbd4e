// SPDX-License-Identifier: BSD-3-Clause
// Pinned LSD output: a hash of every segment (endpoints, width, -log10 NFA, precision, as float
// bits) on the benchmark's procedural images (bench/bench_image_lsd.cpp) for the default and
// the paper preset, plus the no-subsampling path and float input. The hashes were taken from the
// detector before its speed work of 2026-12-15 (commit f7c4465); the optimisations since are
// required to keep the output bit-identical, so any change of the numbers fails here.
// Pinned for the x86-64 baseline (SSE2, no FMA contraction), where GCC and Clang, -O0 and -O3,
// agree; elsewhere (other ISAs, -mfma) float contraction may legitimately move the last bits,
// and the test skips.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include <doorgeom/image/lsd.hpp>

#include "fnv1a.hpp"
#include "image_scenes.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_golden {

using namespace doorgeom;

namespace {

test_scenes::scene bench_scene(int w, int h, bool textured) {
  test_scenes::scene_params p;
  p.width = w;
  p.height = h;
  p.seed = 2024;
  if (textured) {
    p.texture = 25;
    p.noise_sigma = 3;
  } else {
    p.noise_sigma = 2;
  }
  return test_scenes::quads(p);
}

// FNV-1a (64 bit) over the bytes of a.x, a.y, b.x, b.y, width, log_nfa, precision per segment.
std::uint64_t segments_hash(const std::vector<lsd_segment>& segs) {
  doorgeom::test::fnv1a h;
  for (const auto& s : segs) {
    const float f[7] = {s.segment.a.x(), s.segment.a.y(), s.segment.b.x(), s.segment.b.y(),
                        s.width,         s.log_nfa,       s.precision};
    h.add_bytes(f, sizeof f);
  }
  return h.h;
}

}  // namespace

TEST(image_lsd_golden, output_is_bit_identical_to_the_pinned_hashes) {
  if (!doorgeom::test::pinned_float_platform)
    GTEST_SKIP() << "hashes pinned for the x86-64 baseline without FMA contraction";
  struct expected {
    int height;
    bool textured;
    int preset;  // 0 default, 1 paper, 2 default with scale 1 (no sub-sampling)
    std::size_t n;
    std::uint64_t hash;
  };
  const expected cases[] = {
      {320, false, 0, 48, 0x4131a37f746f10e6ull}, {320, false, 1, 48, 0x8e3d094f99f7e001ull},
      {480, false, 0, 48, 0x2221a96eed6d40b7ull}, {480, false, 1, 48, 0x0d666036b66ceeceull},
      {320, true, 0, 260, 0xa9b1ea6229db88cdull}, {320, true, 1, 264, 0xa180e49e82e149b6ull},
      {480, true, 0, 368, 0x7bc44db3e781abf3ull}, {480, true, 1, 352, 0xa90de0d7d1f886ebull},
      {320, true, 2, 140, 0x84022a33f83e7a1aull},
  };
  lsd_workspace ws;
  std::vector<lsd_segment> segs;
  for (const auto& c : cases) {
    const auto sc = bench_scene(640, c.height, c.textured);
    lsd_params p = c.preset == 1 ? lsd_params::paper() : lsd_params{};
    if (c.preset == 2) p.scale = 1.0;
    detect_line_segments<std::uint8_t>(sc.img.view(), p, ws, segs);
    EXPECT_EQ(segs.size(), c.n) << "640x" << c.height << (c.textured ? " textured" : " synthetic")
                                << " preset " << c.preset;
    EXPECT_EQ(segments_hash(segs), c.hash)
        << "640x" << c.height << (c.textured ? " textured" : " synthetic") << " preset " << c.preset
        << ": output changed";
  }
  // float input (the textured 640x480 image x 3.7, default preset)
  const auto sc = bench_scene(640, 480, true);
  image<float> f(sc.img.width(), sc.img.height());
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) f(x, y) = sc.img(x, y) * 3.7f;
  detect_line_segments<float>(f.view(), lsd_params{}, ws, segs);
  EXPECT_EQ(segs.size(), 869u);
  EXPECT_EQ(segments_hash(segs), 0x5c8e13f054a56cd9ull) << "float input: output changed";
}

}  // namespace test_image_lsd_golden
