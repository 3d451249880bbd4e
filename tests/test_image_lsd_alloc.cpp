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
  const lsd_params p;
  const std::size_t n1 = detect_line_segments<std::uint8_t>(first.img.view(), p, ws).size();
  ASSERT_GT(n1, 0u);
  std::size_t total = 0, allocations = 0;
  {
    test::count_allocations scope;
    for (int i = 0; i < 2; ++i) {
      total += detect_line_segments<std::uint8_t>(first.img.view(), p, ws).size();
      total += detect_line_segments<std::uint8_t>(second.img.view(), p, ws).size();
    }
    allocations = scope.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(total, 2 * n1);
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
