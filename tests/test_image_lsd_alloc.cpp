// SPDX-License-Identifier: BSD-3-Clause
// Proves that the image front end's hot paths allocate nothing once their workspace has seen an
// image of the same size: the global operator new is replaced by a counting one (for the whole
// test binary; counting costs one relaxed atomic increment).
#include <gtest/gtest.h>

#include <doorgeom/image/canny.hpp>
#include <doorgeom/image/gaussian.hpp>
#include <doorgeom/image/lsd.hpp>

#include "allocation_counter.hpp"
#include "image_scenes.hpp"

using namespace doorgeom;

#ifdef DOORGEOM_NO_ALLOCATION_COUNTER
#define DOORGEOM_NEEDS_ALLOCATION_COUNTER() \
  GTEST_SKIP() << "allocation counter disabled in sanitizer builds"
#else
#define DOORGEOM_NEEDS_ALLOCATION_COUNTER() (void)0
#endif

TEST(image_alloc, counting_hook_sees_allocations) {
  DOORGEOM_NEEDS_ALLOCATION_COUNTER();
  doorgeom::test::count_allocations scope;
  auto* v = new std::vector<int>(100);
  delete v;
  EXPECT_GE(scope.count(), 2u);  // the hook is live: the test can fail
}

TEST(image_alloc, lsd_same_size_allocates_nothing) {
  test_scenes::scene_params sp;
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
  DOORGEOM_NEEDS_ALLOCATION_COUNTER();
  doorgeom::test::count_allocations scope;
  std::size_t total = 0;
  for (int i = 0; i < 2; ++i) {
    total += detect_line_segments<std::uint8_t>(first.img.view(), p, ws).size();
    total += detect_line_segments<std::uint8_t>(second.img.view(), p, ws).size();
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_GT(total, 2 * n1);
}

TEST(image_alloc, gaussian_and_canny_same_size_allocate_nothing) {
  const auto sc = test_scenes::quads({});
  image<std::uint8_t> out(sc.img.width(), sc.img.height());
  gaussian_workspace gws;
  canny_workspace cws;
  gaussian_blur<std::uint8_t>(sc.img.view(), out.view(), gaussian_params{}, gws);
  canny(sc.img.view(), out.view(), canny_params{}, cws);
  DOORGEOM_NEEDS_ALLOCATION_COUNTER();
  doorgeom::test::count_allocations scope;
  for (int i = 0; i < 3; ++i) {
    gaussian_blur<std::uint8_t>(sc.img.view(), out.view(), gaussian_params{}, gws);
    canny(sc.img.view(), out.view(), canny_params{}, cws);
  }
  EXPECT_EQ(scope.count(), 0u);
}
