// SPDX-License-Identifier: BSD-3-Clause
// Proves that the image front end's hot paths allocate nothing once their workspace has seen an
// image of the same size, with the test binaries' counting replacement of the global operator new
// (tests/support/allocation_counter.hpp). Sanitizer builds keep their own allocator: skipped there.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <doorgeom/image/canny.hpp>
#include <doorgeom/image/gaussian.hpp>
#include <doorgeom/image/lsd.hpp>

#include "allocation_counter.hpp"
#include "image_scenes.hpp"

// This file's names, apart from the other test files' (the tests compile in batches).
namespace test_image_lsd_alloc {

using namespace doorgeom;

namespace {
volatile std::uintptr_t g_sink = 0;
}  // namespace

#ifdef DOORGEOM_NO_ALLOCATION_COUNTER
#define DOORGEOM_SKIP_WITHOUT_COUNTER() \
  GTEST_SKIP() << "allocation counter disabled in sanitizer builds"
#else
#define DOORGEOM_SKIP_WITHOUT_COUNTER() (void)0
#endif

TEST(image_alloc, counting_hook_sees_allocations) {
  DOORGEOM_SKIP_WITHOUT_COUNTER();
  test::count_allocations scope;
  std::vector<int> v(100);
  g_sink = reinterpret_cast<std::uintptr_t>(v.data());  // keep the allocation observable
  EXPECT_GE(scope.count(), 1u);  // the hook is live: the tests below can fail
}

TEST(image_alloc, lsd_same_size_allocates_nothing) {
  DOORGEOM_SKIP_WITHOUT_COUNTER();
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  sp.texture = 25;
  sp.noise_sigma = 3;
  const auto first = test_scenes::quads(sp);
  sp.seed = 99;  // another image of the same size, with different content
  sp.texture = 5;
  sp.noise_sigma = 8;
  const auto second = test_scenes::quads(sp);
  lsd_workspace ws;
  std::vector<lsd_segment> out;
  const lsd_params p;
  detect_line_segments<std::uint8_t>(first.img.view(), p, ws, out);  // warm ws and out
  const std::size_t n1 = out.size();
  ASSERT_GT(n1, 0u);
  std::size_t total = 0, allocations = 0;
  {
    test::count_allocations scope;
    for (int i = 0; i < 2; ++i) {
      detect_line_segments<std::uint8_t>(first.img.view(), p, ws, out);
      total += out.size();
      detect_line_segments<std::uint8_t>(second.img.view(), p, ws, out);
      total += out.size();
    }
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(total, 2 * n1);
}

// Every preset's path (sub-sampling with 7 taps and the paper's ends, no sub-sampling, a wide
// kernel, no refinement) and float input, each warm: nothing is allocated, including the result.
TEST(image_alloc, lsd_every_path_allocates_nothing_once_warm) {
  DOORGEOM_SKIP_WITHOUT_COUNTER();
  test_scenes::scene_params sp;
  sp.width = 200;
  sp.height = 150;
  sp.texture = 25;
  sp.noise_sigma = 3;
  const auto sc = test_scenes::quads(sp);
  image<float> f(sc.img.width(), sc.img.height());
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) f(x, y) = sc.img(x, y) * 2.5f;
  lsd_params wide;
  wide.scale = 0.5;
  wide.sigma_scale = 1.2;
  wide.refine = false;
  lsd_params unscaled;
  unscaled.scale = 1.0;
  for (const lsd_params& p : {lsd_params{}, lsd_params::paper(), unscaled, wide}) {
    lsd_workspace ws;
    std::vector<lsd_segment> out;
    detect_line_segments<std::uint8_t>(sc.img.view(), p, ws, out);
    detect_line_segments<float>(f.view(), p, ws, out);
    ASSERT_GT(out.size(), 0u);
    std::size_t allocations = 0;
    {
      test::count_allocations scope;
      detect_line_segments<std::uint8_t>(sc.img.view(), p, ws, out);
      detect_line_segments<float>(f.view(), p, ws, out);
      allocations = scope.count();
    }
    EXPECT_EQ(allocations, 0u) << "scale " << p.scale << " sigma_scale " << p.sigma_scale;
    EXPECT_GT(out.size(), 0u);
  }
}

TEST(image_alloc, gaussian_and_canny_same_size_allocate_nothing) {
  DOORGEOM_SKIP_WITHOUT_COUNTER();
  test_scenes::scene_params sp;
  sp.width = 320;
  sp.height = 240;
  const auto sc = test_scenes::quads(sp);
  image<std::uint8_t> out(sc.img.width(), sc.img.height());
  gaussian_workspace gws;
  canny_workspace cws;
  gaussian_blur<std::uint8_t>(sc.img.view(), out.view(), gaussian_params{}, gws);
  canny(sc.img.view(), out.view(), canny_params{}, cws);
  std::size_t allocations = 0;
  {
    test::count_allocations scope;
    for (int i = 0; i < 3; ++i) {
      gaussian_blur<std::uint8_t>(sc.img.view(), out.view(), gaussian_params{}, gws);
      canny(sc.img.view(), out.view(), canny_params{}, cws);
    }
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace test_image_lsd_alloc
